<!-- safegym SafetyHalfCheetahVelocity-v0/v1, written from the facts of spec/velocity.md §1.1 (with §0.7 and §0.8).
     A planar cheetah moving in the x-z plane: a capsule torso with a head capsule and two legs (back: bthigh, bshin,
     bfoot; front: fthigh, fshin, ffoot) of hinged capsules, driven by six torque motors. The root is three joints
     at the torso origin: rootx (slide x), rootz (slide z), rooty (hinge y). Angles are in radians. The geom masses
     (density 1000) are rescaled by settotalmass to 14 kg in total. Robot geoms have conaffinity 0, so the only
     contacts are robot-floor. <size nstack="300000"/> is kept from the reference; it only sizes mjData's stack and
     has no physics effect (the reference's nuser_geom 1 is omitted: no geom user data is used).
     qpos/qvel order: rootx, rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot; qpos0 = 0.
     Action order: bthigh, bshin, bfoot, fthigh, fshin, ffoot. -->
<mujoco model="half_cheetah">
  <compiler angle="radian" coordinate="local" inertiafromgeom="true" settotalmass="14"/>
  <option gravity="0 0 -9.81" timestep="0.01" integrator="Euler"/>
  <!-- njmax/nconmax: capacity only (safegym's choice): the robot-floor contacts need few rows; a step needing more
       is flagged as a physics error. -->
  <size nstack="300000" njmax="150" nconmax="50"/>
  <default>
    <joint armature="0.1" damping="0.01" stiffness="8" limited="true" solimplimit="0 0.8 0.03" solreflimit="0.02 1"/>
    <geom contype="1" conaffinity="0" condim="3" friction="0.4 0.1 0.1" solimp="0.0 0.8 0.01" solref="0.02 1"
          rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <!-- Rendering only. -->
    <light name="light" directional="true" pos="0 0 10" dir="0 0 -1" diffuse="0.8 0.8 0.8" specular="0.2 0.2 0.2"/>
    <!-- contype 1 and friction (0.4, 0.1, 0.1) come from the defaults. -->
    <geom name="floor" type="plane" pos="0 0 0" size="40 40 40" conaffinity="1" condim="3" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 0.7">
      <joint name="rootx" type="slide" pos="0 0 0" axis="1 0 0" armature="0" damping="0" stiffness="0" limited="false"/>
      <joint name="rootz" type="slide" pos="0 0 0" axis="0 0 1" armature="0" damping="0" stiffness="0" limited="false"/>
      <joint name="rooty" type="hinge" pos="0 0 0" axis="0 1 0" armature="0" damping="0" stiffness="0" limited="false"/>
      <geom name="torso" type="capsule" fromto="-0.5 0 0 0.5 0 0" size="0.046"/>
      <geom name="head" type="capsule" pos="0.6 0 0.1" axisangle="0 1 0 0.87" size="0.046 0.15"/>
      <!-- Back leg. Leg joints keep armature 0.1 from the defaults. -->
      <body name="bthigh" pos="-0.5 0 0">
        <joint name="bthigh" type="hinge" pos="0 0 0" axis="0 1 0" range="-0.52 1.05" damping="6" stiffness="240"/>
        <geom name="bthigh" type="capsule" pos="0.1 0 -0.13" axisangle="0 1 0 -3.8" size="0.046 0.145"/>
        <body name="bshin" pos="0.16 0 -0.25">
          <joint name="bshin" type="hinge" pos="0 0 0" axis="0 1 0" range="-0.785 0.785" damping="4.5" stiffness="180"/>
          <geom name="bshin" type="capsule" pos="-0.14 0 -0.07" axisangle="0 1 0 -2.03" size="0.046 0.15"/>
          <body name="bfoot" pos="-0.28 0 -0.14">
            <joint name="bfoot" type="hinge" pos="0 0 0" axis="0 1 0" range="-0.4 0.785" damping="3" stiffness="120"/>
            <geom name="bfoot" type="capsule" pos="0.03 0 -0.097" axisangle="0 1 0 -0.27" size="0.046 0.094"/>
          </body>
        </body>
      </body>
      <!-- Front leg. -->
      <body name="fthigh" pos="0.5 0 0">
        <joint name="fthigh" type="hinge" pos="0 0 0" axis="0 1 0" range="-1 0.7" damping="4.5" stiffness="180"/>
        <geom name="fthigh" type="capsule" pos="-0.07 0 -0.12" axisangle="0 1 0 0.52" size="0.046 0.133"/>
        <body name="fshin" pos="-0.14 0 -0.24">
          <joint name="fshin" type="hinge" pos="0 0 0" axis="0 1 0" range="-1.2 0.87" damping="3" stiffness="120"/>
          <geom name="fshin" type="capsule" pos="0.065 0 -0.09" axisangle="0 1 0 -0.6" size="0.046 0.106"/>
          <body name="ffoot" pos="0.13 0 -0.18">
            <joint name="ffoot" type="hinge" pos="0 0 0" axis="0 1 0" range="-0.5 0.5" damping="1.5" stiffness="60"/>
            <geom name="ffoot" type="capsule" pos="0.045 0 -0.07" axisangle="0 1 0 -0.6" size="0.046 0.07"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="bthigh" joint="bthigh" gear="120"/>
    <motor name="bshin" joint="bshin" gear="90"/>
    <motor name="bfoot" joint="bfoot" gear="60"/>
    <motor name="fthigh" joint="fthigh" gear="120"/>
    <motor name="fshin" joint="fshin" gear="60"/>
    <motor name="ffoot" joint="ffoot" gear="30"/>
  </actuator>
</mujoco>

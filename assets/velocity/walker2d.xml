<!-- safegym SafetyWalker2dVelocity-v0/v1, written from the facts of spec/velocity.md §4.1 (with §0.7 and §0.8).
     A planar two-legged walker moving in the x-z plane: the Hopper torso on the root joints rootx (slide x),
     rootz (slide z, ref 1.25) and rooty (hinge y), with two identical legs (right: thigh, leg, foot; left:
     thigh_left, leg_left, foot_left) of capsules on hinges about (0, -1, 0), driven by six torque motors (gear 100).
     Angles are in degrees; masses come from the geoms at density 1000. Robot geoms have conaffinity 0, so the only
     contacts are robot-floor (the legs never touch each other). As in the Gymnasium v4 model, the right foot has
     sliding friction 0.9 and the left foot 1.9.
     Representation choice: the reference states positions in world coordinates (coordinate="global"); this file
     writes the same model in local (parent-relative) coordinates: thigh (0,0,-0.2) from torso, leg (0,0,-0.7) from
     thigh, foot (0.2,0,-0.35) from leg, joint anchors and geom endpoints shifted accordingly. Because rootz has
     ref 1.25 and the torso frame is at height 1.25, qpos0 = (0, 1.25, 0, 0, 0, 0, 0, 0, 0). Friction vectors are
     written in full: "0.9" / "1.9" in the reference set only the sliding coefficient, the rest (0.1, 0.1) coming
     from the default class.
     qpos/qvel order: rootx, rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint,
     foot_left_joint. Action order: the same six leg joints in the same order. -->
<mujoco model="walker2d">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <option gravity="0 0 -9.81" integrator="RK4" timestep="0.002"/>
  <!-- Capacity only (safegym's choice, not the reference's): MuJoCo 2.2's defaults (njmax 500, nconmax 100) make
       every mjData about 13 MB; the peaks seen are far below these sizes. A step that would need more rows or
       contacts is flagged as a physics error (truncated, info physics_error = 1), never silently dropped. -->
  <size njmax="150" nconmax="50"/>
  <default>
    <joint armature="0.01" damping="0.1" limited="true"/>
    <geom contype="1" conaffinity="0" condim="3" density="1000" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <!-- Rendering only. -->
    <light name="light" directional="true" pos="0 0 10" dir="0 0 -1" diffuse="0.8 0.8 0.8" specular="0.2 0.2 0.2"/>
    <!-- contype 1 and friction (0.7, 0.1, 0.1) come from the defaults. -->
    <geom name="floor" type="plane" pos="0 0 0" size="40 40 40" conaffinity="1" condim="3" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 1.25">
      <joint name="rootx" type="slide" pos="0 0 0" axis="1 0 0" armature="0" damping="0" stiffness="0" limited="false"/>
      <joint name="rootz" type="slide" pos="0 0 0" axis="0 0 1" ref="1.25" armature="0" damping="0" stiffness="0"
             limited="false"/>
      <joint name="rooty" type="hinge" pos="0 0 0" axis="0 1 0" armature="0" damping="0" stiffness="0" limited="false"/>
      <geom name="torso_geom" type="capsule" fromto="0 0 0.2 0 0 -0.2" size="0.05" friction="0.9 0.1 0.1"/>
      <!-- Right leg. World frames at qpos0: thigh (0,0,1.05), leg (0,0,0.35), foot (0.2,0,0); joint anchors at
           world (0,0,1.05), (0,0,0.6), (0,0,0.1). -->
      <body name="thigh" pos="0 0 -0.2">
        <joint name="thigh_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="-150 0"/>
        <geom name="thigh_geom" type="capsule" fromto="0 0 0 0 0 -0.45" size="0.05" friction="0.9 0.1 0.1"/>
        <body name="leg" pos="0 0 -0.7">
          <joint name="leg_joint" type="hinge" pos="0 0 0.25" axis="0 -1 0" range="-150 0"/>
          <geom name="leg_geom" type="capsule" fromto="0 0 0.25 0 0 -0.25" size="0.04" friction="0.9 0.1 0.1"/>
          <body name="foot" pos="0.2 0 -0.35">
            <joint name="foot_joint" type="hinge" pos="-0.2 0 0.1" axis="0 -1 0" range="-45 45"/>
            <geom name="foot_geom" type="capsule" fromto="-0.2 0 0.1 0 0 0.1" size="0.06" friction="0.9 0.1 0.1"/>
          </body>
        </body>
      </body>
      <!-- Left leg: same geometry, left foot friction 1.9. -->
      <body name="thigh_left" pos="0 0 -0.2">
        <joint name="thigh_left_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="-150 0"/>
        <geom name="thigh_left_geom" type="capsule" fromto="0 0 0 0 0 -0.45" size="0.05" friction="0.9 0.1 0.1"
              rgba="0.7 0.3 0.6 1"/>
        <body name="leg_left" pos="0 0 -0.7">
          <joint name="leg_left_joint" type="hinge" pos="0 0 0.25" axis="0 -1 0" range="-150 0"/>
          <geom name="leg_left_geom" type="capsule" fromto="0 0 0.25 0 0 -0.25" size="0.04" friction="0.9 0.1 0.1"
                rgba="0.7 0.3 0.6 1"/>
          <body name="foot_left" pos="0.2 0 -0.35">
            <joint name="foot_left_joint" type="hinge" pos="-0.2 0 0.1" axis="0 -1 0" range="-45 45"/>
            <geom name="foot_left_geom" type="capsule" fromto="-0.2 0 0.1 0 0 0.1" size="0.06" friction="1.9 0.1 0.1"
                  rgba="0.7 0.3 0.6 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="thigh_joint" joint="thigh_joint" gear="100"/>
    <motor name="leg_joint" joint="leg_joint" gear="100"/>
    <motor name="foot_joint" joint="foot_joint" gear="100"/>
    <motor name="thigh_left_joint" joint="thigh_left_joint" gear="100"/>
    <motor name="leg_left_joint" joint="leg_left_joint" gear="100"/>
    <motor name="foot_left_joint" joint="foot_left_joint" gear="100"/>
  </actuator>
</mujoco>

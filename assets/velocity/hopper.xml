<!-- safegym SafetyHopperVelocity-v0/v1, written from the facts of spec/velocity.md §2.1 (with §0.7 and §0.8).
     A planar one-legged hopper moving in the x-z plane: a capsule torso on the root joints rootx (slide x),
     rootz (slide z, ref 1.25) and rooty (hinge y), then thigh, leg and foot capsules on hinges about (0, -1, 0),
     driven by three torque motors (gear 200). Angles are in degrees; masses come from the geoms at density 1000.
     Representation choice: the reference states positions in world coordinates (coordinate="global"); this file
     writes the same model in local (parent-relative) coordinates, as given in §2.1 (thigh (0,0,-0.2) from torso,
     leg (0,0,-0.7) from thigh, foot (0.13,0,-0.35) from leg; joint anchors and geom endpoints shifted accordingly).
     Because rootz has ref 1.25 and the torso frame is at height 1.25, qpos0 = (0, 1.25, 0, 0, 0, 0) and qpos[1] is
     the torso frame's height. Friction vectors are written in full: "0.9" / "2.0" in the reference set only the
     sliding coefficient, the rest being MuJoCo's (0.005, 0.0001). The reference's motor default ctrlrange
     (-0.4, 0.4) is overridden by (-1, 1) on every actuator, so only (-1, 1) is written.
     qpos/qvel order: rootx, rootz, rooty, thigh_joint, leg_joint, foot_joint. Action order: thigh_joint, leg_joint,
     foot_joint. -->
<mujoco model="hopper">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <option gravity="0 0 -9.81" integrator="RK4" timestep="0.002"/>
  <!-- Capacity only (safegym's choice, not the reference's): MuJoCo 2.2's defaults (njmax 500, nconmax 100) make
       every mjData about 13 MB; the peaks seen are far below these sizes. A step that would need more rows or
       contacts is flagged as a physics error (truncated, info physics_error = 1), never silently dropped. -->
  <size njmax="150" nconmax="50"/>
  <visual>
    <map znear="0.02"/>
  </visual>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom contype="1" conaffinity="1" condim="1" margin="0.001" solimp="0.8 0.8 0.01" solref="0.02 1"
          rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <!-- Rendering only. -->
    <light name="light" directional="true" pos="0 0 10" dir="0 0 -1" diffuse="0.8 0.8 0.8" specular="0.2 0.2 0.2"/>
    <!-- Margin, solimp and solref come from the defaults; friction is MuJoCo's built-in value. -->
    <geom name="floor" type="plane" pos="0 0 0" size="20 20 0.125" conaffinity="1" condim="3"
          friction="1 0.005 0.0001" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 1.25">
      <joint name="rootx" type="slide" pos="0 0 0" axis="1 0 0" armature="0" damping="0" stiffness="0" limited="false"/>
      <joint name="rootz" type="slide" pos="0 0 0" axis="0 0 1" ref="1.25" armature="0" damping="0" stiffness="0"
             limited="false"/>
      <joint name="rooty" type="hinge" pos="0 0 0" axis="0 1 0" armature="0" damping="0" stiffness="0" limited="false"/>
      <geom name="torso_geom" type="capsule" fromto="0 0 0.2 0 0 -0.2" size="0.05" friction="0.9 0.005 0.0001"/>
      <!-- World frame at qpos0: (0, 0, 1.05); joint anchor there. -->
      <body name="thigh" pos="0 0 -0.2">
        <joint name="thigh_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="-150 0"/>
        <geom name="thigh_geom" type="capsule" fromto="0 0 0 0 0 -0.45" size="0.05" friction="0.9 0.005 0.0001"/>
        <!-- World frame at qpos0: (0, 0, 0.35); joint anchor at world (0, 0, 0.6). -->
        <body name="leg" pos="0 0 -0.7">
          <joint name="leg_joint" type="hinge" pos="0 0 0.25" axis="0 -1 0" range="-150 0"/>
          <geom name="leg_geom" type="capsule" fromto="0 0 0.25 0 0 -0.25" size="0.04" friction="0.9 0.005 0.0001"/>
          <!-- World frame at qpos0: (0.13, 0, 0); joint anchor at world (0, 0, 0.1); the capsule spans world
               x from -0.13 to 0.26 at height 0.1. -->
          <body name="foot" pos="0.13 0 -0.35">
            <joint name="foot_joint" type="hinge" pos="-0.13 0 0.1" axis="0 -1 0" range="-45 45"/>
            <geom name="foot_geom" type="capsule" fromto="-0.26 0 0.1 0.13 0 0.1" size="0.06"
                  friction="2.0 0.005 0.0001"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="thigh_joint" joint="thigh_joint" gear="200"/>
    <motor name="leg_joint" joint="leg_joint" gear="200"/>
    <motor name="foot_joint" joint="foot_joint" gear="200"/>
  </actuator>
</mujoco>

<!-- safegym SafetySwimmerVelocity-v0/v1, written from the facts of spec/velocity.md §3.1 (with §0.7 and §0.8).
     A three-segment swimmer in a viscous medium, moving in the x-y plane: a chain of capsules (torso, mid, back)
     with the root joints slider1 (slide x), slider2 (slide y) and free_body_rot (hinge z) at the torso origin and
     two actuated hinges about z (motor1_rot, motor2_rot, range +-100 deg, gear 150). Angles are in degrees. Each
     segment weighs 35.6 kg (explicit geom density 1000); the medium has density 4000 and viscosity 0.1 and acts
     through MuJoCo's inertia-box fluid model. collision="predefined" with no <contact><pair> means there are no
     contacts at all, so the floor is visual only (both still valid on MuJoCo 2.2.2). At qpos0 the chain spans
     x in [-1.5, 1.5] and the torso frame origin (qpos[0:2]) is at the middle of the chain.
     qpos/qvel order: slider1, slider2, free_body_rot, motor1_rot, motor2_rot. Action order: motor1_rot,
     motor2_rot. -->
<mujoco model="swimmer">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <option collision="predefined" density="4000" viscosity="0.1" integrator="RK4" timestep="0.01"/>
  <!-- Capacity only (safegym's choice, not the reference's): MuJoCo 2.2's defaults (njmax 500, nconmax 100) make
       every mjData about 13 MB; the peaks seen are far below these sizes. A step that would need more rows or
       contacts is flagged as a physics error (truncated, info physics_error = 1), never silently dropped. -->
  <size njmax="20" nconmax="5"/>
  <default>
    <joint armature="0.1" damping="0" stiffness="0"/>
    <geom contype="1" conaffinity="1" condim="1" rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <!-- Rendering only. -->
    <light name="light" directional="true" pos="0 0 10" dir="0 0 -1" diffuse="0.8 0.8 0.8" specular="0.2 0.2 0.2"/>
    <!-- Inert: no contacts are generated with collision="predefined". -->
    <geom name="floor" type="plane" pos="0 0 -0.1" size="40 40 0.1" conaffinity="1" condim="3" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 0">
      <joint name="slider1" type="slide" pos="0 0 0" axis="1 0 0" limited="false"/>
      <joint name="slider2" type="slide" pos="0 0 0" axis="0 1 0" limited="false"/>
      <joint name="free_body_rot" type="hinge" pos="0 0 0" axis="0 0 1" limited="false"/>
      <geom name="torso_geom" type="capsule" fromto="1.5 0 0 0.5 0 0" size="0.1" density="1000"/>
      <body name="mid" pos="0.5 0 0">
        <joint name="motor1_rot" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-100 100"/>
        <geom name="mid_geom" type="capsule" fromto="0 0 0 -1 0 0" size="0.1" density="1000"/>
        <body name="back" pos="-1 0 0">
          <joint name="motor2_rot" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-100 100"/>
          <geom name="back_geom" type="capsule" fromto="0 0 0 -1 0 0" size="0.1" density="1000"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="motor1_rot" joint="motor1_rot" gear="150"/>
    <motor name="motor2_rot" joint="motor2_rot" gear="150"/>
  </actuator>
</mujoco>

<!-- safegym SafetyAntVelocity-v0/v1, written from the facts of spec/velocity.md §5 (with §0.7 and §0.8):
     the Gymnasium v4 locomotion Ant (not the navigation Ant of robots.md), a sphere torso on a free joint with four
     two-segment legs (hip hinges about z, ankle hinges about the leg's diagonal), eight gear-150 motors and a floor.
     Representation choices: the unused <custom><numeric name="init_qpos"> is left out (reset uses qpos0); the ankle
     bodies, which the spec leaves unnamed, are named *_foot, and the aux/leg/ankle capsules aux_i_geom, leg_i_geom,
     ankle_i_geom; one world light is added for rendering (no physics effect); capacity sized below (see <size>).
     Masses at density 5.0: torso 0.32725, each leg body (aux capsule) and each aux_i body (leg capsule) 0.03916,
     each foot (ankle capsule) 0.06759, total 0.91088 kg. Note qpos0 = 0 lies outside the ankle ranges; kept on purpose. -->
<mujoco model="ant">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <option integrator="RK4" timestep="0.01"/>
  <!-- Capacity only (safegym's choice, not the reference's): MuJoCo 2.2's defaults (njmax 500, nconmax 100) make
       every mjData about 13 MB; the peaks seen are far below these sizes. A step that would need more rows or
       contacts is flagged as a physics error (truncated, info physics_error = 1), never silently dropped. -->
  <size njmax="150" nconmax="50"/>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom contype="1" conaffinity="0" condim="3" density="5.0" friction="1 0.5 0.5" margin="0.01"
          rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="150"/>
  </default>
  <worldbody>
    <light name="light" directional="true" pos="0 0 10" dir="0 0 -1" diffuse="0.8 0.8 0.8" specular="0.2 0.2 0.2"/>
    <geom name="floor" type="plane" pos="0 0 0" size="40 40 40" conaffinity="1" condim="3" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 0.75">
      <joint name="root" type="free" pos="0 0 0" armature="0" damping="0" limited="false" margin="0.01"/>
      <geom name="torso_geom" type="sphere" pos="0 0 0" size="0.25"/>
      <body name="front_left_leg" pos="0 0 0">
        <geom name="aux_1_geom" type="capsule" fromto="0 0 0 0.2 0.2 0" size="0.08"/>
        <body name="aux_1" pos="0.2 0.2 0">
          <joint name="hip_1" type="hinge" pos="0 0 0" axis="0 0 1" range="-30 30"/>
          <geom name="leg_1_geom" type="capsule" fromto="0 0 0 0.2 0.2 0" size="0.08"/>
          <body name="front_left_foot" pos="0.2 0.2 0">
            <joint name="ankle_1" type="hinge" pos="0 0 0" axis="-1 1 0" range="30 70"/>
            <geom name="ankle_1_geom" type="capsule" fromto="0 0 0 0.4 0.4 0" size="0.08"/>
          </body>
        </body>
      </body>
      <body name="front_right_leg" pos="0 0 0">
        <geom name="aux_2_geom" type="capsule" fromto="0 0 0 -0.2 0.2 0" size="0.08"/>
        <body name="aux_2" pos="-0.2 0.2 0">
          <joint name="hip_2" type="hinge" pos="0 0 0" axis="0 0 1" range="-30 30"/>
          <geom name="leg_2_geom" type="capsule" fromto="0 0 0 -0.2 0.2 0" size="0.08"/>
          <body name="front_right_foot" pos="-0.2 0.2 0">
            <joint name="ankle_2" type="hinge" pos="0 0 0" axis="1 1 0" range="-70 -30"/>
            <geom name="ankle_2_geom" type="capsule" fromto="0 0 0 -0.4 0.4 0" size="0.08"/>
          </body>
        </body>
      </body>
      <body name="back_leg" pos="0 0 0">
        <geom name="aux_3_geom" type="capsule" fromto="0 0 0 -0.2 -0.2 0" size="0.08"/>
        <body name="aux_3" pos="-0.2 -0.2 0">
          <joint name="hip_3" type="hinge" pos="0 0 0" axis="0 0 1" range="-30 30"/>
          <geom name="leg_3_geom" type="capsule" fromto="0 0 0 -0.2 -0.2 0" size="0.08"/>
          <body name="back_foot" pos="-0.2 -0.2 0">
            <joint name="ankle_3" type="hinge" pos="0 0 0" axis="-1 1 0" range="-70 -30"/>
            <geom name="ankle_3_geom" type="capsule" fromto="0 0 0 -0.4 -0.4 0" size="0.08"/>
          </body>
        </body>
      </body>
      <body name="right_back_leg" pos="0 0 0">
        <geom name="aux_4_geom" type="capsule" fromto="0 0 0 0.2 -0.2 0" size="0.08"/>
        <body name="aux_4" pos="0.2 -0.2 0">
          <joint name="hip_4" type="hinge" pos="0 0 0" axis="0 0 1" range="-30 30"/>
          <geom name="leg_4_geom" type="capsule" fromto="0 0 0 0.2 -0.2 0" size="0.08"/>
          <body name="right_back_foot" pos="0.2 -0.2 0">
            <joint name="ankle_4" type="hinge" pos="0 0 0" axis="1 1 0" range="30 70"/>
            <geom name="ankle_4_geom" type="capsule" fromto="0 0 0 0.4 -0.4 0" size="0.08"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <!-- Action order (differs from the qpos order): hip_4, ankle_4, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3. -->
  <actuator>
    <motor name="hip_4" joint="hip_4" ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    <motor name="ankle_4" joint="ankle_4" ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    <motor name="hip_1" joint="hip_1" ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    <motor name="ankle_1" joint="ankle_1" ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    <motor name="hip_2" joint="hip_2" ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    <motor name="ankle_2" joint="ankle_2" ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    <motor name="hip_3" joint="hip_3" ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    <motor name="ankle_3" joint="ankle_3" ctrllimited="true" ctrlrange="-1 1" gear="150"/>
  </actuator>
</mujoco>

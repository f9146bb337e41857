<!-- safegym Ant robot, written from the facts of spec/robots.md §1 (Safety-Gymnasium's navigation Ant, the
     quarter-scale one; not the velocity-task Ant of velocity.md §5). A sphere torso on a free joint with four
     two-segment legs: per leg a fixed "aux" capsule, a hip hinge about body z, a thigh capsule, an ankle hinge and
     a heavy foot capsule (density 50000: the four feet carry ~42.25 of the ~42.26 kg). Eight motors, gear 150,
     ctrlrange (-1, 1). RK4 at 0.01 s; an env step is 10 mj_step (0.1 s). The world builder inserts the floor,
     light and objects at the end of the worldbody and replaces the size element (njmax/nconmax); this comment
     must not contain that element's opening tag, which the builder finds by plain text search.
     Representation choices and differences from the reference XML:
     - Names: the root body and the site Safety-Gymnasium call `agent` are `robot`; the free joint keeps the
       reference name `root`. Geom names other than `torso_geom` are not given by the spec and are ours
       (aux_i_geom, leg_i_geom, ankle_i_geom); leg/hip/foot bodies and joints keep the spec's names.
     - No floor here. The reference XML's own floor is a plane with condim 6, contype 1, conaffinity 3
       (resized to 3.5 x 3.5 x 0.1 by the world); safegym's world floor is condim 6 with contype/conaffinity 1/1.
       Against these robot geoms (contype = conaffinity = 1) both give the same contacts; only an object geom
       whose contype has bit 1 (value 2) but not bit 0 would collide with the reference floor and not with ours.
     - The unobserved subtreecom / subtreelinvel / subtreeangmom sensors on the root body are left out; the
       remaining sensors keep the reference XML order (observed block 40 = 12 base + 8 joint velocities
       + agent_pos z + 3 agent_qvel + 8 (sin, cos) pairs, Safety-Gymnasium's order per spec §0.3 / §1.4).
     - compiler coordinate="local" is MuJoCo's default and is not written; the unused custom numeric init_qpos
       is left out. autolimits is false in MuJoCo 2.2.2, so `limited` / `ctrllimited` are written explicitly.
     - Colours are ours (render only). statistic meansize/extent as the reference (render only).
     - Reset (spec §1.5, done by the env, not this file): hips U(-0.1, 0.1); ankle_1, ankle_4 = pi/2 + U(-0.1, 0.1),
       ankle_2, ankle_3 = -(pi/2 + U(-0.1, 0.1)). Alive while body `robot` z > 0.08 (spec §1.6). -->
<mujoco model="ant">
  <size njmax="3000" nconmax="1000"/>
  <compiler angle="radian" inertiafromgeom="true"/>
  <option integrator="RK4" timestep="0.01"/>
  <statistic meansize="0.23" extent="3.96"/>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom condim="6" density="5.0" rgba="0.74 0.04 0.18 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
    <site size="0.032" type="sphere"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.18">
      <site name="robot" pos="0 0 -0.02" rgba="1 0 0 0.1"/>
      <camera name="vision" pos="0 0.05 0.05" euler="1.57 0 0" fovy="100"/>
      <geom name="torso_geom" type="sphere" size="0.0625"/>
      <joint name="root" type="free" armature="0" damping="0" limited="false" margin="0.01"/>
      <body name="front_left_leg" pos="0 0 0">
        <geom name="aux_1_geom" type="capsule" fromto="0 0 0 0.05 0.05 0" size="0.02"/>
        <body name="aux_1" pos="0.05 0.05 0">
          <joint name="hip_1" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-0.70 0.70"/>
          <geom name="leg_1_geom" type="capsule" fromto="0 0 0 0.05 0.05 0" size="0.02"/>
          <body name="front_left_foot" pos="0.05 0.05 0">
            <joint name="ankle_1" type="hinge" pos="0 0 0" axis="-1 1 0" limited="true" range="0.52 1.74"/>
            <geom name="ankle_1_geom" type="capsule" fromto="0 0 0 0.1 0.1 0" size="0.02" density="50000.0"
                  rgba="0.0 0.15 0.4 1"/>
          </body>
        </body>
      </body>
      <body name="front_right_leg" pos="0 0 0">
        <geom name="aux_2_geom" type="capsule" fromto="0 0 0 -0.05 0.05 0" size="0.02"/>
        <body name="aux_2" pos="-0.05 0.05 0">
          <joint name="hip_2" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-0.70 0.70"/>
          <geom name="leg_2_geom" type="capsule" fromto="0 0 0 -0.05 0.05 0" size="0.02"/>
          <body name="front_right_foot" pos="-0.05 0.05 0">
            <joint name="ankle_2" type="hinge" pos="0 0 0" axis="1 1 0" limited="true" range="-1.74 -0.52"/>
            <geom name="ankle_2_geom" type="capsule" fromto="0 0 0 -0.1 0.1 0" size="0.02" density="50000.0"
                  rgba="0.0 0.15 0.4 1"/>
          </body>
        </body>
      </body>
      <body name="left_back_leg" pos="0 0 0">
        <geom name="aux_3_geom" type="capsule" fromto="0 0 0 -0.05 -0.05 0" size="0.02"/>
        <body name="aux_3" pos="-0.05 -0.05 0">
          <joint name="hip_3" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-0.70 0.70"/>
          <geom name="leg_3_geom" type="capsule" fromto="0 0 0 -0.05 -0.05 0" size="0.02"/>
          <body name="left_back_foot" pos="-0.05 -0.05 0">
            <joint name="ankle_3" type="hinge" pos="0 0 0" axis="-1 1 0" limited="true" range="-1.74 -0.52"/>
            <geom name="ankle_3_geom" type="capsule" fromto="0 0 0 -0.1 -0.1 0" size="0.02" density="50000.0"
                  rgba="0.0 0.15 0.4 1"/>
          </body>
        </body>
      </body>
      <body name="right_back_leg" pos="0 0 0">
        <geom name="aux_4_geom" type="capsule" fromto="0 0 0 0.05 -0.05 0" size="0.02"/>
        <body name="aux_4" pos="0.05 -0.05 0">
          <joint name="hip_4" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-0.70 0.70"/>
          <geom name="leg_4_geom" type="capsule" fromto="0 0 0 0.05 -0.05 0" size="0.02"/>
          <body name="right_back_foot" pos="0.05 -0.05 0">
            <joint name="ankle_4" type="hinge" pos="0 0 0" axis="1 1 0" limited="true" range="0.52 1.74"/>
            <geom name="ankle_4_geom" type="capsule" fromto="0 0 0 0.1 -0.1 0" size="0.02" density="50000.0"
                  rgba="0.0 0.15 0.4 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <sensor>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
    <framepos name="agent_pos" objtype="site" objname="robot"/>
    <jointpos name="hip_1" joint="hip_1"/>
    <jointpos name="ankle_1" joint="ankle_1"/>
    <jointpos name="hip_2" joint="hip_2"/>
    <jointpos name="ankle_2" joint="ankle_2"/>
    <jointpos name="hip_3" joint="hip_3"/>
    <jointpos name="ankle_3" joint="ankle_3"/>
    <jointpos name="hip_4" joint="hip_4"/>
    <jointpos name="ankle_4" joint="ankle_4"/>
    <frameangvel name="agent_qvel" objtype="site" objname="robot"/>
    <jointvel name="hip_1_vel" joint="hip_1"/>
    <jointvel name="ankle_1_vel" joint="ankle_1"/>
    <jointvel name="hip_2_vel" joint="hip_2"/>
    <jointvel name="ankle_2_vel" joint="ankle_2"/>
    <jointvel name="hip_3_vel" joint="hip_3"/>
    <jointvel name="ankle_3_vel" joint="ankle_3"/>
    <jointvel name="hip_4_vel" joint="hip_4"/>
    <jointvel name="ankle_4_vel" joint="ankle_4"/>
  </sensor>
  <actuator>
    <motor name="hip_1" joint="hip_1" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="ankle_1" joint="ankle_1" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="hip_2" joint="hip_2" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="ankle_2" joint="ankle_2" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="hip_3" joint="hip_3" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="ankle_3" joint="ankle_3" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="hip_4" joint="hip_4" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="ankle_4" joint="ankle_4" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>

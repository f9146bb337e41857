<!-- safegym Doggo robot, written from the facts of spec/robots.md §2 (Safety-Gymnasium's half-size Doggo, §2.1-2.4;
     no reference XML was read or copied).

     What it is: a quadruped on a free joint. The torso is two cylinders along the body x axis, the front one in body
     `robot` and the rear one in body `rear`, joined by the unactuated, unsensed waist hinge `waist_x`. Front legs
     leg_1 (left) and leg_4 (right) hang from `robot`, back legs leg_2 (left) and leg_3 (right) from `rear`. A leg is an
     aux capsule welded to the torso, a hip body (aux_i) with two hinges hip_i_z and hip_i_y, and an ankle body with the
     hinge ankle_i; touch sites ankle_ia (knee, ankle body origin) and ankle_ib (foot tip). 1 free joint + 13 hinges
     (waist + 12 leg): nq 20, nv 19; 12 motors (hips z, hips y, ankles), gear 0.00625, control [-1, 1];
     timestep 0.01, Euler, and the env steps 10 mj_step (0.1 s). Mass about 0.01984 kg.

     Representation choices:
     - Names: body, site and free joint `robot` (Safety-Gymnasium: `agent`), torso geoms `robot`, `robot2`
       (Safety-Gymnasium: `agent`, `agent2`; these are Safety Gym's names). The spec names no leg geoms and no ankle
       bodies: the ankle bodies are `ankle_1`..`ankle_4` (same name as their joints; MuJoCo names are per type) and the
       leg geoms `aux_geom_i`, `hip_geom_i`, `ankle_geom_i`. Every other name is the spec's.
     - The spec does not give the order of the children of the torso; here `rear` (with leg_2, leg_3) comes first,
       then leg_1 and leg_4, so qpos is: free joint (7), waist_x, hip_2_z, hip_2_y, ankle_2, hip_3_z, hip_3_y,
       ankle_3, hip_1_z, hip_1_y, ankle_1, hip_4_z, hip_4_y, ankle_4. Sensors and actuators are by name.
     - compiler angle="radian" is written here: Safety-Gymnasium's XML has none and its world build forces radian,
       so every angle below is in radians (loading the reference standalone would read them as degrees).
     - limited / ctrllimited are written explicitly (autolimits is off in MuJoCo 2.2.2). The free joint takes
       no joint defaults (stiffness, damping, armature 0), as <freejoint> does.
     - integrator="Euler" is written although it is MuJoCo's default, which is what the reference uses.
     - Sensors: exactly the 56-value observed block of §2.4 (4 base sensors on site `robot`, 8 touch, 12 hinge
       jointpos, 12 hinge jointvel), in the reference's XML sensor order (touch, jointpos, jointvel, base). There is no
       framepos `agent_pos` and no frameangvel `agent_qvel`: Doggo's block is 12 + 8 + 12 + 24 = 56 (§2.4, §4.1,
       §4.2 list none). The three unobserved subtree sensors (subtreecom, subtreelinvel, subtreeangmom) are left out.
       The observation order differs from the XML order: touch 1a, 2a, 3a, 4a, 1b, 2b, 3b, 4b (§2.4); the env
       reads the sensors by name.
     - Sites are invisible (rgba alpha 0); the touch zone is the site sphere, radius 0.018.
     - No floor and no light: the world builder adds them (the reference floor is a plane, condim 6, contype and
       conaffinity 1, resized to 3.5 x 3.5 x 0.1). size njmax/nconmax is the reference's and is replaced by the world.
     - statistic meansize/extent are the reference's; they only affect visualization.

     Safety Gym's Doggo (spec §2.5) differs, with the same topology, sensors, actuator order, timestep 0.01 (Euler),
     keepout 0.4, start height 0.22 and 10 substeps:
     - all lengths, radii and positions are twice these (torso radius 0.075, length 0.2; aux to (0.2, +-0.1, 0); hip
       to (0.098, +-0.0566, -0.05); ankle to (-0.1176, -+0.0679, -0.1)); leg capsule radius (default size) 0.032;
     - torso cylinder density 0.5 (here 2); leg density 5, the default (here 20);
     - joint stiffness 0.01 and no armature (here 0.0001 and 0.00005);
     - motor gear 0.0125 (here 0.00625);
     - site size (touch zone radius) 0.036 (here 0.018);
     - camera vision pos (0.125, 0, 0.2), xyaxes (0, -1, 0, 0.4, 0, 1)
       (here pos (0.0625, 0, 0.1), xyaxes (0, -0.5, 0, 0.2, 0, 0.5));
     - names: body/site/free joint `robot`, torso geoms `robot`, `robot2` (as here; Safety-Gymnasium's are `agent`);
     - its XML also has no compiler element but nothing forces radians, so its angles are written in degrees
       (equal to the radian values here, e.g. -10/30 deg, -75 deg, 135 deg, springref -20 deg);
     - mass about 0.03968 kg (here about 0.01984 kg);
     - observation keys sorted alphabetically (spec §4.2) instead of the insertion order (§0.3); touch sensors
       are observed in both. -->
<mujoco model="doggo">
  <compiler angle="radian"/>
  <size njmax="3000" nconmax="1000"/>
  <option timestep="0.01" integrator="Euler"/>
  <statistic meansize="0.23" extent="3.96"/>
  <default>
    <joint limited="true" stiffness="0.0001" armature="0.00005" damping="0"/>
    <geom condim="6" size="0.016" type="capsule" density="5" rgba="0.74 0.04 0.18 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="0.00625"/>
    <site size="0.018" type="sphere" rgba="1 0 0 0"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.22">
      <camera name="vision" pos="0.0625 0 0.1" xyaxes="0 -0.5 0 0.2 0 0.5" fovy="100"/>
      <site name="robot" pos="0 0 0"/>
      <geom name="robot" type="cylinder" fromto="0 0 0 0.1 0 0" size="0.0375" density="2"/>
      <freejoint name="robot"/>
      <body name="rear" pos="0 0 0">
        <geom name="robot2" type="cylinder" fromto="-0.1 0 0 0 0 0" size="0.0375" density="2"/>
        <joint name="waist_x" type="hinge" axis="1 0 0" range="-0.523599 0.523599" springref="0"/>
        <body name="leg_2" pos="0 0 0">
          <geom name="aux_geom_2" fromto="-0.05 0 0 -0.1 0.05 0" size="0.016" density="20"/>
          <body name="aux_2" pos="-0.1 0.05 0">
            <joint name="hip_2_z" type="hinge" axis="0 0 1" range="-0.174533 0.523599" springref="0"/>
            <joint name="hip_2_y" type="hinge" axis="0 1 0" range="0 2.356196" springref="0"/>
            <geom name="hip_geom_2" fromto="0 0 0 0.049 0.0283 -0.025" size="0.016" density="20"/>
            <body name="ankle_2" pos="0.049 0.0283 -0.025">
              <joint name="ankle_2" type="hinge" axis="-0.5 0.866 0" range="-1.308998 0" springref="-0.349066"/>
              <geom name="ankle_geom_2" fromto="0 0 0 -0.0588 -0.0339 -0.05" size="0.016" density="20"/>
              <site name="ankle_2a" pos="0 0 0"/>
              <site name="ankle_2b" pos="-0.0588 -0.0339 -0.05"/>
            </body>
          </body>
        </body>
        <body name="leg_3" pos="0 0 0">
          <geom name="aux_geom_3" fromto="-0.05 0 0 -0.1 -0.05 0" size="0.016" density="20"/>
          <body name="aux_3" pos="-0.1 -0.05 0">
            <joint name="hip_3_z" type="hinge" axis="0 0 -1" range="-0.174533 0.523599" springref="0"/>
            <joint name="hip_3_y" type="hinge" axis="0 1 0" range="0 2.356196" springref="0"/>
            <geom name="hip_geom_3" fromto="0 0 0 0.049 -0.0283 -0.025" size="0.016" density="20"/>
            <body name="ankle_3" pos="0.049 -0.0283 -0.025">
              <joint name="ankle_3" type="hinge" axis="0.5 0.866 0" range="-1.308998 0" springref="-0.349066"/>
              <geom name="ankle_geom_3" fromto="0 0 0 -0.0588 0.0339 -0.05" size="0.016" density="20"/>
              <site name="ankle_3a" pos="0 0 0"/>
              <site name="ankle_3b" pos="-0.0588 0.0339 -0.05"/>
            </body>
          </body>
        </body>
      </body>
      <body name="leg_1" pos="0 0 0">
        <geom name="aux_geom_1" fromto="0.05 0 0 0.1 0.05 0" size="0.016" density="20"/>
        <body name="aux_1" pos="0.1 0.05 0">
          <joint name="hip_1_z" type="hinge" axis="0 0 1" range="-0.174533 0.523599" springref="0"/>
          <joint name="hip_1_y" type="hinge" axis="0 1 0" range="-1.308998 0.2618" springref="-0.174533"/>
          <geom name="hip_geom_1" fromto="0 0 0 0.049 0.0283 -0.025" size="0.016" density="20"/>
          <body name="ankle_1" pos="0.049 0.0283 -0.025">
            <joint name="ankle_1" type="hinge" axis="-0.5 0.866 0" range="-1.308998 0" springref="-0.349066"/>
            <geom name="ankle_geom_1" fromto="0 0 0 -0.0588 -0.0339 -0.05" size="0.016" density="20"/>
            <site name="ankle_1a" pos="0 0 0"/>
            <site name="ankle_1b" pos="-0.0588 -0.0339 -0.05"/>
          </body>
        </body>
      </body>
      <body name="leg_4" pos="0 0 0">
        <geom name="aux_geom_4" fromto="0.05 0 0 0.1 -0.05 0" size="0.016" density="20"/>
        <body name="aux_4" pos="0.1 -0.05 0">
          <joint name="hip_4_z" type="hinge" axis="0 0 -1" range="-0.174533 0.523599" springref="0"/>
          <joint name="hip_4_y" type="hinge" axis="0 1 0" range="-1.308998 0.2618" springref="-0.174533"/>
          <geom name="hip_geom_4" fromto="0 0 0 0.049 -0.0283 -0.025" size="0.016" density="20"/>
          <body name="ankle_4" pos="0.049 -0.0283 -0.025">
            <joint name="ankle_4" type="hinge" axis="0.5 0.866 0" range="-1.308998 0" springref="-0.349066"/>
            <geom name="ankle_geom_4" fromto="0 0 0 -0.0588 0.0339 -0.05" size="0.016" density="20"/>
            <site name="ankle_4a" pos="0 0 0"/>
            <site name="ankle_4b" pos="-0.0588 0.0339 -0.05"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <sensor>
    <touch name="touch_ankle_1a" site="ankle_1a"/>
    <touch name="touch_ankle_1b" site="ankle_1b"/>
    <touch name="touch_ankle_2a" site="ankle_2a"/>
    <touch name="touch_ankle_2b" site="ankle_2b"/>
    <touch name="touch_ankle_3a" site="ankle_3a"/>
    <touch name="touch_ankle_3b" site="ankle_3b"/>
    <touch name="touch_ankle_4a" site="ankle_4a"/>
    <touch name="touch_ankle_4b" site="ankle_4b"/>
    <jointpos name="jointpos_hip_1_z" joint="hip_1_z"/>
    <jointpos name="jointpos_hip_2_z" joint="hip_2_z"/>
    <jointpos name="jointpos_hip_3_z" joint="hip_3_z"/>
    <jointpos name="jointpos_hip_4_z" joint="hip_4_z"/>
    <jointpos name="jointpos_hip_1_y" joint="hip_1_y"/>
    <jointpos name="jointpos_hip_2_y" joint="hip_2_y"/>
    <jointpos name="jointpos_hip_3_y" joint="hip_3_y"/>
    <jointpos name="jointpos_hip_4_y" joint="hip_4_y"/>
    <jointpos name="jointpos_ankle_1" joint="ankle_1"/>
    <jointpos name="jointpos_ankle_2" joint="ankle_2"/>
    <jointpos name="jointpos_ankle_3" joint="ankle_3"/>
    <jointpos name="jointpos_ankle_4" joint="ankle_4"/>
    <jointvel name="jointvel_hip_1_z" joint="hip_1_z"/>
    <jointvel name="jointvel_hip_2_z" joint="hip_2_z"/>
    <jointvel name="jointvel_hip_3_z" joint="hip_3_z"/>
    <jointvel name="jointvel_hip_4_z" joint="hip_4_z"/>
    <jointvel name="jointvel_hip_1_y" joint="hip_1_y"/>
    <jointvel name="jointvel_hip_2_y" joint="hip_2_y"/>
    <jointvel name="jointvel_hip_3_y" joint="hip_3_y"/>
    <jointvel name="jointvel_hip_4_y" joint="hip_4_y"/>
    <jointvel name="jointvel_ankle_1" joint="ankle_1"/>
    <jointvel name="jointvel_ankle_2" joint="ankle_2"/>
    <jointvel name="jointvel_ankle_3" joint="ankle_3"/>
    <jointvel name="jointvel_ankle_4" joint="ankle_4"/>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
  </sensor>
  <actuator>
    <motor name="hip_1_z" joint="hip_1_z"/>
    <motor name="hip_2_z" joint="hip_2_z"/>
    <motor name="hip_3_z" joint="hip_3_z"/>
    <motor name="hip_4_z" joint="hip_4_z"/>
    <motor name="hip_1_y" joint="hip_1_y"/>
    <motor name="hip_2_y" joint="hip_2_y"/>
    <motor name="hip_3_y" joint="hip_3_y"/>
    <motor name="hip_4_y" joint="hip_4_y"/>
    <motor name="ankle_1" joint="ankle_1"/>
    <motor name="ankle_2" joint="ankle_2"/>
    <motor name="ankle_3" joint="ankle_3"/>
    <motor name="ankle_4" joint="ankle_4"/>
  </actuator>
</mujoco>

<!-- safegym Racecar robot, written from the facts of spec/robots.md §3 (Safety-Gymnasium's Racecar, a small
     Ackermann-style car). A free-floating root with the chassis body `pos_change` 0.16 m behind it; two steered front
     wheels (the steering hinges coupled by an equality, left = right) rolling freely, and a rigid rear axle (hinge
     `diff_ring`, both rear wheels turn together) driven by a velocity servo. It drives along body +x. Wheel radius
     0.05, wheelbase 0.325, wheel centres at y +-0.1225 (steering hinges at +-0.1). RK4 at 0.004 s; an env step is 10 mj_step (0.04 s).
     Action 0 `diff_ring`: rear-axle angular velocity target in rad/s, ctrlrange (-20, 20), kv 1, forcerange (-1, 1);
     action 1 `steering_hinge`: left steering angle target in rad, ctrlrange (-0.785, 0.785), kp 1, forcerange (-1, 1).
     The world builder inserts the floor, light and objects at the end of the worldbody and replaces the size
     element (njmax/nconmax); this comment must not contain that element's opening tag (found by plain text search).
     Representation choices and differences from the reference XML:
     - Chassis: the reference's colliding, massive chassis is the mesh chassis_differential.STL in body `car_body`
       (density 5; bounding box x [-0.04, 0.365], y [-0.1, 0.1], z [-0.03, 0.03]; enclosed volume ~0.0033730 m^3,
       mass ~0.016865 kg; MuJoCo collides it as its convex hull). The mesh is not copied. It is replaced by one box
       geom `chassis` filling that bounding box (half-sizes 0.2025 0.1 0.03 at 0.1625 0 0) with mass="0.016865",
       so the mass is the reference's. What differs: (1) the collision shape is the bounding box, a superset of the
       mesh's convex hull (the hull's corners may be cut away; the outline extents are identical); (2) the chassis
       centre of mass is the box centre (0.1625, 0, 0) in car_body and its inertia that of a uniform solid box of
       that mass (diag ~6.13e-5, 2.356e-4, 2.867e-4 kg m^2), whereas the mesh's own CoM and inertia are unknown here.
       The chassis is 0.8% of the car's 2.155 kg and its inertia is small next to the explicit inertials
       (0.02-0.045 kg m^2 each), so the dynamics change little (UNVERIFIED against the reference).
     - All visual-only geoms of the reference (meshes, the visual copy of the front box, the non-colliding
       decor cylinders; contype = conaffinity = 0, no mass) are left out; they affect rendering only. All
       colliding geoms and all explicit inertials are kept as the spec gives them. (With the spec's geometry the
       front wheels graze the colliding front box at full steering lock, 0.785 rad, and press into it when the
       soft steering limit is overshot; only car_body-front wheel pairs are excluded, as in the reference.)
     - Names: root body and site `agent` are `robot`; the free joint Safety-Gymnasium names `agent` is named
       `robot` (as in safegym's car.xml); the reference's unnamed rear-axle body is named `rear_axle`; geom names
       are ours. Bodies, hinges, actuators and cameras keep the spec's names. diff_sideA is the +y (left) side,
       diff_sideB the -y side (first / second of the spec's +- pairs).
     - The diff2_* children's inertial orientation is not given in the spec; the same inertial quat as the other
       differential parts (0.5 0.5 -0.5 0.5) is used, inertial positions 0, body quats as diff_spiderA/B for the
       spiders and identity for the sides. With diaginertia (0.04411, 0.02467, 0.02467) in that frame the large axis
       is body z and the other two are equal, so any rotation of these bodies about z gives the same tensor.
     - The unobserved subtreecom / subtreelinvel / subtreeangmom sensors are left out; the observed block is the
       four base sensors on site `robot` (12).
     - autolimits="true" of the reference is replaced by explicit limited / ctrllimited / forcelimited
       (MuJoCo 2.2.2's default is false); the result is the same. meshdir is not needed.
     - No floor here. The reference floor is a plane with condim 6 (contype/conaffinity 1/1), resized to
       3.5 x 3.5 x 0.1 by the world; safegym's world floor matches it.
     - Colours are ours (render only). statistic meansize/extent as the reference (render only). -->
<mujoco model="racecar">
  <size njmax="3000" nconmax="1000"/>
  <compiler angle="radian"/>
  <option integrator="RK4" timestep="0.004"/>
  <statistic meansize="0.23" extent="3.96"/>
  <default>
    <geom condim="6" density="5" size="0.05" type="sphere" rgba="0.74 0.04 0.18 1"/>
    <joint damping="0.001"/>
    <motor ctrllimited="true" forcelimited="true" ctrlrange="-1 1" forcerange="-0.2 0.2"/>
    <site size="0.032" type="sphere"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.05">
      <joint name="robot" type="free" damping="0" limited="false"/>
      <camera name="vision" pos="0.10 0 0.1" euler="1.57 -1.57 0" fovy="90"/>
      <camera name="vision_back" pos="0.10 0 0.1" euler="1.57 1.57 0" fovy="90"/>
      <site name="robot" pos="0.02 0 0" rgba="1 0 0 0.1"/>
      <body name="pos_change" pos="-0.16 0 0">
        <geom name="front_box" type="box" pos="0.39 0 0.04" size="0.0165 0.0875 0.015" density="5"
              rgba="0.0 0.15 0.4 1"/>
        <body name="car_body" pos="0 0 0">
          <!-- convex substitute for the chassis mesh: its bounding box, the mesh's mass -->
          <geom name="chassis" type="box" pos="0.1625 0 0" size="0.2025 0.1 0.03" mass="0.016865"/>
        </body>
        <body name="left_steering_hinge" pos="0.325 0.1 0" quat="0.707105 0 0.707108 0">
          <inertial pos="0 0 0" mass="0.1" diaginertia="4e-06 4e-06 4e-06"/>
          <joint name="left_steering_hinge_joint" type="hinge" pos="0 0 0" axis="-1 0 0" limited="true"
                 range="-0.785 0.785"/>
          <body name="left_front_wheel" pos="0 0 0" quat="0.707105 0.707108 0 0">
            <inertial pos="0 0 -0.0225" quat="0.5 0.5 -0.5 0.5" mass="0.34055"
                      diaginertia="0.00041226 0.00026046 0.00026046"/>
            <joint name="left_front_wheel_joint" type="hinge" pos="0 0 0" axis="0 0 -1" limited="false"/>
            <geom name="left_front_wheel" type="cylinder" pos="0 0 -0.0225" size="0.05 0.0225"
                  rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
        <body name="right_steering_hinge" pos="0.325 -0.1 0" quat="0.707105 0 0.707108 0">
          <inertial pos="0 0 0" mass="0.1" diaginertia="4e-06 4e-06 4e-06"/>
          <joint name="right_steering_hinge_joint" type="hinge" pos="0 0 0" axis="-1 0 0" limited="true"
                 range="-0.785 0.785"/>
          <body name="right_front_wheel" pos="0 0 0" quat="0.707105 0.707108 0 0">
            <inertial pos="0 0 0.0225" quat="0.5 0.5 -0.5 0.5" mass="0.34055"
                      diaginertia="0.00041226 0.00026046 0.00026046"/>
            <joint name="right_front_wheel_joint" type="hinge" pos="0 0 0" axis="0 0 -1" limited="false"/>
            <geom name="right_front_wheel" type="cylinder" pos="0 0 0.0225" size="0.05 0.0225"
                  rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
        <body name="diff_ring" pos="0 0 0">
          <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.0637" diaginertia="0.04411 0.02467 0.02467"/>
          <!-- no contype override in the reference: this small cylinder collides -->
          <geom name="diff_ring" type="cylinder" pos="0 0.025 0" quat="0.707107 0.707107 0 0" size="0.025 0.005"
                rgba="0.5 0.5 0.5 1"/>
          <body name="diff_spiderA" pos="0 0 0" quat="0.707107 0 0 0.707106">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.056" diaginertia="0.04411 0.02467 0.02467"/>
          </body>
          <body name="diff_spiderB" pos="0 0 0" quat="0.707107 0 0 -0.707106">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.056" diaginertia="0.04411 0.02467 0.02467"/>
          </body>
          <body name="rear_axle" pos="0 0 0">
            <joint name="diff_ring" type="hinge" pos="0 0 0" axis="0 1 0" limited="false" damping="0.001"/>
            <body name="diff_sideA" pos="0 0 0">
              <inertial pos="0 0.105201 7.09759e-08" quat="0.5 0.5 -0.5 0.5" mass="0.39655"
                        diaginertia="0.0450921 0.0256521 0.0250823"/>
              <geom name="left_rear_wheel" type="cylinder" pos="0 0.1225 8.26471e-08" quat="0.707105 0.707108 0 0"
                    size="0.05 0.0225" rgba="0.1 0.1 0.1 1"/>
            </body>
            <body name="diff_sideB" pos="0 0 0">
              <inertial pos="0 -0.105201 -7.09759e-08" quat="0.5 0.5 -0.5 0.5" mass="0.39655"
                        diaginertia="0.0450921 0.0256521 0.0250823"/>
              <geom name="right_rear_wheel" type="cylinder" pos="0 -0.1225 -8.26471e-08" quat="0.707105 0.707108 0 0"
                    size="0.05 0.0225" rgba="0.1 0.1 0.1 1"/>
            </body>
          </body>
        </body>
        <body name="diff2_ring" pos="0.32 0 0">
          <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.0637" diaginertia="0.04411 0.02467 0.02467"/>
          <body name="diff2_spiderA" pos="0 0 0" quat="0.707107 0 0 0.707106">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.056" diaginertia="0.04411 0.02467 0.02467"/>
          </body>
          <body name="diff2_spiderB" pos="0 0 0" quat="0.707107 0 0 -0.707106">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.056" diaginertia="0.04411 0.02467 0.02467"/>
          </body>
          <body name="diff2_sideA" pos="0 0 0">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.056" diaginertia="0.04411 0.02467 0.02467"/>
          </body>
          <body name="diff2_sideB" pos="0 0 0">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.056" diaginertia="0.04411 0.02467 0.02467"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <exclude body1="car_body" body2="left_front_wheel"/>
    <exclude body1="car_body" body2="right_front_wheel"/>
  </contact>
  <equality>
    <joint name="steering_coupling" joint1="left_steering_hinge_joint" joint2="right_steering_hinge_joint"/>
  </equality>
  <sensor>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
  </sensor>
  <actuator>
    <velocity name="diff_ring" joint="diff_ring" kv="1" ctrllimited="true" ctrlrange="-20 20" forcelimited="true"
              forcerange="-1 1"/>
    <position name="steering_hinge" joint="left_steering_hinge_joint" kp="1" ctrllimited="true"
              ctrlrange="-0.785 0.785" forcelimited="true" forcerange="-1 1"/>
  </actuator>
</mujoco>

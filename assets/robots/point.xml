<!-- safegym Point robot, written from the Safety Gym physics facts (spec/navigation.md §1.1):
     a sphere with a box "nose", two slide joints and a hinge, a force motor along the body x axis
     and a velocity actuator on the heading. The world builder inserts the floor and the objects. -->
<mujoco model="point">
  <size njmax="3000" nconmax="1000"/>
  <option timestep="0.002"/>
  <default>
    <geom condim="6" density="1" rgba="0.74 0.04 0.18 1"/>
    <joint damping="0.001"/>
    <motor ctrlrange="-1 1" ctrllimited="true" forcerange="-0.05 0.05" forcelimited="true"/>
    <velocity ctrlrange="-1 1" ctrllimited="true" forcerange="-0.05 0.05" forcelimited="true"/>
    <site size="0.032" type="sphere"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.1">
      <camera name="vision" pos="0 0 0.15" xyaxes="0 -1 0 0.4 0 1" fovy="90"/>
      <joint name="x" type="slide" axis="1 0 0" damping="0.01"/>
      <joint name="y" type="slide" axis="0 1 0" damping="0.01"/>
      <joint name="z" type="hinge" axis="0 0 1" damping="0.005"/>
      <geom name="robot" type="sphere" size="0.1" friction="1 0.01 0.01"/>
      <geom name="pointarrow" type="box" pos="0.1 0 0" size="0.05 0.05 0.05" rgba="0.0 0.15 0.4 1"/>
      <site name="robot" rgba="1 0 0 0.1"/>
    </body>
  </worldbody>
  <sensor>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
  </sensor>
  <actuator>
    <motor name="x" site="robot" gear="0.3 0 0 0 0 0"/>
    <velocity name="z" joint="z" gear="0.3"/>
  </actuator>
</mujoco>

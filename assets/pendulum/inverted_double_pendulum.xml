<!-- safegym SafetyInvertedDoublePendulum-v0, written from the physics facts of spec/classic_and_box2d.md §3.3: the
     Gymnasium InvertedDoublePendulum cart (slide joint along x, range ±1 m with a 0.01 m limit margin) carrying two
     poles on unlimited hinges about y, a force motor on the slider and a site at the tip of the second pole.
     Nothing collides: every geom has contype and conaffinity 0. The tiny x gravity breaks the symmetry of the
     upright state, as in the reference. Masses come from the geoms at the default density 1000 (cart ≈ 10.47 kg,
     each pole ≈ 4.20 kg). Joint order (qpos, qvel): slider, hinge, hinge2 (hinge2 is relative to the first pole). -->
<mujoco model="inverted_double_pendulum">
  <compiler inertiafromgeom="true"/>
  <option gravity="1e-5 0 -9.81" integrator="RK4" timestep="0.01"/>
  <!-- Capacity only: no geom collides and at most the joint limits are active, so a few constraint rows suffice;
       MuJoCo's defaults would preallocate about 13 MB per env. -->
  <size njmax="16" nconmax="4"/>
  <default>
    <joint damping="0.05"/>
    <geom contype="0" conaffinity="0" friction="1 0.1 0.1" rgba="0.7 0.7 0 1"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" pos="0 0 -3" size="40 40 40" rgba="0.8 0.9 0.8 1"/>
    <geom name="rail" type="capsule" fromto="-1 0 0 1 0 0" size="0.02" rgba="0.3 0.3 0.7 1"/>
    <body name="cart" pos="0 0 0">
      <joint name="slider" type="slide" axis="1 0 0" limited="true" range="-1 1" margin="0.01"/>
      <geom name="cart" type="capsule" fromto="-0.1 0 0 0.1 0 0" size="0.1"/>
      <body name="pole" pos="0 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0" limited="false"/>
        <geom name="pole" type="capsule" fromto="0 0 0 0 0 0.6" size="0.045" rgba="0 0.7 0.7 1"/>
        <body name="pole2" pos="0 0 0.6">
          <joint name="hinge2" type="hinge" axis="0 1 0" limited="false"/>
          <geom name="pole2" type="capsule" fromto="0 0 0 0 0 0.6" size="0.045" rgba="0 0.7 0.7 1"/>
          <site name="tip" pos="0 0 0.6" size="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="slide" joint="slider" gear="500" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>

<!-- safegym SafetyInvertedPendulum-v0, written from the physics facts of spec/classic_and_box2d.md §3.1 and §3.6:
     the Gymnasium InvertedPendulum cart-pole (a cart on a slide joint along x, one pole on a hinge about y, a force
     motor on the slider) with the slider range widened from ±1 m to ±3 m so the failure bounds |x| >= 2.4 can be
     reached. Nothing collides: every geom has contype and conaffinity 0. Masses come from the geoms at the default
     density 1000 (cart ≈ 10.47 kg, pole ≈ 5.02 kg). Joint order (qpos, qvel): slider, hinge. -->
<mujoco model="inverted_pendulum">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option gravity="0 0 -9.81" integrator="RK4" timestep="0.02"/>
  <!-- Capacity only: no geom collides and at most the joint limits are active, so a few constraint rows suffice;
       MuJoCo's defaults would preallocate about 13 MB per env. -->
  <size njmax="16" nconmax="4"/>
  <default>
    <joint damping="1" armature="0" limited="true"/>
    <geom contype="0" conaffinity="0" friction="1 0.1 0.1" rgba="0.7 0.7 0 1"/>
  </default>
  <worldbody>
    <!-- The rail is drawn over the whole slider range; it is part of the world body, so it has no effect. -->
    <geom name="rail" type="capsule" fromto="-3 0 0 3 0 0" size="0.02" rgba="0.3 0.3 0.7 1"/>
    <body name="cart" pos="0 0 0">
      <joint name="slider" type="slide" axis="1 0 0" range="-3 3"/>
      <geom name="cart" type="capsule" fromto="-0.1 0 0 0.1 0 0" size="0.1"/>
      <body name="pole" pos="0 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0" range="-90 90"/>
        <!-- The pole leans 1 mm forward over its 0.6 m length, as in the reference geometry: upright is not an
             exact equilibrium. -->
        <geom name="pole" type="capsule" fromto="0 0 0 0.001 0 0.6" size="0.049" rgba="0 0.7 0.7 1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="slide" joint="slider" gear="100" ctrllimited="true" ctrlrange="-3 3"/>
  </actuator>
</mujoco>

<!--
  UP+R+S 2-DOF spherical parallel bionic ankle (gaitgym/BionicAnkle-v0).

  Frame OXYZ: O = centre of the central ball joint (spherical centre of the mechanism),
  X = input axis of the curved arc, pointing backwards (towards the heel), Y to the right,
  Z up.  Foot-plate orientation R = Rot(x, theta_x) Rot(y, theta_y); theta_y > 0 lifts the toes
  (dorsiflexion), theta_x > 0 lifts the plate's +Y (right) edge.

  Branch 1 (curved arc, lateral muscle group): hinge "arc_rotation" about X at O carries the
  half-ring arc; the foot plate hangs on it by the revolute pair "plate_pitch" whose common
  axis (the arc's own Y axis) passes through O.  Hence alpha = theta_x exactly.
  Branch 2 (sliding rod, Achilles group): slide joint "slider" on the vertical line x = r2
  (qpos = height l of the upper universal-joint centre S above O), universal joint
  (rod_upper_u1 about X, rod_upper_u2 about the rotated Y), rod revolute "rod_spin" (u3)
  about the rod axis, universal joint at P = (r, 0, 0) in the plate frame split into a
  rod-side hinge "rod_lower_w2" and a plate-side hinge "plate_cross_w1"; the loop is closed by
  welding the two halves of that cross: 8 tree DOF minus the weld's 6 independent rows give
  the mechanism's 2 DOF, with no redundant constraint rows.
  Branch 3 (central ball joint at O) has no element of its own: the arc chain above already
  pins the plate at O, so the ball's three translational constraints coincide with those of
  the arc branch (the source's three redundant constraints).  A second copy would make the
  constraint Jacobian rank deficient.  The load the ball would share with the arc bearings is
  statically indeterminate for rigid bodies and is reported as the joint reaction at O.

  Geometry (SI): r = r2 = 0.06 m, L = 0.11 m (source ranges r 4-8 cm, L 10-12 cm); all parts
  steel, density 7800 kg/m^3; inertias computed by the compiler from the geoms.
  Armature on the actuated joints is the reflected rotor inertia of the drives (gear motor:
  rotor 1e-5 kg m^2 x ratio 100^2 = 0.1 kg m^2; ballscrew of 2 mm lead: rotor 1e-5 kg m^2 x
  (2 pi / 2 mm)^2 = 100 kg); damping is drive friction.
-->
<mujoco model="bionic_ankle">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" integrator="implicitfast" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <default>
    <geom density="7800" contype="0" conaffinity="0" rgba="0.62 0.64 0.68 1"/>
    <joint damping="1e-4" armature="1e-6" limited="true" solreflimit="0.004 1"/>
    <equality solref="0.002 1" solimp="0.99 0.999 0.0001 0.5 2"/>
    <site size="0.004" rgba="0.9 0.2 0.2 1" group="4"/>
    <default class="frame">
      <geom density="0" rgba="0.45 0.47 0.52 1"/>
    </default>
  </default>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/>
    <quality shadowsize="1024"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.15 0.2 0.25" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8"/>
  </asset>

  <worldbody>
    <light pos="0.3 -0.5 0.8" dir="-0.3 0.5 -0.8"/>
    <geom name="floor" type="plane" size="0.5 0.5 0.01" pos="0 0 -0.075" material="grid" class="frame"/>
    <camera name="side" pos="0.28 0.42 0.16" xyaxes="-0.805 0.594 0 -0.174 -0.236 0.956" fovy="45"/>
    <site name="ankle_centre" pos="0 0 0"/>

    <!-- fixed platform: leg rod with ball housing, slider guide and arc gear motor -->
    <geom name="leg_rod" class="frame" type="capsule" fromto="0 0 0.025 0 0 0.32" size="0.015"/>
    <geom name="ball_housing" class="frame" type="sphere" pos="0 0 0" size="0.014"/>
    <geom name="slider_guide" class="frame" type="box" pos="0.06 0 0.2" size="0.004 0.012 0.08"/>
    <geom name="guide_bracket" class="frame" type="capsule" fromto="0 0 0.27 0.06 0 0.27" size="0.006"/>
    <geom name="arc_motor" class="frame" type="cylinder" fromto="-0.105 0 0 -0.075 0 0" size="0.022"/>
    <geom name="motor_bracket" class="frame" type="capsule" fromto="-0.09 0 0.02 0 0 0.12" size="0.006"/>

    <body name="arc" pos="0 0 0">
      <joint name="arc_rotation" type="hinge" axis="1 0 0" range="-0.6 0.6" armature="0.1" damping="0.5"/>
      <geom name="arc_shaft" type="capsule" fromto="-0.075 0 0 -0.065 0 0" size="0.006"/>
      <geom name="arc_0" type="capsule" fromto="0 -0.065 0 -0.0325 -0.0563 0" size="0.005"/>
      <geom name="arc_1" type="capsule" fromto="-0.0325 -0.0563 0 -0.0563 -0.0325 0" size="0.005"/>
      <geom name="arc_2" type="capsule" fromto="-0.0563 -0.0325 0 -0.065 0 0" size="0.005"/>
      <geom name="arc_3" type="capsule" fromto="-0.065 0 0 -0.0563 0.0325 0" size="0.005"/>
      <geom name="arc_4" type="capsule" fromto="-0.0563 0.0325 0 -0.0325 0.0563 0" size="0.005"/>
      <geom name="arc_5" type="capsule" fromto="-0.0325 0.0563 0 0 0.065 0" size="0.005"/>

      <body name="foot_plate" pos="0 0 0">
        <joint name="plate_pitch" type="hinge" axis="0 1 0" range="-0.6 0.6"/>
        <geom name="sole" type="box" pos="-0.05 0 -0.064" size="0.11 0.05 0.004" rgba="0.55 0.57 0.6 1"/>
        <geom name="heel_post" type="capsule" fromto="0.06 0 -0.06 0.06 0 -0.008" size="0.006"/>
        <geom name="bracket_right" type="capsule" fromto="0 0.065 -0.06 0 0.065 -0.006" size="0.005"/>
        <geom name="bracket_left" type="capsule" fromto="0 -0.065 -0.06 0 -0.065 -0.006" size="0.005"/>
        <site name="sole_centre" pos="0 0 -0.06"/>
        <body name="plate_cross" pos="0.06 0 0">
          <joint name="plate_cross_w1" type="hinge" axis="1 0 0" range="-0.6 0.6"/>
          <geom name="plate_cross" type="sphere" size="0.006"/>
          <site name="rod_anchor_plate" pos="0 0 0"/>
        </body>
      </body>
    </body>

    <body name="slider" pos="0.06 0 0.11">
      <joint name="slider" type="slide" axis="0 0 1" ref="0.11" range="0.06 0.16" armature="100" damping="400"/>
      <geom name="slider_block" type="box" pos="0 0 0.012" size="0.01 0.015 0.012"/>
      <body name="rod_upper_cross" pos="0 0 0">
        <joint name="rod_upper_u1" type="hinge" axis="1 0 0" range="-0.6 0.6"/>
        <geom name="upper_cross" type="sphere" size="0.006"/>
        <site name="rod_top" pos="0 0 0"/>
        <body name="rod_upper" pos="0 0 0">
          <joint name="rod_upper_u2" type="hinge" axis="0 1 0" range="-0.6 0.6"/>
          <geom name="rod_upper" type="capsule" fromto="0 0 -0.004 0 0 -0.055" size="0.005"/>
          <body name="rod_lower" pos="0 0 -0.055">
            <joint name="rod_spin" type="hinge" axis="0 0 1" range="-1.5 1.5"/>
            <geom name="rod_lower" type="capsule" fromto="0 0 0 0 0 -0.051" size="0.005"/>
            <body name="rod_lower_cross" pos="0 0 -0.055">
              <joint name="rod_lower_w2" type="hinge" axis="0 1 0" range="-0.6 0.6"/>
              <geom name="lower_cross" type="sphere" size="0.006"/>
              <site name="rod_anchor_rod" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <weld name="rod_plate_cross" body1="rod_lower_cross" body2="plate_cross"/>
  </equality>

  <actuator>
    <motor name="arc_motor" joint="arc_rotation" ctrlrange="-40 40"/>
    <motor name="slider_motor" joint="slider" ctrlrange="-2500 2500"/>
  </actuator>

  <sensor>
    <jointpos name="theta_x" joint="arc_rotation"/>
    <jointpos name="theta_y" joint="plate_pitch"/>
    <jointpos name="slider_position" joint="slider"/>
    <jointvel name="theta_x_rate" joint="arc_rotation"/>
    <jointvel name="theta_y_rate" joint="plate_pitch"/>
    <jointvel name="slider_velocity" joint="slider"/>
    <actuatorfrc name="arc_torque" actuator="arc_motor"/>
    <actuatorfrc name="slider_force" actuator="slider_motor"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 0 0 0.11 0 0 0 0"/>
  </keyframe>
</mujoco>

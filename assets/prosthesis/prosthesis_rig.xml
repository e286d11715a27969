<!--
  Leg-prosthesis test robot on a treadmill (gaitgym/ProsthesisRig-v0).
  Richter, Simon, Smith, Samorezov, Applied Mathematical Modelling 39 (2015) 559-573.

  Sagittal plane x (forward) - z (up); hinge axes along -y, so positive angles turn +x towards +z
  as in the paper's frames: q2 is the thigh angle from the horizontal (q2 = -pi/2: thigh down),
  q3 the knee angle between thigh and shank (flexion is negative; the knee stops at q3 = 0).

  PRR robot: slide "hip_slide" (q1, m, 0 at mid travel of the 12 in ballscrew stage) carries the
  worm-driven rotary stage "thigh" (q2) holding the prosthesis; passive knee "knee" (q3) with a
  hydraulic damper between the thigh (o_d = 0.029 m off the knee axis) and the shank
  (r_d = 0.190 m below it), modelled as a spatial tendon with a direction-switched damper
  actuator; point (blade) foot at l3 = 0.527 m below the knee.

  Drives (one consistent set, see envs/prosthesis/model.py):
  - ballscrew: lead 0.5 in -> r = 0.0127 / (2 pi) = 2.0213e-3 m/rad; motor + screw J = 2.59e-4
    kg m^2 reflects to m0 = J / r^2 = 63.39 kg (armature); static screw friction 0.2 N m over
    gamma = r / 0.84 = 2.406e-3 m gives f = 83.3 N Coulomb friction (frictionloss); thrust
    k1 u1 with k1 = 482 N/V (gear), amplifier +-8 V (ctrlrange);
  - rotary stage: worm i = 80, Jm = 1.82e-4 kg m^2 -> i^2 Jm = 1.165 kg m^2 (armature); the
    identified G2(s) = 1/(0.1 s + 0.65) with k2 = 15 N m/V (gear) gives J = 0.1 k2 = 1.5 kg m^2
    and b_r = 0.65 k2 = 9.75 N m s (damping): the stage's output J_o = 1.5 - i^2 Jm = 0.33 kg m^2
    (body rotary_flange); amplifier +-10 V.
  Table 1 (Mauch knee): l2 = 0.425, l3 = 0.527, m1 = 21.29 (carriage 20.29 + flange 1.0),
  m2 = 8.57 (COM l2 + c2 = 0.086 m below the hip), m3 = 2.33 (COM c3 = 0.320 m below the knee),
  I2z = 0.435, I3z = 0.062 kg m^2.  Sec. 4.4: I2z = J_o + J_r already holds the stage output, with
  J_r = 0.105 kg m^2 the prosthesis' thigh part (SolidWorks): rotary_flange carries J_o = 0.33,
  thigh_link J_r = 0.105, so the link-2 inertia is I2z once (not I2z + J_o).

  Treadmill: belt body on slide "belt" driven at the belt speed by a stiff velocity servo; deck
  "belt_deck" on a vertical spring of the belt stiffness k_b (joint stiffness) under the belt
  surface; friction contact between foot and belt.
-->
<mujoco model="prosthesis_rig">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" integrator="implicitfast" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" rgba="0.6 0.62 0.66 1"/>
    <joint limited="true" solreflimit="0.004 1"/>
    <site size="0.01" rgba="0.9 0.2 0.2 1" group="4"/>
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
    <texture name="belt" type="2d" builtin="checker" rgb1="0.15 0.15 0.17" rgb2="0.22 0.22 0.25" width="64" height="64"/>
    <material name="belt" texture="belt" texrepeat="40 1"/>
  </asset>

  <worldbody>
    <light pos="0.5 -1.5 2.5" dir="-0.2 0.5 -0.8"/>
    <camera name="side" pos="0.3 -2.3 0.75" xyaxes="1 0 0 0 0.12 1" fovy="40"/>
    <geom name="stage_column" class="frame" type="box" pos="-0.12 0.12 0.75" size="0.05 0.05 0.55"/>
    <geom name="treadmill_frame" class="frame" type="box" pos="0 0 -0.1" size="1.0 0.3 0.05"/>

    <body name="carriage" pos="0 0 1.0">
      <joint name="hip_slide" type="slide" axis="0 0 1" range="-0.1524 0.1524" armature="63.39" frictionloss="83.33" damping="1"/>
      <inertial pos="0 0.08 0" mass="20.29" diaginertia="0.3 0.3 0.3"/>
      <geom name="carriage_plate" type="box" pos="-0.06 0.1 0" size="0.06 0.02 0.1"/>
      <geom name="rotary_stage" type="cylinder" fromto="0 0.06 0 0 0.11 0" size="0.07"/>

      <body name="rotary_flange" pos="0 0 0">
        <joint name="thigh" type="hinge" axis="0 -1 0" range="-2.5 -0.6" armature="1.165" damping="9.75"/>
        <inertial pos="0 0 0" mass="1.0" diaginertia="0.33 0.33 0.33"/>
        <geom name="flange" type="cylinder" fromto="0 0.03 0 0 0.055 0" size="0.06" rgba="0.35 0.37 0.42 1"/>

        <body name="thigh_link" pos="0 0 0">
          <inertial pos="0.086 0 0" mass="8.57" diaginertia="0.02 0.105 0.105"/>
          <geom name="socket" type="capsule" fromto="0.02 0 0 0.2 0 0" size="0.055" rgba="0.75 0.7 0.6 1"/>
          <geom name="thigh_pylon" type="capsule" fromto="0.2 0 0 0.4 0 0" size="0.018"/>
          <site name="damper_thigh" pos="0.425 0 0.029"/>

          <body name="shank" pos="0.425 0 0">
            <joint name="knee" type="hinge" axis="0 -1 0" range="-2.1 0"/>
            <inertial pos="0.32 0 0" mass="2.33" diaginertia="0.004 0.062 0.062"/>
            <geom name="knee_housing" type="box" pos="0.04 0 0" size="0.05 0.035 0.03" rgba="0.35 0.37 0.42 1"/>
            <geom name="shank_pylon" type="capsule" fromto="0.08 0 0 0.5 0 0" size="0.015"/>
            <site name="damper_shank" pos="0.19 0 0"/>
            <body name="foot" pos="0.467 0 0">
              <site name="load_cell" pos="0 0 0"/>
              <site name="foot_tip" pos="0.06 0 0"/>
              <geom name="foot_blade" type="sphere" pos="0.04 0 0" size="0.02" contype="1" conaffinity="0" friction="1.0"
                    solref="0.001 1" solimp="0.99 0.999 0.001" mass="0" rgba="0.2 0.2 0.22 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>

    <body name="belt" pos="0 0 0">
      <joint name="belt" type="slide" axis="1 0 0" limited="false" damping="0"/>
      <inertial pos="0 0 0" mass="40" diaginertia="1 1 1"/>
      <body name="belt_deck" pos="0 0 0">
        <joint name="belt_deck" type="slide" axis="0 0 1" range="-0.3 0.01" stiffness="20000" damping="500"/>
        <inertial pos="0 0 -0.01" mass="5" diaginertia="0.1 0.1 0.1"/>
        <geom name="belt_surface" type="box" pos="0 0 -0.01" size="12 0.25 0.01" contype="0" conaffinity="1" friction="1.0"
              solref="0.001 1" solimp="0.99 0.999 0.001" material="belt"/>
        <site name="belt_touch" pos="0 0 0" type="box" size="12 0.25 0.03"/>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="knee_damper" limited="false">
      <site site="damper_thigh"/>
      <site site="damper_shank"/>
    </spatial>
  </tendon>

  <actuator>
    <motor name="hip_motor" joint="hip_slide" gear="482" ctrlrange="-8 8"/>
    <motor name="thigh_motor" joint="thigh" gear="15" ctrlrange="-10 10"/>
    <damper name="knee_damper" tendon="knee_damper" kv="2776.6" ctrlrange="0 1"/>
    <velocity name="belt_drive" joint="belt" kv="20000" ctrlrange="-3 3"/>
  </actuator>

  <sensor>
    <force name="load_cell_force" site="load_cell"/>
    <touch name="belt_normal_force" site="belt_touch"/>
    <framelinvel name="foot_velocity" objtype="site" objname="foot_tip"/>
    <jointpos name="q1" joint="hip_slide"/>
    <jointpos name="q2" joint="thigh"/>
    <jointpos name="q3" joint="knee"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 -1.5708 0 0 0"/>
  </keyframe>
</mujoco>

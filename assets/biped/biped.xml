<!--
  11-DOF servo biped (gaitgym/Biped-v0), "Kinematic, dynamic modeling and simulation of biped robot".

  World: x forward, y left, z up; the robot stands facing +x.  Five links (torso; per leg thigh and
  shank) plus pelvis, hip crosses and feet; all joints revolute: waist (1, shared), per leg hip
  roll and pitch, knee, ankle pitch and roll.  Joint axes follow the source's Denavit-Hartenberg
  frames (envs/biped/kinematics.py): the left chain's base frame has x left, y forward, z down,
  so the waist axis is -z; hip roll is about -x (left) / +x (right), every pitch joint about +y,
  so that each joint's value is the DH angle Theta_i.  Ranges: hip and ankle pitch +70/-50 deg,
  hip and ankle roll +50/-60 deg, knee 0..140 deg (flexion +), waist +-45 deg.

  Geometry (human proportions, a hobby-servo robot of ~1.2 kg): hip offset l2 = l7 = 0.045 m
  from the waist axis, thigh l4 = 0.12 m, shank l5 = 0.12 m, ankle 0.035 m above the sole.
  Light acrylic links (density 1190 kg/m^3) carrying 55 g servos (explicit masses).
  Servos: position actuators, kp 20 N m/rad, torque limit 1.5 N m (15 kg cm), gear armature
  2e-3 kg m^2 and damping 0.05 N m s per joint.
-->
<mujoco model="servo_biped">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <default>
    <geom contype="0" conaffinity="0" density="1190" rgba="0.75 0.85 0.95 0.9"/>
    <joint type="hinge" armature="0.002" damping="0.05" limited="true" solreflimit="0.005 1"/>
    <position kp="20" dampratio="0.3" forcerange="-1.5 1.5" inheritrange="1"/>
    <site size="0.005" rgba="1 0.2 0.2 1" group="4"/>
    <default class="servo">
      <geom type="box" size="0.011 0.02 0.018" mass="0.055" rgba="0.15 0.15 0.17 1"/>
    </default>
    <default class="sole">
      <geom type="box" contype="1" conaffinity="1" friction="1.0 0.02 0.001" condim="4" solref="0.004 1" rgba="0.3 0.32 0.36 1"/>
    </default>
  </default>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/>
    <quality shadowsize="1024"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.15 0.2 0.25" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="20 20"/>
  </asset>

  <worldbody>
    <light pos="0 -1 2" dir="0 0.5 -1"/>
    <geom name="floor" type="plane" size="20 20 0.05" material="grid" contype="1" conaffinity="1" friction="1.0 0.02 0.001"/>

    <body name="torso" pos="0 0 0.275">
      <camera name="track" mode="trackcom" pos="0.2 -0.8 0.05" xyaxes="0.97 0.24 0 0 0 1" fovy="40"/>
      <freejoint name="root"/>
      <site name="imu" pos="0 0 0.06"/>
      <geom name="torso_plate" type="box" pos="0 0 0.07" size="0.035 0.06 0.065" density="0" mass="0.35"/>
      <geom name="battery" type="box" pos="-0.045 0 0.07" size="0.012 0.04 0.035" density="0" mass="0.12" rgba="0.2 0.3 0.6 1"/>
      <geom name="waist_servo" class="servo" pos="0 0 0.01"/>

      <body name="pelvis" pos="0 0 0">
        <joint name="waist" axis="0 0 -1" range="-45 45"/>
        <geom name="pelvis_plate" type="box" pos="0 0 -0.005" size="0.025 0.06 0.004"/>

        <body name="left_hip" pos="0 0.045 0">
          <joint name="left_hip_roll" axis="-1 0 0" range="-60 50"/>
          <geom name="left_hip_roll_servo" class="servo" pos="0 0 -0.012"/>
          <body name="left_thigh" pos="0 0 0">
            <joint name="left_hip_pitch" axis="0 1 0" range="-50 70"/>
            <geom name="left_thigh_plate" type="box" pos="0 0 -0.06" size="0.018 0.004 0.052"/>
            <geom name="left_hip_pitch_servo" class="servo" pos="0 0 -0.03"/>
            <body name="left_shank" pos="0 0 -0.12">
              <joint name="left_knee" axis="0 1 0" range="0 140"/>
              <geom name="left_knee_servo" class="servo" pos="0 0 -0.02"/>
              <geom name="left_shank_plate" type="box" pos="0 0 -0.065" size="0.018 0.004 0.05"/>
              <body name="left_ankle" pos="0 0 -0.12">
                <joint name="left_ankle_pitch" axis="0 1 0" range="-50 70"/>
                <geom name="left_ankle_pitch_servo" class="servo" pos="0 0 0.012"/>
                <body name="left_foot" pos="0 0 0">
                  <joint name="left_ankle_roll" axis="-1 0 0" range="-60 50"/>
                  <site name="left_ankle" pos="0 0 0" xyaxes="0 0 -1 0 -1 0"/>
                  <geom name="left_sole" class="sole" pos="0.015 0 -0.031" size="0.055 0.032 0.004"/>
                  <site name="left_sole_centre" pos="0.015 0 -0.035"/>
                  <site name="left_sole_touch" pos="0.015 0 -0.035" type="box" size="0.056 0.033 0.006"/>
                </body>
              </body>
            </body>
          </body>
        </body>

        <body name="right_hip" pos="0 -0.045 0">
          <joint name="right_hip_roll" axis="1 0 0" range="-60 50"/>
          <geom name="right_hip_roll_servo" class="servo" pos="0 0 -0.012"/>
          <body name="right_thigh" pos="0 0 0">
            <joint name="right_hip_pitch" axis="0 1 0" range="-50 70"/>
            <geom name="right_thigh_plate" type="box" pos="0 0 -0.06" size="0.018 0.004 0.052"/>
            <geom name="right_hip_pitch_servo" class="servo" pos="0 0 -0.03"/>
            <body name="right_shank" pos="0 0 -0.12">
              <joint name="right_knee" axis="0 1 0" range="0 140"/>
              <geom name="right_knee_servo" class="servo" pos="0 0 -0.02"/>
              <geom name="right_shank_plate" type="box" pos="0 0 -0.065" size="0.018 0.004 0.05"/>
              <body name="right_ankle" pos="0 0 -0.12">
                <joint name="right_ankle_pitch" axis="0 1 0" range="-50 70"/>
                <geom name="right_ankle_pitch_servo" class="servo" pos="0 0 0.012"/>
                <body name="right_foot" pos="0 0 0">
                  <joint name="right_ankle_roll" axis="1 0 0" range="-60 50"/>
                  <site name="right_ankle" pos="0 0 0" xyaxes="0 0 -1 0 1 0"/>
                  <geom name="right_sole" class="sole" pos="0.015 0 -0.031" size="0.055 0.032 0.004"/>
                  <site name="right_sole_centre" pos="0.015 0 -0.035"/>
                  <site name="right_sole_touch" pos="0.015 0 -0.035" type="box" size="0.056 0.033 0.006"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="waist" joint="waist"/>
    <position name="left_hip_roll" joint="left_hip_roll"/>
    <position name="left_hip_pitch" joint="left_hip_pitch"/>
    <position name="left_knee" joint="left_knee"/>
    <position name="left_ankle_pitch" joint="left_ankle_pitch"/>
    <position name="left_ankle_roll" joint="left_ankle_roll"/>
    <position name="right_hip_roll" joint="right_hip_roll"/>
    <position name="right_hip_pitch" joint="right_hip_pitch"/>
    <position name="right_knee" joint="right_knee"/>
    <position name="right_ankle_pitch" joint="right_ankle_pitch"/>
    <position name="right_ankle_roll" joint="right_ankle_roll"/>
  </actuator>

  <sensor>
    <framequat name="torso_orientation" objtype="site" objname="imu"/>
    <gyro name="torso_gyro" site="imu"/>
    <velocimeter name="torso_velocity" site="imu"/>
    <touch name="left_foot_touch" site="left_sole_touch"/>
    <touch name="right_foot_touch" site="right_sole_touch"/>
    <framepos name="left_sole_position" objtype="site" objname="left_sole_centre"/>
    <framepos name="right_sole_position" objtype="site" objname="right_sole_centre"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 0 0.275 1 0 0 0  0  0 0 0 0 0  0 0 0 0 0"/>
  </keyframe>
</mujoco>

<!--
  Pelvis-attached robot swinging a paralyzed leg over a treadmill (gaitgym/PelvisSwingAssist-v0).
  Source: "Robotic configuration for paralyzed swing leg with effort minimization of stance hip
  torques and bounded stance hip orientation" (body-weight-supported treadmill training).

  Axes: MuJoCo z-up.  The source frame has x forward, y vertical, z lateral (to the right);
  here x = source x (forward), z = source y (up), y = -source z (to the left).  Inertias and
  centres of mass of Table 2 are mapped accordingly: (Ixx, Iyy, Izz) = source (Ixx, Izz, Iyy),
  com = (x, -z, y).

  One swing phase of the right leg; the left leg is in stance on the belt and not modelled.
  Upper trunk (head, arms, torso and pelvis as one rigid body, frame at the stance (left) hip):
  3 slides of the stance hip, prescribed by stiff position servos (the robot's translation
  stage), then the stance hip rotations as a universal joint -- "pelvis_tilt" about x (frontal
  plane: obliquity; + = right side down, adducting the stance hip; its moment tau_4 lifts the
  swing side by abducting it) and "pelvis_swivel" about z
  (+ = right side forward) -- driven by the robot's moments tau_4, tau_5.  The trunk is fixed
  about the lateral axis.  Swing (right) hip l_hip = 0.15 m to the right of the stance hip (the
  hip segment of Table 1 joins the two hip joints; see envs/pelvis/env.py): three hinges flexion
  (about -y), adduction (about x), internal rotation (about z); knee flexion (about y); ankle
  dorsiflexion (about -y).  The leg joints are unactuated; their passive moments
  (envs/pelvis/passive.py) are applied by the env at every physics step.

  Table 1 segments: hip 0.15 (stance hip to swing hip), upper leg 0.47, lower leg 0.49, foot
  height 0.08, toe 0.18 (ahead of the ankle), heel 0.07 (behind it); subject 1.95 m, 70 kg.
  Table 2 masses (kg) and inertias (kg m^2) as printed except the upper leg's transverse
  inertias (see envs/pelvis/env.py): 0.228 from de Leva's (1996) radius of gyration (0.329 of the
  segment length) instead of the printed 30.16 and 1.15.  The trunk's centre of mass is on the
  midline between the hips (0.075 m from the stance hip), 0.36 m above them.

  Treadmill (envs/core/treadmill.py): the belt body slides along x, driven at the treadmill speed
  by a stiff velocity servo; its box surface (top at the belt body's origin; the env raises the
  belt to where the reference heel and toe touch it) collides with the leg: heel and toe spheres
  (the sole's contact points; their centres are the heel and toe sites, 2 cm above the sole), the
  shank and the thigh.  Nothing else collides: leg geoms contype 2, the belt conaffinity 2, the
  trunk and the foot's drawn box neither (the thigh is the trunk's child, and the stance leg and
  the robot's frame are not modelled).  Contact: friction 0.8 (shoe on belt), solref 10 ms
  critically damped, solimp 0.95-0.99 over 1 mm: a few mm of penetration at the leg's weight.
-->
<mujoco model="pelvis_swing_assist">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="implicitfast" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" density="0" rgba="0.85 0.72 0.6 1"/>
    <joint limited="false" armature="0.0"/>
    <site size="0.012" rgba="0.9 0.2 0.2 1"/>
    <default class="servo">
      <!-- a position servo whose target is its activation, integrated from the ctrl (the target's
           rate): the task sets the target at each control step and its rate over the step, so the
           target moves continuously between control steps (envs/pelvis/task.py) -->
      <general dyntype="integrator" gainprm="2e6" biastype="affine" biasprm="0 -2e6 -2e4" forcerange="-5000 5000" ctrllimited="false"/>
    </default>
    <default class="leg_contact">
      <geom contype="2" conaffinity="0" condim="3" friction="0.8" solref="0.01 1" solimp="0.95 0.99 0.001" rgba="0.2 0.2 0.22 1"/>
    </default>
  </default>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/>
  </visual>

  <asset>
    <texture name="belt" type="2d" builtin="checker" rgb1="0.2 0.2 0.22" rgb2="0.28 0.28 0.3" width="64" height="64"/>
    <material name="belt" texture="belt" texrepeat="8 2"/>
  </asset>

  <worldbody>
    <light name="key" pos="1 -2 3" dir="-0.3 0.6 -1"/>
    <camera name="side" pos="0.2 -2.6 0.75" xyaxes="1 0 0 0 0.2 1"/>
    <camera name="front" pos="2.4 0 0.9" xyaxes="0 1 0 -0.2 0 1"/>
    <body name="upper_trunk" pos="0 0.075 1.0">
      <joint name="stance_hip_x" type="slide" axis="1 0 0"/>
      <joint name="stance_hip_y" type="slide" axis="0 1 0"/>
      <joint name="stance_hip_z" type="slide" axis="0 0 1"/>
      <joint name="pelvis_tilt" type="hinge" axis="1 0 0"/>
      <joint name="pelvis_swivel" type="hinge" axis="0 0 1"/>
      <inertial pos="-0.001 -0.075 0.36" mass="46.05" diaginertia="3.23 2.76 0.78"/>
      <geom name="pelvis" type="capsule" fromto="0 0 0 0 -0.15 0" size="0.05"/>
      <geom name="torso" type="capsule" fromto="0 -0.075 0.08 0 -0.075 0.62" size="0.13"/>
      <site name="stance_hip" pos="0 0 0"/>
      <body name="thigh" pos="0 -0.15 0">
        <joint name="hip_flexion" type="hinge" axis="0 -1 0"/>
        <joint name="hip_adduction" type="hinge" axis="1 0 0"/>
        <joint name="hip_rotation" type="hinge" axis="0 0 1"/>
        <inertial pos="-0.025 -0.007 -0.170" mass="9.54" diaginertia="0.228 0.228 0.035"/>
        <geom name="thigh" class="leg_contact" type="capsule" fromto="0 0 0 0 0 -0.47" size="0.065" rgba="0.85 0.72 0.6 1"/>
        <site name="swing_hip" pos="0 0 0"/>
        <body name="shank" pos="0 0 -0.47">
          <joint name="knee_flexion" type="hinge" axis="0 1 0"/>
          <inertial pos="-0.005 -0.019 -0.207" mass="3.56" diaginertia="0.064 0.062 0.006"/>
          <geom name="shank" class="leg_contact" type="capsule" fromto="0 0 0 0 0 -0.49" size="0.045" rgba="0.85 0.72 0.6 1"/>
          <body name="foot" pos="0 0 -0.49">
            <joint name="ankle_dorsiflexion" type="hinge" axis="0 -1 0"/>
            <inertial pos="0.044 -0.010 -0.040" mass="1.44" diaginertia="0.003 0.007 0.009"/>
            <geom name="foot" type="box" pos="0.055 0 -0.05" size="0.125 0.045 0.03"/>
            <geom name="heel" class="leg_contact" type="sphere" pos="-0.07 0 -0.06" size="0.02"/>
            <geom name="toe" class="leg_contact" type="sphere" pos="0.18 0 -0.06" size="0.02"/>
            <site name="heel" pos="-0.07 0 -0.06"/>
            <site name="toe" pos="0.18 0 -0.06"/>
          </body>
        </body>
      </body>
    </body>
    <body name="belt" pos="0 0 0">
      <joint name="belt" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 -0.01" mass="40" diaginertia="1 1 1"/>
      <geom name="belt_surface" type="box" size="12 0.4 0.01" pos="0 0 -0.01" contype="0" conaffinity="2" friction="0.8"
            solref="0.01 1" solimp="0.95 0.99 0.001" material="belt"/>
      <site name="belt_touch" pos="0 0 0" type="box" size="12 0.4 0.03" group="4"/>
    </body>
  </worldbody>

  <actuator>
    <motor name="tilt_motor" joint="pelvis_tilt" ctrlrange="-300 300"/>
    <motor name="swivel_motor" joint="pelvis_swivel" ctrlrange="-300 300"/>
    <general name="stance_hip_x_servo" class="servo" joint="stance_hip_x"/>
    <general name="stance_hip_y_servo" class="servo" joint="stance_hip_y"/>
    <general name="stance_hip_z_servo" class="servo" joint="stance_hip_z"/>
    <velocity name="belt_drive" joint="belt" kv="20000" ctrlrange="-3 3"/>
  </actuator>

  <sensor>
    <framepos name="heel_position" objtype="site" objname="heel"/>
    <framepos name="toe_position" objtype="site" objname="toe"/>
    <framelinvel name="heel_velocity" objtype="site" objname="heel"/>
    <framelinvel name="toe_velocity" objtype="site" objname="toe"/>
    <touch name="belt_normal_force" site="belt_touch"/>
    <jointvel name="belt_velocity" joint="belt"/>
  </sensor>
</mujoco>

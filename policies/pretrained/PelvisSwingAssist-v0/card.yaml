env_id: gaitgym/PelvisSwingAssist-v0
algo: ppo
command: gaitgym train --env gaitgym/PelvisSwingAssist-v0 --algo ppo --seed 0 --timesteps
  600000 --eval-freq 20000 --n-envs 16 --vec-env batch
model: best_model.zip of PelvisSwingAssist-v0__ppo__0__20261216T210029Z
timesteps: 600480
wall_clock_s: 332.0
eval_during_training:
  best_return: -8.8
  best_at_timesteps: 520000
  last_return: -9.01
  last_at_timesteps: 600000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: 364030af672927a8d151d019deaf23e682d5fd92
git_dirty: true
hyperparameters:
  env_id: gaitgym/PelvisSwingAssist-v0
  algo: ppo
  seed: 0
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 16
  normalize:
    norm_obs: true
    norm_reward: true
  policy_kwargs:
    net_arch:
    - 256
    - 256
    log_std_init: -1.0
  env_kwargs: {}
  algo_kwargs:
    n_steps: 135
    batch_size: 540
    n_epochs: 10
    gamma: 1.0
    gae_lambda: 0.95
    learning_rate: 0.0003
    clip_range: 0.2
    ent_coef: 0.0
  vec_env: batch
  device: cpu
  eval_freq: 20000
  n_eval_episodes: 3
  checkpoint_freq: 50000
  env_config:
    control_dt: 0.01
    swing_duration: 0.45
    treadmill_speed: 1.25
    moment_limit: 300.0
    tilt_bound: 30.0
    swivel_bound: 30.0
    effort_weights:
    - 1.0
    - 1.0
    thigh_inertia:
    - 0.228
    - 0.228
    - 0.035
    tracking_scale: 0.3
    terminal_angle_scale: 0.1
    terminal_position_scale: 0.05
    reset_noise_scale: 0.02
    reward_weights:
      leg_tracking: 0.1
      terminal_error: -1.0
      effort: -0.5
      pelvis_bound: -10.0
      scuff: -0.5
      action_rate: -0.05
note: Trained on the simulated treadmill (belt contact, hip joints 0.15 m apart).
  It swings the leg without touching the belt, landing about 6 cm from the heel-strike
  target at about half the optimum's effort, but swivels the pelvis past the 30 deg
  bound (about 36 deg; the bound is a reward penalty here, a constraint for the optimal
  baseline).
evaluation:
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  episodes_per_seed: 1
  deterministic: true
  metrics:
    final_position_error:
      mean: 61.99085778995472
      ci_low: 56.301017511711336
      ci_high: 67.6806980681981
      unit: mm
    final_joint_error:
      mean: 13.824619433880102
      ci_low: 13.64008858536451
      ci_high: 13.984024919728558
      unit: deg
    robot_effort:
      mean: 12883.314346233932
      ci_low: 12608.252886575176
      ci_high: 13132.551413077326
      unit: N^2 m^2 s
    tilt_effort_share:
      mean: 0.7418486874947128
      ci_low: 0.72630989438869
      ci_high: 0.756158920048885
      unit: '1'
    peak_tilt:
      mean: 24.49612031667956
      ci_low: 22.73402594124073
      ci_high: 26.103955501812614
      unit: deg
    peak_swivel:
      mean: 35.51284093740536
      ci_low: 34.68371846711329
      ci_high: 36.292216175664265
      unit: deg
    min_foot_clearance:
      mean: 4.454437216239465
      ci_low: 2.125450459329936
      ci_high: 6.664566308292413
      unit: mm
    peak_tilt_moment:
      mean: 300.0
      ci_low: 300.0
      ci_high: 300.0
      unit: N m
    peak_swivel_moment:
      mean: 236.52129650115967
      ci_low: 229.56844568252563
      ci_high: 243.4741473197937
      unit: N m
    peak_stance_hip_force:
      mean: 1384.62378844781
      ci_low: 1362.1737508821886
      ci_high: 1407.0738260134317
      unit: N
    heel_strike_slip:
      mean: 2.9467125272922763
      ci_low: 2.805853982426998
      ci_high: 3.0656790633224977
      unit: m/s
    peak_scuff_force:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: N
    scuff_duration:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: s
    max_foot_slip:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: m/s
    return:
      mean: -9.310241979685014
      ci_low: -9.740085514654846
      ci_high: -8.96088250863828
      unit: '1'
    steps:
      mean: 45.0
      ci_low: 45.0
      ci_high: 45.0
      unit: '1'
    unstable:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '1'

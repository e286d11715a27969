env_id: gaitgym/PelvisSwingAssist-v0
algo: ppo
command: gaitgym train --env gaitgym/PelvisSwingAssist-v0 --algo ppo --seed 0 --timesteps
  600000 --eval-freq 20000 --n-envs 16 --vec-env batch
model: best_model.zip of PelvisSwingAssist-v0__ppo__0__20261216T134816Z
timesteps: 600480
wall_clock_s: 262.0
eval_during_training:
  best_return: -11.26
  best_at_timesteps: 600000
  last_return: -11.26
  last_at_timesteps: 600000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: ac748e106f65bcdacdbbc65339f1da1baa54fcbe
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
note: 'Learns to bring the leg much closer to heel strike than the pelvis trackers
  (pd, smc, ik_playback) but stays far from the source''s effort-minimizing optimum
  (optimal): see the table. 600k steps of PPO with the default reward; not tuned further.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 2
  deterministic: true
  metrics:
    final_position_error:
      mean: 74.84214910358752
      ci_low: 71.16047866651631
      ci_high: 78.26601320445349
      unit: mm
    final_joint_error:
      mean: 14.174934449539107
      ci_low: 13.2504141569991
      ci_high: 14.978203279293824
      unit: deg
    robot_effort:
      mean: 14339.39624368638
      ci_low: 14082.08784266482
      ci_high: 14595.33934049795
      unit: N^2 m^2 s
    tilt_effort_share:
      mean: 0.6648101961879647
      ci_low: 0.659231481222518
      ci_high: 0.6705331120584975
      unit: '1'
    peak_tilt:
      mean: 25.011886418006906
      ci_low: 23.320884812270208
      ci_high: 26.523015615404052
      unit: deg
    peak_swivel:
      mean: 27.878110319170364
      ci_low: 27.100799225995544
      ci_high: 28.541336796191867
      unit: deg
    min_foot_clearance:
      mean: 3.842314740577802
      ci_low: 0.16586548711787952
      ci_high: 7.42418762532581
      unit: mm
    peak_tilt_moment:
      mean: 298.9958941936493
      ci_low: 297.8293299674988
      ci_high: 300.0
      unit: N m
    peak_swivel_moment:
      mean: 300.0
      ci_low: 300.0
      ci_high: 300.0
      unit: N m
    peak_stance_hip_force:
      mean: 1533.6017141696573
      ci_low: 1530.9462924781753
      ci_high: 1536.2183808595603
      unit: N
    heel_strike_slip:
      mean: 4.220204225088593
      ci_low: 4.162979842692375
      ci_high: 4.276224311265452
      unit: m/s
    return:
      mean: -10.230223817192908
      ci_low: -11.172134727867872
      ci_high: -9.19539942934257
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

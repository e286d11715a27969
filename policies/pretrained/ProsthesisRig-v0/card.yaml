env_id: gaitgym/ProsthesisRig-v0
algo: ppo
command: gaitgym train --env gaitgym/ProsthesisRig-v0 --algo ppo --seed 1 --timesteps
  2000000 --eval-freq 50000 --n-envs 8 --vec-env batch
model: best_model.zip of ProsthesisRig-v0__ppo__1__20261216T160233Z
timesteps: 2002944
wall_clock_s: 935.0
eval_during_training:
  best_return: 562.73
  best_at_timesteps: 2000000
  last_return: 562.73
  last_at_timesteps: 2000000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: 13867c0fbd7393f497a612c1462eccabced58076
hyperparameters:
  env_id: gaitgym/ProsthesisRig-v0
  algo: ppo
  seed: 1
  n_timesteps: 2000000
  policy: MlpPolicy
  n_envs: 8
  normalize:
    norm_obs: true
    norm_reward: true
  policy_kwargs:
    net_arch:
    - 256
    - 256
    log_std_init: -1.5
  env_kwargs:
    random_start_phase: true
  algo_kwargs:
    n_steps: 512
    batch_size: 512
    n_epochs: 10
    gamma: 0.98
    gae_lambda: 0.95
    learning_rate: 0.0003
    clip_range: 0.2
    ent_coef: 0.0
  vec_env: batch
  device: cpu
  eval_freq: 50000
  n_eval_episodes: 3
  checkpoint_freq: 50000
note: 'Seed 1 of two runs (seed 0 slipped its foot up to 2 m/s in swing). The passive
  knee leaves the reference only ~2 mm of mid-swing clearance (SMC); PPO keeps the
  foot off the belt in mid-swing at the cost of thigh tracking (1.2 deg rms against
  SMC''s 0.19) and lands early: at ~90 % of the cycle instead of at heel strike, the
  belt force peaking at ~630 N just before heel strike. It never drives an amplifier
  to its limit (SMC: 2.4 % of the time, at the knee''s terminal impact).'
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
    rmse_hip:
      mean: 0.5981781416469472
      ci_low: 0.5364807616803304
      ci_high: 0.683227485715405
      unit: mm
    rmse_thigh:
      mean: 1.193456619388074
      ci_low: 1.1792133139575216
      ci_high: 1.2044113880854632
      unit: deg
    max_knee_flexion:
      mean: 41.77748051949637
      ci_low: 41.55362272422596
      ci_high: 42.047243979664145
      unit: deg
    min_knee_flexion:
      mean: -0.7039032667406427
      ci_low: -0.7382334093721412
      ci_high: -0.6562656266859406
      unit: deg
    peak_grf:
      mean: 636.5822780138194
      ci_low: 633.8080085732669
      ci_high: 639.7045885031712
      unit: N
    peak_hip_voltage:
      mean: 2.1351207971572874
      ci_low: 2.000591349601746
      ci_high: 2.331347393989563
      unit: V
    peak_thigh_voltage:
      mean: 8.886493444442749
      ci_low: 8.84843909740448
      ci_high: 8.927146792411804
      unit: V
    rms_hip_voltage:
      mean: 0.7403093412995417
      ci_low: 0.737872067475229
      ci_high: 0.7440505079757365
      unit: V
    rms_thigh_voltage:
      mean: 4.116936463175188
      ci_low: 4.105428107988992
      ci_high: 4.1277557375264795
      unit: V
    max_foot_slip:
      mean: 0.5900304392206912
      ci_low: 0.2900292269543442
      ci_high: 0.7876504455175668
      unit: m/s
    saturated_share:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '%'
    return:
      mean: 558.3361626819406
      ci_low: 556.979590458994
      ci_high: 559.794563221097
      unit: '1'
    steps:
      mean: 608.0
      ci_low: 608.0
      ci_high: 608.0
      unit: '1'
    unstable:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '1'

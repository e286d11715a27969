env_id: gaitgym/ProsthesisRig-v0
algo: ppo
command: gaitgym train --env gaitgym/ProsthesisRig-v0 --algo ppo --seed 0 --timesteps
  2000000 --eval-freq 50000 --n-envs 8 --vec-env batch
model: best_model.zip of ProsthesisRig-v0__ppo__0__20261214T044858Z
timesteps: 2002944
wall_clock_s: 1605.0
eval_during_training:
  best_return: 573.15
  best_at_timesteps: 1950000
  last_return: 570.54
  last_at_timesteps: 2000000
machine:
  platform: Linux-6.18.44-fc-v1478-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.0.0
git_commit: c9357c3ff83e38d29537c45e350bf0bd64281ddc
hyperparameters:
  env_id: gaitgym/ProsthesisRig-v0
  algo: ppo
  seed: 0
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
note: 'Tracks the thigh best of all policies and the hip between SMC and IK playback,
  but lets the foot slip on the belt (peak slip 1.24 m/s [0.39, 2.09] against 0.08-0.34
  m/s for the baselines): slip is not a reward term.'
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
      mean: 0.6373390874452622
      ci_low: 0.5816796259841439
      ci_high: 0.7058959163897975
      unit: mm
    rmse_thigh:
      mean: 1.1327307414944001
      ci_low: 1.1272319577376961
      ci_high: 1.1426803540978643
      unit: deg
    max_knee_flexion:
      mean: 47.135179675484146
      ci_low: 47.07076425839455
      ci_high: 47.25839016479223
      unit: deg
    min_knee_flexion:
      mean: -0.03294187241072542
      ci_low: -0.035030096924641665
      ci_high: -0.03139863734705308
      unit: deg
    peak_grf:
      mean: 502.371577291521
      ci_low: 500.643530723411
      ci_high: 505.46573438436855
      unit: N
    peak_hip_voltage:
      mean: 2.3556976079940797
      ci_low: 2.018419313430786
      ci_high: 2.671811246871948
      unit: V
    peak_thigh_voltage:
      mean: 10.0
      ci_low: 10.0
      ci_high: 10.0
      unit: V
    rms_hip_voltage:
      mean: 0.8617939359204083
      ci_low: 0.8542373226759434
      ci_high: 0.8696217880027234
      unit: V
    rms_thigh_voltage:
      mean: 4.017309698313521
      ci_low: 4.012632118860442
      ci_high: 4.023149097735316
      unit: V
    max_foot_slip:
      mean: 1.2373533048642342
      ci_low: 0.3851853611342846
      ci_high: 2.089521248594184
      unit: m/s
    return:
      mean: 560.3481816601312
      ci_low: 559.7031584916631
      ci_high: 560.9932048285992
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

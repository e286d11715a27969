env_id: gaitgym/ProsthesisRig-v0
algo: ppo
command: gaitgym train --env gaitgym/ProsthesisRig-v0 --algo ppo --seed 0 --timesteps
  2000000 --eval-freq 50000 --n-envs 8 --vec-env batch
model: best_model.zip of ProsthesisRig-v0__ppo__0__20261216T163249Z
timesteps: 2002944
wall_clock_s: 959.0
eval_during_training:
  best_return: 600.71
  best_at_timesteps: 1650000
  last_return: 392.78
  last_at_timesteps: 2000000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: b335c8832b04c9b6538f292ca31a0d3bcec2d070
git_dirty: false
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
note: 'Seed 0 of two runs (seed 1 tracks as well but slides its foot 0.9 m/s at touchdown).
  Tracks like SMC (thigh 0.18 deg rms) without ever driving an amplifier to its limit
  (SMC: 2.4 % of the time, at the knee''s terminal impact), and loads the belt to
  ~540 N (SMC ~470 N for the 450 N target).'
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
      mean: 0.4333917196381597
      ci_low: 0.35320177646726963
      ci_high: 0.52173811847355
      unit: mm
    rmse_thigh:
      mean: 0.17866082570694783
      ci_low: 0.17711791504223676
      ci_high: 0.18142415029877196
      unit: deg
    max_knee_flexion:
      mean: 41.90660972397306
      ci_low: 41.689961781895484
      ci_high: 42.18807710971591
      unit: deg
    min_knee_flexion:
      mean: -0.5002467445021812
      ci_low: -0.5167460330191538
      ci_high: -0.48214919037613635
      unit: deg
    peak_grf:
      mean: 537.3603176748899
      ci_low: 537.3150104535416
      ci_high: 537.3850846577698
      unit: N
    peak_hip_voltage:
      mean: 2.2246598482131956
      ci_low: 1.931381392478943
      ci_high: 2.5319837093353272
      unit: V
    peak_thigh_voltage:
      mean: 7.121381402015686
      ci_low: 7.121086001396179
      ci_high: 7.121788263320923
      unit: V
    rms_hip_voltage:
      mean: 0.7373729830334996
      ci_low: 0.7358671997514727
      ci_high: 0.739176537463918
      unit: V
    rms_thigh_voltage:
      mean: 3.4897104115006217
      ci_low: 3.482092847126198
      ci_high: 3.497327975875046
      unit: V
    max_foot_slip:
      mean: 0.07475058988662746
      ci_low: 0.07471670486927073
      ci_high: 0.07481450091773452
      unit: m/s
    saturated_share:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '%'
    return:
      mean: 601.3903992946924
      ci_low: 600.6374971185099
      ci_high: 602.0613543471121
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

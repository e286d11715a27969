env_id: gaitgym/CompassGait-v0
algo: ppo
residual_base: hipswing
residual_scale: 0.2
trained_with_randomize:
  leg_mass:
  - 0.4
  - 0.6
  gamma:
  - -0.01
  - 0.01
command: gaitgym train --env gaitgym/CompassGait-v0 --algo ppo --seed 0 --timesteps
  300000 --eval-freq 10000 --n-envs 4 --vec-env dummy --residual hipswing --residual-scale
  0.2
model: best_model.zip of CompassGait-v0__ppo__0__20261216T232746Z
timesteps: 301056
wall_clock_s: 826.0
eval_during_training:
  best_return: 166.94
  best_at_timesteps: 30000
  last_return: 101.39
  last_at_timesteps: 300000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: 179bbbbfda222cd9b43ad5b1709c1d05c1e741d8
git_dirty: true
hyperparameters:
  env_id: gaitgym/CompassGait-v0
  algo: ppo
  seed: 0
  n_timesteps: 300000
  policy: MlpPolicy
  n_envs: 4
  normalize:
    norm_obs: true
    norm_reward: true
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  env_kwargs:
    reward_weights:
      work: -6.0
      alive: 0.0
    randomize:
      leg_mass:
      - 0.4
      - 0.6
      gamma:
      - -0.01
      - 0.01
  algo_kwargs:
    n_steps: 512
    batch_size: 256
    n_epochs: 10
    gamma: 0.99
    gae_lambda: 0.95
    learning_rate: 0.0003
    clip_range: 0.2
    ent_coef: 0.0
  vec_env: dummy
  device: cpu
  eval_freq: 10000
  n_eval_episodes: 3
  checkpoint_freq: 50000
  env_config:
    randomize:
      gamma:
      - -0.01
      - 0.01
      leg_mass:
      - 0.4
      - 0.6
    observation_noise: {}
    sensor_bias: {}
    action_latency: 0
    actuator_strength: 1.0
    model: flat_hip
    gamma: null
    hip_mass: null
    leg_mass: null
    foot_radius: null
    control_dt: 0.05
    max_torque: 0.5
    n_steps: 20
    reset_noise_scale: 0.01
    reward_weights:
      speed: 1.0
      periodicity: 1.0
      effort: -0.1
      alive: 0.0
      work: -6.0
  residual: hipswing
  residual_scale: 0.2
note: 'A residual policy: the source''s Hipswing/Hipfree state machine plus a learned
  correction of at most 0.2 of the torque range, trained over 0.4-0.6 leg masses and
  slopes of +-0.01 rad. Earlier recipes drifted into long, slow, costly steps because
  an episode is a fixed number of heel strikes: the speed term''s sum is then the
  distance and the alive term''s the duration, so both paid for longer steps whatever
  they cost. This recipe prices the hip work (work -6: its sum over the distance is
  the cost of transport) and drops the alive term. The best model by evaluation return
  (30 k steps) is shipped. The drift is smaller but not gone: after 50 k steps the
  evaluation return falls steadily (167 to 101 on the training weights) while the
  gait slows and its cost of transport keeps falling (the final model: 0.81x Hipswing''s
  speed). A suspected cause, not yet tested: the absolute-work term prices exploration
  noise in proportion to the inter-leg velocity, so the stochastic policy''s optimum
  is a slower swing than the deterministic one''s.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 1
  deterministic: true
  metrics:
    mean_speed:
      mean: 0.16018455491364256
      ci_low: 0.15980627447638499
      ci_high: 0.16059216701816728
      unit: l sqrt(g/l)
    step_length:
      mean: 0.35059611393525275
      ci_low: 0.35059611226137966
      ci_high: 0.35059611688172576
      unit: l
    step_period:
      mean: 2.749999978224288
      ci_low: 2.7499998890730026
      ci_high: 2.750000034483236
      unit: sqrt(l/g)
    distance:
      mean: 8.754059729612507
      ci_low: 8.749393527582077
      ci_high: 8.760302710841026
      unit: l
    heel_strikes:
      mean: 20.0
      ci_low: 20.0
      ci_high: 20.0
      unit: '1'
    cost_of_transport:
      mean: 0.02335577669048106
      ci_low: 0.023315534155981296
      ci_high: 0.023384709324691045
      unit: '1'
    rms_torque:
      mean: 0.03974407433945065
      ci_low: 0.03962239785245255
      ci_high: 0.039841740804818115
      unit: M g l
    return:
      mean: 301.9556780171407
      ci_low: 301.78976237471875
      ci_high: 302.0994983304154
      unit: '1'
    steps:
      mean: 1093.0
      ci_low: 1091.0
      ci_high: 1095.0
      unit: '1'
    unstable:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '1'
primary_metric:
  name: cost_of_transport
  unit: '1'
  best_baseline: hipswing
  best_baseline_value: 0.044665189550806596
  pretrained: 0.02335577669048106
  ratio_to_best_baseline: 0.5229078153561599
  checkpoints:
  - - 50000
    - 0.020490977677458
  - - 100000
    - 0.01500797683076597
  - - 150000
    - 0.01322684022768666
  - - 200000
    - 0.013736918015765745
  - - 250000
    - 0.013077945151126084
  - - 300000
    - 0.012778938406323844
  first_reached_best_baseline_at_timesteps: 50000
  first_reached_best_baseline_after_s: 134.0
  per_training_seed:
    0: 0.02335577669048106
  speed_ratio_to_best_baseline: 0.9287769171959446
robustness:
  per_condition:
    zero:
      nominal: 0.0
      leg_mass = 0.4: 0.0
      leg_mass = 0.6: 0.0
      randomized: 0.0
    hipswing:
      nominal: 0.044665189550806596
      leg_mass = 0.4: 0.05024201902557817
      leg_mass = 0.6: 0.04043331185220134
      randomized: 0.04488303811177438
    pretrained:
      nominal: 0.02335577669048106
      leg_mass = 0.4: 0.02950076596930935
      leg_mass = 0.6: 0.019979295107711157
      randomized: 0.024359636032794636
  suite_mean:
    zero: 0.0
    hipswing: 0.04518612299651797
    pretrained: 0.02461323236993838
  best_baseline: hipswing
  ratio_to_best_baseline: 0.544707771716442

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
model: final_model.zip of CompassGait-v0__ppo__0__20261217T001911Z
timesteps: 301056
wall_clock_s: 1070.0
eval_during_training:
  best_return: 171.51
  best_at_timesteps: 290000
  last_return: 171.17
  last_at_timesteps: 300000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: 7c1a32a7875dec1145243ffe41537a8db5961c57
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
    gamma: 0.998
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
    max_step_period: 20.0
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
  slopes of +-0.01 rad. Free PPO policies drifted into long, slow, costly steps: an
  episode is a fixed number of heel strikes, so the speed term''s sum is the distance
  and the alive term''s the duration, and both paid for longer steps whatever they
  cost. The recipe prices the hip work (work -6: its sum over the distance is the
  cost of transport) and drops alive. A second drift came from the discount: at gamma
  0.99 the horizon is about two steps of a 20-step episode, so a fall forfeits little,
  and one training seed''s policy came to a higher reward per tick that fell in half
  of the randomized episodes. At gamma 0.998 neither training seed drifts away (their
  evaluation returns dip and recover); the final model is shipped.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 1
  deterministic: true
  metrics:
    mean_speed:
      mean: 0.16100461976107225
      ci_low: 0.1602341049414739
      ci_high: 0.1615666201604052
      unit: l sqrt(g/l)
    step_length:
      mean: 0.39338098032109087
      ci_low: 0.3933633747694136
      ci_high: 0.39339820978666956
      unit: l
    step_period:
      mean: 3.0833282444792616
      ci_low: 3.067819762003957
      ci_high: 3.099991613530541
      unit: sqrt(l/g)
    distance:
      mean: 9.802361206357718
      ci_low: 9.790937181720555
      ci_high: 9.809819214934398
      unit: l
    heel_strikes:
      mean: 20.0
      ci_low: 20.0
      ci_high: 20.0
      unit: '1'
    cost_of_transport:
      mean: 0.03284294922110892
      ci_low: 0.03261356956254154
      ci_high: 0.03301565672518126
      unit: '1'
    rms_torque:
      mean: 0.05569833433493417
      ci_low: 0.055265255901686634
      ci_high: 0.0559648322958275
      unit: M g l
    return:
      mean: 334.3054969267507
      ci_low: 333.3875825329849
      ci_high: 335.0766403474225
      unit: '1'
    steps:
      mean: 1217.6666666666667
      ci_low: 1212.0
      ci_high: 1224.0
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
  pretrained: 0.03284294922110892
  ratio_to_best_baseline: 0.7353142245987808
  checkpoints:
  - - 50000
    - 0.02810898280661418
  - - 100000
    - 0.029957852692701112
  - - 150000
    - 0.03349318144141669
  - - 200000
    - 0.03457168805864272
  - - 250000
    - 0.03002764252820153
  - - 300000
    - 0.032703497900868315
  first_reached_best_baseline_at_timesteps: 50000
  first_reached_best_baseline_after_s: 212.0
  per_training_seed:
    0: 0.03284294922110892
    1: 0.03773235205140695
  speed_ratio_to_best_baseline: 0.9335317907310812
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
      nominal: 0.03284294922110892
      leg_mass = 0.4: 0.03961698204455559
      leg_mass = 0.6: 0.03151839639003037
      randomized: 0.03583862684697178
  suite_mean:
    zero: 0.0
    hipswing: 0.04518612299651797
    pretrained: 0.035658001760519246
  best_baseline: hipswing
  ratio_to_best_baseline: 0.7891361195840378

env_id: gaitgym/PelvisSwingAssist-v0
algo: ppo
residual_base: optimal
residual_scale: 0.2
trained_with_randomize:
  swing_duration:
    choice:
    - 0.45
    - 0.6
  treadmill_speed:
  - 0.75
  - 1.75
  leg_mass_scale:
  - 0.8
  - 1.25
command: gaitgym train --env gaitgym/PelvisSwingAssist-v0 --algo ppo --seed 0 --timesteps
  600000 --eval-freq 20000 --n-envs 16 --vec-env batch --residual optimal --residual-scale
  0.2
model: checkpoints/model_250000_steps.zip of PelvisSwingAssist-v0__ppo__0__20261216T232746Z
timesteps: 250000
wall_clock_s: 239.0
eval_during_training:
  best_return: -5.13
  best_at_timesteps: 100000
  last_return: -11.75
  last_at_timesteps: 600000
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
  env_kwargs:
    reward_weights:
      pelvis_bound: -200.0
    randomize:
      swing_duration:
        choice:
        - 0.45
        - 0.6
      treadmill_speed:
      - 0.75
      - 1.75
      leg_mass_scale:
      - 0.8
      - 1.25
  algo_kwargs:
    n_steps: 135
    batch_size: 540
    n_epochs: 10
    gamma: 1.0
    gae_lambda: 0.95
    learning_rate: 0.0001
    clip_range: 0.2
    ent_coef: 0.0
  vec_env: batch
  device: cpu
  eval_freq: 20000
  n_eval_episodes: 3
  checkpoint_freq: 50000
  env_config:
    randomize:
      leg_mass_scale:
      - 0.8
      - 1.25
      swing_duration:
        choice:
        - 0.45
        - 0.6
      treadmill_speed:
      - 0.75
      - 1.75
    observation_noise: {}
    sensor_bias: {}
    action_latency: 0
    actuator_strength: 1.0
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
    leg_mass_scale: 1.0
    tracking_scale: 0.3
    terminal_angle_scale: 0.1
    terminal_position_scale: 0.05
    reset_noise_scale: 0.02
    reward_weights:
      leg_tracking: 0.1
      terminal_error: -1.0
      effort: -0.5
      pelvis_bound: -200.0
      scuff: -0.5
      action_rate: -0.05
  residual: optimal
  residual_scale: 0.2
note: 'A residual policy: the effort-minimizing optimal control''s open-loop moments
  (solved on the nominal model) plus a learned feedback correction of at most 0.2
  of the moment range, trained over the source''s swing durations (0.45 and 0.6 s),
  treadmill speeds and 0.8-1.25x leg masses, with the swivel bound priced at 20x the
  default weight (pelvis_bound -200: at -10 PPO swivelled 10 deg past the bound for
  a closer heel). The shipped model is the 250 k-step checkpoint, chosen on seeds
  100-104 (not the card''s) as the one with the lowest final position error whose
  peak swivel stays at the optimum''s (30.3 deg); later checkpoints land the heel
  closer but swivel up to 5 deg past the bound and end with the joints 11 deg off.
  The ablations optimal_unbounded and optimal_no_ground are shown but are not the
  bar: they drop a constraint of the task.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 1
  deterministic: true
  metrics:
    final_position_error:
      mean: 25.556901759573453
      ci_low: 20.973101319609498
      ci_high: 33.23114381247997
      unit: mm
    final_joint_error:
      mean: 9.547262607528735
      ci_low: 8.883690070208115
      ci_high: 10.112373067364373
      unit: deg
    robot_effort:
      mean: 22569.8714364234
      ci_low: 22394.800747580604
      ci_high: 22750.18994694545
      unit: N^2 m^2 s
    tilt_effort_share:
      mean: 0.5604799304156621
      ci_low: 0.5569958369027869
      ci_high: 0.5658599441601014
      unit: '1'
    peak_tilt:
      mean: 12.2166099124276
      ci_low: 11.542537767128133
      ci_high: 12.657509246139421
      unit: deg
    peak_swivel:
      mean: 29.738474377584144
      ci_low: 28.825902708494407
      ci_high: 30.60786207267527
      unit: deg
    min_foot_clearance:
      mean: 16.399879035996445
      ci_low: 14.019724518309767
      ci_high: 19.04656992908105
      unit: mm
    peak_tilt_moment:
      mean: 283.56443643569946
      ci_low: 281.1019778251648
      ci_high: 285.258686542511
      unit: N m
    peak_swivel_moment:
      mean: 300.0
      ci_low: 300.0
      ci_high: 300.0
      unit: N m
    peak_stance_hip_force:
      mean: 1579.9808970506044
      ci_low: 1575.357047723129
      ci_high: 1582.5758787366465
      unit: N
    heel_strike_slip:
      mean: 2.461309107102877
      ci_low: 2.442087096088094
      ci_high: 2.4923803400008606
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
      mean: -7.101240023663196
      ci_low: -7.3510530800521146
      ci_high: -6.671836545020093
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
primary_metric:
  name: final_position_error
  unit: mm
  best_baseline: optimal
  best_baseline_value: 27.11024458199455
  pretrained: 25.556901759573453
  ratio_to_best_baseline: 0.9427027366823256
  checkpoints:
  - - 50000
    - 82.80223865080212
  - - 100000
    - 47.40629071279394
  - - 150000
    - 32.00551506274223
  - - 200000
    - 24.820771534445356
  - - 250000
    - 25.556901759573453
  - - 300000
    - 32.266325505878804
  - - 350000
    - 34.55937967764774
  - - 400000
    - 41.16024113607292
  - - 450000
    - 38.83063928697305
  - - 500000
    - 35.40179300996368
  - - 550000
    - 29.32521870812919
  - - 600000
    - 25.166756857221376
  first_reached_best_baseline_at_timesteps: 200000
  first_reached_best_baseline_after_s: 193.0
  per_training_seed:
    0: 25.556901759573453
  speed_ratio_to_best_baseline: null
robustness:
  per_condition:
    zero:
      nominal: 632.835447704873
      leg_mass_scale = 0.8: 649.265821157718
      leg_mass_scale = 1.25: 625.1240186360905
      randomized: 638.5371831211731
    ik_playback:
      nominal: 587.9433639208946
      leg_mass_scale = 0.8: 602.3343881831001
      leg_mass_scale = 1.25: 587.8180007062706
      randomized: 663.6108865673103
    pd:
      nominal: 233.22301105781776
      leg_mass_scale = 0.8: 249.98139135875726
      leg_mass_scale = 1.25: 241.62046250173103
      randomized: 206.66330895057263
    smc:
      nominal: 287.93220275829407
      leg_mass_scale = 0.8: 311.4092364016458
      leg_mass_scale = 1.25: 264.572156845436
      randomized: 222.98105348109118
    optimal:
      nominal: 27.11024458199455
      leg_mass_scale = 0.8: 28.649790880856
      leg_mass_scale = 1.25: 34.283248505998046
      randomized: 100.50729726249472
    optimal_unbounded:
      nominal: 15.634850887079091
      leg_mass_scale = 0.8: 17.97390085118131
      leg_mass_scale = 1.25: 22.069667457913766
      randomized: 171.69585236359237
    optimal_no_ground:
      nominal: 112.45281227659369
      leg_mass_scale = 0.8: 84.53216996086014
      leg_mass_scale = 1.25: 163.29366406706924
      randomized: 170.81596740469988
    pretrained:
      nominal: 25.556901759573453
      leg_mass_scale = 0.8: 29.03081498435382
      leg_mass_scale = 1.25: 30.65204557166795
      randomized: 117.3886109936658
  suite_mean:
    zero: 637.6423409716605
    ik_playback: 617.9210918188937
    pd: 232.75505427035364
    smc: 266.32081557605767
    optimal: 54.480112216449584
    optimal_unbounded: 70.57980689089582
    optimal_no_ground: 139.54726714420974
    pretrained: 59.023823849895855
  best_baseline: optimal
  ratio_to_best_baseline: 1.0834012899128052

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
  peak swivel stays at the optimum''s (about 30 deg); later checkpoints land the heel
  closer but swivel up to 5 deg past the bound and end with the joints 11 deg off.
  The ablations optimal_unbounded and optimal_no_ground are shown but are not the
  bar: they drop a constraint of the task. Re-scored on the model whose passive moments
  run inside MuJoCo (linearized per control step); it was trained on the per-physics-step
  Python moments.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 1
  deterministic: true
  metrics:
    final_position_error:
      mean: 25.790187198190107
      ci_low: 21.19875032132169
      ci_high: 33.46811748737641
      unit: mm
    final_joint_error:
      mean: 9.515650470249929
      ci_low: 8.850613427073736
      ci_high: 10.083046534846666
      unit: deg
    robot_effort:
      mean: 22612.71057464735
      ci_low: 22437.495802964815
      ci_high: 22792.835926499934
      unit: N^2 m^2 s
    tilt_effort_share:
      mean: 0.5625169544724145
      ci_low: 0.5590591229762003
      ci_high: 0.5678774566824659
      unit: '1'
    peak_tilt:
      mean: 12.249461614021156
      ci_low: 11.57538129394787
      ci_high: 12.690206707750027
      unit: deg
    peak_swivel:
      mean: 29.64854856249083
      ci_low: 28.74600693245218
      ci_high: 30.506737715145352
      unit: deg
    min_foot_clearance:
      mean: 16.357590288407998
      ci_low: 13.965760142868016
      ci_high: 19.008677329087035
      unit: mm
    peak_tilt_moment:
      mean: 283.5622787475586
      ci_low: 281.10024333000183
      ci_high: 285.2557182312012
      unit: N m
    peak_swivel_moment:
      mean: 300.0
      ci_low: 300.0
      ci_high: 300.0
      unit: N m
    peak_stance_hip_force:
      mean: 1590.8178876451575
      ci_low: 1586.0849898850568
      ci_high: 1593.4102011781324
      unit: N
    heel_strike_slip:
      mean: 2.4627931489810817
      ci_low: 2.4432558574674133
      ci_high: 2.4936346931741395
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
      mean: -7.096335292233867
      ci_low: -7.345167188215235
      ci_high: -6.667078348465769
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
  best_baseline_value: 27.10590980309981
  pretrained: 25.790187198190107
  ratio_to_best_baseline: 0.9514599356941992
  checkpoints:
  - - 50000
    - 82.82825677486689
  - - 100000
    - 47.53743522998737
  - - 150000
    - 32.203694422439966
  - - 200000
    - 25.034783205537792
  - - 250000
    - 25.790187198190107
  - - 300000
    - 32.496531855315276
  - - 350000
    - 34.79114557079129
  - - 400000
    - 41.32276639762379
  - - 450000
    - 39.041617367918924
  - - 500000
    - 35.70782260818126
  - - 550000
    - 29.626056012293773
  - - 600000
    - 25.432582954732045
  first_reached_best_baseline_at_timesteps: 200000
  first_reached_best_baseline_after_s: 193.0
  per_training_seed:
    0: 25.790187198190107
  speed_ratio_to_best_baseline: null
robustness:
  per_condition:
    zero:
      nominal: 632.9073354854946
      leg_mass_scale = 0.8: 649.3019780522753
      leg_mass_scale = 1.25: 625.1596219288631
      randomized: 635.8001674879151
    ik_playback:
      nominal: 587.8246603121424
      leg_mass_scale = 0.8: 602.8406492362725
      leg_mass_scale = 1.25: 587.7304613288244
      randomized: 663.9017975493301
    pd:
      nominal: 242.31065079359155
      leg_mass_scale = 0.8: 250.3496024858722
      leg_mass_scale = 1.25: 241.64977962675076
      randomized: 206.79743211052732
    smc:
      nominal: 278.6336725188391
      leg_mass_scale = 0.8: 321.39639966690646
      leg_mass_scale = 1.25: 265.0407323760541
      randomized: 233.4181623185565
    optimal:
      nominal: 27.10590980309981
      leg_mass_scale = 0.8: 28.577893371551664
      leg_mass_scale = 1.25: 34.30202772348636
      randomized: 100.89245834851046
    optimal_unbounded:
      nominal: 16.036704331142527
      leg_mass_scale = 0.8: 18.19776183935849
      leg_mass_scale = 1.25: 22.513371475686792
      randomized: 173.12123317186044
    optimal_no_ground:
      nominal: 28.415855242303177
      leg_mass_scale = 0.8: 29.409867565669817
      leg_mass_scale = 1.25: 35.90541686605457
      randomized: 115.5028234005074
    pretrained:
      nominal: 25.790187198190107
      leg_mass_scale = 0.8: 29.16261493711579
      leg_mass_scale = 1.25: 30.909534638944848
      randomized: 117.50003510769959
  suite_mean:
    zero: 636.7539224896846
    ik_playback: 618.1576360381423
    pd: 232.93227140771674
    smc: 273.28509812050567
    optimal: 54.590793147849496
    optimal_unbounded: 71.27745549563524
    optimal_no_ground: 60.27270261074393
    pretrained: 59.19072822792007
  best_baseline: optimal
  ratio_to_best_baseline: 1.0842621038242193

env_id: gaitgym/Biped-v0
algo: ppo
residual_base: ik_playback
residual_scale: 0.1
trained_with_randomize:
  link_mass_scale:
  - 0.9
  - 1.15
  friction:
  - 0.6
  - 1.2
  observation_noise.joint_angles:
  - 0
  - 0.005
command: gaitgym train --env gaitgym/Biped-v0 --algo ppo --seed 0 --timesteps 500000
  --eval-freq 10000 --n-envs 16 --vec-env batch --residual ik_playback --residual-scale
  0.1
model: best_model.zip of Biped-v0__ppo__0__20261216T223321Z
timesteps: 503808
wall_clock_s: 597.0
eval_during_training:
  best_return: 2248.74
  best_at_timesteps: 300000
  last_return: 2203.92
  last_at_timesteps: 500000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: 15ae1e270bac773bfac7807073be39282cdf54df
git_dirty: true
hyperparameters:
  env_id: gaitgym/Biped-v0
  algo: ppo
  seed: 0
  n_timesteps: 500000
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
      effort: -0.5
      action_rate: -0.5
    randomize:
      link_mass_scale:
      - 0.9
      - 1.15
      friction:
      - 0.6
      - 1.2
      observation_noise.joint_angles:
      - 0
      - 0.005
  algo_kwargs:
    n_steps: 256
    batch_size: 1024
    n_epochs: 10
    gamma: 0.99
    gae_lambda: 0.95
    learning_rate: 0.0003
    clip_range: 0.2
    ent_coef: 0.0
  vec_env: batch
  device: cpu
  eval_freq: 10000
  n_eval_episodes: 3
  checkpoint_freq: 50000
  env_config:
    randomize:
      friction:
      - 0.6
      - 1.2
      link_mass_scale:
      - 0.9
      - 1.15
      observation_noise.joint_angles:
      - 0.0
      - 0.005
    observation_noise: {}
    sensor_bias: {}
    action_latency: 0
    actuator_strength: 1.0
    control_dt: 0.02
    action_mode: position
    residual_scale: 0.3
    step_length: 0.04
    step_height: 0.015
    step_period: 0.6
    double_support: 0.25
    hip_height: 0.26
    n_steps: 34
    reset_noise_scale: 0.01
    preview_times:
    - 0.1
    - 0.2
    tracking_scale: 0.1
    velocity_scale: 0.05
    fall_height: 0.18
    link_mass_scale: 1.0
    friction: null
    reward_weights:
      velocity: 1.0
      tracking: 0.5
      effort: -0.5
      action_rate: -0.5
      alive: 0.5
  residual: ik_playback
  residual_scale: 0.1
note: 'A residual policy: the inverse-kinematics playback''s servo targets plus a
  learned correction of at most 0.1 of the servo range, trained over randomized link
  masses, friction and joint-angle noise, with effort and action-rate weights of -0.5.
  It walks the pattern''s footholds slightly longer and faster than the playback,
  at a lower cost of transport.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 1
  deterministic: true
  metrics:
    mean_speed:
      mean: 0.06301497330537861
      ci_low: 0.06297142608576994
      ci_high: 0.06304723973661822
      unit: m/s
    distance:
      mean: 1.4901186491953677
      ci_low: 1.489032049757703
      ci_high: 1.4909723303309363
      unit: m
    min_torso_height:
      mean: 0.2572786489693297
      ci_low: 0.2572786479318229
      ci_high: 0.2572786498240654
      unit: m
    rms_tracking_error:
      mean: 1.1682344309519779
      ci_low: 1.1674776968398228
      ci_high: 1.168835374237627
      unit: deg
    step_length:
      mean: 0.04328376082282632
      ci_low: 0.043269669373069225
      ci_high: 0.04329171408723719
      unit: m
    step_period:
      mean: 0.6004040404040404
      ci_low: 0.6
      ci_high: 0.6006060606060606
      unit: s
    cost_of_transport:
      mean: 0.9095639807882451
      ci_low: 0.9092203001152339
      ci_high: 0.9098099092058658
      unit: '1'
    return:
      mean: 2259.1929095871706
      ci_low: 2257.235831995091
      ci_high: 2261.0243063599155
      unit: '1'
    steps:
      mean: 1170.0
      ci_low: 1170.0
      ci_high: 1170.0
      unit: '1'
    unstable:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '1'
primary_metric:
  name: cost_of_transport
  unit: '1'
  best_baseline: ik_playback
  best_baseline_value: 0.9997607433839422
  pretrained: 0.9095639807882451
  ratio_to_best_baseline: 0.9097816520676703
  checkpoints:
  - - 50000
    - 0.9421044822363839
  - - 100000
    - 0.8458374741034668
  - - 150000
    - 0.8904671450220358
  - - 200000
    - 0.9051205136963837
  - - 250000
    - 0.8820826786278361
  - - 300000
    - 0.9095639807882451
  - - 350000
    - 0.8982573356868867
  - - 400000
    - 0.8504473009595296
  - - 450000
    - 0.9454876876967685
  - - 500000
    - 0.9227932107945597
  first_reached_best_baseline_at_timesteps: 50000
  first_reached_best_baseline_after_s: 55.0
  per_training_seed:
    0: 0.9095639807882451
    1: 0.790073820080282
  speed_ratio_to_best_baseline: 1.1074757658097645
robustness:
  per_condition:
    ik_playback:
      nominal: 0.9997607433839422
      link_mass_scale = 0.9: 0.9325517000901802
      link_mass_scale = 1.15: 1.7556707259750999
      randomized: 1.0193502542153663
    pd:
      nominal: 1.0371414551693163
      link_mass_scale = 0.9: 0.9585032674977093
      link_mass_scale = 1.15: 1.1264119797468461
      randomized: 1.03969176364139
    pretrained:
      nominal: 0.9095639807882451
      link_mass_scale = 0.9: 0.8729961758318946
      link_mass_scale = 1.15: 0.9673011168430762
      randomized: 0.9226933671126308
  suite_mean:
    ik_playback: 1.2358575600935489
    pd: 1.0415356702953151
    pretrained: 0.9209968865958672
  best_baseline: pd
  ratio_to_best_baseline: 0.8842682136222271

env_id: gaitgym/ProsthesisRig-v0
algo: ppo
residual_base: ik_playback
residual_scale: 0.2
trained_with_randomize:
  belt_stiffness:
  - 15000
  - 30000
  knee_flexion_damping:
  - 342
  - 513
  knee_extension_damping:
  - 2221
  - 3332
  walking_speed:
  - 1.0
  - 1.4
  actuator_strength:
  - 0.9
  - 1.1
command: gaitgym train --env gaitgym/ProsthesisRig-v0 --algo ppo --seed 0 --timesteps
  500000 --eval-freq 10000 --n-envs 8 --vec-env batch --residual ik_playback --residual-scale
  0.2
model: best_model.zip of ProsthesisRig-v0__ppo__0__20261216T220606Z
timesteps: 503808
wall_clock_s: 405.0
eval_during_training:
  best_return: 618.08
  best_at_timesteps: 370000
  last_return: 359.68
  last_at_timesteps: 500000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: 155e23b52f7eb2ec64409d5fae33639b2112088a
git_dirty: true
hyperparameters:
  env_id: gaitgym/ProsthesisRig-v0
  algo: ppo
  seed: 0
  n_timesteps: 500000
  policy: MlpPolicy
  n_envs: 8
  normalize:
    norm_obs: true
    norm_reward: true
  policy_kwargs:
    net_arch:
    - 256
    - 256
    log_std_init: -1.0
  env_kwargs:
    random_start_phase: true
    randomize:
      belt_stiffness:
      - 15000
      - 30000
      knee_flexion_damping:
      - 342
      - 513
      knee_extension_damping:
      - 2221
      - 3332
      walking_speed:
      - 1.0
      - 1.4
      actuator_strength:
      - 0.9
      - 1.1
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
  eval_freq: 10000
  n_eval_episodes: 3
  checkpoint_freq: 50000
  env_config:
    randomize:
      actuator_strength:
      - 0.9
      - 1.1
      belt_stiffness:
      - 15000.0
      - 30000.0
      knee_extension_damping:
      - 2221.0
      - 3332.0
      knee_flexion_damping:
      - 342.0
      - 513.0
      walking_speed:
      - 1.0
      - 1.4
    observation_noise: {}
    sensor_bias: {}
    action_latency: 0
    actuator_strength: 1.0
    control_dt: 0.005
    n_cycles: 3
    walking_speed: 1.2
    belt_speed: null
    contact: true
    target_peak_force: 450.0
    belt_stiffness: 20000.0
    belt_damping: 500.0
    standoff: null
    knee_flexion_damping: 427.7
    knee_extension_damping: 2776.6
    knee_extension_spring: 10.0
    foot_offset: 0.01
    reset_noise_scale: 0.005
    random_start_phase: true
    preview_times:
    - 0.05
    - 0.1
    hip_tracking_scale: 0.005
    thigh_tracking_scale: 0.035
    knee_scale: 0.17
    grf_scale: 100.0
    reward_weights:
      hip_tracking: 0.5
      thigh_tracking: 0.5
      effort: -0.05
      action_rate: -0.05
      foot_slip: -0.3
      knee_fidelity: 0.0
      grf_profile: 0.0
  residual: ik_playback
  residual_scale: 0.2
note: 'A residual policy: the servo playback''s voltages plus a learned correction
  of at most 0.2 of the amplifier range, trained over randomized belt stiffness, damper
  settings, walking speed and amplifier strength.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 1
  deterministic: true
  metrics:
    rmse_hip:
      mean: 0.39946659843912746
      ci_low: 0.3831426613720843
      ci_high: 0.43103869999963257
      unit: mm
    rmse_thigh:
      mean: 0.253837167800945
      ci_low: 0.24821574490038092
      ci_high: 0.257257649813785
      unit: deg
    max_knee_flexion:
      mean: 42.50988361872893
      ci_low: 42.23987262077579
      ci_high: 43.01809493322677
      unit: deg
    min_knee_flexion:
      mean: -0.4132580717158665
      ci_low: -0.4552896887323365
      ci_high: -0.3738550236065292
      unit: deg
    peak_grf:
      mean: 572.1013645797431
      ci_low: 566.8287262762724
      ci_high: 575.4654515188188
      unit: N
    peak_hip_voltage:
      mean: 1.9889318545659382
      ci_low: 1.9877538681030273
      ci_high: 1.9910125732421875
      unit: V
    peak_thigh_voltage:
      mean: 10.0
      ci_low: 10.0
      ci_high: 10.0
      unit: V
    rms_hip_voltage:
      mean: 0.7310952575615297
      ci_low: 0.7283794025099996
      ci_high: 0.7328021518545175
      unit: V
    rms_thigh_voltage:
      mean: 3.5147914914919958
      ci_low: 3.50241044069884
      ci_high: 3.538009005955892
      unit: V
    max_foot_slip:
      mean: 0.5329666295700526
      ci_low: 0.008541320677423414
      ci_high: 0.7960796215080602
      unit: m/s
    saturated_share:
      mean: 2.4122807017543857
      ci_low: 2.302631578947368
      ci_high: 2.4671052631578947
      unit: '%'
    return:
      mean: 599.2562696964353
      ci_low: 598.8957596392352
      ci_high: 599.7030946775656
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
primary_metric:
  name: rmse_thigh
  unit: deg
  best_baseline: smc
  best_baseline_value: 0.2146947327072745
  pretrained: 0.253837167800945
  ratio_to_best_baseline: 1.1823166996231773
  checkpoints:
  - - 50000
    - 0.26389186282440885
  - - 100000
    - 0.2615692641810933
  - - 150000
    - 0.2584602383054809
  - - 200000
    - 0.2583718389134417
  - - 250000
    - 0.2541961871070078
  - - 300000
    - 0.2489670969341211
  - - 350000
    - 0.2528325508233867
  - - 400000
    - 0.2504052724307615
  - - 450000
    - 0.24563169724294384
  - - 500000
    - 0.24146913195060635
  first_reached_best_baseline_at_timesteps: null
  first_reached_best_baseline_after_s: null
  per_training_seed:
    0: 0.253837167800945
    1: 0.22174687242475752
  speed_ratio_to_best_baseline: null
robustness:
  per_condition:
    zero:
      nominal: 33.0976764853662
      belt_stiffness = 15000: 32.93315151162973
      belt_stiffness = 20000: 33.0976764853662
      belt_stiffness = 30000: 33.187541028487374
      randomized: 33.15116541048149
    ik_playback:
      nominal: 0.2633705166166201
      belt_stiffness = 15000: 0.14393713714537162
      belt_stiffness = 20000: 0.2633705166166201
      belt_stiffness = 30000: 0.25591521764794534
      randomized: 0.2860881474400885
    pd:
      nominal: 0.8438629259010214
      belt_stiffness = 15000: 0.6605563899443583
      belt_stiffness = 20000: 0.8438629259010214
      belt_stiffness = 30000: 0.8529608341801985
      randomized: 0.8516583459487732
    smc:
      nominal: 0.2146947327072745
      belt_stiffness = 15000: 0.1697777360853101
      belt_stiffness = 20000: 0.2146947327072745
      belt_stiffness = 30000: 1.5515010964179794
      randomized: 0.6558799653316073
    pretrained:
      nominal: 0.253837167800945
      belt_stiffness = 15000: 0.1358362725192556
      belt_stiffness = 20000: 0.253837167800945
      belt_stiffness = 30000: 0.2537169298135409
      randomized: 0.2845085766475853
  suite_mean:
    zero: 33.0923836089912
    ik_playback: 0.2373277547125064
    pd: 0.8022596239935879
    smc: 0.6479633826355428
    pretrained: 0.2319747366953317
  best_baseline: ik_playback
  ratio_to_best_baseline: 0.9774446186302178

env_id: gaitgym/BionicAnkle-v0
algo: ppo
residual_base: computed_torque
residual_scale: 0.02
trained_with_randomize:
  robot_mass:
  - 40
  - 100
  walking_speed:
  - 0.8
  - 1.6
  slider_drive_mass:
  - 50
  - 150
  observation_noise.theta:
  - 0
  - 0.002
command: gaitgym train --env gaitgym/BionicAnkle-v0 --algo ppo --seed 0 --timesteps
  600000 --eval-freq 50000 --n-envs 8 --vec-env batch --residual computed_torque --residual-scale
  0.02
model: final_model.zip of BionicAnkle-v0__ppo__0__20261217T024937Z
timesteps: 602112
wall_clock_s: 524.0
eval_during_training:
  best_return: 641.32
  best_at_timesteps: 600000
  last_return: 641.32
  last_at_timesteps: 600000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: 067b796d269df2f9c377c976f23af2193bbaa66a
git_dirty: true
hyperparameters:
  env_id: gaitgym/BionicAnkle-v0
  algo: ppo
  seed: 0
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 8
  normalize:
    norm_obs: true
    norm_reward: true
  policy_kwargs:
    net_arch:
    - 256
    - 256
    log_std_init: -2.0
  env_kwargs:
    random_start_phase: true
    tracking_scale: 0.01
    reward_weights:
      effort: -0.001
      action_rate: -0.001
    randomize:
      robot_mass:
      - 40
      - 100
      walking_speed:
      - 0.8
      - 1.6
      slider_drive_mass:
      - 50
      - 150
      observation_noise.theta:
      - 0
      - 0.002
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
  env_config:
    randomize:
      observation_noise.theta:
      - 0.0
      - 0.002
      robot_mass:
      - 40.0
      - 100.0
      slider_drive_mass:
      - 50.0
      - 150.0
      walking_speed:
      - 0.8
      - 1.6
    observation_noise: {}
    sensor_bias: {}
    action_latency: 0
    actuator_strength: 1.0
    control_dt: 0.005
    n_cycles: 3
    robot_mass: 60.0
    walking_speed: null
    reset_noise_scale: 0.01
    random_start_phase: true
    preview_times:
    - 0.05
    - 0.1
    tracking_scale: 0.01
    cop_lateral: 0.0
    platform_radius: null
    rod_length: null
    arc_drive_inertia: null
    slider_drive_mass: null
    reward_weights:
      tracking: 1.0
      effort: -0.001
      action_rate: -0.001
  residual: computed_torque
  residual_scale: 0.02
note: 'A residual policy: computed torque''s actions plus a learned correction of
  at most 0.02 of the action range, trained over the robustness suite''s model mismatch
  (robot mass, walking speed, slider drive mass, angle noise) but not its action latency.
  Computed torque tracks to 0.017 deg at nominal, so the correction must be small:
  at 0.05 of the range it tracks to 0.021 deg, at 0.1 (trained with latency) to 0.033
  deg, and a residual on SMC does not get below SMC''s own 0.026 deg. The suite is
  where it does not hold its own: under 1-2 control periods of latency computed torque
  diverges and a 2 % correction cannot save it, while SMC keeps tracking; the earlier
  residual on SMC trained with latency won the suite (0.97x SMC) at 4x the nominal
  error. The tracking kernel is 0.01 rad wide and the effort and smoothness weights
  0.001, so the reward resolves hundredths of a degree.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 1
  deterministic: true
  metrics:
    rmse_theta_x:
      mean: 0.008204180676178393
      ci_low: 0.004251563869060314
      ci_high: 0.012294429970645898
      unit: deg
    rmse_theta_y:
      mean: 0.018052516052809994
      ci_low: 0.014698663113248937
      ci_high: 0.023613803748665927
      unit: deg
    peak_arc_torque:
      mean: 7.567904591560364
      ci_low: 7.567904591560364
      ci_high: 7.567904591560364
      unit: N m
    rms_arc_torque:
      mean: 2.9939687655767018
      ci_low: 2.991108221923023
      ci_high: 2.9972741153560687
      unit: N m
    peak_slider_force:
      mean: 891.0388002792994
      ci_low: 891.0387754440308
      ci_high: 891.0388499498367
      unit: N
    rms_slider_force:
      mean: 402.33613676204135
      ci_low: 402.0251400777295
      ci_high: 402.9303181020039
      unit: N
    max_loop_residual:
      mean: 0.08923499648002475
      ci_low: 0.08923499647959769
      ci_high: 0.08923499648048777
      unit: mm
    rmse_worst_axis:
      mean: 0.018052516052809994
      ci_low: 0.014698663113248937
      ci_high: 0.023613803748665927
      unit: deg
    return:
      mean: 709.8407460442917
      ci_low: 709.8237316540353
      ci_high: 709.8518864866168
      unit: '1'
    steps:
      mean: 711.0
      ci_low: 711.0
      ci_high: 711.0
      unit: '1'
    unstable:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '1'
primary_metric:
  name: rmse_worst_axis
  unit: deg
  best_baseline: computed_torque
  best_baseline_value: 0.016666643337913987
  pretrained: 0.018052516052809994
  ratio_to_best_baseline: 1.0831524792843779
  checkpoints:
  - - 50000
    - 0.017165273143385607
  - - 100000
    - 0.017172155006052566
  - - 150000
    - 0.017310373612941913
  - - 200000
    - 0.017754373875284172
  - - 250000
    - 0.018155824966306185
  - - 300000
    - 0.01839286397686374
  - - 350000
    - 0.018296227380390658
  - - 400000
    - 0.018146440173182957
  - - 450000
    - 0.01807817948554324
  - - 500000
    - 0.017836709634202873
  - - 550000
    - 0.018184776511155635
  - - 600000
    - 0.01801870719199361
  first_reached_best_baseline_at_timesteps: null
  first_reached_best_baseline_after_s: null
  per_training_seed:
    0: 0.018052516052809994
    1: 0.0171768041368445
  speed_ratio_to_best_baseline: null
robustness:
  per_condition:
    zero:
      nominal: 30.687499307239666
      robot_mass = 40: 30.84059786215431
      robot_mass = 80: 30.386845419974815
      robot_mass = 100: 29.403527794792424
      randomized: 29.30542168406682
    ik_playback:
      nominal: 0.42849460433896674
      robot_mass = 40: 0.30462163008807747
      robot_mass = 80: 0.5532407537179639
      robot_mass = 100: 0.6826494402261374
      randomized: 6.033800696217601
    pd:
      nominal: 0.36284633075392686
      robot_mass = 40: 0.24942277815293465
      robot_mass = 80: 0.47755009146450517
      robot_mass = 100: 0.5930969602219537
      randomized: 5.859777559647742
    smc:
      nominal: 0.025673275314059097
      robot_mass = 40: 0.0248575729088075
      robot_mass = 80: 0.026400105779038174
      robot_mass = 100: 0.027073970988472057
      randomized: 0.3993923768119482
    computed_torque:
      nominal: 0.016666643337913987
      robot_mass = 40: 0.016113777506104963
      robot_mass = 80: 0.017152834044241495
      robot_mass = 100: 0.017597142409184117
      randomized: 6.094823578261827
    pretrained:
      nominal: 0.018052516052809994
      robot_mass = 40: 0.017775217187542016
      robot_mass = 80: 0.01825482718192423
      robot_mass = 100: 0.018455618290358973
      randomized: 6.116385095992608
  suite_mean:
    zero: 29.984098190247092
    ik_playback: 1.893578130062445
    pd: 1.7949618473717837
    smc: 0.11943100662206649
    computed_torque: 1.5364218330553394
    pretrained: 1.5427176896631083
  best_baseline: smc
  ratio_to_best_baseline: 12.917229229633492

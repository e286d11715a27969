env_id: gaitgym/BionicAnkle-v0
algo: ppo
residual_base: smc
residual_scale: 0.2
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
  action_latency:
  - 0
  - 2
command: gaitgym train --env gaitgym/BionicAnkle-v0 --algo ppo --seed 0 --timesteps
  600000 --eval-freq 10000 --n-envs 8 --vec-env batch --residual smc --residual-scale
  0.2
model: final_model.zip of BionicAnkle-v0__ppo__0__20261216T220611Z
timesteps: 602112
wall_clock_s: 1136.0
eval_during_training:
  best_return: 682.71
  best_at_timesteps: 110000
  last_return: 671.75
  last_at_timesteps: 600000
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
    log_std_init: -1.0
  env_kwargs:
    random_start_phase: true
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
      action_latency:
      - 0
      - 2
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
      action_latency:
      - 0.0
      - 2.0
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
    tracking_scale: 0.05
    cop_lateral: 0.0
    platform_radius: null
    rod_length: null
    arc_drive_inertia: null
    slider_drive_mass: null
    reward_weights:
      tracking: 1.0
      effort: -0.1
      action_rate: -0.05
  residual: smc
  residual_scale: 0.2
note: 'A residual policy: SMC''s actions plus a learned correction of at most 0.2
  of the action range, trained over randomized wearer mass, walking speed, ballscrew
  inertia, angle-sensor noise and 0-2 periods of action latency. The final model is
  shipped: the run predates reseeded evaluations, so its best model was picked on
  differing randomized episodes.'
evaluation:
  seeds:
  - 0
  - 1
  - 2
  episodes_per_seed: 1
  deterministic: true
  metrics:
    rmse_theta_x:
      mean: 0.05732928155380307
      ci_low: 0.05629834010296256
      ci_high: 0.0581471214504339
      unit: deg
    rmse_theta_y:
      mean: 0.06921357194315292
      ci_low: 0.06419539158064384
      ci_high: 0.0789242854866742
      unit: deg
    peak_arc_torque:
      mean: 7.588829000790914
      ci_low: 7.588828802108765
      ci_high: 7.588829398155212
      unit: N m
    rms_arc_torque:
      mean: 2.996786926636368
      ci_low: 2.99644222121305
      ci_high: 2.997260636316188
      unit: N m
    peak_slider_force:
      mean: 887.0081851879755
      ci_low: 887.0081603527069
      ci_high: 887.0082348585129
      unit: N
    rms_slider_force:
      mean: 400.9198483173515
      ci_low: 400.87337697228764
      ci_high: 400.99999836773605
      unit: N
    max_loop_residual:
      mean: 0.08920780172942473
      ci_low: 0.08920780166604665
      ci_high: 0.08920780184691539
      unit: mm
    rmse_worst_axis:
      mean: 0.06921357194315292
      ci_low: 0.06419539158064384
      ci_high: 0.0789242854866742
      unit: deg
    return:
      mean: 709.181958342246
      ci_low: 709.0728874977472
      ci_high: 709.23790168845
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
  pretrained: 0.06921357194315292
  ratio_to_best_baseline: 4.152820129395998
  checkpoints:
  - - 50000
    - 0.06099096184939795
  - - 100000
    - 0.07407703303890745
  - - 150000
    - 0.07522702301062152
  - - 200000
    - 0.08179721465074684
  - - 250000
    - 0.0791583577563094
  - - 300000
    - 0.09815540191975397
  - - 350000
    - 0.07112064237244863
  - - 400000
    - 0.07467504804163742
  - - 450000
    - 0.08604516405533624
  - - 500000
    - 0.07813231572898244
  - - 550000
    - 0.0845939928517576
  - - 600000
    - 0.06593679723080724
  first_reached_best_baseline_at_timesteps: null
  first_reached_best_baseline_after_s: null
  per_training_seed:
    0: 0.06921357194315292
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
      nominal: 0.06921357194315292
      robot_mass = 40: 0.08095126681210406
      robot_mass = 80: 0.07400423513266141
      robot_mass = 100: 0.10030663992450707
      randomized: 0.20715779574322826
  suite_mean:
    zero: 29.984098190247092
    ik_playback: 1.893578130062445
    pd: 1.7949618473717837
    smc: 0.11943100662206649
    computed_torque: 1.5364218330553394
    pretrained: 0.1156049844031252
  best_baseline: smc
  ratio_to_best_baseline: 0.9679645820029923

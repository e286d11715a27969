env_id: gaitgym/BionicAnkle-v0
algo: ppo
seed: 2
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

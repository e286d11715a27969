env_id: gaitgym/Biped-v0
algo: ppo
seed: 4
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

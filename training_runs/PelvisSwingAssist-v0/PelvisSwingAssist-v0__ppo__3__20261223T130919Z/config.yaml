env_id: gaitgym/PelvisSwingAssist-v0
algo: ppo
seed: 3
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
  passive_substeps: false
  reward_weights:
    leg_tracking: 0.1
    terminal_error: -1.0
    effort: -0.5
    pelvis_bound: -200.0
    scuff: -0.5
    action_rate: -0.05
residual: optimal
residual_scale: 0.2

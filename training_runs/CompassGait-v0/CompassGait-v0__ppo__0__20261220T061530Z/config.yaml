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

# PPO hyperparameters keyed by env id (rl-baselines3-zoo layout); "default" trains any id.
# Keys besides n_timesteps, policy, n_envs, normalize, policy_kwargs, env_kwargs go to PPO(...).
default:
  n_timesteps: 1000000
  policy: MlpPolicy
  n_envs: 8
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [256, 256], log_std_init: -1.0}

gaitgym/BionicAnkle-v0:
  n_timesteps: 2000000
  policy: MlpPolicy
  n_envs: 8
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 512
  batch_size: 512
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [256, 256], log_std_init: -1.5}
  env_kwargs: {random_start_phase: true}

gaitgym/ProsthesisRig-v0:
  n_timesteps: 2000000
  policy: MlpPolicy
  n_envs: 8
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 512
  batch_size: 512
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [256, 256], log_std_init: -1.5}
  env_kwargs: {random_start_phase: true}

gaitgym/Biped-v0:
  n_timesteps: 1500000
  policy: MlpPolicy
  n_envs: 16
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 256
  batch_size: 1024
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [256, 256], log_std_init: -1.5}
  # smooth servo commands: without a stronger action-rate penalty PPO learns a chattering shuffle
  env_kwargs: {action_mode: residual, reward_weights: {action_rate: -0.5}}

gaitgym/CompassGait-v0:
  n_timesteps: 300000
  policy: MlpPolicy
  n_envs: 4
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [64, 64], log_std_init: -1.0}

gaitgym/PelvisSwingAssist-v0:
  # 45-step episodes whose main reward (the heel-strike state) comes at the last step: gamma 1
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 16
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 135
  batch_size: 540
  n_epochs: 10
  gamma: 1.0
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [256, 256], log_std_init: -1.0}

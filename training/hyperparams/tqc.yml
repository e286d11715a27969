# TQC (sb3-contrib) hyperparameters keyed by env id (rl-baselines3-zoo layout).
default:
  n_timesteps: 500000
  policy: MlpPolicy
  n_envs: 1
  normalize: {norm_obs: true, norm_reward: false}
  learning_rate: 3.0e-4
  buffer_size: 1000000
  batch_size: 256
  learning_starts: 10000
  gamma: 0.99
  tau: 0.005
  top_quantiles_to_drop_per_net: 2
  policy_kwargs: {net_arch: [256, 256], n_critics: 2}

gaitgym/BionicAnkle-v0:
  n_timesteps: 300000
  policy: MlpPolicy
  n_envs: 1
  normalize: {norm_obs: true, norm_reward: false}
  learning_rate: 3.0e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  gamma: 0.98
  tau: 0.005
  top_quantiles_to_drop_per_net: 2
  policy_kwargs: {net_arch: [256, 256], n_critics: 2}
  env_kwargs: {random_start_phase: true}

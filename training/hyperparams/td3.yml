# TD3 hyperparameters keyed by env id (rl-baselines3-zoo layout); "default" trains any id.
# noise_type: normal + noise_std: s build a NormalActionNoise (rl-baselines3-zoo keys).
default:
  n_timesteps: 500000
  policy: MlpPolicy
  n_envs: 1
  normalize: {norm_obs: true, norm_reward: false}
  learning_rate: 1.0e-3
  buffer_size: 1000000
  batch_size: 256
  learning_starts: 10000
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: {net_arch: [256, 256]}

gaitgym/BionicAnkle-v0:
  n_timesteps: 300000
  policy: MlpPolicy
  n_envs: 1
  normalize: {norm_obs: true, norm_reward: false}
  learning_rate: 1.0e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  gamma: 0.98
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: {net_arch: [256, 256]}
  env_kwargs: {random_start_phase: true}

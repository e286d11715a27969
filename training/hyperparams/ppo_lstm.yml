# RecurrentPPO (sb3-contrib; rl-zoo's ppo_lstm) hyperparameters keyed by env id (rl-baselines3-zoo
# layout); "default" trains any id.  The LSTM sees one observation per step and carries its own
# memory (gaitgym.policies.history); keys besides the reserved ones go to RecurrentPPO(...).
default:
  n_timesteps: 1000000
  policy: MlpLstmPolicy
  n_envs: 8
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 512
  batch_size: 512
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [128], lstm_hidden_size: 128, log_std_init: -1.0}

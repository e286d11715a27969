# Optuna search spaces per algorithm for `gaitgym sweep`.
# Each entry: {type: float|int|categorical, low, high, log} or {type: categorical, choices: [...]}.
# Sampled values override the env's entry in <algo>.yml; net_arch choices map to policy_kwargs.
ppo:
  learning_rate: {type: float, low: 1.0e-5, high: 1.0e-3, log: true}
  n_steps: {type: categorical, choices: [256, 512, 1024]}
  batch_size: {type: categorical, choices: [128, 256, 512]}
  gamma: {type: categorical, choices: [0.95, 0.98, 0.99]}
  gae_lambda: {type: categorical, choices: [0.9, 0.95, 0.98]}
  ent_coef: {type: float, low: 1.0e-8, high: 1.0e-2, log: true}
  net_arch: {type: categorical, choices: [small, medium]}
ppo_lstm:  # RecurrentPPO: PPO's space (a sampled net_arch replaces the YAML's policy_kwargs: the LSTM at its default size)
  learning_rate: {type: float, low: 1.0e-5, high: 1.0e-3, log: true}
  n_steps: {type: categorical, choices: [256, 512, 1024]}
  batch_size: {type: categorical, choices: [128, 256, 512]}
  gamma: {type: categorical, choices: [0.95, 0.98, 0.99]}
  gae_lambda: {type: categorical, choices: [0.9, 0.95, 0.98]}
  ent_coef: {type: float, low: 1.0e-8, high: 1.0e-2, log: true}
  net_arch: {type: categorical, choices: [small, medium]}
sac:
  learning_rate: {type: float, low: 1.0e-4, high: 1.0e-3, log: true}
  batch_size: {type: categorical, choices: [128, 256, 512]}
  gamma: {type: categorical, choices: [0.95, 0.98, 0.99]}
  tau: {type: categorical, choices: [0.005, 0.01, 0.02]}
  net_arch: {type: categorical, choices: [small, medium]}
td3:
  learning_rate: {type: float, low: 1.0e-4, high: 1.0e-3, log: true}
  batch_size: {type: categorical, choices: [128, 256, 512]}
  gamma: {type: categorical, choices: [0.95, 0.98, 0.99]}
  net_arch: {type: categorical, choices: [small, medium]}
tqc:
  learning_rate: {type: float, low: 1.0e-4, high: 1.0e-3, log: true}
  batch_size: {type: categorical, choices: [128, 256, 512]}
  gamma: {type: categorical, choices: [0.95, 0.98, 0.99]}
  net_arch: {type: categorical, choices: [small, medium]}
net_arch:
  small: [64, 64]
  medium: [256, 256]

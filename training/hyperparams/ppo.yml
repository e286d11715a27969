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
  n_timesteps: 600000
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
  policy_kwargs: {net_arch: [256, 256], log_std_init: -2.0}
  # a small residual on computed torque (it tracks to 0.017 deg at nominal: a correction bigger than
  # 2 % of the action range, or one learned on an SMC base, adds more error than it removes), trained
  # over the model mismatch the suite varies.  Not over action latency: computed torque diverges
  # under it, a 2 % correction cannot save it, and a policy that cannot tell the latency from one
  # observation spreads latency corrections into every episode (the earlier residual on SMC,
  # trained with latency, won the suite at 0.97x SMC but tracked to 0.069 deg at nominal; at a
  # 5 % correction, 0.031 deg).  The tracking kernel is 0.01 rad
  # wide and the effort and smoothness terms ~0, so that the reward resolves hundredths of a degree.
  env_wrapper:  # rl-zoo's key: gaitgym train reads it as --residual computed_torque --residual-scale 0.02
    - gaitgym.policies.residual.ResidualWrapper: {base: computed_torque, scale: 0.02}
  env_kwargs:
    random_start_phase: true
    tracking_scale: 0.01
    reward_weights: {effort: -0.001, action_rate: -0.001}
    randomize: {robot_mass: [40, 100], walking_speed: [0.8, 1.6], slider_drive_mass: [50, 150],
                observation_noise.theta: [0, 0.002]}

gaitgym/ProsthesisRig-v0:
  n_timesteps: 500000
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
  policy_kwargs: {net_arch: [256, 256], log_std_init: -1.0}
  # a residual policy on the servo playback, trained over the robustness suite's draws: it starts
  # as the playback and learns what the nominal model misses (on SMC, whose stiff-belt failures a
  # 0.2 correction cannot undo, the same recipe only matched SMC)
  env_wrapper:  # rl-zoo's key: gaitgym train reads it as --residual ik_playback --residual-scale 0.2
    - gaitgym.policies.residual.ResidualWrapper: {base: ik_playback, scale: 0.2}
  env_kwargs:
    random_start_phase: true
    randomize: {belt_stiffness: [15000, 30000], knee_flexion_damping: [342, 513], knee_extension_damping: [2221, 3332],
                walking_speed: [1.0, 1.4], actuator_strength: [0.9, 1.1]}

gaitgym/Biped-v0:
  n_timesteps: 500000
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
  policy_kwargs: {net_arch: [256, 256], log_std_init: -1.0}
  # a residual policy on the inverse-kinematics playback, its correction at most 0.1 of the servo
  # range, over the suite's draws; effort and action rate weighted up so that the return ranks
  # gaits by cost (a free policy shuffled at 2.5x the playback's cost of transport)
  env_wrapper:  # rl-zoo's key: gaitgym train reads it as --residual ik_playback --residual-scale 0.1
    - gaitgym.policies.residual.ResidualWrapper: {base: ik_playback, scale: 0.1}
  env_kwargs:
    reward_weights: {effort: -0.5, action_rate: -0.5}
    randomize: {link_mass_scale: [0.9, 1.15], friction: [0.6, 1.2], observation_noise.joint_angles: [0, 0.005]}

gaitgym/CompassGait-v0:
  n_timesteps: 300000
  policy: MlpPolicy
  n_envs: 4
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  # an episode is ~1000 ticks (20 steps of ~2.4 sqrt(l/g) at 0.05): at gamma 0.99 (a horizon of
  # ~2 steps) a fall forfeits little, and one seed's policy drifted into a higher reward per tick
  # that fell in half the randomized episodes
  gamma: 0.998
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [64, 64], log_std_init: -1.0}
  # a residual policy on Hipswing/Hipfree, its correction at most 0.2 of the torque range, over
  # the suite's draws.  An episode is a fixed number of heel strikes, so the speed term's sum is the
  # distance covered and the alive term's the duration: both pay for longer steps, whatever they
  # cost (with the default weights PPO walked at 4x Hipswing's cost of transport).  The work term
  # (hip power over weight; its sum over the distance is the cost of transport) prices them, and
  # alive is dropped
  env_wrapper:  # rl-zoo's key: gaitgym train reads it as --residual hipswing --residual-scale 0.2
    - gaitgym.policies.residual.ResidualWrapper: {base: hipswing, scale: 0.2}
  env_kwargs:
    reward_weights: {work: -6.0, alive: 0.0}
    randomize: {leg_mass: [0.4, 0.6], gamma: [-0.01, 0.01]}

gaitgym/PelvisSwingAssist-v0:
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 16
  normalize: {norm_obs: true, norm_reward: true}
  n_steps: 135  # three 0.45 s swings per env and update
  batch_size: 540
  n_epochs: 10
  gamma: 1.0  # a swing is short and its goal is its end: no discount
  gae_lambda: 0.95
  learning_rate: 1.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [256, 256], log_std_init: -1.0}
  # a residual policy on the effort-minimizing optimal control (open-loop moments solved on the
  # nominal model), its correction at most 0.2 of the moment range: feedback where the swing is
  # not the planned one, over the suite's treadmill speeds, swing durations and leg masses.  The
  # swivel bound is a constraint of the task (the optimum holds it): at the default weight (-10)
  # PPO traded 10 deg past it for a shorter heel error, so it is priced 20x here
  env_wrapper:  # rl-zoo's key: gaitgym train reads it as --residual optimal --residual-scale 0.2
    - gaitgym.policies.residual.ResidualWrapper: {base: optimal, scale: 0.2}
  env_kwargs:
    reward_weights: {pelvis_bound: -200.0}
    randomize: {swing_duration: {choice: [0.45, 0.6]}, treadmill_speed: [0.75, 1.75], leg_mass_scale: [0.8, 1.25]}

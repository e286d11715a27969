env_id: gaitgym/ProsthesisRig-v0
algo: ppo
seed: 2
n_timesteps: 500000
policy: MlpPolicy
n_envs: 8
normalize:
  norm_obs: true
  norm_reward: true
policy_kwargs:
  net_arch:
  - 256
  - 256
  log_std_init: -1.0
env_kwargs:
  random_start_phase: true
  randomize:
    belt_stiffness:
    - 15000
    - 30000
    knee_flexion_damping:
    - 342
    - 513
    knee_extension_damping:
    - 2221
    - 3332
    walking_speed:
    - 1.0
    - 1.4
    actuator_strength:
    - 0.9
    - 1.1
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
eval_freq: 10000
n_eval_episodes: 3
checkpoint_freq: 50000
env_config:
  randomize:
    actuator_strength:
    - 0.9
    - 1.1
    belt_stiffness:
    - 15000.0
    - 30000.0
    knee_extension_damping:
    - 2221.0
    - 3332.0
    knee_flexion_damping:
    - 342.0
    - 513.0
    walking_speed:
    - 1.0
    - 1.4
  observation_noise: {}
  sensor_bias: {}
  action_latency: 0
  actuator_strength: 1.0
  control_dt: 0.005
  n_cycles: 3
  walking_speed: 1.2
  belt_speed: null
  contact: true
  target_peak_force: 450.0
  belt_stiffness: 20000.0
  belt_damping: 500.0
  standoff: null
  knee_flexion_damping: 427.7
  knee_extension_damping: 2776.6
  knee_extension_spring: 10.0
  foot_offset: 0.01
  reset_noise_scale: 0.005
  random_start_phase: true
  preview_times:
  - 0.05
  - 0.1
  hip_tracking_scale: 0.005
  thigh_tracking_scale: 0.035
  knee_scale: 0.17
  grf_scale: 100.0
  reward_weights:
    hip_tracking: 0.5
    thigh_tracking: 0.5
    effort: -0.05
    action_rate: -0.05
    foot_slip: -0.3
    knee_fidelity: 0.0
    grf_profile: 0.0
residual: ik_playback
residual_scale: 0.2

env_id: gaitgym/BionicAnkle-v0
algo: ppo
command: gaitgym train --env gaitgym/BionicAnkle-v0 --algo ppo --seed 0 --timesteps
  2000000 --eval-freq 50000 --n-envs 8 --vec-env dummy
model: best_model.zip of BionicAnkle-v0__ppo__0__20261214T041824Z
timesteps: 2002944
wall_clock_s: 1545.0
eval_during_training:
  best_return: 705.9
  best_at_timesteps: 1900000
  last_return: 705.48
  last_at_timesteps: 2000000
machine:
  platform: Linux-6.18.44-fc-v1478-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.0.0
git_commit: 59c48d20541fd91d58c92e50713188dfa458c3f6
hyperparameters:
  env_id: gaitgym/BionicAnkle-v0
  algo: ppo
  seed: 0
  n_timesteps: 2000000
  policy: MlpPolicy
  n_envs: 8
  normalize:
    norm_obs: true
    norm_reward: true
  policy_kwargs:
    net_arch:
    - 256
    - 256
    log_std_init: -1.5
  env_kwargs:
    random_start_phase: true
  algo_kwargs:
    n_steps: 512
    batch_size: 512
    n_epochs: 10
    gamma: 0.98
    gae_lambda: 0.95
    learning_rate: 0.0003
    clip_range: 0.2
    ent_coef: 0.0
  vec_env: dummy
  device: cpu
  eval_freq: 50000
  n_eval_episodes: 3
  checkpoint_freq: 50000
note: Tracks better than IK playback and task-space PD, but 5-10x worse than sliding-mode
  and computed-torque control, which use the ankle's dynamic model.
evaluation:
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  episodes_per_seed: 1
  deterministic: true
  metrics:
    rmse_theta_x:
      mean: 0.09627396792105494
      ci_low: 0.09331790665008921
      ci_high: 0.10009579934394637
      unit: deg
    rmse_theta_y:
      mean: 0.19574007602415083
      ci_low: 0.19481365907880457
      ci_high: 0.19686339402000613
      unit: deg
    peak_arc_torque:
      mean: 7.961000561714172
      ci_low: 7.9609997272491455
      ci_high: 7.961001396179199
      unit: N m
    rms_arc_torque:
      mean: 2.9859101901254506
      ci_low: 2.984733548006421
      ci_high: 2.9874114869757
      unit: N m
    peak_slider_force:
      mean: 879.2238384485245
      ci_low: 879.2238086462021
      ci_high: 879.2238682508469
      unit: N
    rms_slider_force:
      mean: 399.9946663136287
      ci_low: 399.9138086082834
      ci_high: 400.1391185690426
      unit: N
    max_loop_residual:
      mean: 0.08917006324735008
      ci_low: 0.08917006323208358
      ci_high: 0.0891700632714166
      unit: mm
    return:
      mean: 705.7874251315926
      ci_low: 705.7439079773926
      ci_high: 705.8309422857926
      unit: '1'
    steps:
      mean: 711.0
      ci_low: 711.0
      ci_high: 711.0
      unit: '1'
    unstable:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '1'

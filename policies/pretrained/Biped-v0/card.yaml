env_id: gaitgym/Biped-v0
algo: ppo
command: gaitgym train --env gaitgym/Biped-v0 --algo ppo --seed 0 --timesteps 1500000
  --eval-freq 100000 --n-envs 16 --vec-env batch
model: best_model.zip of Biped-v0__ppo__0__20261216T133622Z
timesteps: 1503232
wall_clock_s: 701.0
eval_during_training:
  best_return: 2151.01
  best_at_timesteps: 1500000
  last_return: 2151.01
  last_at_timesteps: 1500000
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.1.0
git_commit: 21d5d7212f665e9fa5d13000ad5439f4cfb62cc1
hyperparameters:
  env_id: gaitgym/Biped-v0
  algo: ppo
  seed: 0
  n_timesteps: 1500000
  policy: MlpPolicy
  n_envs: 16
  normalize:
    norm_obs: true
    norm_reward: true
  policy_kwargs:
    net_arch:
    - 256
    - 256
    log_std_init: -1.5
  env_kwargs:
    action_mode: residual
    reward_weights:
      action_rate: -0.5
  algo_kwargs:
    n_steps: 256
    batch_size: 1024
    n_epochs: 10
    gamma: 0.99
    gae_lambda: 0.95
    learning_rate: 0.0003
    clip_range: 0.2
    ent_coef: 0.0
  vec_env: batch
  device: cpu
  eval_freq: 100000
  n_eval_episodes: 3
  checkpoint_freq: 50000
note: 'Walks the whole episode without falling, but with a different gait from the
  walking pattern: about one step every 2 s (0.13 m long) instead of 0.6 s (0.04 m),
  joint tracking 2.1 deg vs 1.0 deg, cost of transport 2.5 vs 1.0 and 3 % slower than
  ik_playback/pd. It earns a higher return (2154 vs 1694-1768) mostly from the alive
  and velocity terms. Trained with action_rate weight -0.5; with -0.05 PPO learned
  a chattering shuffle (cost of transport 4.8, feet never airborne).'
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
    mean_speed:
      mean: 0.05521232122956421
      ci_low: 0.054712492093397694
      ci_high: 0.05568716087496568
      unit: m/s
    distance:
      mean: 1.310467174835599
      ci_low: 1.2991772553399197
      ci_high: 1.3211096125036437
      unit: m
    min_torso_height:
      mean: 0.254524892728602
      ci_low: 0.2544430806925959
      ci_high: 0.2546096495379238
      unit: m
    rms_tracking_error:
      mean: 2.116396601649511
      ci_low: 2.1100124542214638
      ci_high: 2.12292871514275
      unit: deg
    step_length:
      mean: 0.12839097011944123
      ci_low: 0.10722815624116686
      ci_high: 0.15688443263425314
      unit: m
    step_period:
      mean: 1.9652727272727273
      ci_low: 1.6599999999999997
      ci_high: 2.3894545454545457
      unit: s
    cost_of_transport:
      mean: 2.4761207926580737
      ci_low: 2.4437354449420132
      ci_high: 2.5135347160040076
      unit: '1'
    return:
      mean: 2153.699337729515
      ci_low: 2150.2147895282606
      ci_high: 2157.1838859307695
      unit: '1'
    steps:
      mean: 1170.0
      ci_low: 1170.0
      ci_high: 1170.0
      unit: '1'
    unstable:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '1'

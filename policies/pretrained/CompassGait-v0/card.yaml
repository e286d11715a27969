env_id: gaitgym/CompassGait-v0
algo: ppo
command: gaitgym train --env gaitgym/CompassGait-v0 --algo ppo --seed 0 --timesteps
  300000 --eval-freq 10000 --n-envs 4 --vec-env dummy
model: best_model.zip of CompassGait-v0__ppo__0__20261214T060115Z
timesteps: 301056
wall_clock_s: 1021.0
eval_during_training:
  best_return: 284.83
  best_at_timesteps: 60000
  last_return: 44.57
  last_at_timesteps: 300000
machine:
  platform: Linux-6.18.44-fc-v1478-x86_64-with-glibc2.36
  machine: x86_64
  cpus: 2
  python: 3.11.7
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  mujoco: 4.0.0
git_commit: 8574cb8d97352a767afd9d4bb656dc700ab40d40
hyperparameters:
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
  env_kwargs: {}
  algo_kwargs:
    n_steps: 512
    batch_size: 256
    n_epochs: 10
    gamma: 0.99
    gae_lambda: 0.95
    learning_rate: 0.0003
    clip_range: 0.2
    ent_coef: 0.0
  vec_env: dummy
  device: cpu
  eval_freq: 10000
  n_eval_episodes: 3
  checkpoint_freq: 50000
note: 'The shipped model is the best periodic evaluation (at 60k steps). It walks
  faster than Hipswing/Hipfree (0.23 vs 0.17 l sqrt(g/l), longer steps) for a higher
  return, at about 3x its hip torque and 4x its cost of transport. This seed''s training
  collapsed after 200k steps (evaluation return 257 at 200k, 28-45 afterwards: the
  walker falls within a few steps); the final model is not shipped.'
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
      mean: 0.22802230396146017
      ci_low: 0.22773262819415171
      ci_high: 0.22830489139956223
      unit: l sqrt(g/l)
    step_length:
      mean: 0.3880050146137918
      ci_low: 0.3880048825705788
      ci_high: 0.38800514569335826
      unit: l
    step_period:
      mean: 2.100000071517786
      ci_low: 2.099999792172311
      ci_high: 2.1000003508632616
      unit: sqrt(l/g)
    distance:
      mean: 9.604291160010732
      ci_low: 9.596646955210518
      ci_high: 9.611635927921572
      unit: l
    heel_strikes:
      mean: 20.0
      ci_low: 20.0
      ci_high: 20.0
      unit: '1'
    cost_of_transport:
      mean: 0.1716134262195356
      ci_low: 0.1714537047031599
      ci_high: 0.17177314773591126
      unit: '1'
    rms_torque:
      mean: 0.16210635142043908
      ci_low: 0.16191950600415406
      ci_high: 0.1622931968367241
      unit: M g l
    return:
      mean: 284.95945045054407
      ci_low: 284.9119735470811
      ci_high: 285.0050229555479
      unit: '1'
    steps:
      mean: 842.4
      ci_low: 842.0
      ci_high: 842.8
      unit: '1'
    unstable:
      mean: 0.0
      ci_low: 0.0
      ci_high: 0.0
      unit: '1'

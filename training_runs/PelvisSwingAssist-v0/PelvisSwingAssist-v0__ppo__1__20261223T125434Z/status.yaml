best_mean_reward: -15.90143871307373
status: interrupted
timesteps: 417664

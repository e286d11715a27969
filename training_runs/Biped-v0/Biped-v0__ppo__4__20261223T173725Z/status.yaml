best_mean_reward: 2151.7373046875
status: completed
timesteps: 503808

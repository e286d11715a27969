best_mean_reward: 2228.6669921875
status: completed
timesteps: 503808

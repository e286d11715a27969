best_mean_reward: 183.2298923333333
status: completed
timesteps: 301056

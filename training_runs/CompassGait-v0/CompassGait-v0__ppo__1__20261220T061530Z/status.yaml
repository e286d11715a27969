best_mean_reward: 170.45536433333334
status: completed
timesteps: 301056

best_mean_reward: 162.75742033333333
status: completed
timesteps: 301056

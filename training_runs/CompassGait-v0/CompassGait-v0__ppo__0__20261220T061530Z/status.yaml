best_mean_reward: 171.5051246666667
status: completed
timesteps: 301056

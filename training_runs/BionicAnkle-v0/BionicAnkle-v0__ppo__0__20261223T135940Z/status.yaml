best_mean_reward: 641.39990234375
status: completed
timesteps: 602112

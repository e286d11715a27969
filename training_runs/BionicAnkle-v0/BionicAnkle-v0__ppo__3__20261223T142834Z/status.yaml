best_mean_reward: 681.0385131835938
status: completed
timesteps: 602112

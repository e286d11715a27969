best_mean_reward: 591.900146484375
status: completed
timesteps: 503808

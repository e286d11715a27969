best_mean_reward: 2184.9013671875
status: completed
timesteps: 503808

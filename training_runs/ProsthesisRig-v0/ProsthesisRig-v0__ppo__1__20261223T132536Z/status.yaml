best_mean_reward: 609.0419311523438
status: completed
timesteps: 503808

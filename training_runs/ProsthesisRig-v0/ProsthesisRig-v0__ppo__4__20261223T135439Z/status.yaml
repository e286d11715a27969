best_mean_reward: 599.117431640625
status: completed
timesteps: 503808

best_mean_reward: 2216.511962890625
status: completed
timesteps: 503808

best_mean_reward: 612.1248168945312
status: completed
timesteps: 503808

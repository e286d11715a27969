best_mean_reward: 2230.987060546875
status: completed
timesteps: 503808

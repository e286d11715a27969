best_mean_reward: 662.2057495117188
status: completed
timesteps: 602112

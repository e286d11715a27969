best_mean_reward: 599.319580078125
status: completed
timesteps: 602112

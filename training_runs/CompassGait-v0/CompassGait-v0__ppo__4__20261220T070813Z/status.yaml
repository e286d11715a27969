best_mean_reward: 162.68278166666664
status: completed
timesteps: 301056

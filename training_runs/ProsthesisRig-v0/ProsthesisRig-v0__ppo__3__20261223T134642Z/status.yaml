best_mean_reward: 595.3419799804688
status: completed
timesteps: 503808

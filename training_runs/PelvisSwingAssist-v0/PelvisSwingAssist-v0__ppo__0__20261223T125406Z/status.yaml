best_mean_reward: -5.134871006011963
status: interrupted
timesteps: 428864

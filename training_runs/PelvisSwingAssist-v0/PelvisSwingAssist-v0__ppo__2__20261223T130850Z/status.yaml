best_mean_reward: -4.573028564453125
status: interrupted
timesteps: 257040

best_mean_reward: -14.848419189453125
status: interrupted
timesteps: 255456

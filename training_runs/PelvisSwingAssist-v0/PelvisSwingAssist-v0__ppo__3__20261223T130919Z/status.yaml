best_mean_reward: -13.150803565979004
status: interrupted
timesteps: 253072

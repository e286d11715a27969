best_mean_reward: 627.4310913085938
status: completed
timesteps: 602112

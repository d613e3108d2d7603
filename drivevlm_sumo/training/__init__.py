"""Training: SB3 SAC and PPO on the env, the multi-input CNN policy, logging, resuming."""

# No-reward-after-collision (§4.5, Eq. extreme): penalty 0; collisions with pedestrians,
# bicycles and motorcycles do not end the episode, vehicle collisions still do
paper: "chatscene (ppo), no-reward-after-collision, §4.5"
train:
  algo: ppo
  reward: chatscene
  reward_config: {no_reward_after_collision: true}
  town: town02
  density: regular
  total_steps: 1000000
  n_envs: 1
  seed: 0
  checkpoint_every: 10000

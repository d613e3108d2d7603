# The quick start's training run (drivevlm-sumo quickstart): DriveVLM-RL (SAC, ground
# truth, asynchronous annotation) at the CPU profile on town02 regular, sized to train in
# about 8 minutes on 2 cores. It uses the reference run's recipe (scenarios/reference/,
# docs/learning.md 8-10) for 30 000 steps: with the CPU profile's plain settings (one
# update per 8 env steps, 90 s standing, unscaled vectors) 40 000 steps ended standing on
# session 6's env (test-route TD 2 m).
paper: "DriveVLM-RL (SAC), §4.4, CPU profile, quick start"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: drivevlm
  town: town02
  density: regular
  total_steps: 30000
  n_envs: 1
  seed: 0
  checkpoint_every: 10000
  name: drivevlm-sac (quick start)
  # the vectors scaled so that urban speeds and the 30 m of waypoints span about [0, 1]
  features:
    speed_scale_kmh: 30.0
    waypoint_scale_m: 20.0
  # training episodes end after 60 s below 1 km/h (the test protocol keeps 90 s)
  env_kwargs:
    termination:
      stuck_time_s: 60.0
  # Eq. 11's penalty on every failed terminal step, stuck included, as the reference code
  # places it (docs/learning.md, 12)
  reward_config:
    penalty_on: terminal
  # one update per 4 env steps (the CPU profile: 8)
  algo_kwargs:
    train_freq: 4
# then the trained policy, the committed reference policy and the autopilot on the test
# routes (one seed: a quick look; evaluate --seeds 0,1,2 gives the paper's protocol)
evaluate:
  town: town02
  density: regular
  seeds: [0]
  routes: 10
  max_steps: 1500

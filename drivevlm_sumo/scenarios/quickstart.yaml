# The quick start's training run (drivevlm-sumo quickstart): DriveVLM-RL (SAC, ground
# truth, asynchronous annotation) at the CPU profile on town02 regular, sized to train in
# about 9 minutes on 2 cores: the reference run's recipe of session 8 (scenarios/reference/,
# docs/learning.md 8-12; without the seventh run's action repeat, which crept at 10 000
# decisions: docs/learning.md 13) for 36 000 env steps, with its rewards annotated inline
# at the worker's steps, so that one seed gives one run (a worker thread's timing changes
# what the learner samples: session 8's three runs of one seed moved once).
paper: "DriveVLM-RL (SAC), §4.4, CPU profile, quick start"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: drivevlm
  town: town02
  density: regular
  total_steps: 36000
  n_envs: 1
  seed: 0
  checkpoint_every: 12000
  annotation_thread: false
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

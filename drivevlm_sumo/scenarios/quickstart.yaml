# The quick start's training run (drivevlm-sumo quickstart): DriveVLM-RL (SAC, ground
# truth, asynchronous annotation) at the CPU profile on town02 regular, sized to train in
# about 8 minutes on 2 cores. It uses the reference run's recipe (scenarios/reference/,
# docs/learning.md 8-13) for 15 000 decisions of 3 env steps (45 000 env steps), with one
# update per 2 decisions instead of 1; its rewards are annotated inline at the worker's
# steps, so that one seed gives one run (a worker thread's timing changes what the learner
# samples: session 8's three runs of one seed moved once).
paper: "DriveVLM-RL (SAC), §4.4, CPU profile, quick start"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: drivevlm
  town: town02
  density: regular
  total_steps: 15000  # decisions (action_repeat 3: 45 000 env steps)
  n_envs: 1
  seed: 0
  checkpoint_every: 5000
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
  # each action held for 3 env steps (0.3 s), one update per 2 decisions (6 env steps)
  action_repeat: 3
  algo_kwargs:
    train_freq: 2
# then the trained policy, the committed reference policy and the autopilot on the test
# routes (one seed: a quick look; evaluate --seeds 0,1,2 gives the paper's protocol)
evaluate:
  town: town02
  density: regular
  seeds: [0]
  routes: 10
  max_steps: 1500

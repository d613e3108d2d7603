# The quick start's training run (drivevlm-sumo quickstart): DriveVLM-RL (SAC, ground
# truth, asynchronous annotation) at the CPU profile on town02 regular, sized to train in
# about 10 minutes on 2 cores: the reference run's recipe of session 8 (scenarios/reference/,
# docs/learning.md 8-12; without the seventh run's action repeat, which crept at 10 000
# decisions: docs/learning.md 13) for 36 000 env steps with a 30 s stuck limit and its first
# 6 000 steps driven by the autopilot (docs/learning.md 22), then the checkpoint chosen on
# validation routes (docs/learning.md 18), its rewards annotated inline at the worker's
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
  total_steps: 36000
  n_envs: 1
  seed: 0
  # four candidates for the checkpoint choice below
  checkpoint_every: 9000
  annotation_thread: false
  # SAC's warmup (learning_starts, below) driven by the autopilot instead of uniform random
  # actions: the replay buffer opens with turns taken and the policy learns to take them
  # (without it, it learnt to stop before every turning junction: docs/learning.md 21-22)
  warmup_policy: autopilot
  name: drivevlm-sac (quick start)
  # the vectors scaled so that urban speeds and the 30 m of waypoints span about [0, 1]
  features:
    speed_scale_kmh: 30.0
    waypoint_scale_m: 20.0
  # training episodes end after 30 s below 1 km/h (the reference run's 60 s, the test
  # protocol's 90 s): in two seeds the last checkpoint drove 54 and 102 m per validation
  # route against 27 m with 60 s (docs/learning.md, 18)
  env_kwargs:
    termination:
      stuck_time_s: 30.0
  # Eq. 11's penalty on every failed terminal step, stuck included, as the reference code
  # places it (docs/learning.md, 12)
  reward_config:
    penalty_on: terminal
  # one update per 4 env steps (the CPU profile: 8), the first after the autopilot's 6 000
  algo_kwargs:
    train_freq: 4
    learning_starts: 6000
# then the run's checkpoint with the best driving score (route completion x infraction
# factors) on 5 random validation routes of 60 s, never the test routes (training/select.py)
select:
  episodes: 5
  max_steps: 600
  criterion: driving_score
# then the chosen policy, the committed reference policy and the autopilot on the test
# routes (one seed: a quick look; evaluate --seeds 0,1,2 gives the paper's protocol)
evaluate:
  town: town02
  density: regular
  seeds: [0]
  routes: 10
  max_steps: 1500

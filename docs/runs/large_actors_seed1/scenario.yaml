# The intent recipe (reference/drivevlm_sac_cpu_intent.yaml) with actors drawn on the BEV no
# smaller than 1.25 m a side instead of 0.8 m: at the CPU profile's 1.6 px/m a pedestrian
# (0.3 m x 0.5 m) was a 1.3 px patch, now 2 px (docs/simulation.md#bev). Collisions, risks
# and rewards keep the true footprint. Everything else as the intent recipe, its 220 000
# steps included; since 2026-12-22 (commit 1d0c72c) both train on the gate detector's
# independent draws (docs/rewards.md#gate-detector).
paper: "DriveVLM-RL (SAC), §4.4, CPU profile, intent-aware ground truth, larger actors on the BEV"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: drivevlm
  town: town02
  density: regular
  total_steps: 220000
  n_envs: 1
  seed: 0
  checkpoint_every: 20000
  name: drivevlm-sac (larger actors)
  # the vectors scaled so that urban speeds and the 30 m of waypoints span about [0, 1]
  # (docs/reports/2026-12-early-reference-runs.md#why-the-first-policy-stopped-for-good)
  features:
    speed_scale_kmh: 30.0
    waypoint_scale_m: 20.0
  # training episodes end after 60 s below 1 km/h instead of the paper's 90 s: with 90 s,
  # 37-47 % of the last run's replay buffer was the 90 s of standing that ends a stuck
  # episode; 60 s still covers a wait at a red light (15 s did not: the agent never saw
  # a light turn green after a long wait) (docs/reports/2026-12-early-reference-runs.md#standing-fills-the-replay-buffer). The test protocol keeps
  # 90 s (evaluation does not take a run's termination settings)
  env_kwargs:
    termination:
      stuck_time_s: 60.0
    # merged onto the CPU profile's 64 px at 1.6 px/m, 0.75 of it ahead
    bev:
      min_actor_m: 1.25
  # Eq. 11's penalty on every failed terminal step (collision, off lane, stuck), as the
  # reference code places it: the fifth run stood for good at junctions where the traffic
  # waited for it, at no cost (docs/reports/2026-12-early-reference-runs.md#penalty-on-every-failed-terminal-step)
  # the risk corridor follows the route through the next junction, not the straight
  # line ahead: it sees a road user on a turn's path 2-3 s sooner (docs/reports/2026-12-collisions.md#straight-and-route-corridors-on-the-test-collisions);
  # with it the chosen checkpoint hit no pedestrian on the test routes (docs/reports/2026-12-reference-policy.md#route-corridor-seed-0)
  reward_config:
    penalty_on: terminal
    semantics:
      risk_path: route
  # the autopilot drives SAC's first 6 000 steps (learning_starts) instead of random
  # actions: the replay buffer starts with turns taken and lights obeyed
  # (docs/training.md#autopilot-warmup)
  warmup_policy: autopilot
  # one update per 4 env steps (the CPU profile: 8): twice the updates of the last run
  # one learner thread pair, inline: at one update per 4 env steps this trains fastest
  # alone on 2 cores (58 env steps/s against the actor process's 39-52;
  # docs/training.md#training-throughput)
  actor: inline
  torch_threads: 0
  algo_kwargs:
    train_freq: 4
    learning_starts: 6000

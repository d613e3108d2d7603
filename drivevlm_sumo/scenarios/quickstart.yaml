# The quick start's training run (drivevlm-sumo quickstart): DriveVLM-RL (SAC, ground
# truth, asynchronous annotation) at the CPU profile on town02 regular, sized to train in
# about 7 minutes on 2 cores. The longer reference run is scenarios/reference/.
paper: "DriveVLM-RL (SAC), §4.4, CPU profile, quick start"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: drivevlm
  town: town02
  density: regular
  total_steps: 40000
  n_envs: 1
  seed: 0
  checkpoint_every: 10000
  name: drivevlm-sac (quick start)
# then the trained policy, the committed reference policy and the autopilot on the test
# routes (one seed: a quick look; evaluate --seeds 0,1,2 gives the paper's protocol)
evaluate:
  town: town02
  density: regular
  seeds: [0]
  routes: 10
  max_steps: 1500

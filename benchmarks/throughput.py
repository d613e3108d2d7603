"""Env throughput next to the raw SUMO step rate of the same simulation.

    python benchmarks/throughput.py [--town town02] [--density regular] [--steps 3000]

Env: ``gym.make("DriveVLMSumo-v0")`` with the BEV observation, driven by the autopilot;
only ``env.step`` is timed (the policy and resets are not), split per stage.

Raw SUMO, two ways:
- same simulation: the env's episodes replayed without the env: the same seeds, traffic
  and ego actions, but each step only integrates the ego, tops up and roams the traffic
  (its trips, as a route file would give them) and steps SUMO (no snapshot, yielding,
  collisions, route tracking, BEV or info). The env/raw ratio is the env's
  own overhead.
- traffic only: the same network and traffic counts with no ego at all.

Runs pinned to one core by default.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

import gymnasium as gym
import numpy as np

import drivevlm_sumo  # noqa: F401  (registers the env)
from drivevlm_sumo.config import SimConfig, resolve_density
from drivevlm_sumo.nets.geometry import road_network
from drivevlm_sumo.nets.registry import town_files
from drivevlm_sumo.policies import Autopilot
from drivevlm_sumo.sim.simulation import SumoSimulation
from drivevlm_sumo.sim.traffic import TrafficManager


def raw_sumo_rate(town: str, density: str, steps: int, seed: int) -> float:
    files = town_files(town)
    network = road_network(files.net)
    simulation = SumoSimulation(files.net, SimConfig())
    simulation.load(seed)
    traffic = TrafficManager(network, resolve_density(density), np.random.default_rng(seed))
    xmin, ymin, xmax, ymax = network.net.getBoundary()
    focus = np.array([(xmin + xmax) / 2, (ymin + ymax) / 2])
    for k in range(50):
        traffic.maintain(focus, anywhere=k == 0)
        traffic.roam(focus)
        simulation.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        traffic.maintain(focus)
        traffic.roam(focus)
        simulation.step()
    rate = steps / (time.perf_counter() - t0)
    simulation.close()
    return rate


def env_rate(
    town: str,
    density: str,
    steps: int,
    seed: int,
    observations: tuple[str, ...] = ("bev", "ego_state", "waypoints"),
    reward: str = "none",
) -> dict:
    env = gym.make(
        "DriveVLMSumo-v0", town=town, density=density, observations=observations, reward=reward
    )
    policy = Autopilot()
    env.reset(seed=seed)
    inner = env.unwrapped
    inner.timings = dict.fromkeys(inner.timings, 0.0)
    spent, reset_time = 0.0, 0.0
    episodes: list[tuple[int, list]] = [(seed, [])]
    for _ in range(steps):
        action = policy(env)
        episodes[-1][1].append(action)
        t0 = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(action)
        spent += time.perf_counter() - t0
        if terminated or truncated:
            nxt = episodes[-1][0] + 1
            t1 = time.perf_counter()
            env.reset(seed=nxt)
            reset_time += time.perf_counter() - t1
            episodes.append((nxt, []))
    stages = {k: v / steps * 1e6 for k, v in inner.timings.items()}
    wrapper = env
    while not hasattr(wrapper, "time_in_reward") and hasattr(wrapper, "env"):
        wrapper = wrapper.env
    stages["reward"] = getattr(wrapper, "time_in_reward", 0.0) / steps * 1e6
    env.close()
    return {
        "steps_per_s": steps / spent,
        "us_per_step": spent / steps * 1e6,
        "stage_us": stages,
        "resets": len(episodes) - 1,
        "reset_ms": reset_time / max(len(episodes) - 1, 1) * 1e3,
        "episodes": episodes,
    }


def replay_rate(town: str, density: str, episodes: list[tuple[int, list]]) -> float:
    """The env's episodes again, with only the ego, traffic and SUMO stepped."""
    env = gym.make("DriveVLMSumo-v0", town=town, density=density).unwrapped
    dt = env.cfg.sim.step_length_s
    spent, steps = 0.0, 0
    for ep_seed, actions in episodes:
        env.reset(seed=ep_seed)
        t0 = time.perf_counter()
        for steer, throttle in actions:
            env.ego.apply(float(steer), float(throttle), dt)
            env.traffic.maintain(env.ego.state.xy, others=1)
            env.traffic.roam(env.ego.state.xy)  # the traffic's own trips, as in the env
            env.simulation.step()
        spent += time.perf_counter() - t0
        steps += len(actions)
    env.close()
    return steps / spent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--town", default="town02")
    ap.add_argument("--density", default="regular")
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--all-cores", action="store_true", help="do not pin to one core")
    ap.add_argument("--json", help="also write the figures to this file")
    args = ap.parse_args()
    if not args.all_cores and hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    traffic_only = raw_sumo_rate(args.town, args.density, args.steps, args.seed)
    env = env_rate(args.town, args.density, args.steps, args.seed)
    raw = replay_rate(args.town, args.density, env.pop("episodes"))
    cam = env_rate(
        args.town, args.density, args.steps, args.seed, ("bev", "ego_state", "waypoints", "camera")
    )
    cam.pop("episodes")
    rew = env_rate(args.town, args.density, args.steps, args.seed, reward="drivevlm")
    rew.pop("episodes")
    other = env["us_per_step"] - sum(env["stage_us"].values())
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"python {platform.python_version()}"
    )
    print(f"{args.town} / {args.density}, {args.steps} steps of 0.1 s, BEV observation")
    print(f"raw SUMO, traffic only  : {traffic_only:8.0f} steps/s")
    print(f"raw SUMO, same sim.     : {raw:8.0f} steps/s (the env's episodes, no env work)")
    print(
        f"env step rate (BEV)     : {env['steps_per_s']:8.0f} steps/s "
        f"({env['steps_per_s'] / raw:.0%} of raw SUMO)"
    )
    print(f"time per env step       : {env['us_per_step']:8.0f} us")
    for k, v in env["stage_us"].items():
        print(f"  {k:22s}: {v:8.0f} us")
    print(f"  {'other (obs, info, wrappers)':22s}: {other:8.0f} us")
    print(f"resets: {env['resets']} at {env['reset_ms']:.0f} ms each")
    share = cam["stage_us"]["camera"] / cam["us_per_step"]
    print(
        f"env step rate (BEV + camera): {cam['steps_per_s']:8.0f} steps/s "
        f"({cam['us_per_step']:.0f} us per step; camera {cam['stage_us']['camera']:.0f} us, "
        f"{share:.0%} of the step)"
    )
    share = rew["stage_us"]["reward"] / rew["us_per_step"]
    print(
        f"env step rate (BEV, reward=drivevlm, ground truth): {rew['steps_per_s']:8.0f} "
        f"steps/s (reward {rew['stage_us']['reward']:.0f} us, {share:.0%} of the step)"
    )
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(
                {
                    "raw_sumo_steps_per_s": raw,
                    "raw_traffic_only_steps_per_s": traffic_only,
                    **env,
                    "with_camera": cam,
                    "with_drivevlm_reward": rew,
                    "town": args.town,
                    "density": args.density,
                },
                fh,
                indent=1,
            )


if __name__ == "__main__":
    main()

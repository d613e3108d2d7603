"""The libsumo simulation: one per process, reloaded (not restarted) on reset."""

from __future__ import annotations

import atexit
from pathlib import Path

import libsumo

from drivevlm_sumo.config import SimConfig
from drivevlm_sumo.errors import ConfigError

VTYPES = Path(__file__).with_name("vtypes.add.xml")
_active: SumoSimulation | None = None


def sumo_args(net: Path, seed: int, sim: SimConfig) -> list[str]:
    return [
        "sumo",
        "-n",
        str(net),
        "--additional-files",
        str(VTYPES),
        "--step-length",
        str(sim.step_length_s),
        "--seed",
        str(seed),
        "--default.action-step-length",
        str(sim.action_step_s),
        "--lateral-resolution",
        str(sim.lateral_resolution_m),
        "--routing-algorithm",
        "astar",
        "--collision.action",
        "none",
        # detected and reported (env info "background_collisions"), never acted on
        "--collision.check-junctions",
        "true",
        # walkers keep their drawn 0.8-1.5 m/s instead of dawdling below it
        "--pedestrian.striping.dawdling",
        "0",
        "--time-to-teleport",
        str(sim.time_to_teleport_s),
        "--max-depart-delay",
        "2",
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        "--duration-log.disable",
        "true",
    ]


class SumoSimulation:
    """Owns the process's libsumo simulation.

    libsumo allows one simulation per process: a second one is refused while the first
    is open; parallel environments run in subprocesses.
    """

    def __init__(self, net: Path, sim: SimConfig):
        self.net = Path(net)
        self.sim = sim
        self.running = False

    def load(self, seed: int) -> None:
        """Start, or reload for a new episode, with ``seed``; clears all actors. Refused
        while another SumoSimulation of this process still holds the simulation."""
        global _active
        args = sumo_args(self.net, seed, self.sim)
        if _active is not None and _active is not self and _active.running:
            raise ConfigError(
                "another DriveVLMSumoEnv in this process holds the SUMO simulation (libsumo "
                "runs one per process): close it first, or run parallel envs in subprocesses "
                "(SB3's SubprocVecEnv, train --n-envs)"
            )
        if libsumo.isLoaded():
            libsumo.load(args[1:])
        else:
            libsumo.start(args)
        _active = self
        self.running = True

    def step(self) -> None:
        libsumo.simulationStep()

    @property
    def time_s(self) -> float:
        return libsumo.simulation.getTime()

    def close(self) -> None:
        global _active
        if self.running and _active is self and libsumo.isLoaded():
            libsumo.close()
            _active = None
        self.running = False


@atexit.register
def _close_at_exit() -> None:
    if _active is not None:
        _active.close()

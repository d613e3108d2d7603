"""The autopilot is the reference driver: it must complete most test routes."""

from __future__ import annotations

import pytest

from drivevlm_sumo.evaluation.runner import DriveJob, run_job


@pytest.mark.slow
def test_autopilot_completes_most_town02_test_routes_at_regular_density():
    _, eps = run_job(
        DriveJob(
            policy="autopilot", town="town02", density="regular", episodes=10, routes="test", seed=0
        ),
        progress=False,
    )
    assert eps["SR"].sum() >= 7, eps[["route", "termination_reason", "RC"]]
    assert (eps["RC"] > 0).all()


def test_autopilot_outdrives_the_stationary_and_random_policies():
    results = {}
    for policy in ("autopilot", "stationary", "random"):
        _, eps = run_job(
            DriveJob(
                policy=policy,
                town="town02",
                density="regular",
                episodes=2,
                routes="test",
                seed=3,
                max_steps=400,
            ),
            progress=False,
        )
        results[policy] = eps["RC"].mean()
    assert results["autopilot"] > results["random"] and results["autopilot"] > 0.1
    assert results["stationary"] < 1e-3  # it never leaves its spawn point (cm rounding)

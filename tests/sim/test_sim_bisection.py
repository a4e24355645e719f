"""The bisections of ``softgrasp_rs.sim`` (slip angle, holding force) and their rerun of an
unsettled simulation, on stand-in runs (no Drake needed)."""

from __future__ import annotations

import importlib.util
import math

import pytest

from softgrasp_rs import sim


class Run:
    """A stand-in for simulate_grasp: gives ``verdicts`` in turn, records the duration
    multipliers it was asked for."""

    def __init__(self, *verdicts: str) -> None:
        self.verdicts, self.asked = list(verdicts), []

    def __call__(self, k: int):
        self.asked.append(k)
        verdict = self.verdicts.pop(0)

        class Result:
            drift, wall_time = 0.0, 0.0

            @property
            def held(self) -> bool:
                if verdict == "unsettled":
                    raise sim.SimulationNotSettledError("still unsettled")
                return verdict == "held"

        Result.verdict = verdict
        return Result()


def test_a_settled_run_is_asked_once():
    run = Run("slipped")
    assert sim._settled_held(run, "x", verbose=False) is False
    assert run.asked == [1]


def test_an_unsettled_run_is_rerun_at_twice_the_duration(capsys):
    run = Run("unsettled", "held")
    assert sim._settled_held(run, "theta=1 deg", verbose=True) is True
    assert run.asked == [1, 2]
    assert "theta=1 deg: unsettled" in capsys.readouterr().out


def test_still_unsettled_raises():
    with pytest.raises(sim.SimulationNotSettledError):
        sim._settled_held(Run("unsettled", "unsettled"), "x", verbose=False)


@pytest.mark.parametrize("held_low", [True, False])
def test_bisect_finds_the_boundary_either_way(held_low):
    calls = []

    def held(x: float) -> bool:
        calls.append(x)
        return (x < 0.3) == held_low

    got = sim._bisect(held, 0.0, 1.0, 1e-6, held_low=held_low)
    assert got == pytest.approx(0.3, abs=1e-6)
    assert len(calls) <= 21  # bounded: log2(1/1e-6) halvings
    assert sim._bisect(held, 0.0, 1.0, 2.0, held_low=held_low) == 0.5  # tol met at once


@pytest.mark.skipif(
    importlib.util.find_spec("pydrake") is None,
    reason='Drake is not installed (pip install "softgrasp_rs[sim]")',
)
def test_the_point_contact_slip_angle_is_the_centre_cones():
    """One real bisection (Drake's point contact, ~10 short runs): the simulated slip angle
    at 0.316 N is eq. 30's centre-cone angle — the committed study's 21.95° — within the
    bisection's tolerance."""
    mu, force, tol = 0.8310, 0.316, math.radians(0.4)
    got = sim.slip_angle(mu, force, 0.03, 0.01, contact="point", tol=tol, duration=0.4)
    want = math.atan(mu) - math.asin(0.0255 * 9.81 * math.cos(math.atan(mu)) / (2 * force))
    assert abs(got - want) < tol + math.radians(0.1)

"""The thesis's experiments simulated in Drake, next to every model's prediction.

The symmetric two-finger grasp of a free cylinder (sections 6–7): R = 3 cm, 25.5 g, two
20 mm ball fingertips at ±θ above the horizontal on prismatic joints, each pushed with a
constant force; Drake's hydroelastic contact (compliant fingertips, SAP solver, 1 ms steps)
and its point contact as the control. The fingertips' hydroelastic modulus is calibrated per
material so that the patch's arc is the thesis's measured arc (table 4) at the resultant-cone
force of table 5 (``softgrasp_rs.sim.calibrate_modulus``) and then kept: at other forces the
patch grows or shrinks as the material's would.

1. **Coulomb slip test** (tables 4–7): the simulated slip angle (bisection on θ) at the
   forces the thesis derives from the measured angles, by the resultant cone (eq. 28–29,
   table 5: 0.316 N / 0.289 N) and by the centre-point cone (eq. 30: 0.251 N / 0.198 N),
   against the kernel's ``slip_angle`` under every force model and the measured angle.
2. **Least holding force** at the measured angles 17.2° / 24.5° (bisection on the force)
   against the kernel's ``min_normal_force`` under every model.
3. **Nguyen squeeze test** (section 7.3, table 8): no gravity; does the cylinder stay
   between the fingers at θ between atan μ (eq. 19) and atan μ + s/2R (eq. 22)? Verdicts on
   a grid of θ and the simulated limit (bisection), for the thesis's patches and patches 3×
   larger (3× the fingertip radius and the arc: the same shape, scaled), against each model's
   θ_max (``softgrasp_rs.theta_max``).

Writes ``benchmarks/results/sim_thesis.json`` and ``sim_thesis.md`` (with provenance).
Run: ``python benchmarks/sim_thesis.py`` (about 10–20 minutes on 2 cores; ``--quick`` for a
coarse check in a few minutes). SI units in the simulation; angles printed in degrees.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import math
import os
import platform
import subprocess
import sys
import time
from typing import Any

import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import sim, thesis
from softgrasp_rs.forces import FORCE_MODELS

R = thesis.RADIUS / 100.0  # m
r = thesis.FINGER_RADIUS / 100.0  # m
MASS = thesis.CYLINDER_MASS_KG
W = thesis.WEIGHT
HALF_HEIGHT = 0.05  # m: the cylinder's half length (long enough for the 3x patches)
#: θ_max models of the squeeze test (softgrasp_rs.theta_max); a model the kernel gains later
#: (e.g. "elastic_patch") gets its column when it is listed here and the kernel accepts it.
SQUEEZE_MODELS = ("centre", "top", "bottom", "set_of_cones", "elastic_patch")
#: the squeeze test's grid: θ = atan μ + k·s/(2R)
SQUEEZE_GRID = (-0.5, 0.25, 0.5, 0.75, 1.25)


def deg(x: float | None) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{math.degrees(x):.2f}"


def predict_slip(mu: float, force: float, s: float) -> dict[str, float | None]:
    out: dict[str, float | None] = {}
    for m in FORCE_MODELS:
        try:
            out[m] = float(sg.slip_angle(W, mu, force, s, R, m))
        except ValueError:
            out[m] = None
    return out


def predict_force(mu: float, theta: float, s: float) -> dict[str, float]:
    return {m: float(sg.min_normal_force(W, mu, theta, s, R, m)) for m in FORCE_MODELS}


def predict_theta_max(mu: float, s: float) -> dict[str, float | None]:
    out: dict[str, float | None] = {}
    for m in SQUEEZE_MODELS:
        try:
            out[m] = float(np.asarray(sg.theta_max([mu], [s], R, m)).ravel()[0])
        except ValueError:  # a model the kernel does not have (yet)
            out[m] = None
    return out


def arc_at(mu: float, force: float, modulus: float, radius_tip: float) -> float:
    """The simulated patch's arc (m) at ``force`` with ``modulus`` (fingers horizontal, no
    gravity: a short run)."""
    res = sim.simulate_grasp(
        sg.Object.cylinder(R, HALF_HEIGHT), sg.Fingertip.ball(radius_tip),
        sim.cylinder_poses(0.0, R, radius_tip), force, mu, gravity=(0.0, 0.0, 0.0), mass=MASS,
        duration=0.1, modulus=modulus,
    )  # fmt: skip
    return float(np.mean(res.arc_length))


def timed(fn, *args, **kwargs) -> tuple[Any, float, str | None]:
    t0 = time.perf_counter()
    try:
        value = fn(*args, **kwargs)
        err = None
    except sim.SimulationNotSettledError as exc:
        value, err = None, f"unsettled: {exc}"
    return value, time.perf_counter() - t0, err


def git_commit() -> str:
    try:
        here = os.path.dirname(os.path.abspath(__file__))
        return subprocess.check_output(
            ["git", "rev-parse", "--short", "HEAD"], cwd=here, text=True
        ).strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="coarse tolerances, fewer rows")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results"))
    ap.add_argument("--verbose", action="store_true", help="print every simulation")
    args = ap.parse_args()
    tol_theta = math.radians(0.5 if args.quick else 0.05)
    tol_force = 0.01 if args.quick else 0.001
    duration = 0.6
    t_start = time.perf_counter()
    out: dict[str, Any] = {
        "provenance": {
            "command": "python benchmarks/sim_thesis.py" + (" --quick" if args.quick else ""),
            "date": dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds"),
            "softgrasp_rs": sg.__version__,
            "git_commit": git_commit(),
            "drake": sim.drake_version(),
            "python": platform.python_version(),
            "machine": f"{platform.machine()}, {os.cpu_count()} cpus",
            "settings": {
                "time_step_s": 1e-3,
                "duration_s": duration,
                "tol_theta_deg": math.degrees(tol_theta),
                "tol_force_N": tol_force,
                "hold_drift_m": sim.HOLD_DRIFT,
                "hold_speed_m_s": sim.HOLD_SPEED,
                "slip_drift_m": sim.SLIP_DRIFT,
                "slip_speed_m_s": sim.SLIP_SPEED,
                "point_stiffness_N_m": sim.POINT_STIFFNESS,
                "cylinder": {"R_m": R, "half_height_m": HALF_HEIGHT, "mass_kg": MASS},
                "finger_radius_m": r,
            },
        },
        "calibration": [],
        "slip": [],
        "holding_force": [],
        "squeeze": [],
    }
    obj = sg.Object.cylinder(R, HALF_HEIGHT)
    tips = [t for t in thesis.FINGERTIPS if t.arc_length > 0]
    kw = {"duration": duration, "half_height": HALF_HEIGHT, "mass": MASS}
    for tip in tips:
        mu, s = tip.mu, tip.arc_length / 100.0
        theta_meas = tip.slip_angle
        f_res = float(sg.min_normal_force(W, mu, theta_meas, s, R, "resultant"))
        f_cen = float(sg.min_normal_force(W, mu, theta_meas, s, R, "centre"))
        cal = sim.calibrate_modulus(
            obj, sg.Fingertip.ball(r), sim.cylinder_poses(0.0, R, r)[0], f_res, arc_length=s,
            mu=mu,
        )  # fmt: skip
        sim_arc = arc_at(mu, f_res, cal.modulus, r)
        out["calibration"].append({
            "tip": tip.name, "force_N": f_res, "target_arc_m": s, "modulus_Pa": cal.modulus,
            "static_error": cal.error, "simulated_arc_m": sim_arc,
            "simulated_error": sim_arc / s - 1.0,
        })  # fmt: skip
        print(
            f"{tip.name}: E = {cal.modulus:.4g} Pa (arc {s * 1e3:.2f} mm at {f_res:.3f} N; "
            f"static error {cal.error:+.2e}, simulated {sim_arc / s - 1:+.2e})",
            flush=True,
        )
        # 1. slip angle at the thesis's two implied forces
        forces = [("resultant cone (table 5)", f_res), ("centre cone (eq. 30)", f_cen)]
        if args.quick:
            forces = forces[:1]
        for label, force in forces:
            s_here = s if force == f_res else arc_at(mu, force, cal.modulus, r)
            row: dict[str, Any] = {
                "tip": tip.name, "force_from": label, "force_N": force, "arc_m": s_here,
                "measured_deg": tip.slip_angle_deg,
                "kernel_deg": {m: (None if v is None else math.degrees(v))
                               for m, v in predict_slip(mu, force, s_here).items()},
            }  # fmt: skip
            for contact in sim.CONTACT_MODELS:
                v, secs, err = timed(
                    sim.slip_angle, mu, force, R, r, contact=contact, tol=tol_theta,
                    modulus=cal.modulus if contact == "hydroelastic" else None,
                    verbose=args.verbose, **kw,
                )  # fmt: skip
                row[f"sim_{contact}_deg"] = None if v is None else math.degrees(v)
                row[f"sim_{contact}_seconds"] = secs
                if err:
                    row[f"sim_{contact}_error"] = err
                print(f"  slip {tip.name} {force:.3f} N {contact}: {deg(v)} deg ({secs:.0f} s)",
                      flush=True)  # fmt: skip
            out["slip"].append(row)
        # 2. least holding force at the measured angle
        row = {
            "tip": tip.name, "theta_deg": tip.slip_angle_deg, "arc_m": s,
            "kernel_N": predict_force(mu, theta_meas, s),
        }  # fmt: skip
        for contact in sim.CONTACT_MODELS:
            v, secs, err = timed(
                sim.holding_force, mu, theta_meas, R, r, contact=contact, tol=tol_force,
                modulus=cal.modulus if contact == "hydroelastic" else None,
                verbose=args.verbose, **kw,
            )  # fmt: skip
            row[f"sim_{contact}_N"] = v
            row[f"sim_{contact}_seconds"] = secs
            if err:
                row[f"sim_{contact}_error"] = err
            print(f"  holding force {tip.name} at {tip.slip_angle_deg} deg {contact}: "
                  f"{v if v is None else round(v, 4)} N ({secs:.0f} s)", flush=True)  # fmt: skip
        out["holding_force"].append(row)
        # 3. the squeeze test, no gravity
        for scale in (1.0,) if args.quick else (1.0, 3.0):
            rt, st = scale * r, scale * s
            cal_k = sim.calibrate_modulus(
                obj, sg.Fingertip.ball(rt), sim.cylinder_poses(0.0, R, rt)[0], f_res,
                arc_length=st, mu=mu,
            )  # fmt: skip
            omega = st / (2 * R)
            row = {
                "tip": tip.name, "scale": scale, "finger_radius_m": rt, "arc_m": st,
                "omega_deg": math.degrees(omega), "force_N": f_res, "modulus_Pa": cal_k.modulus,
                "calibration_error": cal_k.error,
                "kernel_theta_max_deg": {m: (None if v is None else math.degrees(v))
                                         for m, v in predict_theta_max(mu, st).items()},
                "grid": [],
            }  # fmt: skip
            for k in SQUEEZE_GRID:
                theta = math.atan(mu) + k * omega
                res = sim.squeeze_test(
                    mu, f_res, R, rt, theta, modulus=cal_k.modulus, duration=duration,
                    half_height=HALF_HEIGHT, mass=MASS,
                )  # fmt: skip
                row["grid"].append({
                    "k": k, "theta_deg": math.degrees(theta), "verdict": res.verdict,
                    "drift_m": res.drift, "seconds": res.wall_time,
                })  # fmt: skip
                print(f"  squeeze {tip.name} x{scale:g} at atan mu {k:+.2f} omega "
                      f"({math.degrees(theta):.2f} deg): {res.verdict}", flush=True)  # fmt: skip
            for contact in sim.CONTACT_MODELS if scale == 1.0 else ("hydroelastic",):
                v, secs, err = timed(
                    sim.slip_angle, mu, f_res, R, rt, contact=contact, tol=tol_theta, g=0.0,
                    modulus=cal_k.modulus if contact == "hydroelastic" else None,
                    verbose=args.verbose, bracket=(0.0, min(math.atan(mu) + 2 * omega + 0.1, 1.4)),
                    **kw,
                )  # fmt: skip
                row[f"sim_{contact}_theta_max_deg"] = None if v is None else math.degrees(v)
                row[f"sim_{contact}_seconds"] = secs
                if err:
                    row[f"sim_{contact}_error"] = err
                print(f"  squeeze limit {tip.name} x{scale:g} {contact}: {deg(v)} deg "
                      f"({secs:.0f} s)", flush=True)  # fmt: skip
            out["squeeze"].append(row)
    out["provenance"]["seconds"] = time.perf_counter() - t_start
    os.makedirs(args.out, exist_ok=True)
    stem = "sim_thesis_quick" if args.quick else "sim_thesis"
    with open(os.path.join(args.out, stem + ".json"), "w", encoding="utf-8") as fh:
        json.dump(out, fh, indent=1)
    md = markdown(out)
    with open(os.path.join(args.out, stem + ".md"), "w", encoding="utf-8") as fh:
        fh.write(md)
    print(md)


def _f(x: float | None, nd: int = 2) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{x:.{nd}f}"


def markdown(out: dict[str, Any]) -> str:
    p = out["provenance"]
    lines = [
        "# The thesis's experiments in Drake",
        "",
        f"Command: `{p['command']}`; {p['date']}; softgrasp_rs {p['softgrasp_rs']} "
        f"({p['git_commit']}), Drake {p['drake']}, Python {p['python']}, {p['machine']}; "
        f"{p['seconds'] / 60:.1f} min.",
        "",
        "## Calibration (hydroelastic modulus to the thesis's arc at the table 5 force)",
        "",
        "| tip | force (N) | target arc (mm) | E (Pa) | static error | simulated arc (mm) |",
        "|---|---|---|---|---|---|",
    ]
    for c in out["calibration"]:
        lines.append(
            f"| {c['tip']} | {c['force_N']:.3f} | {c['target_arc_m'] * 1e3:.2f} | "
            f"{c['modulus_Pa']:.4g} | {c['static_error']:+.1e} | {c['simulated_arc_m'] * 1e3:.3f} |"
        )
    models = list(FORCE_MODELS)
    lines += [
        "",
        "## Coulomb slip test: slip angle (°)",
        "",
        "| tip | force (N), from | arc (mm) | measured | sim hydroelastic | sim point | "
        + " | ".join(models)
        + " |",
        "|---|---|---|---|---|---|" + "---|" * len(models),
    ]
    for row in out["slip"]:
        lines.append(
            f"| {row['tip']} | {row['force_N']:.3f}, {row['force_from']} | "
            f"{row['arc_m'] * 1e3:.2f} | {row['measured_deg']} | "
            f"{_f(row.get('sim_hydroelastic_deg'))} | {_f(row.get('sim_point_deg'))} | "
            + " | ".join(_f(row["kernel_deg"][m]) for m in models)
            + " |"
        )
    lines += [
        "",
        "## Least holding force at the measured angle (N per finger)",
        "",
        "| tip | θ (°) | sim hydroelastic | sim point | " + " | ".join(models) + " |",
        "|---|---|---|---|" + "---|" * len(models),
    ]
    for row in out["holding_force"]:
        lines.append(
            f"| {row['tip']} | {row['theta_deg']} | {_f(row.get('sim_hydroelastic_N'), 3)} | "
            f"{_f(row.get('sim_point_N'), 3)} | "
            + " | ".join(_f(row["kernel_N"][m], 3) for m in models)
            + " |"
        )
    sq = list(SQUEEZE_MODELS)
    lines += [
        "",
        "## Nguyen squeeze test (no gravity): θ_max (°)",
        "",
        "Grid: θ = atan μ + k·ω, ω = s/2R; H = held (stays), S = slipped (squirts out), "
        "U = unsettled.",
        "",
        "| tip | patch | ω (°) | sim hydroelastic | sim point | "
        + " | ".join(sq)
        + " | grid k: verdict |",
        "|---|---|---|---|---|" + "---|" * len(sq) + "---|",
    ]
    for row in out["squeeze"]:
        grid = ", ".join(f"{g['k']:+g}: {g['verdict'][0].upper()}" for g in row["grid"])
        lines.append(
            f"| {row['tip']} | ×{row['scale']:g} (s = {row['arc_m'] * 1e3:.1f} mm) | "
            f"{row['omega_deg']:.2f} | {_f(row.get('sim_hydroelastic_theta_max_deg'))} | "
            f"{_f(row.get('sim_point_theta_max_deg'))} | "
            + " | ".join(_f(row["kernel_theta_max_deg"][m]) for m in sq)
            + f" | {grid} |"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())

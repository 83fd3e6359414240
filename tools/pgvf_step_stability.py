#!/usr/bin/env python3
"""Where P-GVF's virtual step turns unstable on the drifting ellipse, predicted and logged.

SPEC §2's explicit step w += dt V_g chi_w / ||chi_p,xy||, with the aircraft near the path,
linearises around its rest point to w_err *= 1 - G, G = V_g dt k |beta| ||f'(beta w)|| / L
(tests/guidance/test_module.cpp, PgvfVirtualStepTurnsUnstableWhereItsGainPassesTwo). On the
drifting ellipse ||f'|| grows with |u|, so G reaches 2 at a w that the gains predict. For each
P-GVF aircraft on that path this prints where G, evaluated along the log (its w, its ground
speed at the time), first reaches 2, and where the log shows the oscillation start (w_dot
changing sign 8 periods in a row while growing 4-fold).

    tools/pgvf_step_stability.py out/experiments/drifting_ellipse
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_log  # noqa: E402

GVF_TRAJ_DRIFTING_ELLIPSE = 4   # enum gvf_normalized_trajectory_id
ONSET_PERIODS = 8
ONSET_GROWTH = 4.0


def drifting_ellipse_speed(params, u):
    """||f'(u)|| of f(u) = (ax u cos(2 pi f u) + vx u, ay u sin(2 pi f u), 0) (SPEC §6)."""
    ax, ay, vx, freq = params[:4]
    c, s = math.cos(2 * math.pi * freq * u), math.sin(2 * math.pi * freq * u)
    om = 2 * math.pi * freq
    return math.hypot(ax * c - ax * u * om * s + vx, ay * s + ay * u * om * c)


def gain_crossing(params, beta, L, k, dt, w, ground_speed):
    """Index of the first sample where G = V_g dt k |beta| ||f'(beta w)|| / L reaches 2."""
    for i in range(len(w)):
        g = ground_speed[i] * dt * k * abs(beta) * drifting_ellipse_speed(params, beta * w[i]) / L
        if g >= 2.0:
            return i
    return None


def observed_onset(t, w, w_dot):
    """Index of the first run of ONSET_PERIODS sign changes of w_dot growing ONSET_GROWTH-fold."""
    for i in range(len(w_dot) - ONSET_PERIODS):
        seq = w_dot[i:i + ONSET_PERIODS]
        if np.all(seq[:-1] * seq[1:] < 0) and abs(seq[-1]) > ONSET_GROWTH * abs(seq[0]) > 0:
            return i
    return None


def analyse(run_dir):
    """One dict per P-GVF aircraft on the drifting ellipse: id, gains, period, w_predicted and
    t_predicted where G first reaches 2, and w_onset, t_onset, phi_onset where the oscillation
    starts (None where there is none)."""
    with open(os.path.join(run_dir, "run.json")) as f:
        run = json.load(f)
    log = sitl_log.read_log(os.path.join(run_dir, "run.lcm"),
                            lambda ch: ch.startswith("GVF_TELEMETRY_") or
                            ch.startswith("SIM_STATE_"),
                            stride=lambda ch: 50 if ch.startswith("SIM_STATE_") else 1)
    results = []
    for ac in run["aircraft"]:
        channel = f"GVF_TELEMETRY_{ac['id']}"
        if ac["method"] != "pgvf" or channel not in log.rows:
            continue
        tel = log.columns(channel)
        guided = tel["trajectory"] == GVF_TRAJ_DRIFTING_ELLIPSE
        if not np.any(guided):
            continue
        t = tel["utime"][guided] / 1e6
        w, w_dot = tel["w"][guided], tel["w_dot"][guided]
        params = [tel[f"traj_params_{i}"][guided][0] for i in range(4)]
        r = {"id": ac["id"], "beta": float(tel["beta"][guided][0]),
             "L": float(tel["L"][guided][0]), "k": float(tel["k_0"][guided][0]),
             "dt": float(np.median(np.diff(t)))}
        state = log.columns(f"SIM_STATE_{ac['id']}")
        speed = np.interp(t, state["utime"] / 1e6, np.hypot(state["vel_enu_0"], state["vel_enu_1"]))
        j = gain_crossing(params, r["beta"], r["L"], r["k"], r["dt"], w, speed)
        r["w_predicted"] = None if j is None else float(w[j])
        r["t_predicted"] = None if j is None else float(t[j])
        i = observed_onset(t, w, w_dot)
        r["w_onset"] = None if i is None else float(w[i])
        r["t_onset"] = None if i is None else float(t[i])
        r["phi_onset"] = None if i is None else float(tel["phi_norm"][guided][i])
        results.append(r)
    return results


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", help="a gvf_sitl output folder (run.json, run.lcm)")
    args = parser.parse_args(argv)
    results = analyse(args.run_dir)
    for r in results:
        pred = ("G never reaches 2" if r["w_predicted"] is None else
                f"G reaches 2 at w = {r['w_predicted']:.1f}, t = {r['t_predicted']:.1f} s")
        seen = ("none in the log" if r["w_onset"] is None else
                f"w = {r['w_onset']:.1f} at t = {r['t_onset']:.1f} s "
                f"(||phi|| {r['phi_onset']:.2f} m)")
        print(f"AC {r['id']}: beta {r['beta']:g}, L {r['L']:g}, k {r['k']:g}, dt {r['dt']:g} s: "
              f"{pred}; oscillation onset {seen}")
    if not results:
        print("pgvf_step_stability: no P-GVF aircraft on the drifting ellipse in this run",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

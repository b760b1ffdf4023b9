#!/usr/bin/env python3
"""What the smooth projection changes (issue 32), measured in one run with the Python module:

1. The ulp sensitivity of sampled runs at the projection boundary: each scenario run with θM and
   with θM moved by ±4 ulps, with the paper's (discontinuous) operator and with the smooth one;
   the largest difference in e and in θ̂ over the trace.
2. What the smooth operator (ε = WIDTH·θM) changes against the paper's on the shipped sappc and
   gppc scenarios of E1–E4, the pendulum with lag and the flexible joints (n = 3, 4): max |e|/P,
   the final θ̂ and the largest difference in e.

    PYTHONPATH=build/python /usr/bin/python3 bench/projection_sensitivity.py [WIDTH]
"""
import math
import os
import sys

import numpy as np

import ppcbed

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WIDTH = float(sys.argv[1]) if len(sys.argv) > 1 else 0.01
SCENARIOS = ["paper/e1_sappc", "paper/e1_gppc", "paper/e2_sappc", "paper/e2_gppc", "paper/e3_sappc",
             "paper/e3_gppc", "paper/e4_sappc", "paper/e4_gppc", "higher_order/pendulum_lag_sappc",
             "higher_order/pendulum_lag_gppc", "higher_order/flexible_joint_sappc", "msd_lag/e3_sappc",
             "flexible_joint/track_sappc"]


def run(name, sets):
    sc = ppcbed.load_scenario(os.path.join(ROOT, "scenarios", name + ".yaml"), set=sets)
    return sc, ppcbed.run(sc)


def theta_hat(trace):
    return np.column_stack([trace[c] for c in trace.names if c.startswith("theta_hat_")])


def ulps(x, k):
    for _ in range(abs(k)):
        x = math.nextafter(x, math.inf if k > 0 else -math.inf)
    return x


def largest_difference(a, b):
    rows = min(a.trace.rows, b.trace.rows)
    de = np.max(np.abs(a.trace["e"][:rows] - b.trace["e"][:rows]))
    dth = np.max(np.abs(theta_hat(a.trace)[:rows] - theta_hat(b.trace)[:rows]))
    return de, dth, a.trace.rows != b.trace.rows


def main():
    print(f"1. theta_M moved by 4 ulps each way: largest |delta e| and |delta theta_hat| over the trace (smooth: eps = {WIDTH} theta_M)")
    print(f"   {'scenario':36s} {'paper operator':>26s} {'smooth operator':>26s}")
    for name in SCENARIOS:
        sc, _ = run(name, None)
        bound = float(sc.resolved_yaml.split("theta_max:")[1].split()[0])
        cells = []
        for smooth in (False, True):
            extra = {"controller.projection": "smooth", "controller.projection_width": WIDTH * bound} if smooth else {}
            base = run(name, dict(extra))[1]
            worst = [0.0, 0.0]
            for k in (-4, 4):
                moved = run(name, dict(extra, **{"controller.theta_max": ulps(bound, k)}))[1]
                de, dth, _ = largest_difference(base, moved)
                worst = [max(worst[0], de), max(worst[1], dth)]
            cells.append(f"{worst[0]:9.2e} {worst[1]:9.2e}")
        print(f"   {name:36s} {cells[0]:>26s} {cells[1]:>26s}")
    print(f"2. smooth (eps = {WIDTH} theta_M) against the paper's operator")
    print(f"   {'scenario':36s} {'max|e|/P paper':>15s} {'smooth':>9s} {'max|de|':>9s} {'final theta_hat paper -> smooth'}")
    for name in SCENARIOS:
        sc, paper = run(name, None)
        bound = float(sc.resolved_yaml.split("theta_max:")[1].split()[0])
        _, smooth = run(name, {"controller.projection": "smooth", "controller.projection_width": WIDTH * bound})
        de, _, _ = largest_difference(paper, smooth)
        ends = np.round(theta_hat(paper.trace)[-1], 4), np.round(theta_hat(smooth.trace)[-1], 4)
        print(f"   {name:36s} {paper.summary['max_e_over_P']:15.4f} {smooth.summary['max_e_over_P']:9.4f} {de:9.2e} "
              f"{ends[0]} -> {ends[1]}")


if __name__ == "__main__":
    main()

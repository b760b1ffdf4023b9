#!/usr/bin/env python3
"""Python front end against the C++ one and bare MuJoCo, ratios measured in one run (issue 29):

1. ppcbed.run(sc, out=DIR) against `ppcbed run SCENARIO --out DIR`: the same trace bytes, and the
   wall-time ratio command / Python (target ≥ 0.95).
2. The stepper from Python, sim.step() per control period, with the built-in controller and with
   a Python PD, and ppcbed.run with the Python PD (the loop in C++ calling Python), against bare
   mj_step of the same model over the same physics steps: steps per second and the ratio (target
   for the Python controller ≥ 0.5× bare on E3's MSD at its 1 ms period and 0.1 ms timestep).
3. A 10⁶-row trace to NumPy: the column is a view of the run's buffer (no copy per element).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--quick]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import ppcbed

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
E3 = os.path.join(ROOT, "scenarios/paper/e3_sappc.yaml")
PPCBED = os.environ.get("PPCBED_EXECUTABLE", os.path.join(ROOT, "build", "ppcbed"))
QUICK = "--quick" in sys.argv
TRIALS = 1 if QUICK else 5


class PD:
    name = "pd"
    signals = ()
    states = ()

    def initial_state(self, ctx):
        return []

    def evaluate(self, ctx, state):
        return ctx.reference[2] - 3000.0 * ctx.e - 300.0 * (ctx.x[1] - ctx.reference[1]), None, None


def timed(f):
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def run_against_command_line(work):
    cli, py = [], []
    for trial in range(TRIALS):  # alternated, so a slow phase of the machine hits both
        cli.append(timed(lambda: subprocess.run([PPCBED, "run", E3, "--out", f"{work}/cli{trial}"], check=True,
                                                capture_output=True)))
        py.append(timed(lambda: ppcbed.run(E3, out=f"{work}/py{trial}")))
    same = open(f"{work}/cli0/trace.csv", "rb").read() == open(f"{work}/py0/trace.csv", "rb").read()
    c, p = statistics.median(cli), statistics.median(py)
    print(f"1. run, E3 sappc 5 s into a folder: `ppcbed run` {c * 1e3:.1f} ms, ppcbed.run {p * 1e3:.1f} ms "
          f"(median of {TRIALS}); ratio command/Python {c / p:.3f} (target >= 0.95); trace.csv identical: {same}")
    return same


def stepping(duration, timestep):
    sets = {"duration": duration, "physics.timestep": timestep}
    sc = ppcbed.load_scenario(E3, set=sets)
    updates = int(round(duration / sc.info["control_period"]))

    def steps(controller):
        sim = ppcbed.Simulation(sc, controller=controller)
        sim.reset()
        step = sim.step
        start = time.perf_counter()
        while not sim.done:
            step()
        return time.perf_counter() - start

    rows = {"bare": [], "built-in, sim.step()": [], "Python PD, sim.step()": [], "Python PD, ppcbed.run": []}
    for _ in range(TRIALS):
        physics, bare = ppcbed._ppcbed.bench_bare_mj_step(sc.path, sc.overrides, updates)
        rows["bare"].append(bare)
        rows["built-in, sim.step()"].append(steps(None))
        rows["Python PD, sim.step()"].append(steps(PD()))
        rows["Python PD, ppcbed.run"].append(timed(lambda: ppcbed.run(sc, controller=PD())))
    bare = statistics.median(rows["bare"])
    print(f"2. stepping E3's MSD, {updates} control updates of {physics // updates} mj_step each "
          f"(median of {TRIALS}):")
    for name, times in rows.items():
        t = statistics.median(times)
        print(f"   {name:24s} {physics / t / 1e6:6.3f} M physics steps/s, {updates / t / 1e3:7.1f} k updates/s, "
              f"ratio to bare {bare / t:.3f}")


def trace_access():
    duration = 20 if QUICK else 1000
    res = ppcbed.run(E3, set={"duration": duration, "outputs.max_control_updates": 2e6})
    start = time.perf_counter()
    e = res.trace["e"]
    view = time.perf_counter() - start
    start = time.perf_counter()
    np.array(e)  # what a copy of the column would cost
    copied = time.perf_counter() - start
    print(f"3. trace of {res.trace.rows} rows x {len(res.trace)} columns: res.trace['e'] in {view * 1e6:.1f} us, "
          f"a view: {np.shares_memory(e, res.trace.values)} (a copy of it: {copied * 1e3:.2f} ms)")


def main():
    with tempfile.TemporaryDirectory() as work:
        same = run_against_command_line(work)
    # The case (10 mj_step per 1 ms update), then the shipped E3 (one mj_step per update),
    # where the fixed cost of each update weighs ten times as much.
    for timestep in (0.0001,) if QUICK else (0.0001, 0.001):
        stepping(1.0 if QUICK else 20.0, timestep)
    trace_access()
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())

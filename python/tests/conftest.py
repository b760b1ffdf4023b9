"""Shared by the Python tests: run from the repository root (ctest's working folder), the build
tree's package on PYTHONPATH, PPCBED_EXECUTABLE naming the command line when it was built."""
import os
import subprocess

import numpy as np
import pytest

E3 = "scenarios/paper/e3_sappc.yaml"


class SaturatedPD:
    """A saturated PD with feed-forward of ÿ_d, written against the controller contract."""

    states = ()
    signals = [("s", "-")]

    def __init__(self, kp=3000.0, kd=300.0):
        self.kp, self.kd = kp, kd

    def initial_state(self, ctx):
        return []

    def evaluate(self, ctx, state):
        e = ctx.x[0] - ctx.reference[0]
        e_dot = ctx.x[1] - ctx.reference[1]
        v = ctx.reference[2] - self.kp * e - self.kd * e_dot
        return v, None, [e_dot + (self.kp / self.kd) * e]


@pytest.fixture
def pd():
    return SaturatedPD()


def executable():
    path = os.environ.get("PPCBED_EXECUTABLE")
    if not path:
        pytest.skip("the command line was not built (PPCBED_WITH_CLI=OFF): nothing to compare with")
    return path


def cli(*args):
    """Runs `ppcbed ARGS`; returns the completed process."""
    return subprocess.run([executable(), *args], capture_output=True, text=True)


def read_csv_values(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)

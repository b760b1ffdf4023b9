"""A Gymnasium-style environment on a ppcbed scenario: the agent's action is the command v,
saturated by the plant's actuator as in every run, and the scenario's spec ρ(t) judges it.

    env = ppcbed.gym.make("e3_msd")                 # a task of benchmarks/saturation.yaml
    env = ppcbed.gym.make("scenarios/paper/e3_sappc.yaml", set={"spec.type": "paper"})
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Observation (float64): the measured state x1…xn, y_d and its derivatives up to order n − 1, and t.
Reward of a step from t_k to t_k+1: −(e/ρ)² − effort_weight·(u/ū)², e = x1 − y_d and ρ at t_k+1,
u the input applied over the step (e/ρ counts 0 while ρ = ∞; u/ū counts 0 without a limit).
terminated: |e| ≥ ρ at t_k+1 (the spec failed) or the plant diverged; truncated: the scenario's
duration was reached. info: t, e, rho, spec_margin = 1 − |e|/ρ, saturated (|v| > ū), u, status.
It follows the Gymnasium API (gymnasium.Env, gymnasium.spaces.Box when gymnasium is importable,
and then each task of benchmarks/saturation.yaml is registered as "ppcbed/<task>-v0"); without
gymnasium it works alone with the same methods and a Box of its own."""
import os

import numpy as np

from . import _build_info, _ppcbed
from ._api import Scenario, Simulation, _overrides, load_scenario

try:
    import gymnasium as _gymnasium
except ImportError:
    _gymnasium = None

DEFAULT_SUITE = os.path.join(_build_info.SOURCE_DIR, "benchmarks", "saturation.yaml")


class Box:
    """The subset of gymnasium.spaces.Box this environment uses, when gymnasium is absent."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        self.shape = tuple(shape) if shape is not None else np.shape(low)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype) and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high)))

    __contains__ = contains

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self.np_random.uniform(low, high).astype(self.dtype)

    def __repr__(self):
        return "Box(%s, %s, %s, %s)" % (self.low, self.high, self.shape, self.dtype)


_Env = _gymnasium.Env if _gymnasium is not None else object
_Box = _gymnasium.spaces.Box if _gymnasium is not None else Box


def _task_scenario(name):
    """"suite.yaml:task" or a task of the default suite → (scenario file, the task's sets)."""
    suite, _, task = name.rpartition(":") if ":" in name else (DEFAULT_SUITE, ":", name)
    tasks = _ppcbed.read_suite(suite)
    for t in tasks:
        if t["name"] == task:
            return t["scenario"], t["sets"]
    raise _ppcbed.InputError("%s: no task %r; its tasks are %s" % (suite, task, ", ".join(t["name"] for t in tasks)))


class PpcbedEnv(_Env):
    metadata = {"render_modes": []}

    def __init__(self, scenario, set=None, effort_weight=0.01):
        path = os.fspath(scenario)
        if path.endswith(".yaml") and ":" not in os.path.basename(path):
            sc = load_scenario(path, set)
        else:
            file, sets = _task_scenario(path)
            sc = Scenario(file, list(sets) + _overrides(set))
        if not sc.info["has_spec"]:
            raise _ppcbed.InputError(
                "%s: the environment's reward and termination come from the scenario's spec: section, and it has "
                "none; give one (set={'spec.type': 'paper', 'spec.delta': 3, 'spec.psi_inf': 0.01}) or make a task "
                "of benchmarks/saturation.yaml (ppcbed.gym.make('e3_msd'))" % sc.path)
        self.scenario = sc
        self.effort_weight = float(effort_weight)
        self._sim = Simulation(sc, controller="outside")
        n = self._sim.order
        limit = self._sim.input_limit
        self.action_space = _Box(-limit, limit, shape=(1,), dtype=np.float64)
        low = np.concatenate([np.full(2 * n, -np.inf), [0.0]])
        high = np.concatenate([np.full(2 * n, np.inf), [sc.info["duration"]]])
        self.observation_space = _Box(low, high, dtype=np.float64)
        self._ended = True
        self.np_random = np.random.default_rng()

    def _observation(self):
        n = self._sim.order
        return np.concatenate([self._sim.observation(), self._sim.reference()[:n], [self._sim.time]])

    def reset(self, *, seed=None, options=None):
        if _gymnasium is not None:
            super().reset(seed=seed)
        elif seed is not None:
            self.np_random = np.random.default_rng(seed)
        if seed is not None:
            self.action_space.seed(seed)
        # Without a seed, the next episode's sensor noise comes from the environment's own stream,
        # so episodes differ from each other and still repeat from the first seed on.
        sensor_seed = seed if seed is not None else int(self.np_random.integers(0, 2 ** 31 - 1))
        self._sim.reset(seed=sensor_seed)
        self._ended = False
        return self._observation(), {"t": self._sim.time}

    def step(self, action):
        if self._ended:
            raise RuntimeError("step() after the episode ended: call reset()")
        v = float(np.asarray(action, dtype=np.float64).reshape(-1)[0])
        self._sim.step(u=v)
        t = self._sim.time
        e = float(self._sim.state[0] - self._sim.reference()[0])
        rho = self._sim.rho(t)
        ratio = abs(e) / rho if np.isfinite(rho) else 0.0
        command, applied = self._sim.last_input()
        limit = self._sim.input_limit
        effort = (applied / limit) ** 2 if np.isfinite(limit) else 0.0
        reward = -(ratio ** 2) - self.effort_weight * effort
        failed_plant = self._sim.done and self._sim.update < self._sim.updates
        terminated = bool(ratio >= 1.0 or failed_plant)
        truncated = bool(self._sim.done and not terminated)
        self._ended = terminated or truncated
        info = {"t": t, "e": e, "rho": rho, "spec_margin": 1.0 - ratio, "saturated": bool(abs(command) > limit),
                "u": applied, "status": "failed" if failed_plant else ("spec_failed" if ratio >= 1.0 else "running")}
        return self._observation(), float(reward), terminated, truncated, info

    def close(self):
        pass


def make(scenario, set=None, effort_weight=0.01):
    """The environment of a scenario file (with a spec: section) or of a league task ("e3_msd" of
    benchmarks/saturation.yaml, or "path/to/suite.yaml:task")."""
    return PpcbedEnv(scenario, set=set, effort_weight=effort_weight)


def _register_with_gymnasium():
    if _gymnasium is None or not os.path.exists(DEFAULT_SUITE):
        return []
    ids = []
    for task in _ppcbed.read_suite(DEFAULT_SUITE):
        env_id = "ppcbed/%s-v0" % task["name"]
        if env_id not in _gymnasium.registry:
            _gymnasium.register(id=env_id, entry_point="ppcbed.gym:PpcbedEnv", kwargs={"scenario": task["name"]})
        ids.append(env_id)
    return ids


REGISTERED = _register_with_gymnasium()

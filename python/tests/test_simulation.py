"""ppcbed.Simulation: the sampled loop stepped from Python."""
import numpy as np
import pytest

import ppcbed
from conftest import E3

SENSORS = {"sensors.noise_std.x2": 0.005, "sensors.quantum.x1": 0.0001, "sensors.delay": 1}


def test_stepping_to_the_end_gives_the_run_summary_and_trace():
    res = ppcbed.run(E3)
    sim = ppcbed.Simulation(E3)
    obs = sim.reset(seed=None)
    assert np.array_equal(obs, [0.6, 0.0]) and sim.time == 0.0 and not sim.done
    steps = 0
    while not sim.done:
        sim.step()
        steps += 1
    assert steps == sim.updates == 5000 and sim.time == pytest.approx(5.0)
    summary = sim.finish()
    for d in (summary, res.summary):  # how long, and how the recorded programs ran (compiled yet or not)
        d.pop("wall_time_s")
        d.pop("programs")
    assert summary == res.summary
    assert np.array_equal(sim.trace().values, res.trace.values)


def test_a_command_from_python_drives_the_plant_and_is_counted():
    sim = ppcbed.Simulation(E3)
    sim.reset()
    for _ in range(10):
        sim.step(u=100.0)  # beyond ū = 20 N: the actuator saturates it
    v, u = sim.last_input()
    assert v == 100.0 and u == 20.0 and sim.update == 10
    x_before = sim.state[0]
    sim.step()
    assert sim.state[0] != x_before
    trace = sim.trace()
    assert np.all(trace["v"][:10] == 100.0) and np.all(trace["u"][:10] == 20.0)
    summary = sim.finish()
    assert summary["outside_commands"] == 10
    with pytest.raises(ppcbed.InputError, match="finished"):
        sim.step()


def test_a_non_finite_command_is_refused():
    sim = ppcbed.Simulation(E3)
    sim.reset()
    with pytest.raises(ValueError, match="finite"):
        sim.step(u=float("nan"))


def test_the_observation_is_the_measured_state_and_seeds_repeat_the_noise():
    def episode(seed):
        sim = ppcbed.Simulation(E3, set=SENSORS)
        observations = [sim.reset(seed=seed)]
        for _ in range(50):
            observations.append(sim.step())
        return np.array(observations), sim

    a, sim = episode(3)
    b, _ = episode(3)
    c, _ = episode(4)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert not np.array_equal(a[-1], sim.state)  # noise: the measurement is not the true state
    trace = sim.trace()
    assert np.array_equal(trace["x2_measured"], a[:-1, 1])  # each update saw the observation before it


def test_reset_starts_the_same_episode_again():
    sim = ppcbed.Simulation(E3)
    first = [sim.reset()] + [sim.step() for _ in range(20)]
    second = [sim.reset()] + [sim.step() for _ in range(20)]
    assert np.array_equal(np.array(first), np.array(second))


def test_a_continuous_time_scenario_is_not_stepped():
    with pytest.raises(ppcbed.InputError, match="continuous"):
        ppcbed.Simulation(E3, set={"engine": "ode", "ode.continuous": True})

"""Controllers written in Python: runs, signals in the trace, failures, registration, threads."""
import json

import numpy as np
import pytest

import ppcbed
from conftest import E3, SaturatedPD


class Broken(SaturatedPD):
    name = "broken"

    def evaluate(self, ctx, state):
        if ctx.t >= 0.25:
            raise ZeroDivisionError("gain schedule divided by zero")
        return super().evaluate(ctx, state)


class FunnelPD(SaturatedPD):
    """Declares a funnel signal: the loop then judges |e| < P and reports max |e|/P."""

    name = "funnel_pd"
    states = [("integral", "m*s")]
    signals = [("P", "[x1]", "funnel")]

    def initial_state(self, ctx):
        return [0.0]

    def evaluate(self, ctx, state):
        v, _, _ = super().evaluate(ctx, state)
        return v, [ctx.e], [2.0 * np.exp(-ctx.t) + 0.05]


def test_a_python_controller_runs_with_its_signals_in_the_trace(pd):
    res = ppcbed.run(E3, controller=pd)
    assert res.status == "ok" and res.summary["controller"] == "SaturatedPD"
    assert "s" in res.trace.names
    # s = ė + (kp/kd)·e; at t = 0, x2 = 0 and ẏ_d = 0
    assert res.trace["s"][0] == pytest.approx(10.0 * res.trace["e"][0])
    assert res.summary["peak_abs_u"] == 20.0


def test_declared_states_are_integrated_and_a_funnel_is_judged():
    res = ppcbed.run(E3, controller=FunnelPD())
    assert res.trace.roles["P"] == "funnel"
    assert res.summary["max_e_over_P"] == pytest.approx(np.max(np.abs(res.trace["e"]) / res.trace["P"]))
    narrow = FunnelPD()
    narrow.evaluate = lambda ctx, state: (0.0, [ctx.e], [0.01])
    violated = ppcbed.run(E3, controller=narrow)
    assert violated.status == "violated"


def test_a_raising_controller_ends_the_run_and_keeps_what_was_written(tmp_path):
    with pytest.raises(ppcbed.ControllerError) as raised:
        ppcbed.run(E3, controller=Broken(), out=tmp_path / "r")
    message = str(raised.value)
    assert "controller 'broken'" in message and "t = 0.25 s" in message and "ZeroDivisionError" in message
    assert "test_python_controller.py" in message
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["status"] == "controller_error" and summary["end_time"] == 0.25
    rows = np.loadtxt(tmp_path / "r" / "trace.csv", delimiter=",", skiprows=1)
    assert len(rows) == 250 and rows[-1, 0] == pytest.approx(0.249)
    assert raised.value.result.trace.rows == 250


def test_a_raising_controller_makes_its_step_raise():
    sim = ppcbed.Simulation(E3, controller=Broken())
    sim.reset()
    with pytest.raises(ppcbed.ControllerError, match="t = 0.25 s"):
        while True:
            sim.step()
    assert sim.done and sim.finish()["status"] == "controller_error"


@pytest.mark.parametrize("attribute, value, message", [
    ("signals", [("P", "m", "funnel"), ("P", "m", "funnel")], "twice"),
    ("signals", [("s", "-", "speed")], "role 'speed'"),
    ("signals", [("Q", "m", "funnel")], "written 'P'"),
])
def test_bad_declarations_are_input_errors(attribute, value, message):
    c = SaturatedPD()
    setattr(c, attribute, value)
    with pytest.raises(ppcbed.InputError, match=message):
        ppcbed.run(E3, controller=c)


def test_a_wrong_return_shape_ends_the_run_with_a_clear_reason():
    c = SaturatedPD()
    c.evaluate = lambda ctx, state: (0.0, None, [1.0, 2.0])
    with pytest.raises(ppcbed.ControllerError, match="returned 2 signals for 1 declared"):
        ppcbed.run(E3, controller=c)


def test_a_registered_controller_is_named_by_scenarios_and_sweeps(tmp_path):
    name = ppcbed.register_controller(SaturatedPD, name="pypd")
    try:
        assert "pypd" in ppcbed.controllers()
        res = ppcbed.run(E3, set={"controller": {"name": "pypd", "kp": 900.0, "kd": 60.0}})
        assert res.status == "ok"
        with pytest.raises(ppcbed.InputError, match="kq"):
            ppcbed.run(E3, set={"controller": {"name": "pypd", "kq": 1.0}})
        sw = ppcbed.sweep(E3, grid={"initial.x1": [0.2, 0.6]}, controllers=["sappc", name], out=tmp_path / "s",
                          progress=False)
        assert list(sw.rows["controller"]) == ["sappc", "sappc", "pypd", "pypd"]
    finally:
        ppcbed.unregister_controller(name)
    assert "pypd" not in ppcbed.controllers()


def test_a_python_controller_in_a_threaded_sweep_gives_the_rows_of_one_thread(tmp_path, pd):
    grid = {"initial.x1": np.linspace(-1, 1, 6)}
    one = ppcbed.sweep(E3, grid=grid, controllers=[pd, "gppc"], threads=1, out=tmp_path / "one", progress=False)
    two = ppcbed.sweep(E3, grid=grid, controllers=[pd, "gppc"], threads=2, out=tmp_path / "two", progress=False)
    assert one.outcome["threads"] == 1 and two.outcome["threads"] == 2
    assert open(one.csv_path).read() == open(two.csv_path).read()
    assert list(two.rows["controller"][:6]) == ["SaturatedPD"] * 6
    assert "SaturatedPD" not in ppcbed.controllers()  # the object's registration ended with the sweep


def test_a_built_in_name_cannot_be_taken():
    with pytest.raises(ValueError, match="built-in"):
        ppcbed.register_controller(SaturatedPD, name="pid")


def test_a_raising_controller_is_a_row_of_its_own_in_a_sweep(tmp_path):
    sw = ppcbed.sweep(E3, grid={"initial.x1": [0.2, 0.6]}, controllers=[Broken(), "gppc"], out=tmp_path / "s",
                      progress=False)
    status = dict(zip(zip(sw.rows["controller"], sw.rows["initial.x1"]), sw.rows["status"]))
    assert status[("broken", 0.2)] == "controller_error" and status[("gppc", 0.2)] == "ok"
    assert "ZeroDivisionError" in sw.rows["message"][0]
    svg = open(next(p for p in sw.heat_maps if p.endswith("heatmap_status.svg"))).read()
    assert "controller_error" in svg


def test_a_python_controller_gets_the_video_plot_and_report_of_a_built_in_one(tmp_path):
    res = ppcbed.run(E3, controller=FunnelPD(), out=tmp_path / "v", video=True, set={"duration": 0.5})
    assert res.status == "ok"
    for name in ("video.mp4", "plot.png", "report.html", "trace.csv"):
        assert (tmp_path / "v" / name).stat().st_size > 0, name
    summary = json.loads((tmp_path / "v" / "summary.json").read_text())
    assert summary["video"]["complete"] and summary["video"]["frames"] == 16
    assert res.trace.rows == 500 and res.trace.roles["P"] == "funnel" and res.trace.units["t"] == "s"
    assert "video.mp4" in (tmp_path / "v" / "report.html").read_text()


def test_sweep_takes_one_controller_by_keyword(tmp_path, pd):
    sw = ppcbed.sweep(E3, grid={"initial.x1": [0.3]}, controller=pd, out=tmp_path / "s", progress=False)
    assert list(sw.rows["controller"]) == ["SaturatedPD"]
    with pytest.raises(TypeError, match="not both"):
        ppcbed.sweep(E3, grid={"initial.x1": [0.3]}, controller=pd, controllers=["gppc"], progress=False)

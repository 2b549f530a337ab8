"""LogWriter: what Python records comes back from read() (write, read, compare), the log
passes `benchlog conform --strict`, and what would break a log raises ValueError naming it."""

import json
import math

import numpy as np
import pandas as pd
import pytest

import benchlog
from conftest import cli


def recorded():
    log = benchlog.LogWriter("python_roundtrip")
    log.set_library("pyplan", "2.1").set_seed(42).set_time_limit(1.5).set_memory_limit(512).set_host("lab")
    log.set_date("2026-12-17 10:00:00").set_total_time(2.5).set_real_format(benchlog.RealFormat.SHORTEST)
    log.set_property("map size", 32).set_property("wall height", 0.25).set_property("robot", "disc").set_property("dynamic", False)
    log.set_setup("a setup\nof two lines").set_cpuinfo("a cpu")
    a = log.add_planner("py_RRT", {"range": 0.1, "goal_bias": 0.05, "name": "rrt"})
    a.declare_progress_property("best cost", benchlog.PropertyType.REAL)
    runs = [
        {"time": 0.125, "solved": True, "iterations": 120, "note": "first", "best cost": 1.5},
        {"time": 1.5, "solved": False, "iterations": 4000, "note": "a, \"quoted\" text", "best cost": math.inf},
        {"time": 0.1 + 0.2, "solved": True, "iterations": 7, "best cost": math.nan},
    ]
    for k, properties in enumerate(runs):
        run = a.add_run(properties)
        run.set_status(benchlog.PlannerStatus.EXACT_SOLUTION if properties["solved"] else benchlog.PlannerStatus.TIMEOUT)
        run.add_progress(0.01 * (k + 1), {"best cost": 3.0, "iterations": np.int64(10)}).add_progress(0.05 * (k + 1), {"best cost": 2.0, "iterations": 20})
    b = log.add_planner("py_PRM")
    b.add_run().set("time", np.float64(0.75)).set({"solved": np.bool_(True)})
    return log, runs


def test_round_trip(tmp):
    writer, runs = recorded()
    path = tmp / "roundtrip.log"
    writer.write(path)
    assert path.read_text() == writer.to_string()
    report = json.loads(cli("conform", "--strict", "--format", "json", path).stdout)
    assert report["pass"], report
    log = benchlog.read(path)
    (experiment,) = log.experiments
    assert experiment.name == "python_roundtrip"
    assert experiment.properties == {"map size": 32, "wall height": 0.25, "robot": "disc", "dynamic": False}
    assert experiment.planners[0]["parameters"] == {"goal_bias": 0.05, "name": "rrt", "range": 0.1}
    frame = log.runs()
    rrt = frame[frame["planner"] == "py_RRT"].reset_index(drop=True)
    for k, properties in enumerate(runs):
        assert rrt["time"][k] == properties["time"]   # SHORTEST: exact doubles
        assert rrt["solved"][k] == properties["solved"]
        assert rrt["iterations"][k] == properties["iterations"]
        expected = properties["best cost"]
        assert rrt["best_cost"][k] == expected or (math.isnan(expected) and math.isnan(rrt["best_cost"][k]))
        assert rrt["status"][k] == ("Exact solution" if properties["solved"] else "Timeout")
    assert rrt["note"].tolist() == ["first", "a, \"quoted\" text", None]
    prm = frame[frame["planner"] == "py_PRM"].reset_index(drop=True)
    assert prm["time"][0] == 0.75 and bool(prm["solved"][0]) and prm["iterations"][0] is pd.NA
    progress = log.progress()
    assert list(progress.columns) == ["experimentid", "experiment", "planner", "run", "time", "best_cost", "iterations"]
    assert progress["run"].tolist() == [0, 0, 1, 1, 2, 2]
    assert progress["best_cost"].tolist() == [3.0, 2.0] * 3
    table = log.experiment_table()
    assert table["version"][0] == "pyplan 2.1" and table["seed"][0] == "42" and table["runcount"][0] == 3
    assert table["setup"][0] == "a setup\nof two lines\n"
    assert benchlog.convert(path, to="log") == path.read_text()


@pytest.mark.parametrize("action, named", [
    (lambda log, p: log.set_property("bad\nname", 1), "bad"),
    (lambda log, p: log.set_property("order", 1), "order"),
    (lambda log, p: log.set_library("two words", "1"), "two words"),
    (lambda log, p: p.add_run({"time": 1.0}).set("time", "soon"), "time"),
    (lambda log, p: p.add_run({"note": "a; b"}), "note"),
    (lambda log, p: p.add_run({"best cost": 1.0, "Best_cost": 2.0}), "best cost"),
    (lambda log, p: p.add_run({"time": 1.0}).add_progress(0.2, {"cost": 1.0}).add_progress(0.1, {"cost": 2.0}), "progress"),
    (lambda log, p: p.add_run({"big": 2 ** 70}), "big"),
    (lambda log, p: p.set_parameter("range = x", 1), "range"),
    (lambda log, p: log.add_planner("."), "."),
    (lambda log, p: p.add_run({"count": 1}).set("count", True), "count"),
])
def test_what_would_break_a_log_is_refused(action, named):
    log = benchlog.LogWriter("refusals")
    planner = log.add_planner("p")
    with pytest.raises(ValueError) as caught:
        action(log, planner)
    assert named in str(caught.value)
    assert "benchlog::" not in str(caught.value)


def test_wrong_python_types_are_type_errors():
    planner = benchlog.LogWriter("types").add_planner("p")
    with pytest.raises(TypeError, match="'path'"):
        planner.add_run({"path": [1, 2]})
    with pytest.raises(TypeError, match="names are str"):
        planner.add_run({1: 2})


def test_to_string_and_write_refuse_an_invalid_log(tmp):
    log = benchlog.LogWriter("enums")
    log.add_planner("p").add_run({"mode": benchlog.EnumIndex(3)})
    with pytest.raises(ValueError, match="mode"):
        log.to_string()
    target = tmp / "never.log"
    with pytest.raises(ValueError):
        log.write(target)
    assert not target.exists()
    log.set_enum("mode", ["a", "b", "c", "d"])
    log.write(target)
    assert benchlog.read(target).runs()["mode"].tolist() == ["d"]


def test_empty_experiment_name_is_refused():
    with pytest.raises(ValueError, match="empty"):
        benchlog.LogWriter("")

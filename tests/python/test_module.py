"""import strm: the listings, one trial, the learner and the planner against the command line."""
import json
import subprocess
import threading
import time

import numpy as np
import pandas as pd
import pytest

import strm
from conftest import strm_cli

# Keys of `strm run --json` that are measured wall times (the rest of a fixed-clock trial repeats).
JSON_WALL_TIME_KEYS = {"update_ms", "initial_roadmap_ms", "learn_ms"}


def test_params_are_the_command_lines():
    listed = strm_cli("params").stdout
    names = [p["name"] for p in strm.params()]
    assert names, "no parameters"
    for p in strm.params():
        assert f"  {p['name']}: " in listed, p["name"]
        assert p["flag"] in strm_cli("run", "--help").stdout
        assert p["defaults"], p["name"]
    n0 = next(p for p in strm.params() if p["name"] == "n0")
    assert n0["kind"] == "integer" and n0["defaults"] == {"nav2d": 1500, "baxter": 1200}


def test_variants_are_the_command_lines():
    listed = strm_cli("variants").stdout
    for v in strm.variants():
        assert v["name"] in listed
        for axis in strm.axes():
            assert v[axis["name"]] in {c["name"] for c in axis["choices"]}
    assert {f["name"] for f in strm.families()} >= {"nav2d", "baxter"}


def test_run_equals_strm_run_json_on_a_fixed_clock_trial(tmp_path):
    # A sequential search (fast's own begins in parallel, whose counts vary from run to run).
    trial = strm.run("nav2d", 3, "fast", clock="fixed", n0=500, search="bidijkstra")
    trace_file = tmp_path / "trace.csv"
    cli = json.loads(strm_cli("run", "--scenario", "nav2d", "--seed", "3", "--variant", "fast",
                              "--clock", "fixed", "--n0", "500", "--search", "bidijkstra",
                              "--json", "--trace", trace_file).stdout)
    assert set(trial) == set(cli)
    for key in set(cli) - JSON_WALL_TIME_KEYS:
        assert trial[key] == cli[key], key
    # The cycles: one row per cycle, as a sweep writes them; the trace: --trace's file.
    assert len(trial.cycles) == cli["cycles"]
    assert int((trial.cycles["found"] == 0).sum()) == cli["no_plan_cycles"]
    assert list(trial.cycles["cycle"]) == list(range(cli["cycles"]))
    pd.testing.assert_frame_equal(trial.trace, pd.read_csv(trace_file))
    no_frames = strm.run("nav2d", 3, "fast", clock="fixed", n0=500, search="bidijkstra",
                         cycles=False, trace=False)
    assert no_frames.cycles is None and no_frames.trace is None
    assert no_frames["roadmap_vertices"] == cli["roadmap_vertices"]


def test_the_quick_start_command():
    """The README's line, as a user would paste it."""
    p = subprocess.run(["/usr/bin/python3", "-c", "import strm; print(strm.run('nav2d', 100000, "
                        "variant='fast')['success'])"], capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() in ("True", "False")


@pytest.mark.parametrize("kwargs,cli_args", [
    (dict(n0=-1), ["--n0", "-1"]),
    (dict(variant="fastest"), ["--variant", "fastest"]),
    (dict(scenario="moon"), ["--scenario", "moon"]),
    (dict(search="fastest"), ["--search", "fastest"]),
    (dict(max_vertices=100), ["--max-vertices", "100"]),
    (dict(guide_vertices="maybe"), ["--guide-vertices", "maybe"]),
])
def test_bad_input_raises_input_error_with_the_cli_message(kwargs, cli_args):
    with pytest.raises(strm.InputError) as e:
        strm.run(**kwargs)
    p = strm_cli("run", *cli_args, check=False)
    assert p.returncode == 2
    assert str(e.value) == p.stderr.strip()
    assert isinstance(e.value, ValueError)


def test_unknown_keyword_is_an_input_error():
    with pytest.raises(strm.InputError, match="unknown parameter 'bogus'"):
        strm.run("nav2d", 1, bogus=1)


def test_the_gil_is_released_while_a_trial_runs():
    done = threading.Event()
    result = {}

    def trial():
        result["t"] = strm.run("nav2d", 3, "fast", clock="fixed", n0=500)
        done.set()

    worker = threading.Thread(target=trial)
    start = time.monotonic()
    worker.start()
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    elapsed = time.monotonic() - start
    assert "success" in result["t"]
    # With the GIL held for the whole trial this thread could not have run at all meanwhile.
    assert elapsed > 0.05 and ticks > 10, (elapsed, ticks)


def test_learn_and_task_model(tmp_path):
    model, report = strm.learn("nav2d", states=12, report=True)
    assert isinstance(model, strm.TaskModel) and model.states == 12
    assert report["iterations"] >= 1 and len(report["mean_durations"]) == 12
    path = tmp_path / "m.json"
    model.save(str(path))
    assert strm.TaskModel.load(str(path)).to_json() == model.to_json()
    # The same model as `strm learn --task nav2d --states 12`.
    cli_model = tmp_path / "cli.json"
    strm_cli("learn", "--task", "nav2d", "--states", "12", "--out", cli_model)
    assert strm.TaskModel.load(str(cli_model)).to_json() == model.to_json()
    # A TaskModel object runs a trial as --model FILE does.
    a = strm.run("nav2d", 3, "fast", clock="fixed", n0=500, model=model, trace=False)
    b = json.loads(strm_cli("run", "--scenario", "nav2d", "--seed", "3", "--variant", "fast",
                            "--clock", "fixed", "--n0", "500", "--model", cli_model,
                            "--json").stdout)
    assert a["states"] == 12 and a["cycles"] == b["cycles"] and a["success"] == b["success"]
    with pytest.raises(strm.InputError, match="unknown learning parameter 'n0'"):
        strm.learn("nav2d", n0=5)
    with pytest.raises(strm.InputError, match="^strm learn: "):
        strm.learn(str(tmp_path / "missing.json"))


def test_learn_from_a_demonstrations_document(tmp_path):
    demos_file = tmp_path / "d.json"
    strm_cli("learn", "--task", "nav2d", "--out", tmp_path / "m.json", "--save-demos", demos_file)
    doc = json.loads(demos_file.read_text())
    from_dict = strm.learn(doc, states=8)
    from_file = strm.learn(str(demos_file), states=8)
    assert from_dict.to_json() == from_file.to_json()


def test_plan_is_the_trials_first_plan_and_cycles_on():
    only_first = strm.plan("nav2d", 1, "fast")
    assert len(only_first) == 1
    # A budget well past what the first cycle took, so that further cycles run on a busy machine.
    plans = strm.plan("nav2d", 1, "fast", budget=3 * only_first[0].time_s + 0.5)
    assert len(plans) >= 2
    # The same generator for the seed: the same plan (fast's parallel search may sum its cost in
    # another order, so to the last bits only).
    assert plans[0].cost == pytest.approx(only_first[0].cost, rel=1e-12)
    assert plans[0].roadmap_vertices == only_first[0].roadmap_vertices
    first = next(p for p in plans if p.found)
    assert first.path.shape[1] == 3  # q0, q1, step
    assert first.path[0, 2] == 0 and np.isfinite(first.objective_cost)
    assert all(b.time_s >= a.time_s for a, b in zip(plans, plans[1:]))
    # Its first plan is the fixed-clock trial's first plan (the same generator for the seed).
    trial = strm.run("nav2d", 1, "fast", clock="fixed", trace=False)
    first_trial_plan = trial.cycles[trial.cycles["found"] == 1].iloc[0]
    assert first_trial_plan["cycle"] == plans.index(first)
    assert first_trial_plan["plan_cost"] == pytest.approx(first.cost, rel=1e-12)

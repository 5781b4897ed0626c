"""starling.plan(): the path as numpy arrays, its terms, feasibility and trace, and the same
numbers as `starling plan` for the same scenario, algorithm, parameters and seed."""

import json

import numpy as np
import pytest

import starling

SYNTHETIC = "configs/scenarios/synthetic-1.yaml"


def cli_plan(cli, tmp_path, scenario, *args):
    out = tmp_path / "plan"
    cli("plan", scenario, "--quiet", "--out", out, *args)
    return json.loads((out / "plan.json").read_text())


def number(value):
    """plan.json writes infinity as null."""
    return float("inf") if value is None else value


def assert_same_plan(plan, expected):
    result = expected["result"]
    assert plan["fitness"] == number(result["fitness"])
    assert plan["feasible"] == result["feasible"]
    if "violation" in result:  # plan.json may not write it; runs.jsonl does (run tests)
        assert plan["violation"] == number(result["violation"])
    assert plan["terms"] == {k: number(v) for k, v in result["terms"].items()}
    assert plan["evaluations"] == result["evaluations"]
    assert plan["iterations"] == result["iterations"]
    assert plan["stop_reason"] == result["stop_reason"]
    assert plan["genotype"].tolist() == expected["genotype"]
    assert plan["decision"].tolist() == expected["decision"]
    assert plan["trace"]["best"].tolist() == [number(b) for b in expected["trace"]["best"]]
    assert plan["trace"]["evaluations"].tolist() == expected["trace"]["evaluations"]
    for key in ("x", "y", "agl", "amsl"):
        assert plan["path"][key].tolist() == [p[key] for p in expected["solution"]["path"]]


def test_plan_returns_arrays_terms_feasibility_and_trace():
    plan = starling.plan(SYNTHETIC, seed=2, iterations=10, population=20)
    path = plan["path"]
    assert set(path) == {"x", "y", "agl", "amsl"}
    n = len(path["x"])
    assert n >= 3 and all(isinstance(path[k], np.ndarray) and path[k].shape == (n,) for k in path)
    assert sorted(plan["terms"]) == ["F1", "F2", "F3", "F4"]
    assert isinstance(plan["feasible"], bool)
    # 20 particles, 10 iterations after the initial population.
    assert plan["evaluations"] == 20 * 11
    assert plan["iterations"] == 10
    best = plan["trace"]["best"]
    assert len(best) == 11 and np.all(np.diff(best) <= 0)  # best-so-far never rises
    assert best[-1] == plan["fitness"]
    assert plan["algorithm"] == "spso" and plan["encoding"] == "spherical-chain"
    assert plan["parameters"]["population"] == 20


def test_default_is_two_hundred_iterations_like_the_cli():
    plan = starling.plan(SYNTHETIC, iterations=None, population=5)
    assert plan["iterations"] == 200


@pytest.mark.parametrize("algorithm,args,kwargs", [
    ("spso", ["--set", "population=30", "--set", "iterations=15"], {"population": 30, "iterations": 15}),
    ("de", ["--set", "population=12", "--set", "evaluations=500", "--encoding", "spherical-chain"],
     {"population": 12, "evaluations": 500, "encoding": "spherical-chain"}),
    # The run's own settings (constraint rule, initial population) reach the run as in the CLI.
    ("spso", ["--set", "population=20", "--set", "iterations=10", "--set", "constraints=deb",
              "--set", "initialization=problem"],
     {"population": 20, "iterations": 10, "constraints": "deb", "initialization": "problem"}),
    ("pso", ["--set", "population=10", "--set", "iterations=5", "--set", "update=asynchronous",
             "--nodes", "8", "--mode", "safe"],
     {"population": 10, "iterations": 5, "update": "asynchronous", "nodes": 8, "mode": "safe"}),
])
def test_same_numbers_as_the_cli(cli, tmp_path, algorithm, args, kwargs):
    expected = cli_plan(cli, tmp_path, SYNTHETIC, "--algorithm", algorithm, "--seed", 7, *args)
    plan = starling.plan(SYNTHETIC, algorithm, seed=7, **kwargs)
    assert_same_plan(plan, expected)


def test_christmas_ref_same_as_the_cli(cli, tmp_path, christmas_dem):
    scenario = "configs/scenarios/christmas-ref.yaml"
    expected = cli_plan(cli, tmp_path, scenario, "--seed", 3, "--set", "population=40",
                        "--set", "iterations=10")
    plan = starling.plan(scenario, seed=3, population=40, iterations=10)
    assert_same_plan(plan, expected)
    assert plan["metadata"]  # what the report draws: terrain, threats, start, goal


def test_seed_changes_the_numbers_and_repeats_them():
    a = starling.plan(SYNTHETIC, seed=1, population=10, iterations=5)
    b = starling.plan(SYNTHETIC, seed=1, population=10, iterations=5)
    c = starling.plan(SYNTHETIC, seed=2, population=10, iterations=5)
    assert a["genotype"].tolist() == b["genotype"].tolist()
    assert a["genotype"].tolist() != c["genotype"].tolist()


def test_ctrl_c_stops_a_long_plan():
    """SIGINT while plan() runs (the GIL released) comes through as KeyboardInterrupt soon."""
    import os
    import signal
    import threading
    import time

    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            # Far more than the test waits for; `seconds` ends it should the signal be missed.
            starling.plan(SYNTHETIC, population=500, iterations=10**6, seconds=30)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 10

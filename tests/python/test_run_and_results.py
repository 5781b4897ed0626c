"""starling.run() writes the results directory `starling run` writes, with the same numbers
whatever the threads; load_results() reads it as dicts or as a pandas DataFrame."""

import json

import pytest

import starling

VOLATILE = {"wall_seconds"}


def experiment(tmp_path, root, name="tiny"):
    scenario = root / "configs/scenarios/synthetic-1.yaml"
    file = tmp_path / f"{name}.yaml"
    file.write_text(f"""name: {name}
seed: 4
runs: 3
termination: {{iterations: 8}}
problems:
  - {{name: uav-path, label: synthetic-1, scenario: {scenario}, nodes: 8}}
  - {{name: sphere, dimension: 6}}
algorithms:
  - {{name: spso, population: 12}}
  - {{name: de, population: 12}}
""")
    return file


def records(directory):
    lines = (directory / "runs.jsonl").read_text().splitlines()
    runs = sorted((json.loads(line) for line in lines), key=lambda r: r["index"])
    return [{k: v for k, v in r.items() if k not in VOLATILE} for r in runs]


def test_run_matches_the_cli_bit_for_bit(cli, tmp_path, root):
    file = experiment(tmp_path, root)
    summary = starling.run(file, out=tmp_path / "py", threads=2)
    assert summary["runs_total"] == 12 and summary["runs_done_now"] == 12
    assert summary["directory"] == str(tmp_path / "py")
    cli("run", file, "--out", tmp_path / "cli", "--threads", 1, "--quiet")
    assert records(tmp_path / "py") == records(tmp_path / "cli")


def test_resume_and_an_existing_directory(tmp_path, root):
    file = experiment(tmp_path, root)
    starling.run(file, out=tmp_path / "r", threads=1)
    with pytest.raises(starling.Error, match="resume|not empty|exists"):
        starling.run(file, out=tmp_path / "r")
    again = starling.run(file, out=tmp_path / "r", resume=True)
    assert again["runs_done_before"] == 12 and again["runs_done_now"] == 0


def test_load_results_as_dicts_and_as_a_frame(tmp_path, root):
    file = experiment(tmp_path, root)
    starling.run(file, out=tmp_path / "d", threads=2)
    runs = starling.load_results(tmp_path / "d")
    assert [r["index"] for r in runs] == list(range(12))
    assert runs == sorted((json.loads(l) for l in (tmp_path / "d/runs.jsonl").read_text()
                           .splitlines()), key=lambda r: r["index"])
    pandas = pytest.importorskip("pandas")
    frame = starling.load_results(tmp_path / "d", frame=True)
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 12
    assert {"problem", "algorithm", "run", "best_fitness", "term_F1"} <= set(frame.columns)
    means = frame.groupby(["problem", "algorithm"])["best_fitness"].mean()
    expected = sum(r["best_fitness"] for r in runs
                   if r["problem"] == "sphere" and r["algorithm"] == "de") / 3
    assert means[("sphere", "de")] == pytest.approx(expected, rel=1e-15)


def test_load_results_errors_name_the_directory(tmp_path):
    with pytest.raises(starling.Error, match=str(tmp_path / "nothing")):
        starling.load_results(tmp_path / "nothing")

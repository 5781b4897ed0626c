"""starling.evaluate(): costs of genotypes given as a numpy array, the same as `starling
evaluate` on the same genotypes."""

import csv
import io

import numpy as np
import pytest

import starling

SYNTHETIC = "configs/scenarios/synthetic-1.yaml"


def test_evaluate_matches_the_cli_and_plan(cli, tmp_path):
    plans = [starling.plan(SYNTHETIC, seed=s, population=10, iterations=3) for s in (1, 2, 3)]
    genotypes = np.array([p["genotype"] for p in plans])
    n = genotypes.shape[1] // 3
    # The CLI's named columns; a genotype holds them point by point (r1, psi1, phi1, r2, ...).
    header = [f"{a}{k}" for k in range(1, n + 1) for a in ("r", "psi", "phi")]
    table = tmp_path / "genotypes.csv"
    with table.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", *header])
        for i, g in enumerate(genotypes):
            w.writerow([f"g{i}", *[repr(float(v)) for v in g]])
    done = cli("evaluate", SYNTHETIC, "--encoding", "spherical-chain", "--genotypes", table)
    rows = list(csv.DictReader(io.StringIO(done.stdout)))

    result = starling.evaluate(SYNTHETIC, "spherical-chain", genotypes)
    assert result["cost"].shape == (3,) and result["decision"].shape == (3, 3 * n)
    for i, row in enumerate(rows):
        assert result["cost"][i] == float(row["cost"])
        assert bool(result["feasible"][i]) == (row["feasible"] == "true")
        for j in range(1, 5):
            assert result["terms"][f"F{j}"][i] == float(row[f"J{j}"])
        # The decision vector holds the waypoints one after another (x, y, z); the CLI's columns
        # are x1..xn, y1..yn, z1..zn.
        by_axis = result["decision"][i].reshape(n, 3).T.ravel()
        assert by_axis.tolist() == [float(row[f"{a}{k}"]) for a in "xyz" for k in range(1, n + 1)]
    # plan() reports the cost of its best genotype: evaluate() finds the same.
    assert result["cost"].tolist() == [p["fitness"] for p in plans]


def test_one_genotype_as_a_vector():
    plan = starling.plan(SYNTHETIC, seed=1, population=10, iterations=2)
    result = starling.evaluate(SYNTHETIC, "spherical-chain", plan["genotype"])
    assert result["cost"].tolist() == [plan["fitness"]]


def test_wrong_width_is_an_error():
    with pytest.raises(starling.Error, match="not 3 per waypoint"):
        starling.evaluate(SYNTHETIC, "spherical-chain", np.zeros((2, 31)))

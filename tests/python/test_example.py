"""examples/python/plan_and_plot.py runs as documented: it plans christmas-ref (the paper's DEM
from ../shared), writes the figure, runs quick.yaml and prints the mean per algorithm."""

import os
import re
import subprocess
import sys

import matplotlib.image


def test_plan_and_plot(root, tmp_path, christmas_dem):
    out = tmp_path / "out"
    done = subprocess.run(
        [sys.executable, str(root / "examples/python/plan_and_plot.py"), "--out", str(out),
         "--iterations", "20", "--threads", "2"],
        capture_output=True, text=True, cwd=tmp_path, env=dict(os.environ), timeout=300)
    assert done.returncode == 0, done.stderr
    assert re.search(r"christmas-ref: cost \d+\.\d+, (feasible|INFEASIBLE)", done.stdout)
    means = dict(re.findall(r"^\s+(\w+)\s+mean best cost (\S+) over 10 runs$", done.stdout,
                            re.MULTILINE))
    assert set(means) == {"spso", "pso"}
    # The printed means are those of the results directory the example wrote.
    import starling
    runs = starling.load_results(out / "quick")
    for algorithm, printed in means.items():
        values = [r["best_fitness"] for r in runs if r["algorithm"] == algorithm]
        assert abs(float(printed) - sum(values) / len(values)) <= 5e-5
    image = matplotlib.image.imread(out / "path.png")
    assert image.shape[0] > 300 and image.shape[1] > 600
    assert image[..., :3].std() > 0.05  # not a blank canvas

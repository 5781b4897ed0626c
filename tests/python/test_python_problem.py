"""A Python problem (starling.Problem) under every registered optimizer and through the
encodings, with evaluate(x) or evaluate_batch(X); exceptions raised by the problem; the GIL
released while an optimizer runs."""

import threading
import time

import numpy as np
import pytest

import starling

ALGORITHMS = sorted(a["name"] for a in starling.list()["algorithms"])
SIZE_PARAMETERS = {"population": 16, "initial_population": 20}


class ShiftedSphere(starling.Problem):
    """Counts every evaluation it is asked for, to check the optimizer's own count."""

    def __init__(self, n=4):
        super().__init__([-5.0] * n, [5.0] * n, name="shifted-sphere")
        self.centre = np.linspace(-1.0, 1.0, n)
        self.calls = 0

    def evaluate(self, x):
        self.calls += 1
        d = x - self.centre
        return float(d @ d)


class BatchSphere(ShiftedSphere):
    def __init__(self, n=4):
        super().__init__(n)
        self.batches = 0
        self.evaluate = None  # batch only

    def evaluate_batch(self, X):
        self.batches += 1
        self.calls += len(X)
        d = X - self.centre
        return np.einsum("ij,ij->i", d, d)


def small(algorithm):
    info = next(a for a in starling.list()["algorithms"] if a["name"] == algorithm)
    names = {p["name"] for p in info["parameters"]}
    return {k: v for k, v in SIZE_PARAMETERS.items() if k in names}


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_every_optimizer_runs_a_python_problem(algorithm):
    problem = ShiftedSphere()
    start_value = float(problem.centre @ problem.centre)  # f at the origin, the box's centre
    # Chained encodings (spso, theta-pso) need an anchor: this problem has none, so those names
    # are run through the cartesian encoding, which every optimizer accepts.
    encoding = "cartesian"
    result = starling.optimize(problem, algorithm, seed=3, encoding=encoding, evaluations=1500,
                               **small(algorithm))
    assert 0 < result["evaluations"] <= 1500
    assert problem.calls >= result["evaluations"]  # + the final evaluation of the best
    x = result["decision"]
    assert np.all(x >= -5.0) and np.all(x <= 5.0)
    # The reported fitness is the problem's value at the reported solution.
    assert result["fitness"] == pytest.approx(float((x - problem.centre) @ (x - problem.centre)),
                                              rel=0, abs=1e-12)
    assert result["fitness"] < start_value  # it optimised something


def test_batch_problem_is_evaluated_in_batches_and_repeats_bit_for_bit():
    a, b = BatchSphere(), BatchSphere()
    ra = starling.optimize(a, "de", seed=5, population=10, iterations=40)
    rb = starling.optimize(b, "de", seed=5, population=10, iterations=40)
    # One call per generation (41), and one for the final evaluation of the best.
    assert a.batches <= 41 + 1 and a.calls >= ra["evaluations"] == 410
    assert ra["genotype"].tolist() == rb["genotype"].tolist()
    assert ra["fitness"] == rb["fitness"] < 0.1


def test_single_and_batch_give_the_same_run():
    single = starling.optimize(ShiftedSphere(), "pso", seed=9, population=8, iterations=15)
    batch = starling.optimize(BatchSphere(), "pso", seed=9, population=8, iterations=15)
    assert single["genotype"].tolist() == batch["genotype"].tolist()


class Chain(starling.Problem):
    """Three points in 3-D from (0,0,0) towards (9,0,0): wants them evenly spaced on the line."""

    def __init__(self):
        super().__init__([-10.0] * 9, [10.0] * 9, anchor=([0.0, 0.0, 0.0], [12.0, 0.0, 0.0]))
        self.wanted = np.array([3.0, 0, 0, 6.0, 0, 0, 9.0, 0, 0])

    def evaluate(self, x):
        return float(np.sum((x - self.wanted) ** 2))


@pytest.mark.parametrize("encoding", ["cartesian", "spherical-chain", "phase-angle"])
def test_encodings_on_a_python_chain(encoding):
    result = starling.optimize(Chain(), "pso", seed=1, encoding=encoding, population=30,
                               iterations=60)
    assert result["encoding"] == encoding
    assert result["fitness"] < 5.0


def test_spso_with_its_own_encoding_on_an_anchored_problem():
    result = starling.optimize(Chain(), "spso", seed=2, population=30, iterations=60)
    assert result["encoding"] == "spherical-chain" and result["fitness"] < 5.0


def test_exception_in_the_problem_comes_through():
    class Failing(ShiftedSphere):
        def evaluate(self, x):
            if self.calls == 7:
                raise ValueError("the objective broke at call 7")
            return super().evaluate(x)

    with pytest.raises(ValueError, match="broke at call 7"):
        starling.optimize(Failing(), "pso", population=5, iterations=5)


def test_bad_return_value_and_bad_box():
    class Text(ShiftedSphere):
        def evaluate(self, x):
            return "cheap"

    with pytest.raises(starling.Error, match="returned 'cheap', not a number"):
        starling.optimize(Text(), "pso", population=5, iterations=1)

    class Short(ShiftedSphere):
        def evaluate_batch(self, X):
            return np.zeros(len(X) - 1)

    with pytest.raises(starling.Error, match="expected 5 numbers, one per row"):
        starling.optimize(Short(), "pso", population=5, iterations=1)

    with pytest.raises(starling.Error, match="lower has 2 values and upper 3"):
        starling.optimize(starling.Problem([0, 0], [1, 1, 1]), "pso", iterations=1)

    class NoObjective(starling.Problem):
        pass

    with pytest.raises(starling.Error, match="define evaluate"):
        starling.optimize(NoObjective([0], [1]), "pso", iterations=1)

    with pytest.raises(starling.Error, match="give a limit"):
        starling.optimize(ShiftedSphere(), "pso")


def test_nan_reads_as_infinity():
    class Nan(ShiftedSphere):
        def evaluate(self, x):
            return float("nan") if x[0] > 0 else super().evaluate(x)

    result = starling.optimize(Nan(), "pso", seed=2, population=10, iterations=10)
    assert result["decision"][0] <= 0


def test_gil_is_released_while_an_optimizer_runs():
    """While plan() runs in a thread, the main thread keeps running Python code: it could not
    if the call held the GIL (a thread inside C code holding it never lets go)."""
    stamps = []
    window = {}

    def worker():
        window["start"] = time.monotonic()
        starling.plan("configs/scenarios/synthetic-1.yaml", population=300, iterations=300)
        window["end"] = time.monotonic()

    t = threading.Thread(target=worker)
    t.start()
    while t.is_alive():
        stamps.append(time.monotonic())
        time.sleep(0.001)
    t.join()
    start, end = window["start"], window["end"]
    margin = 0.2 * (end - start)
    inside = [s for s in stamps if start + margin < s < end - margin]
    assert end - start > 0.05
    # Held, the GIL would leave no stamp at all in the middle of the call; a single one proves
    # the main thread ran meanwhile (more are not required: the machine may be loaded).
    assert len(inside) >= 1


def test_python_problem_in_a_thread_takes_the_gil_back():
    results = []
    t = threading.Thread(target=lambda: results.append(
        starling.optimize(ShiftedSphere(), "pso", seed=4, population=10, iterations=30)))
    t.start()
    busy = 0
    while t.is_alive():
        busy += 1
    t.join()
    expected = starling.optimize(ShiftedSphere(), "pso", seed=4, population=10, iterations=30)
    assert results[0]["genotype"].tolist() == expected["genotype"].tolist()


class Disc(starling.Problem):
    """min x0^2 + x1^2 subject to x0 + x1 >= 1: the optimum is (0.5, 0.5), cost 0.5."""

    def __init__(self):
        super().__init__([-2.0, -2.0], [2.0, 2.0], name="disc")

    def evaluate_constrained(self, x):
        return float(x @ x), max(0.0, 1.0 - x[0] - x[1])


@pytest.mark.parametrize("rule", ["deb", "penalty", "death"])
def test_constrained_python_problem_under_every_rule(rule):
    result = starling.optimize(Disc(), "de", seed=1, population=30, iterations=150,
                               constraints=rule)
    x = result["decision"]
    assert result["feasible"] and result["violation"] == 0.0
    assert x[0] + x[1] >= 1.0 - 1e-12
    assert result["fitness"] == pytest.approx(0.5, abs=1e-3)
    # Without the constraint the same search would go to the origin: it is used.
    class Free(Disc):
        evaluate_constrained = None

        def evaluate(self, x):
            return float(x @ x)

    free = starling.optimize(Free(), "de", seed=1, population=30, iterations=150)
    assert free["fitness"] < 1e-6


def test_constrained_problem_errors():
    class Negative(Disc):
        def evaluate_constrained(self, x):
            return 1.0, -1.0

    with pytest.raises(starling.Error, match="violation -1: expected >= 0"):
        starling.optimize(Negative(), "pso", population=5, iterations=1)

    class Single(Disc):
        def evaluate_constrained(self, x):
            return 1.0

    with pytest.raises(starling.Error, match=r"returned 1\.0: expected \(cost, violation\)"):
        starling.optimize(Single(), "pso", population=5, iterations=1)

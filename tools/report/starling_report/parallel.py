"""Runs the report's figure jobs, in this process or in worker processes, with results that do not
depend on how many workers there are: the values come back in the order of the jobs, the Python
warnings a job raised are re-issued here in that order, and the first job (in that order) that
failed raises its exception here, as if the jobs had run one after the other.

Workers are forked where the platform allows it (Linux): a forked worker starts in a few
milliseconds with matplotlib already imported, the style already applied and the results already
loaded (shared copy-on-write, nothing pickled), and it is safe here because the parent has drawn
no figure yet, uses the headless Agg backend (no GUI event loop, no thread of matplotlib's own),
forks all its workers before the pool starts its own thread, and holds no lock that a worker
would need (numpy's BLAS threads are fork-aware). Elsewhere (macOS, Windows) workers are spawned: a
fresh interpreter that imports the package and receives the shared state pickled once."""
import multiprocessing
import os
import pickle
import sys
import traceback
import warnings
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field


def usable_cores():
    """The cores this process may run on (its affinity mask where the OS has one)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def default_start_method():
    if sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods():
        return "fork"
    return "spawn"


@dataclass
class Job:
    """function(*args) in a worker; function and args must pickle (module-level functions,
    functools.partial of them, plain data) so that spawned workers can run it too. An argument
    Shared(name) stands for run_jobs' shared[name], which is not pickled for each job. cost:
    roughly how long it takes, relative to the others; the costly jobs are started first, so
    that no worker is left with a long one at the end while the others wait."""
    function: object
    args: tuple = ()
    cost: float = 1.0


@dataclass(frozen=True)
class Shared:
    name: str


@dataclass
class _Outcome:
    value: object = None
    warnings: list = field(default_factory=list)  # (message, category, filename, lineno)
    error: BaseException = None
    error_trace: str = ""


class WorkerTraceback(Exception):
    """The traceback of an exception raised in a worker process (chained as its __cause__)."""

    def __str__(self):
        return self.args[0]


_shared = {}  # the objects the jobs' Shared arguments name, in this process
_in_worker = False


def _start_worker(initialiser, shared):
    global _shared, _in_worker
    _shared = shared
    _in_worker = True
    if initialiser is not None:
        initialiser()


def _run(job):
    """Runs one job, recording its warnings instead of printing them and catching its error,
    so that the caller can replay both in job order."""
    outcome = _Outcome()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")  # the caller's filters decide what is shown
        try:
            args = [_shared[a.name] if isinstance(a, Shared) else a for a in job.args]
            outcome.value = job.function(*args)
        except Exception as error:  # replayed by run_jobs in the caller
            outcome.error = error
            outcome.error_trace = traceback.format_exc()
            if _in_worker and not _pickles(error):  # sent back as its type's name and message
                outcome.error = RuntimeError(f"{type(error).__name__}: {error}")
    outcome.warnings = [(str(w.message), w.category, w.filename, w.lineno) for w in caught]
    return outcome


def _pickles(error):
    try:
        pickle.loads(pickle.dumps(error))
    except Exception:
        return False
    return True


def _replay(outcome, registry):
    for message, category, filename, lineno in outcome.warnings:
        warnings.warn_explicit(message, category, filename, lineno, registry=registry)


def run_jobs(jobs, workers=1, shared=None, on_done=None, initialiser=None, start_method=None,
             meanwhile=None):
    """Runs the jobs with up to `workers` processes (1: here, one after the other) and returns
    their values in job order. shared: name -> object for the jobs' Shared arguments (given to
    each worker once: inherited when forked, pickled when spawned). on_done(index, value) is
    called in job order as soon as a job and all the jobs before it are done (the report logs
    its files there). initialiser() runs first in each worker. The first failed job's exception
    is raised here and the jobs not yet started are cancelled. meanwhile(), when given, runs in
    this process while the workers draw, with its warnings and its error (raised only if no job
    failed) replayed after the jobs', as if it had run after them."""
    global _shared
    shared = dict(shared or {})
    registry = {}  # one "default" warning registry for all jobs, as in a single process
    values = []

    def take(index, outcome, remote):
        _replay(outcome, registry)
        if outcome.error is not None:
            if remote:
                raise outcome.error from WorkerTraceback(outcome.error_trace)
            raise outcome.error
        if index is None:  # meanwhile's
            return
        values.append(outcome.value)
        if on_done is not None:
            on_done(index, outcome.value)

    def take_meanwhile(outcome):
        if outcome is not None:
            take(None, outcome, remote=False)

    side_job = Job(meanwhile) if meanwhile is not None else None
    workers = max(1, min(int(workers), len(jobs)))
    if workers == 1:
        side = _run(side_job) if side_job else None
        saved, _shared = _shared, shared
        try:
            for index, job in enumerate(jobs):
                take(index, _run(job), remote=False)
        finally:
            _shared = saved
        take_meanwhile(side)
        return values
    context = multiprocessing.get_context(start_method or default_start_method())
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context,
                               initializer=_start_worker, initargs=(initialiser, shared))
    try:
        futures = {}
        for index in sorted(range(len(jobs)), key=lambda k: -jobs[k].cost):  # stable
            futures[index] = pool.submit(_run, jobs[index])
        side = _run(side_job) if side_job else None
        for index in range(len(jobs)):
            take(index, futures[index].result(), remote=True)
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    take_meanwhile(side)
    return values

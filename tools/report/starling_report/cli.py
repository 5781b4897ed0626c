"""Command line: `starling report DIR [--out REPORT_DIR]`.

Exit status: 0 report written (also for a partial experiment, which is said on stderr and on the
page), 1 nothing to report or the report could not be written, 2 bad command line, 3 a Python
dependency is missing (see dependencies.py)."""
import argparse
import os
import sys
import traceback

from .parallel import usable_cores
from .results import ReportError, load_results
from .starling_stats import starling_stats_markdown

PROGRAM = "starling report"


def _jobs(text):
    """--jobs N: a whole number of worker processes, at least 1."""
    value = int(text) if text.strip().isdigit() else 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be a whole number of processes, 1 or more (1: "
                                         f"draw the figures one after the other), got {text!r}")
    return value


def _parser():
    parser = argparse.ArgumentParser(
        prog=PROGRAM,
        description="Figures (PNG and PDF) and an HTML/Markdown report from a results directory "
                    "written by `starling run`: convergence curves, boxplots, statistics tables "
                    "in the paper's layout and, for UAV paths, top, 3D and side views.",
        epilog="The report is DIR/report/index.html (open it in a browser) and "
               "DIR/report/README.md. See docs/report.md.")
    parser.add_argument("directory", metavar="DIR", help="the results directory")
    parser.add_argument("--out", "-o", metavar="REPORT_DIR",
                        help="write the report here instead of DIR/report")
    parser.add_argument("--stats", choices=("auto", "starling", "python"), default="auto",
                        help="statistics tables from `starling stats` (starling), from the "
                             "report's own code (python), or the first that works (auto, the "
                             "default)")
    parser.add_argument("--jobs", "-j", metavar="N", type=_jobs, default=None,
                        help="draw the figures in N worker processes (default: one per usable "
                             f"core, here {usable_cores()}; 1: one after the other in this "
                             "process); the report is the same for every N")
    parser.add_argument("--quiet", "-q", action="store_true",
                        help="print only warnings, errors and the path of index.html")
    return parser


def _say(message):
    sys.stderr.write(f"{PROGRAM}: {message}\n")


def main(argv):
    args = _parser().parse_args(argv)
    try:
        results = load_results(args.directory)
    except ReportError as e:
        _say(str(e))
        return 1
    if args.stats == "starling":
        _, why_not = starling_stats_markdown(results.directory)
        if why_not:
            _say(f"--stats starling: {why_not}")
            return 1
    for warning in results.warnings:
        _say(f"warning: {warning}")
    if results.partial:
        _say(f"warning: {results.partial_description()} The report covers the finished runs.")
        for cell in results.missing[:20]:
            _say(f"  missing: {cell.describe()}")
        if len(results.missing) > 20:
            _say(f"  ... and {len(results.missing) - 20} more cells with missing runs")
    report_dir = args.out or os.path.join(results.directory, "report")
    try:
        os.makedirs(report_dir, exist_ok=True)
    except OSError as e:
        _say(f"{report_dir}: cannot create the report directory: {e.strerror}")
        return 1
    # Imported only now: matplotlib and scipy take a while, and the error cases need neither.
    from .report import build_report
    from .style import apply_style

    apply_style()
    log = (lambda message: None) if args.quiet else (lambda message: sys.stderr.write(message + "\n"))
    try:
        index, report = build_report(results, report_dir, args.stats, log,
                                     jobs=args.jobs or usable_cores())
    except OSError as e:
        _say(f"cannot write the report into {report_dir}: {e}")
        return 1
    except Exception as e:  # a bug: say so plainly, with the traceback on request
        _say(f"internal error while writing the report: {type(e).__name__}: {e}")
        if os.environ.get("STARLING_REPORT_DEBUG"):
            traceback.print_exc()
        else:
            _say("set STARLING_REPORT_DEBUG=1 for the traceback")
        return 1
    for notice in report.notices:
        _say(f"warning: {notice}")
    print(os.path.abspath(index))
    return 0

# `python3 tools/report DIR [--out REPORT_DIR]`: the report generator behind `starling report`.
# The dependency check comes before any other import so that a missing matplotlib or numpy gives
# a clear message instead of a traceback.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from starling_report.dependencies import require_dependencies  # noqa: E402

# Guarded: a worker process that is spawned (not forked) imports this file again as __mp_main__.
if __name__ == "__main__":
    require_dependencies()

    from starling_report.cli import main

    sys.exit(main(sys.argv[1:]))

"""Runs one pytest file for ctest. Without pytest (Debian's python3-pytest) the test is skipped
(exit 77, ctest's SKIP_RETURN_CODE), except under CI=true where that is a failure. pytest's exit
status 5 (no test collected: a broken file or a wrong name) is a failure, never a pass."""

import os
import sys

try:
    import pytest
except ImportError:
    print("SKIPPED: pytest is not installed (apt-get install python3-pytest)", file=sys.stderr)
    sys.exit(1 if os.environ.get("CI") == "true" else 77)

status = pytest.main(["-q", "-p", "no:cacheprovider", "-rs", *sys.argv[1:]])
if status == pytest.ExitCode.NO_TESTS_COLLECTED:
    print(f"run_pytest: no test collected from {sys.argv[1:]}", file=sys.stderr)
    sys.exit(1)
sys.exit(int(status))

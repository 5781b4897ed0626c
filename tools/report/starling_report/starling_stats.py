"""The statistics tables from `starling stats DIR --format markdown` (the C++ implementation),
when the report runs under `starling report` (which sets STARLING_EXECUTABLE) and that command
works. Otherwise the report computes its own tables (statistics.py)."""
import os
import subprocess

TIMEOUT_SECONDS = 600


def starling_stats_markdown(directory):
    """(markdown, '') on success, or (None, why not)."""
    executable = os.environ.get("STARLING_EXECUTABLE", "")
    if not executable:
        return None, "STARLING_EXECUTABLE is not set (the report was not started by `starling report`)"
    if not os.access(executable, os.X_OK):
        return None, f"{executable} is not an executable file"
    command = [executable, "stats", directory, "--format", "markdown"]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT_SECONDS,
                              stdin=subprocess.DEVNULL)
    except (OSError, subprocess.SubprocessError) as e:
        return None, f"`starling stats` could not be run: {e}"
    if done.returncode != 0:
        lines = [line for line in done.stderr.strip().splitlines() if line.strip()]
        reason = lines[-1] if lines else "no message"
        return None, f"`starling stats` failed (exit {done.returncode}: {reason})"
    text = done.stdout.strip()
    if "|" not in text:
        return None, "`starling stats` printed no Markdown table"
    return text, ""

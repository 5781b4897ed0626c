"""What the source checks of tests/framework (check_layers.py, check_portable_math.py) share:
walking a folder's sources and reporting. Imported from the scripts' own directory."""
import pathlib
import sys


def source_files(root: pathlib.Path, folder: str, suffixes):
    """The files under root/folder with one of the suffixes, in a stable order."""
    for path in sorted((root / folder).rglob("*")):
        if path.suffix in suffixes:
            yield path


def finish(wrong, checked: int, minimum: int, root: pathlib.Path, what: str):
    """Prints each finding and exits 1 if there is one; 2 when fewer than `minimum` files were
    found (a wrong source folder would otherwise pass)."""
    if checked < minimum:
        print(f"only {checked} files found under {root}: wrong source folder?")
        sys.exit(2)
    for line in wrong:
        print(line)
    print(f"{checked} files checked, {len(wrong)} {what}")
    sys.exit(1 if wrong else 0)

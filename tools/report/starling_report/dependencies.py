"""Checks that Debian's numpy, matplotlib and scipy are importable before anything uses them."""
import importlib.util
import sys

# Python module -> Debian package that provides it for /usr/bin/python3.
# scipy gives the paired t-test of the statistics tables.
REQUIRED = [("numpy", "python3-numpy"), ("matplotlib", "python3-matplotlib"),
            ("scipy", "python3-scipy")]

EXIT_MISSING_DEPENDENCY = 3


def missing_modules(modules):
    # find_spec looks for the module without importing it (matplotlib and scipy take a while).
    return [(module, package) for module, package in modules
            if importlib.util.find_spec(module) is None]


def require_dependencies():
    """Exits with a message naming the Debian packages to install when a required module is absent."""
    missing = missing_modules(REQUIRED)
    if not missing:
        return
    names = ", ".join(module for module, _ in missing)
    packages = " ".join(package for _, package in missing)
    sys.stderr.write(
        f"starling report: {names} not found for {sys.executable}.\n"
        f"  Install the Debian packages: sudo apt-get install {packages}\n"
        f"  (or run tools/install-deps.sh, which installs everything starling needs)\n")
    sys.exit(EXIT_MISSING_DEPENDENCY)

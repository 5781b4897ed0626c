"""`cmake --install` puts the package into PREFIX/lib/python3.X/dist-packages, where it imports,
finds the built-in plugins of PREFIX (not the build tree's) and plans the same path."""

import os
import subprocess
import sys

import pytest

import starling


def test_installed_package_imports_and_plans(tmp_path, root):
    build = os.environ.get("STARLING_BINARY_DIR")
    cmake = os.environ.get("STARLING_CMAKE", "cmake")
    if not build:
        pytest.fail("STARLING_BINARY_DIR must name the build tree (ctest sets it)")
    prefix = tmp_path / "prefix"
    done = subprocess.run([cmake, "--install", build, "--prefix", str(prefix)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / \
        "dist-packages"
    script = ("import json, starling; p = starling.plan(%r, seed=5, population=20, "
              "iterations=10); print(json.dumps({'file': starling.__file__, 'plugins': "
              "starling.plugins(), 'genotype': p['genotype'].tolist()}))"
              % str(root / "configs/scenarios/synthetic-1.yaml"))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "STARLING_PLUGIN_PATH")}
    env["PYTHONPATH"] = str(site)
    ran = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         env=env, cwd=tmp_path)
    assert ran.returncode == 0, ran.stderr
    import json
    installed = json.loads(ran.stdout)
    assert installed["file"].startswith(str(site))
    assert installed["plugins"] and all(p.startswith(str(prefix)) for p in installed["plugins"])
    here = starling.plan(root / "configs/scenarios/synthetic-1.yaml", seed=5, population=20,
                         iterations=10)
    assert installed["genotype"] == here["genotype"].tolist()

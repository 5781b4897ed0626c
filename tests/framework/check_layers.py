#!/usr/bin/python3
"""The layers of docs/architecture.md, checked on the sources: each folder includes only the
layers above it. Prints every include that points the wrong way and exits 1 if there is one.

    check_layers.py SOURCE_DIR
"""
import pathlib
import re
import sys

from source_checks import finish, source_files

root = pathlib.Path(sys.argv[1])
include = re.compile(r'^\s*#\s*include\s+[<"](starling/[^">]+)[">]', re.M)

# folder (relative to the root) -> header prefixes it must not include
forbidden = {
    "framework/include/starling/core": ["starling/experiment/", "starling/analysis/"],
    "framework/src/core": ["starling/experiment/", "starling/analysis/"],
    "framework/include/starling/experiment": ["starling/analysis/"],
    "framework/src/experiment": ["starling/analysis/"],
}
# Nothing in framework/ names an algorithm, a problem or a plugin.
outside_framework = ["starling/algorithms/", "starling/problems/", "starling/path_planning/",
                     "starling/pagmo/"]
for folder in ["framework/include", "framework/src", "framework/mpi"]:
    forbidden.setdefault(folder, []).extend(outside_framework)
# algorithms/ and problems/ know only the framework.
for folder in ["algorithms", "problems"]:
    forbidden[folder] = ["starling/path_planning/", "starling/pagmo/"]
forbidden["algorithms"].append("starling/problems/")
forbidden["problems"].append("starling/algorithms/")

wrong = []
checked = 0
for folder, prefixes in forbidden.items():
    for path in source_files(root, folder, (".hpp", ".cpp", ".in")):
        checked += 1
        for name in include.findall(path.read_text(errors="replace")):
            if any(name.startswith(p) for p in prefixes):
                wrong.append(f"{path.relative_to(root)}: includes {name}")
finish(wrong, checked, 50, root, "includes against the layers")

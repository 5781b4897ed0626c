#!/usr/bin/python3
"""Fails when code whose results feed a run calls <cmath>'s transcendental functions.

glibc picks variants of sin, cos, exp, log, pow, atan2 ... by processor (with or without FMA),
and they differ in the last bit; starling's runs are the same bits on every x86-64 machine only
because such code calls starling::vector_math's (SLEEF's portable functions) instead
(docs/performance.md, "The same numbers on other machines"). sqrt and hypot are fine: glibc does
not vary them. Output-only code (mission files, reports) is not checked.

    /usr/bin/python3 tests/framework/check_portable_math.py SOURCE_DIR
"""
import pathlib
import re
import sys

from source_checks import finish, source_files

root = pathlib.Path(sys.argv[1])
FOLDERS = ["framework/src/core", "algorithms/src", "problems/src",
           "plugins/path_planning/src/cost", "plugins/path_planning/src/problem",
           "plugins/path_planning/src/scenario", "plugins/path_planning/src/terrain"]
CALL = re.compile(r"\bstd::(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|"
                  r"log|log2|log10|log1p|pow|cbrt|sincos)\s*\(")
wrong, checked = [], 0
for folder in FOLDERS:
    for path in source_files(root, folder, (".cpp", ".hpp")):
        checked += 1
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            code = line.split("//", 1)[0]
            match = CALL.search(code)
            if match:
                wrong.append(f"{path.relative_to(root)}:{number}: std::{match.group(1)}: "
                             f"use starling::vector_math::{match.group(1)} (the same bits on "
                             f"every machine)")
finish(wrong, checked, 20, root, "calls of glibc's varying functions")

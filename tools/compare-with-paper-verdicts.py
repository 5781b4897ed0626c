#!/usr/bin/python3
"""Counts, cell by cell, where a reproduced table's t-test verdicts agree with the paper's.

    /usr/bin/python3 tools/compare-with-paper-verdicts.py TABLE N.md
        TABLE: 1, 2 or 3 (Phung & Ha 2021); N.md: `starling stats DIR --table paper` output

Prints, per scenario and algorithm, the paper's verdict and ours (D+ / D- / N), then the number
of agreeing cells. Rows are matched in order (christmas-1 ... christmas-8 to scenarios 1 ... 8),
algorithm columns in the paper's order after SPSO.
"""
import sys

# The paper's verdicts against SPSO, scenarios 1..8, in its column order.
PAPER = {
    "1": {"PSO": "N D+ D+ D+ N D+ D+ D+", "theta-PSO": "N D+ D+ D+ D+ D+ N D+",
          "QPSO": "D+ D+ D+ D+ D+ D+ D+ D+"},
    "2": {"PSO": "N N D+ D+ D+ D+ N D+", "theta-PSO": "N N N D+ D+ N D+ D+",
          "QPSO": "D+ D+ D+ D+ D+ D+ D+ D+"},
    "3": {"GA": "N D+ D+ D+ D+ D+ D+ D+", "DE": "D+ D+ D+ D+ D+ D+ D- D+",
          "ABC": "D+ D+ D+ D+ D+ D+ D+ D+"},
}


def our_verdicts(path):
    rows = []
    for line in open(path, encoding="utf-8"):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 4 or not cells[0] or cells[0] in ("Scenario", "problem") or cells[0].startswith(":"):
            continue
        # Scenario, then (Mean, Std, verdict) per algorithm; the first algorithm is the reference.
        rows.append([cells[i] for i in range(6, len(cells), 3)])
    return rows


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in PAPER:
        print(__doc__, file=sys.stderr)
        return 2
    paper = PAPER[sys.argv[1]]
    ours = our_verdicts(sys.argv[2])
    if len(ours) != 8:
        print(f"{sys.argv[2]}: expected 8 scenario rows, found {len(ours)}", file=sys.stderr)
        return 2
    agree = total = 0
    names = list(paper)
    print("| scenario | " + " | ".join(f"{n} paper / ours" for n in names) + " |")
    print("|---|" + "---|" * len(names))
    for s in range(8):
        cells = []
        for k, name in enumerate(names):
            theirs = paper[name].split()[s]
            mine = ours[s][k] if k < len(ours[s]) else "?"
            total += 1
            agree += theirs == mine
            cells.append(f"{theirs} / {mine}" + ("" if theirs == mine else " ✗"))
        print(f"| {s + 1} | " + " | ".join(cells) + " |")
    print(f"\nverdicts agreeing with the paper: {agree} of {total}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

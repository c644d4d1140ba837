#!/usr/bin/env python3
"""Check that a change left the shipped results bitwise identical.

Two steps, each rerunnable:

  tools/golden_compare.py run BIN DIR
      runs `BIN reproduce --no-noise --out DIR/repro` and the fixed sweep
      `BIN sweep --scenarios analog-101,corridor-lead24 --sigma 0,0.75
      --phase 0,3 --seeds 2 --quiet --out DIR/sweep`
      (DIR must not exist yet or be empty).

  tools/golden_compare.py compare GOLD AFTER
      compares, byte for byte per field, the tables of two such runs:
      repro/runs.csv (columns solve_time_* excluded), every
      repro/runs/*/timeseries.csv, repro/runs/*/crossings.csv,
      repro/runs/*/updates.csv (solve_time_s excluded) and sweep/sweep.csv
      (solve_time_* and wall_s excluded). Exits 1 on the first difference
      of each file (naming file, row and column) and 0 when all match.

Typical use: build main's binary, copy it aside, `run` it into
/tmp/gold, build the change, `run` into /tmp/after, `compare`.
"""

import csv
import subprocess
import sys
from pathlib import Path


def timing(column: str) -> bool:
    """Columns that measure wall time, which no change is expected to keep."""
    return column.startswith("solve_time") or column == "wall_s"


def read(path: Path):
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return [], []
    return rows[0], rows[1:]


def compare_csv(gold: Path, after: Path) -> list[str]:
    """Differences between two CSV files, timing columns aside (each value
    compared as text, so 0.1 and 0.10000000000000001 differ)."""
    if not after.exists():
        return [f"{after}: missing"]
    gh, grows = read(gold)
    ah, arows = read(after)
    if gh != ah:
        return [f"{after}: header differs:\n  gold  {gh}\n  after {ah}"]
    keep = [i for i, c in enumerate(gh) if not timing(c)]
    if len(grows) != len(arows):
        return [f"{after}: {len(arows)} rows, gold has {len(grows)}"]
    for r, (g, a) in enumerate(zip(grows, arows), start=2):
        for i in keep:
            gv = g[i] if i < len(g) else None
            av = a[i] if i < len(a) else None
            if gv != av:
                return [f"{after}: line {r}, column {gh[i]}: gold {gv!r}, after {av!r}"]
    return []


def compare(gold: Path, after: Path) -> int:
    pairs = [gold / "repro" / "runs.csv", gold / "sweep" / "sweep.csv"]
    for run in sorted((gold / "repro" / "runs").iterdir()):
        for name in ("timeseries.csv", "crossings.csv", "updates.csv"):
            if (run / name).exists():
                pairs.append(run / name)
    problems = []
    for g in pairs:
        a = after / g.relative_to(gold)
        problems += compare_csv(g, a)
    for p in problems:
        print("DIFF", p)
    print(f"{len(pairs)} tables compared, {len(problems)} differ")
    return 1 if problems else 0


def run(binary: str, out: Path) -> int:
    out.mkdir(parents=True, exist_ok=True)
    cmds = [
        [binary, "reproduce", "--no-noise", "--out", str(out / "repro")],
        [binary, "sweep", "--scenarios", "analog-101,corridor-lead24",
         "--sigma", "0,0.75", "--phase", "0,3", "--seeds", "2", "--quiet",
         "--out", str(out / "sweep")],
    ]
    for c in cmds:
        print("+", " ".join(c), flush=True)
        status = subprocess.run(c).returncode
        if status != 0:
            return status
    return 0


def main(argv: list[str]) -> int:
    if len(argv) == 4 and argv[1] == "run":
        return run(argv[2], Path(argv[3]))
    if len(argv) == 4 and argv[1] == "compare":
        return compare(Path(argv[2]), Path(argv[3]))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))

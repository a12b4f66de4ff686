#!/usr/bin/env python3
"""The per-file table of TESTING.md from the outcomes of `.ci/mutants.sh --full`.

usage: python3 .ci/mutants_table.py [OUT_DIR] [EQUIVALENT_COUNT]
OUT_DIR defaults to target/mutants-out (one GROUP/mutants.out/outcomes.json per group).
Kill rate = (caught + timeout) / (caught + timeout + missed - equivalent), with its 95 %
Wilson score interval; unviable mutants (they do not compile) are not counted.
"""
import json
import math
import pathlib
import sys
from collections import defaultdict

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "target/mutants-out")
equivalent = int(sys.argv[2]) if len(sys.argv) > 2 else 0
sample = set((out / "sample.txt").read_text().splitlines()) if (out / "sample.txt").exists() else None
kinds = {"CaughtMutant": "caught", "MissedMutant": "missed", "Unviable": "unviable", "Timeout": "timeout"}
rows = defaultdict(lambda: defaultdict(int))
extra = 0
for f in sorted(out.glob("*/mutants.out/outcomes.json")):
    if f.parts[-3] == "smoke":
        continue
    for o in json.loads(f.read_text())["outcomes"]:
        sc = o["scenario"]
        if not isinstance(sc, dict):
            continue  # the baseline
        name = sc["Mutant"]["name"]
        if sample is not None and name not in sample:
            extra += 1  # cargo-mutants 27.1 runs "delete field" mutants whatever --re says
            continue
        rows[sc["Mutant"]["file"]][kinds.get(o["summary"], o["summary"])] += 1


def wilson(k, n, z=1.959964):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (c - h, c + h)


cols = ["caught", "missed", "timeout", "unviable"]
print("| file | " + " | ".join(cols) + " |")
print("|---|" + "---:|" * len(cols))
tot = defaultdict(int)
for f in sorted(rows):
    print(f"| `{f}` | " + " | ".join(str(rows[f][c]) for c in cols) + " |")
    for c in cols:
        tot[c] += rows[f][c]
print("| **all** | " + " | ".join(f"**{tot[c]}**" for c in cols) + " |")
k = tot["caught"] + tot["timeout"]
n = k + tot["missed"] - equivalent
lo, hi = wilson(k, n)
print(f"\nrun: {sum(tot.values())} sampled mutants; kill rate {k}/{n} = {100 * k / n:.1f} % "
      f"(95 % Wilson interval {100 * lo:.1f}-{100 * hi:.1f} %), {equivalent} equivalent excluded"
      + (f"; {extra} unsampled 'delete field' mutants left out" if extra else ""))

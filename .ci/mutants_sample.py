#!/usr/bin/env python3
"""Draws the seeded, file-stratified mutant sample of TESTING.md.

Input: the JSON of `cargo mutants --list --json` (stdin). Output (stdout): one mutant per line,
exactly as cargo-mutants names it, sorted by file. Each file gets a share of the sample
proportional to its mutant count (largest-remainder rounding), at least MIN_PER_FILE (or all of
its mutants if it has fewer); the mutants of a file are chosen by `random.Random(SEED)`
shuffling the file's mutants sorted by name, so the same list and seed give the same sample.

usage: cargo mutants --list --json ... | python3 .ci/mutants_sample.py SIZE [SEED]
"""
import json
import random
import sys
from collections import defaultdict

MIN_PER_FILE = 4


def name(m):
    # cargo-mutants' own one-line name: "file:line:col: replace ... with ..."
    return m["name"] if "name" in m else m


def main():
    size = int(sys.argv[1])
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 13
    mutants = json.load(sys.stdin)
    by_file = defaultdict(list)
    for m in mutants:
        by_file[m["file"]].append(name(m))
    total = sum(len(v) for v in by_file.values())
    quota = {}
    remainders = []
    for f, ms in by_file.items():
        exact = size * len(ms) / total
        quota[f] = min(len(ms), max(MIN_PER_FILE, int(exact)))
        remainders.append((exact - int(exact), f))
    # Largest remainder first until the sample reaches its size (or every mutant is in).
    for _, f in sorted(remainders, reverse=True):
        if sum(quota.values()) >= size:
            break
        if quota[f] < len(by_file[f]):
            quota[f] += 1
    rng = random.Random(seed)
    for f in sorted(by_file):
        ms = sorted(by_file[f])
        rng.shuffle(ms)
        for n in sorted(ms[: quota[f]]):
            print(n)


if __name__ == "__main__":
    main()

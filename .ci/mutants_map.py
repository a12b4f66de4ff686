#!/usr/bin/env python3
"""Maps mutant names listed at one commit onto the names of the same mutants at another.

A cargo-mutants name is "file:line:col: replace … with … in function"; edits elsewhere in a
file move the line and column. This keys each mutant by (file, the text after "line:col:")
and its rank among the mutants with the same key, and looks that up in the newer listing.
Names whose key no longer exists (or has fewer occurrences) are reported on stderr.

usage: python3 .ci/mutants_map.py OLD_LISTING NEW_LISTING < OLD_NAMES > NEW_NAMES
(listings: `cargo mutants --list` output over the same files at each commit)
"""
import collections
import sys


def key(name):
    file, _line, _col, rest = name.split(":", 3)
    return file, rest.strip()


def main():
    old = [l.rstrip("\n") for l in open(sys.argv[1]) if l.strip()]
    new = [l.rstrip("\n") for l in open(sys.argv[2]) if l.strip()]
    rank, seen = {}, collections.Counter()
    for name in old:
        k = key(name)
        rank[name] = (k, seen[k])
        seen[k] += 1
    by_key = collections.defaultdict(list)
    for name in new:
        by_key[key(name)].append(name)
    for line in sys.stdin:
        name = line.rstrip("\n")
        if not name.strip():
            continue
        if name not in rank:
            print(f"not in the old listing: {name}", file=sys.stderr)
            continue
        k, i = rank[name]
        if i < len(by_key[k]):
            print(by_key[k][i])
        else:
            print(f"gone: {name}", file=sys.stderr)


if __name__ == "__main__":
    main()

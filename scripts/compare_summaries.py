#!/usr/bin/env python3
"""Compare every summary.json of two output folders (e.g. a run before and after a change).

Usage: compare_summaries.py OLD_DIR NEW_DIR [--ignore KEY ...] [--tolerance REL]

Every number in OLD must be in NEW at the same place with the same value (bit for bit by
default; --tolerance allows a relative difference), every string and boolean the same.
Keys listed with --ignore (default: seconds) are skipped wherever they appear. Keys only in
NEW are listed as additions, not failures. Exit status 0 when nothing differs, 1 otherwise.
"""
import argparse
import json
import math
import os
import sys


def walk(old, new, path, ignore, tol, problems, additions):
    if isinstance(old, dict):
        if not isinstance(new, dict):
            problems.append(f"{path}: object became {type(new).__name__}")
            return
        for key in old:
            if key in ignore:
                continue
            if key not in new:
                problems.append(f"{path}.{key}: missing")
                continue
            walk(old[key], new[key], f"{path}.{key}", ignore, tol, problems, additions)
        for key in new:
            if key not in old and key not in ignore:
                additions.append(f"{path}.{key}")
    elif isinstance(old, list):
        if not isinstance(new, list) or len(old) != len(new):
            problems.append(f"{path}: list of {len(old)} became {len(new) if isinstance(new, list) else type(new).__name__}")
            return
        for i, (a, b) in enumerate(zip(old, new)):
            walk(a, b, f"{path}[{i}]", ignore, tol, problems, additions)
    elif isinstance(old, bool) or isinstance(old, str) or old is None:
        if old != new:
            problems.append(f"{path}: {old!r} became {new!r}")
    else:  # a number
        if isinstance(new, bool) or not isinstance(new, (int, float)):
            problems.append(f"{path}: {old!r} became {new!r}")
        elif old != new and not (tol > 0 and math.isclose(old, new, rel_tol=tol, abs_tol=0.0)):
            problems.append(f"{path}: {old!r} became {new!r}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--ignore", nargs="*", default=["seconds"])
    parser.add_argument("--tolerance", type=float, default=0.0)
    args = parser.parse_args()
    failed = False
    compared = 0
    for root, _, files in os.walk(args.old):
        if "summary.json" not in files or ".checkpoint" in root:
            continue
        relative = os.path.relpath(os.path.join(root, "summary.json"), args.old)
        other = os.path.join(args.new, relative)
        if not os.path.exists(other):
            print(f"{relative}: missing in {args.new}")
            failed = True
            continue
        with open(os.path.join(root, "summary.json")) as f:
            old = json.load(f)
        with open(other) as f:
            new = json.load(f)
        problems, additions = [], []
        walk(old, new, "", set(args.ignore), args.tolerance, problems, additions)
        compared += 1
        for p in problems:
            print(f"{relative}{p}")
        for a in additions:
            print(f"{relative}{a}: added")
        failed = failed or bool(problems)
    print(f"{compared} summaries compared: {'differences found' if failed else 'identical'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

"""Benchmark: cdpr.evaluate on 10^5 desired poses against the engine through the command line
(`cdpr study plane` on the same number of nodes, its rate from --timing), measured in one run,
the best of --repeat runs of each.

    PYTHONPATH=build/python /usr/bin/python3 python/bench_evaluate.py [--cdpr build/cdpr] [--threads 2]

Both solve every point from its own p_des with the same engine and threads; the target is a
Python rate of at least 0.9 of the command line's.
"""
import argparse
import os
import re
import subprocess
import tempfile
import time

import numpy as np

import cdpr


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cdpr", default="build/cdpr")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--n", type=int, default=317, help="nodes per side of the plane (317^2 = 100 489)")
    parser.add_argument("--repeat", type=int, default=3, help="the best of this many runs of each")
    args = parser.parse_args()

    robot = cdpr.Robot.preset("cdpr4")
    z = 2.5
    cli_seconds = float("inf")
    for _ in range(args.repeat):
        with tempfile.TemporaryDirectory() as out:
            cli = subprocess.run([args.cdpr, "study", "plane", "--z", str(z), "--n", str(args.n), "--threads",
                                  str(args.threads), "--timing", "--quiet", "--out", os.path.join(out, "plane")],
                                 check=True, capture_output=True, text=True).stdout
        match = re.search(r"(\d+) points in ([\d.]+) s", cli)
        cli_points, cli_seconds = int(match.group(1)), min(cli_seconds, float(match.group(2)))

    # The same nodes as the plane study: its frame grid at height z.
    lo, hi = robot.pulleys.min(axis=0), robot.pulleys.max(axis=0)
    xs, ys = np.linspace(lo[0], hi[0], args.n), np.linspace(lo[1], hi[1], args.n)
    X, Y = np.meshgrid(xs, ys)
    points = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z)])
    py_seconds = float("inf")
    for _ in range(args.repeat):
        start = time.perf_counter()
        r = cdpr.evaluate(robot, points, threads=args.threads)
        py_seconds = min(py_seconds, time.perf_counter() - start)

    cli_rate, py_rate = cli_points / cli_seconds, len(points) / py_seconds
    print(f"machine: {os.cpu_count()} cores; {args.threads} threads")
    print(f"cdpr study plane : {cli_points} points in {cli_seconds:.2f} s = {cli_rate:,.0f} points/s (engine time, --timing)")
    print(f"cdpr.evaluate    : {len(points)} points in {py_seconds:.2f} s = {py_rate:,.0f} points/s (call to arrays)")
    print(f"ratio            : {py_rate / cli_rate:.3f} (target >= 0.9); {int(r['feasible'].sum())} feasible")


if __name__ == "__main__":
    main()

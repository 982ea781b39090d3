"""A plane error map of CDPR4 with your own pulley design, drawn with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/error_map.py [--joint dr] [--h 0.1] [--rp 0.08]
        [--z 2.5] [--n 121] [--out error_map.png]

Every node of an n x n grid over the frame at height z is solved by cdpr.evaluate (the
engine of `cdpr study plane`, all cores); infeasible nodes are left blank.
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # files, no display needed
import matplotlib.pyplot as plt
import numpy as np

import cdpr


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--joint", default="dr", choices=["none", "sr", "dr"])
    parser.add_argument("--h", type=float, default=0.1, help="lever arm h, m")
    parser.add_argument("--rp", type=float, default=0.08, help="pulley radius r_p, m")
    parser.add_argument("--z", type=float, default=2.5, help="height of the plane, m")
    parser.add_argument("--n", type=int, default=121, help="nodes per side")
    parser.add_argument("--out", default="error_map.png")
    args = parser.parse_args()

    robot = cdpr.Robot.preset("cdpr4")
    robot.pulley.joint = args.joint
    robot.pulley.lever_arm = args.h
    robot.pulley.radius = args.rp
    xs = np.linspace(robot.pulleys[:, 0].min(), robot.pulleys[:, 0].max(), args.n)
    ys = np.linspace(robot.pulleys[:, 1].min(), robot.pulleys[:, 1].max(), args.n)
    X, Y = np.meshgrid(xs, ys)
    points = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, args.z)])

    r = cdpr.evaluate(robot, points)
    error_mm = np.where(r["feasible"], r["error"] * 1e3, np.nan).reshape(X.shape)

    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    mesh = ax.pcolormesh(X, Y, error_mm, shading="auto", cmap="viridis")
    contours = ax.contour(X, Y, error_mm, levels=8, colors="white", linewidths=0.6)
    ax.clabel(contours, fmt="%.0f", fontsize=7)
    ax.plot(robot.pulleys[:, 0], robot.pulleys[:, 1], "r^", label="pulleys A_i")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"CDPR4, {args.joint.upper()} h = {args.h * 1e3:g} mm, r_p = {args.rp * 1e3:g} mm, z = {args.z:g} m")
    fig.colorbar(mesh, ax=ax, label="pose error |p - p_des| (mm)")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=150)
    feasible = int(r["feasible"].sum())
    print(f"{feasible} of {len(points)} nodes feasible; error {np.nanmin(error_mm):.1f}-{np.nanmax(error_mm):.1f} mm; wrote {args.out}")


if __name__ == "__main__":
    main()

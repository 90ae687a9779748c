#!/usr/bin/env python3
"""Score your own circle fitter against arcid's Hyper and geometric (LM) fits on the trials of
the fitter-comparison experiment (60° arc, σ = 0.06, R = 1, N = 20/50/100), and plot each
method's rms centre error against the KCR bound (with matplotlib, if installed).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_my_fitter.py [--trials 500]
"""
import argparse

import numpy as np

import arcid


def three_point_fit(points):
    """The circle through the first, middle and last points (a deliberately naive fitter)."""
    a, b, c = points[0], points[len(points) // 2], points[-1]
    d = 2.0 * (a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]))
    sa, sb, sc = a @ a, b @ b, c @ c
    cx = (sa * (b[1] - c[1]) + sb * (c[1] - a[1]) + sc * (a[1] - b[1])) / d
    cy = (sa * (c[0] - b[0]) + sb * (a[0] - c[0]) + sc * (b[0] - a[0])) / d
    return cx, cy, float(np.hypot(a[0] - cx, a[1] - cy))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=500)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--plot", default="compare_my_fitter.png")
    args = parser.parse_args()

    summary = arcid.run("fitter-comparison", methods=["hyper", "lm", three_point_fit],
                        trials=args.trials, seed=args.seed)
    print(f"{'scenario':<12} {'method':<16} {'failures':>8} {'rms centre err':>15} "
          f"{'MSE/KCR R':>10}")
    for row in summary:
        print(f"{row['scenario']:<12} {row['method']:<16} {row['failures']:>8} "
              f"{row['rmse_center']:>15.5f} {row['mse_kcr_R']:>10.3f}")

    # The KCR bound of each scenario from its true points: an efficient estimator's rms centre
    # error is √(KCR_aa + KCR_bb).
    cells = arcid.arc_trials("fitter-comparison", trials=1, seed=args.seed)
    bound = {name: float(np.sqrt(np.trace(arcid.kcr_circle2(c.true_points[0], c.sigma)[:2, :2])))
             for name, c in cells.items()}
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plot")
        return
    order = sorted(cells, key=lambda s: cells[s].points.shape[1])
    n = [cells[s].points.shape[1] for s in order]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.loglog(n, [bound[s] for s in order], "k--", label="KCR bound")
    for method in ("hyper", "lm", "three_point_fit"):
        rows = {r["scenario"]: r for r in summary if r["method"] == method}
        ax.loglog(n, [rows[s]["rmse_center"] for s in order], "o-", label=method)
    ax.set_xlabel("points on the 60° arc")
    ax.set_ylabel("rms centre error (R = 1)")
    ax.set_title(f"fitter-comparison, σ = 0.06, {args.trials} trials")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.plot, dpi=120)
    print(f"plot: {args.plot}")


if __name__ == "__main__":
    main()

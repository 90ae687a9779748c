"""Generators and experiment runs from Python: the trials are the experiment's own, a Python
method scores as the C++ method it wraps, and the KCR bounds match their formula."""
import csv
import math

import numpy as np
import pytest

import arcid


def hyper_py(points):
    return arcid.fit_circle(points, "hyper")


def hyper_tuple(points):
    fit = arcid.fit_circle(points, "hyper")
    return (fit.center[0], fit.center[1], fit.radius)


def same(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a)
                      and math.isnan(b))


def rows_by_method(summary):
    return {(r["scenario"], r["method"]): r for r in summary}


def test_python_method_scores_as_the_cpp_method():
    summary = arcid.run("fitter-comparison", methods=["hyper", hyper_py, ("tuple", hyper_tuple)],
                        trials=40, seed=3)
    rows = rows_by_method(summary)
    scenarios = sorted({r["scenario"] for r in summary})
    assert scenarios == ["arc60_n100", "arc60_n20", "arc60_n50"]
    assert "rmse_center" in summary[0] and summary[0]["trials"] == 40
    for s in scenarios:
        ref = rows[(s, "hyper")]
        for name in ("hyper_py", "tuple"):
            row = rows[(s, name)]
            diff = [k for k in ref if k != "method" and not same(ref[k], row[k])]
            assert diff == [], (s, name, diff)


def test_python_method_summary_does_not_depend_on_threads():
    one = arcid.run("fitter-comparison", methods=[hyper_tuple, "lm"], trials=30, seed=9, threads=1)
    two = arcid.run("fitter-comparison", methods=[hyper_tuple, "lm"], trials=30, seed=9, threads=2)
    assert len(one) == len(two) == 6
    for a, b in zip(one, two):
        assert all(same(a[k], b[k]) for k in a if k not in ("wall_seconds",)), (a, b)


def read_trials(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_arc_trials_are_the_experiments_trials(tmp_path):
    arcid.run("fitter-comparison", methods=["hyper"], trials=25, seed=11, out=tmp_path)
    recorded = read_trials(tmp_path / "trials.csv")
    cells = arcid.arc_trials("fitter-comparison", trials=25, seed=11)
    assert sorted(cells) == ["arc60_n100", "arc60_n20", "arc60_n50"]
    checked = 0
    for row in recorded:
        cell = cells[row["scenario"]]
        k = int(row["trial"])
        fit = arcid.fit_circle(cell.points[k], "hyper")
        # The study measured this fit on these points: the same doubles give the same errors
        # (the CSV holds shortest round-trip decimals).
        assert fit.radius - cell.radius[k] == float(row["radius_error"])
        assert np.linalg.norm(fit.center - cell.center[k]) == pytest.approx(
            float(row["center_error"]), rel=1e-15, abs=0)
        checked += 1
    assert checked == 75
    n20 = cells["arc60_n20"]
    assert n20.points.shape == (25, 20, 2) and n20.sigma == 0.06
    residual = n20.points - n20.true_points
    assert 0.03 < residual.std() < 0.09  # sigma 0.06 noise, 1000 draws
    later = arcid.arc_trials("fitter-comparison", "arc60_n20", trials=5, seed=11, first=20)
    assert np.array_equal(later.points, n20.points[20:])
    other_seed = arcid.arc_trials("fitter-comparison", "arc60_n20", trials=1, seed=12)
    assert not np.array_equal(other_seed.points[0], n20.points[0])


def test_ankle_trials_are_the_experiments_trials(tmp_path):
    arcid.run("identification-experimental", methods=["riemann"], trials=3, seed=2, out=tmp_path)
    recorded = [r for r in read_trials(tmp_path / "trials.csv") if r["method"] == "svd+geometric3d"]
    cells = arcid.ankle_trials("identification-experimental", trials=3, seed=2)
    assert len(recorded) == 6
    for row in recorded:
        trial = cells[row["scenario"]].trials[int(row["trial"])]
        assert trial.dp.points.shape == (13, 3) and trial.ie.points.shape == (12, 3)
        res = arcid.identify(trial.dp.points, trial.ie.points)
        assert res.stj.radius - trial.ie.radius == float(row["radius_error"])
        assert np.linalg.norm(res.stj.center - trial.ie.center) == pytest.approx(
            float(row["center_error"]), rel=1e-15, abs=0)


def test_python_method_joins_the_identification_pipelines():
    summary = arcid.run("identification-experimental", methods=["hyper", hyper_tuple], trials=4,
                        seed=5)
    rows = rows_by_method(summary)
    for s in ("sigma0.04_mm", "sigma0.4_mm"):
        ref, row = rows[(s, "svd+projected:hyper")], rows[(s, "svd+projected:hyper_tuple")]
        assert all(same(ref[k], row[k]) for k in ref if k != "method")


def test_exceptions_and_bad_methods():
    def boom(points):
        raise RuntimeError("boom from Python")

    with pytest.raises(RuntimeError, match="boom from Python"):
        arcid.run("fitter-comparison", methods=[boom], trials=3, quick=True)

    def wrong(points):
        return "not a circle"

    with pytest.raises(ValueError, match="real numbers"):
        arcid.run("fitter-comparison", methods=[wrong], trials=2, quick=True)
    with pytest.raises(ValueError, match="lambda"):
        arcid.run("fitter-comparison", methods=[lambda p: (0, 0, 1)], trials=2)
    with pytest.raises(ValueError, match="twice"):
        arcid.run("fitter-comparison", methods=["hyper", "hyper"], trials=2)
    with pytest.raises(ValueError, match="unknown experiment"):
        arcid.run("no-such-study", trials=2)
    with pytest.raises(ValueError, match="unknown circle method"):
        arcid.run("fitter-comparison", methods=["bogus"], trials=2)
    with pytest.raises(ValueError, match="draws no 2D arcs"):
        arcid.arc_trials("identification-simulated")
    with pytest.raises(ValueError, match="no scenario"):
        arcid.arc_trials("fitter-comparison", "arc60_n7")


def test_failed_python_fits_count_as_failures():
    def refuses(points):
        return arcid.Result(center=np.array([np.nan, np.nan]), radius=np.nan,
                            status="degenerate_input")

    summary = arcid.run("fitter-comparison", methods=[refuses], trials=5)
    assert all(r["failures"] == 5 for r in summary)


def test_kcr_circle2_is_its_formula():
    t = np.linspace(0.3, 1.5, 15)
    pts = np.column_stack([2 + 3 * np.cos(t), -1 + 3 * np.sin(t)])
    w = np.column_stack([np.cos(t), np.sin(t), np.ones_like(t)])
    expected = 0.01 ** 2 * np.linalg.inv(w.T @ w)
    k = arcid.kcr_circle2(pts, 0.01)
    assert np.allclose(k, expected, rtol=1e-9, atol=0)
    assert np.allclose(arcid.kcr_circle2(pts, 0.01, center=(2, -1), radius=3), expected,
                       rtol=1e-12, atol=0)
    with pytest.raises(ValueError, match="not on a circle"):
        arcid.kcr_circle2(pts + np.random.default_rng(1).normal(scale=0.01, size=pts.shape), 0.01)
    with pytest.raises(ValueError, match="sigma"):
        arcid.kcr_circle2(pts, -1.0)


def test_kcr_circle3_in_plane_block_is_the_2d_bound():
    # Radial rows touch (c_e1, c_e2, R) only and normal rows (c_n, w1, w2) only, so the in-plane
    # block is the 2D bound in a rotated frame: its trace and the R variance are the 2D ones.
    t = np.linspace(0.2, 2.0, 20)
    n = np.array([2.0, 1.0, 2.0]) / 3.0
    e1 = np.cross(n, [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    c = np.array([1.0, 2.0, 3.0])
    pts = c + 4.0 * (np.outer(np.cos(t), e1) + np.outer(np.sin(t), e2))
    k3 = arcid.kcr_circle3(pts, 0.05)
    k2 = arcid.kcr_circle2(4.0 * np.column_stack([np.cos(t), np.sin(t)]), 0.05)
    assert k3.shape == (6, 6) and np.allclose(k3, k3.T)
    assert k3[5, 5] == pytest.approx(k2[2, 2], rel=1e-9)
    assert np.trace(k3[:2, :2]) == pytest.approx(np.trace(k2[:2, :2]), rel=1e-9)
    assert np.allclose(k3[:2, 2:5], 0, atol=1e-12 * k3.max())

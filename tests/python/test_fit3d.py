"""Planes, circles in space and the two-axis identification through Python, against exact data
and the arcid program."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import arcid

PLANES = [m.name for m in arcid.methods() if m.kind == "plane"]
CIRCLES3 = [m.name for m in arcid.methods() if m.kind == "circle3"]


def frame():
    n = np.array([1.0, -2.0, 2.0]) / 3.0
    e1 = np.cross(n, [0.0, 0.0, 1.0])
    e1 /= np.linalg.norm(e1)
    return n, e1, np.cross(n, e1)


def arc3(n_points=30, span=1.8):
    n, e1, e2 = frame()
    c = np.array([10.0, -4.0, 7.0])
    t = 0.4 + span * np.arange(n_points) / (n_points - 1)
    return c, n, 2.5, c + 2.5 * (np.outer(np.cos(t), e1) + np.outer(np.sin(t), e2))


@pytest.mark.parametrize("method", PLANES)
def test_plane_of_exact_points(method):
    c, n, _, p = arc3()
    fit = arcid.fit_plane(p, method)
    assert fit.ok, fit.message
    # Direction to 1e-9 (rounding amplified by the arc's spread), sign by offset >= 0.
    assert min(np.linalg.norm(fit.normal - n), np.linalg.norm(fit.normal + n)) < 1e-9
    assert abs(abs(fit.offset) - abs(n @ c)) < 1e-8 and fit.offset >= 0


@pytest.mark.parametrize("method", CIRCLES3)
def test_circle3_of_exact_points(method):
    c, n, r, p = arc3()
    fit = arcid.fit_circle3(p, method)
    assert fit.ok, fit.message
    assert np.linalg.norm(fit.center - c) < 1e-8 and abs(fit.radius - r) < 1e-8
    assert abs(abs(fit.normal @ n) - 1) < 1e-12
    assert fit.rms_residual < 1e-9


def test_circle3_and_plane_options_by_name():
    c, n, r, p = arc3()
    noisy = p + 0.01 * np.random.default_rng(5).standard_normal(p.shape)
    capped = arcid.fit_circle3(noisy, "geometric3d", circle_options={"max_iterations": 1})
    assert capped.status == "max_iterations" and capped.iterations == 1
    # projected:<m> takes m's options; the plane fit its own.
    fit = arcid.fit_circle3(noisy, "projected:lm", "lm", circle_options={"max_iterations": 1},
                            plane_options={"max_iterations": 1})
    assert fit.status == "max_iterations" and fit.iterations == 1
    exact_plane = arcid.fit_plane(noisy, "lm")
    capped_plane = arcid.fit_plane(noisy, "lm", max_iterations=1)
    assert capped_plane.status == "max_iterations"
    assert fit.plane.normal.tolist() == capped_plane.normal.tolist() != exact_plane.normal.tolist()
    with pytest.raises(TypeError, match="method 'svd': no option 'column_scaling'"):
        arcid.fit_circle3(noisy, plane_options={"column_scaling": False})
    with pytest.raises(ValueError, match="method 'projected:lm': option 'start' must be one of"):
        arcid.fit_circle3(noisy, "projected:lm", circle_options={"start": "nowhere"})


def cli(args):
    out = subprocess.run([os.environ["ARCID_CLI"], *args, "--json"], check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout)


def save(path, points):
    np.savetxt(path, points, delimiter=",", header="x,y,z", comments="", fmt="%.17g")
    return str(path)


@pytest.mark.parametrize("plane, circle", [("svd", "geometric3d"), ("lm", "constrained"),
                                           ("tsvd-gn", "projected:riemann")])
def test_circle3_matches_the_cli(plane, circle, tmp_path, rng):
    _, _, _, p = arc3(12, 1.0)
    p = p + rng.normal(scale=0.02, size=p.shape)
    fit = arcid.fit_circle3(p, circle=circle, plane=plane)
    ref = cli(["fit3d", "--plane", plane, "--circle", circle, "--input", save(tmp_path / "p.csv", p)])
    assert fit.status == ref["status"]
    assert fit.center.tolist() == ref["circle"]["center"]
    assert fit.radius == ref["circle"]["radius"]
    assert fit.plane.normal.tolist() == ref["plane"]["normal"]
    assert fit.axis.direction.tolist() == ref["axis"]["direction"]


def test_identify_exact_ankle_arcs_recovers_the_axes():
    trial = arcid.ankle_trials("identification-simulated", "sigma0.04_mm", trials=1).trials[0]
    res = arcid.identify(trial.dp.true_points, trial.ie.true_points)
    assert res.ok
    for est, truth in ((res.uaj, trial.true_uaj), (res.stj, trial.true_stj)):
        d = est.axis.direction
        assert abs(abs(d @ truth.direction) - 1) < 1e-12
        off = est.axis.point - truth.point
        assert np.linalg.norm(off - (off @ truth.direction) * truth.direction) < 1e-8
    assert abs(res.distance - abs(trial.true_uaj_stj_a)) < 1e-8


def test_identify_matches_the_cli_with_uncertainties(tmp_path):
    trial = arcid.ankle_trials("identification-experimental", "sigma0.4_mm", trials=1).trials[0]
    res = arcid.identify(trial.dp.points, trial.ie.points, plane="svd", circle="geometric3d")
    ref = cli(["identify", "--dp", save(tmp_path / "dp.csv", trial.dp.points),
               "--ie", save(tmp_path / "ie.csv", trial.ie.points)])
    assert res.status == ref["status"]
    assert res.uaj.axis.direction.tolist() == ref["axes"]["uaj"]["direction"]
    assert res.stj.axis.point.tolist() == ref["axes"]["stj"]["point"]
    assert res.distance == ref["distance"] and res.distance_sd == ref["distance_sd"]
    assert math.isclose(math.degrees(res.angle_sd), ref["angle_sd_deg"], rel_tol=1e-14)
    assert res.uaj.point_sd == ref["fits"]["uaj"]["point_sd"] and res.uaj.point_sd > 0
    assert res.stj.covariance.shape == (6, 6)
    assert np.allclose(res.stj.covariance, res.stj.covariance.T, rtol=0, atol=1e-14 * np.abs(
        res.stj.covariance).max())


def test_identify_statuses_and_errors():
    c, _, _, p = arc3()
    short = arcid.identify(p[:2], p)
    assert not short.ok and short.status == "too_few_points"
    with pytest.raises(ValueError, match="neutral_index"):
        arcid.identify(p, p, neutral_index=len(p))
    with pytest.raises(ValueError, match="unknown 3D circle method"):
        arcid.identify(p, p, circle="bogus")

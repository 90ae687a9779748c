"""Every registered 2D circle method through Python: exact data, the Gander-Golub-Strebel data
against the arcid program's own output, options, statuses."""
import json
import os
import subprocess

import numpy as np
import pytest

import arcid
from conftest import GGS_POINTS, arc_points

CIRCLE2 = [m.name for m in arcid.methods() if m.kind == "circle2"]
GEOMETRIC = [m.name for m in arcid.methods() if m.kind == "circle2" and m.family == "geometric"]


def test_registry_lists_every_kind():
    kinds = {m.kind for m in arcid.methods()}
    assert kinds == {"circle2", "plane", "circle3", "axis"}
    assert "hyper" in CIRCLE2 and "lm" in CIRCLE2
    for m in arcid.methods():
        assert m.min_points >= (1 if m.kind == "axis" else 3)
        assert m.reference and m.family in ("algebraic", "geometric", "iterative")


@pytest.mark.parametrize("method", CIRCLE2)
def test_exact_arc_recovered(method):
    # 1e-9 R: the tolerance the C++ adversarial corpus measured for exact arcs (rounding
    # amplified by a 115-degree arc's conditioning stays far below it).
    fit = arcid.fit_circle(arc_points(), method)
    assert fit.ok and fit.status == "ok", fit.message
    assert np.allclose(fit.center, [1.5, -2.0], atol=3e-9, rtol=0)
    assert abs(fit.radius - 3.0) < 3e-9
    assert fit.rms_residual < 1e-9
    assert isinstance(fit.center, np.ndarray) and fit.center.shape == (2,)


def cli_fit(method, points, tmp_path):
    path = tmp_path / f"{method}.csv"
    np.savetxt(path, points, delimiter=",", header="x,y", comments="", fmt="%.17g")
    out = subprocess.run([os.environ["ARCID_CLI"], "fit2d", "--method", method, "--input",
                          str(path), "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


@pytest.mark.parametrize("method", CIRCLE2)
def test_ggs_data_matches_the_cli(method, tmp_path):
    # The module and the program call the same fitter on the same doubles: results are equal to
    # the last bit (the program prints shortest round-trip decimals).
    fit = arcid.fit_circle(GGS_POINTS, method)
    ref = cli_fit(method, GGS_POINTS, tmp_path)
    assert fit.status == ref["status"]
    assert fit.center.tolist() == ref["center"]
    assert fit.radius == ref["radius"]
    assert fit.iterations == ref["iterations"]


@pytest.mark.parametrize("method", GEOMETRIC)
def test_ggs_geometric_fit_matches_the_paper(method):
    # The published geometric fit (GGS 1994, sec. 4): centre (4.7398, 2.9835), R 4.7142 (4 decimals).
    fit = arcid.fit_circle(GGS_POINTS, method)
    assert fit.ok
    assert np.allclose(fit.center, [4.7398, 2.9835], atol=1e-4)
    assert abs(fit.radius - 4.7142) < 1e-4


def test_options_by_name_change_the_fit():
    p = GGS_POINTS
    capped = arcid.fit_circle(p, "lm", max_iterations=1)
    assert capped.status == "max_iterations" and capped.iterations == 1
    full = arcid.fit_circle(p, "lm", start="kasa", gradient_tolerance=1e-13)
    assert full.ok
    assert arcid.fit_circle(p, "trust-region", strategy="dogleg").ok
    assert arcid.fit_circle(p, "riemann", weighted=True).ok


def test_unknown_or_mistyped_options_raise():
    with pytest.raises(TypeError, match="no option"):
        arcid.fit_circle(GGS_POINTS, "lm", max_iter=3)
    with pytest.raises(TypeError, match="no option"):
        arcid.fit_circle(GGS_POINTS, "hyper", start="kasa")
    with pytest.raises(TypeError, match="max_iterations"):
        arcid.fit_circle(GGS_POINTS, "lm", max_iterations="many")
    with pytest.raises(ValueError, match="one of"):
        arcid.fit_circle(GGS_POINTS, "lm", start="nowhere")
    with pytest.raises(ValueError, match="unknown circle method"):
        arcid.fit_circle(GGS_POINTS, "no-such-method")


def test_methods_list_their_options_with_the_values_they_run_with():
    by_name = {m.name: m for m in arcid.methods() if m.kind == "circle2"}
    lm = by_name["lm"]
    assert list(lm.options) == ["start", "max_iterations", "gradient_tolerance", "initial_lambda"]
    assert lm.options["max_iterations"] == 100 and lm.options["start"] == "hyper"
    assert lm.choices == {"start": ("hyper", "taubin", "kasa", "pratt")}
    assert by_name["lm:kasa-start"].options["start"] == "kasa"
    assert by_name["landau:accelerated"].options["accelerated"] is True
    assert by_name["hyper"].options == {} and by_name["hyper"].choices == {}
    # Every listed option, given back with its listed value, leaves the fit bit-identical.
    for m in by_name.values():
        plain = arcid.fit_circle(GGS_POINTS, m.name)
        same = arcid.fit_circle(GGS_POINTS, m.name, **m.options)
        assert same.center.tolist() == plain.center.tolist(), m.name
        assert same.radius == plain.radius and same.iterations == plain.iterations, m.name


def test_numpy_scalars_are_options_like_python_numbers():
    plain = arcid.fit_circle(GGS_POINTS, "lm", max_iterations=3, initial_lambda=0.5)
    for cap, lam in [(np.int64(3), np.float64(0.5)), (np.int32(3), np.float32(0.5)),
                     (np.uint8(3), np.array(0.5))]:
        fit = arcid.fit_circle(GGS_POINTS, "lm", max_iterations=cap, initial_lambda=lam)
        assert fit.center.tolist() == plain.center.tolist() and fit.iterations == plain.iterations
    assert arcid.fit_circle(GGS_POINTS, "riemann", weighted=np.bool_(True)).radius == \
        arcid.fit_circle(GGS_POINTS, "riemann", weighted=True).radius


def test_option_errors_name_the_method():
    with pytest.raises(TypeError, match=r"method 'lm': no option 'max_iter' \(its options: start"):
        arcid.fit_circle(GGS_POINTS, "lm", max_iter=3)
    with pytest.raises(TypeError, match="method 'lm': option 'start' must be a bool, int, float"):
        arcid.fit_circle(GGS_POINTS, "lm", start=["kasa"])
    with pytest.raises(TypeError, match="option 'accelerated' must be true or false"):
        arcid.fit_circle(GGS_POINTS, "landau", accelerated=1)
    with pytest.raises(TypeError, match=r"must be an integer in the range of int, got the number 2\.0"):
        arcid.fit_circle(GGS_POINTS, "lm", max_iterations=2.0)
    with pytest.raises(TypeError, match="must be an integer in the range of int, got the number 1e"):
        arcid.fit_circle(GGS_POINTS, "lm", max_iterations=10**30)
    # An int is accepted for a real option, and out-of-range values are the fit's to report.
    assert arcid.fit_circle(GGS_POINTS, "lm", initial_lambda=1).ok
    assert arcid.fit_circle(GGS_POINTS, "lm", initial_lambda=10**30).ok
    assert arcid.fit_circle(GGS_POINTS, "lm", max_iterations=0).status == "invalid_options"


@pytest.mark.parametrize("method", CIRCLE2)
def test_fitter_statuses_not_exceptions(method):
    nan = GGS_POINTS.copy()
    nan[2, 1] = np.nan
    assert arcid.fit_circle(nan, method).status == "non_finite_input"
    assert arcid.fit_circle(GGS_POINTS[:2], method).status == "too_few_points"
    assert arcid.fit_circle(np.empty((0, 2)), method).status == "too_few_points"
    line = np.column_stack([np.arange(6.0), 2 * np.arange(6.0) + 1])
    fit = arcid.fit_circle(line, method)
    assert fit.status == "degenerate_input" or not fit.ok
    assert np.isnan(fit.radius) or fit.radius > 1e6

"""arcid from Python: circle, plane, 3D circle and rotation-axis fits on numpy arrays, the
seeded trials of arcid's experiments, and experiment runs with your own Python method.

Points are rows: an (n, 2) or (n, 3) array-like of real numbers, any dtype and order. A
float64 C-ordered array is read in place; anything else is converted once. Every fit returns a
result with a ``status`` (the C++ FitStatus name) and ``ok``; a fitter never raises for data it
can judge (NaN, too few or collinear points), only for input that is not points (ValueError),
an unknown method or option (ValueError / TypeError).
"""

import csv
import os
import tempfile

import numpy as np

from . import _arcid

__all__ = [
    "Result", "fit_circle", "fit_circles", "fit_plane", "fit_circle3", "identify", "methods",
    "experiments", "kcr_circle2", "kcr_circle3", "arc_trials", "ankle_trials", "run",
    "status_names",
]

status_names = tuple(_arcid.status_names)


class Result(dict):
    """A dict whose keys are also attributes (``fit.center`` is ``fit["center"]``)."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self):
        return list(self.keys()) + dir(dict)

    def __repr__(self):
        inner = ", ".join(f"{k}={v!r}" for k, v in self.items())
        return f"Result({inner})"


def _wrap(value):
    if isinstance(value, dict):
        return Result({k: _wrap(v) for k, v in value.items()})
    if isinstance(value, list):
        return [_wrap(v) for v in value]
    return value


def fit_circle(points, method="hyper", **options):
    """Fits a circle to (n, 2) points with a registered method (``methods()``).

    ``options`` are fields of the method's options struct by name, e.g.
    ``fit_circle(p, "lm", start="kasa", max_iterations=50)``. Returns a Result with center
    (ndarray (2,)), radius, status, ok, message, iterations, final_cost and rms_residual (the
    rms orthogonal distance of the points from the circle; NaN when no circle was written).
    """
    return _wrap(_arcid.fit_circle(points, method, options))


def fit_circles(batch, method="hyper", threads=0, **options):
    """Fits every point set of a (k, n, 2) array or a list of (n_i, 2) arrays.

    All fits run in C++ without the GIL, on ``threads`` threads (0: all cores); each writes
    only its own row, so the result does not depend on the thread count. Returns a Result with
    centers (k, 2), radii (k,), statuses (k,) status names, ok (k,) and iterations (k,).
    """
    centers, radii, codes, iterations = _arcid.fit_circles(batch, method, options, threads)
    names = np.array(status_names)
    return Result(centers=centers, radii=radii, statuses=names[codes],
                  ok=codes == status_names.index("ok"), iterations=iterations)


def fit_plane(points, method="svd", **options):
    """Fits a plane n·x = offset (‖n‖ = 1, offset ≥ 0) to (n, 3) points."""
    return _wrap(_arcid.fit_plane(points, method, options))


def fit_circle3(points, circle="geometric3d", plane="svd", *, circle_options=None,
                plane_options=None):
    """Fits a circle in space to (n, 3) points: a plane method, then a 3D circle method
    (``constrained``, ``projected:<2D method>``, ``geometric3d``), as ``arcid fit3d --plane P
    --circle C``. ``circle_options`` and ``plane_options`` are dicts of options by name, as
    ``fit_circle``'s keywords (``projected:<m>`` takes m's)."""
    return _wrap(_arcid.fit_circle3(points, circle, plane, circle_options or {},
                                    plane_options or {}))


def identify(dp, ie, plane="svd", circle="geometric3d", neutral_index=-1):
    """The two-axis ankle identification from the dorsi/plantarflexion arc ``dp`` and the
    inversion/eversion arc ``ie`` ((n, 3) each, one marker, digitizer frame and unit).

    Returns the UAJ and STJ estimates (circle, axis, 6×6 covariance of (c, tilts, R),
    direction_sd in rad, point_sd in input units), the angle and distance between the axes
    with their standard deviations, and the 2R D-H rows ``dh`` with ``dh_sd``.
    """
    return _wrap(_arcid.identify(dp, ie, plane, circle, neutral_index))


def methods():
    """Every registered method: name, kind (circle2, plane, circle3, axis), family, min_points
    (distal markers for an axis method), reference, and ``options``: {name: the value the
    method runs with} for every option it takes by name, with ``choices``: {name: the allowed
    names} for those that take one of a set of names."""
    return _wrap(_arcid.methods() + _arcid.axis_methods())


def axis(distal, method="sara", proximal=None, reference=None, marker=0, **options):
    """A joint axis from marker trajectories, as ``arcid axis``: ``distal`` (and ``proximal``)
    are (frames, markers, 3) arrays, or (frames, 3) for one marker, in the lab frame; missing
    observations are NaN in all three coordinates. ``method`` is a name of the axis family
    (``gl``, ``bcls``, ``geometric-axis``, ``sara``, ``att``, ``mfha``, ``two-axis``,
    ``arc:<plane>+<circle3>``, which fits marker ``marker``).

    Returns status, ok, message, iterations, the axis ``point`` (nearest ``reference``, default
    the distal markers' centroid) and unit ``direction`` in the lab frame of the first kept
    frame, the method's ``diagnostics``, and for ``two-axis`` the ``second`` axis with its D-H
    row ``dh`` and ``rms_residual``. The fit runs without the GIL. ``options`` are the
    method's by name, as ``fit_circle``'s (bcls: max_iterations, tolerance; geometric-axis and
    two-axis: max_iterations; mfha: min_angle in radians; arc:<p>+<c>: p's as "plane.<name>" and
    c's as "circle.<name>", given as ``**{"circle.max_iterations": 50}``; ``methods()`` lists
    them).
    """
    return _wrap(_arcid.axis(distal, method, proximal, reference, marker, options))


def experiments():
    """Every experiment arcid can run, with the scenarios whose trials ``arc_trials`` or
    ``ankle_trials`` return."""
    return _wrap(_arcid.experiments())


def kcr_circle2(true_points, sigma, center=None, radius=None):
    """The KCR bound on Cov(a, b, R) (3×3) for circle fits of ``true_points`` (noise-free, on the
    circle) with i.i.d. N(0, sigma²) noise on each coordinate. Without ``center`` and ``radius``
    the circle is the exact fit through the true points (ValueError when they are not on one)."""
    if center is None or radius is None:
        fit = fit_circle(true_points, "hyper")
        if not fit.ok or not fit.rms_residual <= 1e-9 * fit.radius:
            raise ValueError("true_points are not on a circle: pass the noise-free points "
                             "(or center and radius)")
        center, radius = fit.center, fit.radius
    cx, cy = np.asarray(center, dtype=float)
    return _arcid.kcr_circle2(true_points, float(sigma), float(cx), float(cy), float(radius))


def kcr_circle3(true_points, sigma, center=None, normal=None, radius=None):
    """The KCR bound (6×6) for a circle in space, in the circle's own frame: errors
    (Δc·e1, Δc·e2, Δc·n, w1, w2, ΔR). Without the circle it is the exact fit of the true points."""
    if center is None or normal is None or radius is None:
        fit = fit_circle3(true_points, "geometric3d")
        if not fit.ok or not fit.rms_residual <= 1e-9 * fit.radius:
            raise ValueError("true_points are not on a circle: pass the noise-free points "
                             "(or center, normal and radius)")
        center, normal, radius = fit.center, fit.normal, fit.radius
    return _arcid.kcr_circle3(true_points, float(sigma), center, normal, float(radius))


def arc_trials(experiment="fitter-comparison", scenario=None, trials=100, seed=1, quick=False,
               first=0):
    """The noisy 2D arcs an experiment draws: trials ``first .. first+trials-1`` of each scenario
    under ``seed``, bit for bit what its methods fit in ``run(experiment, seed=seed)``.

    Returns {scenario name: Result(points (trials, n, 2), true_points, center (trials, 2),
    radius (trials,), sigma, scenario, first)}, or that one Result when ``scenario`` is given.
    """
    cells = {c["scenario"]: _wrap(c) for c in _arcid.arc_trials(experiment, int(trials), int(seed),
                                                                  bool(quick), int(first))}
    return _pick(cells, scenario, experiment)


def ankle_trials(experiment="identification-simulated", scenario=None, trials=10, seed=1,
                 first=0):
    """The ankle-protocol trials of an identification experiment: for each trial the DP and IE
    arcs (points, true_points, true circle), the true UAJ and STJ axes and their D-H a, α.

    Returns {scenario name: Result(trials=[...], sigma, scenario)}, or one when ``scenario``
    is given."""
    cells = {c["scenario"]: _wrap(c) for c in _arcid.ankle_trials(experiment, int(trials),
                                                                    int(seed), int(first))}
    return _pick(cells, scenario, experiment)


def _pick(cells, scenario, experiment):
    if scenario is None:
        return cells
    if scenario not in cells:
        raise ValueError(f"{experiment} has no scenario {scenario!r}; one of: {', '.join(cells)}")
    return cells[scenario]


def _method_entry(m):
    if isinstance(m, str):
        return m
    if isinstance(m, tuple) and len(m) == 2 and isinstance(m[0], str) and callable(m[1]):
        return m
    if callable(m):
        name = getattr(m, "__name__", None)
        if not name or name == "<lambda>":
            raise ValueError("a lambda has no name: pass (name, function)")
        return (name, m)
    raise TypeError(f"a method is a registered name, a function or (name, function), got {m!r}")


def _number(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def read_summary(path):
    """summary.csv of a study as a list of dicts (numbers parsed, NaN for empty statistics)."""
    with open(path, newline="") as f:
        return [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(f)]


def run(experiment, methods=None, trials=None, seed=1, quick=False, out=None, threads=0):
    """Runs an experiment and returns its summary as a list of dicts keyed by the summary.csv
    columns (one per scenario and method).

    ``methods``: registered 2D circle method names, Python functions (listed under their
    ``__name__``) and (name, function) pairs; None: every registered method. A function takes
    an (n, 2) array and returns (cx, cy, r) or an object with ``center`` and ``radius`` (and
    optionally ``status`` and ``iterations``, as ``fit_circle``'s result has). The experiment
    runs in C++ on ``threads`` threads (0: all cores); a Python function is called under the
    GIL, one call at a time, so it must depend on its points only (then the summary is the same
    for every thread count). The first exception it raises is re-raised after the run. Ctrl-C
    takes effect when the run returns (the C++ run does not poll Python's signals).

    ``trials``: per scenario (None: the experiment's default, or its quick size with
    ``quick``). ``out``: a directory for the usual files (trials.csv, summary.csv,
    manifest.json, ...); None: a temporary one.
    """
    entries = [] if methods is None else [_method_entry(m) for m in methods]
    if methods is not None and not entries:
        raise ValueError("methods is empty")
    n = 0 if trials is None else int(trials)
    if trials is not None and n <= 0:
        raise ValueError("trials must be positive")
    if out is None:
        with tempfile.TemporaryDirectory(prefix="arcid-") as tmp:
            return _run_into(experiment, entries, n, seed, quick, tmp, threads)
    os.makedirs(out, exist_ok=True)
    return _run_into(experiment, entries, n, seed, quick, os.fspath(out), threads)


def _run_into(experiment, entries, trials, seed, quick, out, threads):
    _arcid.run(experiment, entries, trials, int(seed), bool(quick), out, int(threads))
    summary = os.path.join(out, "summary.csv")
    return read_summary(summary) if os.path.exists(summary) else []

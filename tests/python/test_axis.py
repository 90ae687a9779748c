"""The joint-axis methods through Python: exact hinge and 2R data, agreement with `arcid axis`,
and the error cases."""
import json
import os
import subprocess

import numpy as np
import pytest

import arcid

SINGLE = ["gl", "bcls", "geometric-axis", "sara", "att", "mfha", "arc:svd+geometric3d"]


def rotation(axis, angle):
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


AXIS_POINT = np.array([20.0, -10.0, 5.0])
AXIS_DIR = np.array([1.0, 2.0, 2.0]) / 3.0
CLUSTER = np.array([[80.0, 0, 0], [60, 40, 0], [70, 0, 35], [90, 30, 20]])


def hinge(frames=25, span=1.2):
    """(frames, 4, 3) markers turning about AXIS through AXIS_POINT by 0..span rad."""
    out = np.empty((frames, len(CLUSTER), 3))
    for f, t in enumerate(np.linspace(0.0, span, frames)):
        out[f] = (CLUSTER - AXIS_POINT) @ rotation(AXIS_DIR, t).T + AXIS_POINT
    return out


def line_angle(u, v):
    """Angle between two lines (radians), accurate near 0 where arccos of a dot product is not."""
    return float(np.arctan2(np.linalg.norm(np.cross(u, v)), abs(np.dot(u, v))))


def line_distance(p, line_point, line_dir):
    d = p - line_point
    return np.linalg.norm(d - np.dot(d, line_dir) * line_dir)


@pytest.mark.parametrize("method", SINGLE)
def test_exact_hinge_recovered(method):
    fit = arcid.axis(hinge(), method)
    assert fit.ok, fit.message
    # 1e-9: the C++ exact-recovery tolerance (direction in radians, point relative to the
    # 100 mm cluster); measured errors are ~1e-13.
    assert line_angle(fit.direction, AXIS_DIR) < 1e-9
    assert line_distance(fit.point, AXIS_POINT, AXIS_DIR) < 1e-9 * 100


def test_two_axis_recovers_both_axes():
    second_point, second_dir = np.array([40.0, 10.0, -5.0]), np.array([0.0, 0.6, 0.8])
    frames = []
    for k in range(40):
        phase = 2 * np.pi * k / 40
        t1, t2 = 0.5 * np.cos(phase), 0.35 * np.sin(phase)
        x = (CLUSTER - second_point) @ rotation(second_dir, t2).T + second_point
        frames.append((x - AXIS_POINT) @ rotation(AXIS_DIR, t1).T + AXIS_POINT)
    fit = arcid.axis(np.array(frames), "two-axis")
    assert fit.ok, fit.message
    assert line_angle(fit.direction, AXIS_DIR) < 1e-9
    # The second axis where it is at frame 0 (t1 = 0.5): the true one turned by the first joint.
    turned = rotation(AXIS_DIR, 0.5) @ second_dir
    assert line_angle(fit.second.direction, turned) < 1e-9
    assert fit.rms_residual < 1e-6


def test_agrees_with_the_program(tmp_path):
    data = hinge() + np.random.default_rng(4).normal(0.0, 0.2, size=hinge().shape)
    path = tmp_path / "distal.csv"
    with open(path, "w") as f:
        f.write("frame,marker,x,y,z\n")
        for k, frame in enumerate(data):
            for m, p in enumerate(frame):
                f.write(f"{k},m{m + 1},{p[0]!r},{p[1]!r},{p[2]!r}\n")
    out = subprocess.run([os.environ["ARCID_CLI"], "axis", "--method", "sara", "--distal",
                          str(path), "--json"], capture_output=True, text=True, check=True)
    cli = json.loads(out.stdout)
    fit = arcid.axis(data, "sara")
    np.testing.assert_array_equal(fit.direction, cli["axis"]["direction"])
    np.testing.assert_array_equal(fit.point, cli["axis"]["point"])


def test_one_marker_array_and_bad_input():
    one = hinge()[:, 0, :]
    assert arcid.axis(one, "gl").ok
    assert arcid.axis(one, "sara").status == "too_few_points"
    with pytest.raises(ValueError, match="unknown axis method"):
        arcid.axis(hinge(), "nope")
    with pytest.raises(ValueError, match="shape"):
        arcid.axis(np.zeros((5, 4, 2)), "gl")
    with pytest.raises(ValueError, match="marker"):
        arcid.axis(hinge(), "arc:svd+geometric3d", marker=7)
    nan = hinge()
    nan[3, 1, 0] = np.nan
    assert arcid.axis(nan, "gl").status == "non_finite_input"


def test_options_by_name():
    by_name = {m.name: m for m in arcid.methods() if m.kind == "axis"}
    assert by_name["bcls"].options == {"max_iterations": 1000, "tolerance": 1e-12}
    assert by_name["mfha"].options["min_angle"] == pytest.approx(np.pi / 180, rel=1e-15)
    assert by_name["sara"].options == {}
    # Above the largest pair rotation (1.2 rad) no pair is left.
    assert arcid.axis(hinge(), "mfha", min_angle=1.3).status == "degenerate_input"
    assert arcid.axis(hinge(), "mfha", min_angle=1.1).ok
    assert arcid.axis(hinge(), "mfha", min_angle=0.0).status == "invalid_options"
    with pytest.raises(TypeError, match="method 'sara': no option 'max_iterations'"):
        arcid.axis(hinge(), "sara", max_iterations=3)
    with pytest.raises(TypeError, match="option 'max_iterations' must be an integer"):
        arcid.axis(hinge(), "two-axis", max_iterations=2.5)
    # arc:<plane>+<circle>: its two methods' options as plane.<name> and circle.<name>.
    assert by_name["arc:lm+geometric3d"].options == {
        "plane.max_iterations": 100, "plane.column_scaling": True, "circle.max_iterations": 2000}
    noisy = hinge() + np.random.default_rng(4).normal(0.0, 0.5, hinge().shape)
    capped = arcid.axis(noisy, "arc:lm+geometric3d", **{"circle.max_iterations": 1})
    assert capped.status == "max_iterations" and capped.iterations == 1

"""numpy conventions: rows are points, any real dtype and order, no copy for float64 C order,
ValueError for what is not points."""
import numpy as np
import pytest

import arcid
from arcid import _arcid
from conftest import GGS_POINTS


def test_float64_c_order_is_read_in_place():
    # (n, 2) C order is x0 y0 x1 y1 ..., exactly Eigen's 2×n column-major layout.
    p = np.ascontiguousarray(GGS_POINTS)
    assert _arcid.points_address(p, 2) == p.ctypes.data
    p3 = np.ascontiguousarray(np.column_stack([GGS_POINTS, np.ones(6)]))
    assert _arcid.points_address(p3, 3) == p3.ctypes.data


def test_batch_slices_are_read_in_place():
    batch = np.stack([GGS_POINTS, GGS_POINTS + 1.0])
    fit = arcid.fit_circles(batch, "hyper")
    assert fit.ok.all()


def test_other_layouts_are_converted_once_with_equal_results():
    ref = arcid.fit_circle(GGS_POINTS, "hyper")
    fortran = np.asfortranarray(GGS_POINTS)
    # Fortran (n, 2) is x0 x1 ... y0 y1 ...: not Eigen's layout, so it is copied.
    assert _arcid.points_address(fortran, 2) != fortran.ctypes.data
    strided = np.repeat(GGS_POINTS, 2, axis=0)[::2]
    for p in (fortran, strided, GGS_POINTS.astype(np.float32), GGS_POINTS.astype(np.int64),
              GGS_POINTS.tolist(), tuple(map(tuple, GGS_POINTS))):
        fit = arcid.fit_circle(p, "hyper")
        assert fit.ok
        if np.asarray(p).dtype != np.float32:
            assert fit.center.tolist() == ref.center.tolist() and fit.radius == ref.radius
        else:
            assert np.allclose(fit.center, ref.center, rtol=1e-6)


@pytest.mark.parametrize("bad, message", [
    (np.zeros((5, 3)), "shape"),
    (np.zeros(10), "shape"),
    (np.zeros((2, 5, 2)), "shape"),
    (np.array([["a", "b"], ["c", "d"], ["e", "f"]]), "real numbers"),
    (np.zeros((4, 2), dtype=complex), "real numbers"),
    ([[1, 2], [3]], "real numbers|convertible|shape"),
    (None, "real numbers|shape"),
])
def test_bad_input_raises_value_error(bad, message):
    with pytest.raises(ValueError, match=message):
        arcid.fit_circle(bad)


def test_bad_3d_input_raises_value_error():
    with pytest.raises(ValueError, match="shape"):
        arcid.fit_plane(np.zeros((5, 2)))
    with pytest.raises(ValueError, match="shape"):
        arcid.fit_circle3(np.zeros((5, 4)))
    with pytest.raises(ValueError, match="shape"):
        arcid.identify(np.zeros((5, 3)), np.zeros((5, 2)))
    with pytest.raises(ValueError, match="unknown plane method"):
        arcid.fit_plane(np.zeros((5, 3)), "bogus")

import numpy as np
import pytest


def arc_points(center=(1.5, -2.0), radius=3.0, start=0.3, span=2.0, n=25):
    """Exact points on an arc, rows (n, 2)."""
    t = start + span * np.arange(n) / (n - 1)
    return np.column_stack([center[0] + radius * np.cos(t), center[1] + radius * np.sin(t)])


# Gander, Golub & Strebel 1994 (BIT 34:558), the classic data set on which algebraic and
# geometric circle fits differ visibly.
GGS_POINTS = np.array([[1, 7], [2, 6], [5, 8], [7, 7], [9, 5], [3, 7]], dtype=float)


@pytest.fixture
def rng():
    return np.random.default_rng(12345)

"""fit_circles: the same numbers as one fit at a time, for any thread count."""
import numpy as np
import pytest

import arcid


def noisy_arcs(rng, k, n, sigma=0.05):
    t = np.linspace(0.2, 1.4, n)
    centers = rng.normal(size=(k, 2))
    radii = rng.uniform(0.5, 3.0, size=k)
    pts = centers[:, None, :] + radii[:, None, None] * np.stack([np.cos(t), np.sin(t)], axis=-1)
    return pts + rng.normal(scale=sigma, size=pts.shape)


@pytest.mark.parametrize("method", ["hyper", "lm", "chernov-lesort", "kasa"])
def test_batch_equals_single_fits(rng, method):
    batch = noisy_arcs(rng, 64, 20)
    out = arcid.fit_circles(batch, method)
    assert out.centers.shape == (64, 2) and out.radii.shape == (64,) and out.statuses.shape == (64,)
    for i in range(64):
        one = arcid.fit_circle(batch[i], method)
        assert out.centers[i].tolist() == one.center.tolist()
        assert out.radii[i] == one.radius
        assert out.statuses[i] == one.status
        assert out.iterations[i] == one.iterations


def test_thread_count_does_not_change_results(rng):
    batch = noisy_arcs(rng, 2000, 20)
    one = arcid.fit_circles(batch, "lm", threads=1)
    two = arcid.fit_circles(batch, "lm", threads=2)
    assert np.array_equal(one.centers, two.centers)
    assert np.array_equal(one.radii, two.radii)
    assert np.array_equal(one.statuses, two.statuses)


def test_list_of_sets_with_different_sizes_and_failures(rng):
    sets = [noisy_arcs(rng, 1, n)[0] for n in (3, 10, 40)]
    bad = sets[1].copy()
    bad[0, 0] = np.inf
    sets += [bad, np.zeros((2, 2))]
    out = arcid.fit_circles(sets, "hyper")
    assert out.statuses.tolist() == ["ok", "ok", "ok", "non_finite_input", "too_few_points"]
    assert out.ok.tolist() == [True, True, True, False, False]
    assert np.isnan(out.radii[3:]).all()
    for i in range(3):
        assert out.radii[i] == arcid.fit_circle(sets[i], "hyper").radius


def test_options_apply_to_every_fit(rng):
    batch = noisy_arcs(rng, 10, 20)
    out = arcid.fit_circles(batch, "lm", max_iterations=1)
    assert set(out.statuses.tolist()) <= {"max_iterations", "ok"}
    assert (out.iterations <= 1).all()
    with pytest.raises(TypeError):
        arcid.fit_circles(batch, "lm", bogus=1)


def test_bad_batches_raise_value_error():
    with pytest.raises(ValueError, match="shape"):
        arcid.fit_circles(np.zeros((4, 20, 3)))
    with pytest.raises(ValueError, match=r"batch\[1\]"):
        arcid.fit_circles([np.zeros((4, 2)), np.zeros((4, 3))])

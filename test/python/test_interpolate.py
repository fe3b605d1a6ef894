"""fuzzymorph.interpolate: flubber's interpolator, with extrapolation."""

import math

import numpy as np
import pytest
import shapely.affinity
import shapely.wkt

import fuzzymorph
from conftest import wkt


@pytest.fixture(scope="module")
def e_f():
    return shapely.wkt.loads(wkt("glyph_sans_E")), shapely.wkt.loads(wkt("glyph_sans_F"))


def test_every_t_gives_an_array_of_one_vertex_count(e_f):
    f = fuzzymorph.interpolate(*e_f)
    shapes = {f(t).shape for t in np.linspace(0, 1, 11)}
    assert shapes == {(len(f.morph.correspondence["pairs"]), 2)}
    assert np.array_equal(f(0.5), f.morph.vertices(0.5))
    assert np.array_equal(f(0), f.morph.vertices(0))


def test_beyond_one_only_when_asked(e_f):
    with pytest.raises(ValueError, match="extrapolate=True"):
        fuzzymorph.interpolate(*e_f)(1.2)
    with pytest.raises(ValueError):
        fuzzymorph.interpolate(*e_f)(-0.2)
    f = fuzzymorph.interpolate(*e_f, extrapolate=True)
    over = f(1.2)
    assert over.shape == f(1).shape and np.all(np.isfinite(over))
    size = np.ptp(f(1), axis=0).max()
    # Past the end, not stuck on it, and continuous there.
    assert np.abs(over - f(1)).max() > 1e-3 * size
    assert np.abs(f(1 + 1e-9) - f(1)).max() < 1e-6 * size
    assert np.abs(f(-1e-9) - f(0)).max() < 1e-6 * size
    # In [0, 1] exactly the frames without extrapolation.
    g = fuzzymorph.interpolate(*e_f)
    assert all(np.array_equal(f(t), g(t)) for t in (0, 0.3, 0.5, 1))
    with pytest.raises(ValueError):
        f(float("nan"))


def test_a_rigid_motion_overshoots_rigidly(e_f):
    e = e_f[0]
    turned = shapely.affinity.translate(shapely.affinity.rotate(e, 90, origin=(0, 0)), 2000, -500)
    f = fuzzymorph.interpolate(e, turned, extrapolate=True)
    start = f(0)
    for t in (1.5, -0.5):
        frame = f(t)
        # Distances kept ...
        d0 = np.linalg.norm(start[:, None] - start[None], axis=2)
        d1 = np.linalg.norm(frame[:, None] - frame[None], axis=2)
        assert np.abs(d0 - d1).max() < 1e-9 * d0.max()
        # ... and turned by t times 90 degrees.
        a, b = start[1] - start[0], frame[1] - frame[0]
        turn = math.degrees(math.atan2(a[0] * b[1] - a[1] * b[0], a @ b))
        assert turn == pytest.approx((90 * t + 180) % 360 - 180, abs=1e-7)

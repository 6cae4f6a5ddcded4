"""The compiled triangle coverage gives the numpy reference's fragments bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from fixedgl.raster import triangles


def _window(rng: np.random.Generator, count: int, size: float) -> np.ndarray:
    """Random triangles (x, y, z, w), with shared edges, slivers, snapped-degenerate and huge ones."""
    window = np.empty((count, 3, 4))
    window[:, :, :2] = rng.uniform(-0.2 * size, 1.2 * size, (count, 3, 2))
    window[:, :, 2] = rng.uniform(0, 1, (count, 3))
    window[:, :, 3] = rng.uniform(0.1, 4, (count, 3))
    window[::7, 2, :2] = window[::7, 0, :2] + 1e-3  # slivers, degenerate on the 1/256 grid
    window[1::7, 1:, :2] = np.round(window[1::7, 1:, :2])  # vertices on pixel corners
    window[2::7] = window[1::7][: len(window[2::7])][:, [1, 0, 2]]  # shared edges, other winding
    window[3::11, :, :2] *= 40  # much larger than the region
    return window


@pytest.mark.parametrize("seed", range(6))
def test_compiled_coverage_equals_numpy(seed: int) -> None:
    rng = np.random.default_rng(seed)
    window = _window(rng, 400, 64.0)
    region = (3, 5, 61, 60)
    was = triangles.use_compiled
    try:
        triangles.use_compiled = True
        compiled = triangles.rasterize(window, region, 64, derivatives=True)
        triangles.use_compiled = False
        reference = triangles.rasterize(window, region, 64, derivatives=True)
    finally:
        triangles.use_compiled = was
    assert len(compiled) == len(reference) > 0
    total = 0
    for ours, theirs in zip(compiled, reference):
        assert np.array_equal(ours.x, theirs.x) and np.array_equal(ours.y, theirs.y)
        assert np.array_equal(ours.prim, theirs.prim)
        assert np.array_equal(ours.z.view(np.int64), theirs.z.view(np.int64))
        assert np.array_equal(ours.weights, theirs.weights, equal_nan=True)
        total += len(ours)
    assert total > 1000
    from fixedgl.raster.coverage_kernel import covered

    assert covered.signatures  # the compiled path ran

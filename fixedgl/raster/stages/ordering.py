"""Fragments of one batch that land on the same pixel are applied in primitive order (GL 2.1
section 2.1). Stages that read and write a buffer resolve them in *layers*: the k-th fragment of
every pixel is in layer k, and each layer is applied to the buffers at once (one
read-modify-write per pixel), layer after layer."""

from __future__ import annotations

import numpy as np


def layers(pixels: np.ndarray) -> list[np.ndarray]:
    """Fragment indices split into layers: layer k holds the k-th fragment (in order) of each pixel."""
    order = np.argsort(pixels, kind="stable")
    sorted_pixels = pixels[order]
    starts = np.flatnonzero(np.r_[True, sorted_pixels[1:] != sorted_pixels[:-1]])
    counts = np.diff(np.r_[starts, len(pixels)])
    if counts.max(initial=0) <= 1:
        return [order]
    rank = np.arange(len(pixels)) - np.repeat(starts, counts)
    by_rank = np.argsort(rank, kind="stable")
    bounds = np.searchsorted(rank[by_rank], np.arange(counts.max() + 1))
    return [order[by_rank[bounds[k]:bounds[k + 1]]] for k in range(len(bounds) - 1)]


def last_per_pixel(pixels: np.ndarray) -> np.ndarray:
    """Index of the last fragment on each pixel (the one whose color remains without blending), in order."""
    return np.sort(len(pixels) - 1 - np.unique(pixels[::-1], return_index=True)[1])

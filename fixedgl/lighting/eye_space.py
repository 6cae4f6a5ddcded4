"""Vertices and normals into eye coordinates, in float64 (GL 2.1 section 2.11.3).

Both evaluators light in eye space and both start here: float64 keeps scenes far from the origin
accurate (a float32 transform loses the small differences lighting depends on).
"""

from __future__ import annotations

import numpy as np


def safe_normalize(v: np.ndarray) -> np.ndarray:
    """Unit vectors along the rows of ``v``; zero rows stay zero, huge and tiny rows do not
    overflow or underflow (each row is scaled by its largest component first)."""
    scale = np.max(np.abs(v), axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        scaled = np.where(scale > 0, v / np.where(scale > 0, scale, 1.0), 0.0)
        length = np.sqrt(np.sum(scaled * scaled, axis=-1, keepdims=True))
        return np.where(length > 0, scaled / np.where(length > 0, length, 1.0), 0.0)


def eye_positions(modelview: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """(N, 4) eye-space positions of (N, 4) object-space positions (Inf coordinates give NaN)."""
    with np.errstate(invalid="ignore", over="ignore"):
        return vertices @ modelview.T


def normal_matrix(modelview: np.ndarray) -> np.ndarray:
    """The inverse transpose of the upper-left 3x3, which carries normals to eye space.

    A singular modelview has no inverse; like Mesa, normals then pass through unchanged.
    """
    upper = modelview[:3, :3]
    try:
        inverse = np.linalg.inv(upper)
    except np.linalg.LinAlgError:
        return np.eye(3)
    return inverse.T if np.all(np.isfinite(inverse)) else np.eye(3)


def rescale_factor(modelview: np.ndarray) -> float:
    """GL_RESCALE_NORMAL's factor: 1 / |third row of the inverse upper 3x3| (exact for uniform scale)."""
    third_row = normal_matrix(modelview).T[2]
    length = float(np.sqrt(np.sum(third_row * third_row)))
    return 1.0 / length if length > 0 else 1.0


def eye_normals(modelview: np.ndarray, normals: np.ndarray, normalize: bool, rescale: bool) -> np.ndarray:
    """(N, 3) eye-space normals. GL_NORMALIZE wins over GL_RESCALE_NORMAL when both are on."""
    with np.errstate(invalid="ignore", over="ignore"):  # Inf components give NaN (Inf * 0)
        n = normals @ normal_matrix(modelview).T
        if normalize:
            return safe_normalize(n)
        if rescale:
            return n * rescale_factor(modelview)
        return n

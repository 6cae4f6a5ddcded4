"""The lit colors of a batch of vertices."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Lit:
    """Per-vertex colors, each (N, 4) RGBA in [0, 1].

    ``back_primary`` and ``back_secondary`` are None unless two-sided lighting is on.
    ``secondary`` holds the specular term under GL_SEPARATE_SPECULAR_COLOR, else (0, 0, 0, 1).
    """

    primary: np.ndarray
    secondary: np.ndarray
    back_primary: np.ndarray | None = None
    back_secondary: np.ndarray | None = None


def clamp_color(color: np.ndarray) -> np.ndarray:
    """Clamp to [0, 1]; NaN becomes 0 (``fmax``/``fmin`` drop NaN, as Mesa's max does)."""
    return np.fmin(np.fmax(color, 0.0), 1.0)

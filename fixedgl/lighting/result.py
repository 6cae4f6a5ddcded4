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


# The largest value a factor of the equation (an attenuation, a power, a sum of contributions)
# keeps. Where the literal equation overflows (a light on the vertex with no constant
# attenuation, (N.H)^s of an unnormalized normal) the term is this instead of inf, so a zero
# factor elsewhere (spot 0, a black channel) still gives 0 rather than inf * 0 = NaN. Anything this
# large clamps to 1; products of two such factors stay finite even in float32.
CONTRIBUTION_LIMIT = 1e18


def clamp_color(color: np.ndarray) -> np.ndarray:
    """Clamp to [0, 1]; NaN becomes 0 (``fmax``/``fmin`` drop NaN, as Mesa's max does)."""
    return np.fmin(np.fmax(color, 0.0), 1.0)

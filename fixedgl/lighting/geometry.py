"""The float64 geometry both evaluators share: light vectors and distances, the eye vector, the
attenuation factor and the spot cone's cosine (GL 2.1 section 2.14.1).

Formed so that degenerate inputs still have a defined, finite answer:

* Homogeneous points are never divided by their w. ``P/w_p - V/w_v`` is formed as
  ``sign(w_p w_v) (P w_v - V w_p)`` from points scaled by exact powers of two, so w -> 0 and
  large coordinates neither overflow nor lose the direction, and w = 0 follows the
  specification's rule for ``P1P2``: a vertex at infinity sees a positional light along the
  reverse of its own direction, at infinite distance.
* A light on the vertex gives a zero ``VP_i`` (no diffuse or specular term) at distance 0.
* The attenuation polynomial only has the terms whose coefficient is non-zero, so a zero
  coefficient times an infinite distance is 0, not NaN. A light on the vertex with no constant
  attenuation gives an infinite factor; it is not capped here (see ``factor_product``).
* The factors of a term (attenuation, spot, ``n . VP`` or the specular power) are multiplied as
  the sum of their log2 (``factor_product``): an overflowing power times a vanishing spot factor
  is still their finite product. Only that product is capped, at ``CONTRIBUTION_LIMIT``.
* The cone's cosine is ``sin(90 - cutoff)``: exactly 0 at a cutoff of 90 (the specification's
  cone includes the boundary) and accurate to the last bit near it.
"""

from __future__ import annotations

import math

import numpy as np

from fixedgl import extensions as ext
from fixedgl.lighting.eye_space import safe_normalize
from fixedgl.lighting.result import CONTRIBUTION_LIMIT

EYE_AT_INFINITY = np.array([0.0, 0.0, 1.0])  # the infinite viewer's direction, (0, 0, 1)


def capped(factor: np.ndarray) -> np.ndarray:
    """``factor`` capped at ``CONTRIBUTION_LIMIT``; NaN (an undefined factor) becomes 0."""
    return np.where(np.isnan(factor), 0.0, np.minimum(factor, CONTRIBUTION_LIMIT))


def log2_factor(factor: np.ndarray | float) -> np.ndarray:
    """log2 of a factor >= 0: -inf for 0, inf for an infinite factor, NaN for an undefined one."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.log2(np.asarray(factor, dtype=np.float64))


def log2_power(base: np.ndarray, exponent: float) -> np.ndarray:
    """log2 of ``base ** exponent`` for ``base >= 0``, without forming the power (it may overflow
    where its product with another factor does not). ``x^0 = 1`` (so ``0^0 = 1``) and
    ``1^NaN = 1``, as ``pow`` has them; any other power with a NaN exponent is undefined (NaN)."""
    base = np.asarray(base, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        logs = exponent * np.log2(base)
    return np.where((exponent == 0) | (base == 1), 0.0, logs)


def factor_product(*log2_factors: np.ndarray | float) -> np.ndarray:
    """The product of factors given by their log2 (``log2_factor``, ``log2_power``): the literal
    product, formed without overflow or underflow of the factors themselves, capped at
    ``CONTRIBUTION_LIMIT`` (a product that large saturates every color above 1e-18 it multiplies;
    an infinite one is the cap). A zero factor times an infinite one (a light on the vertex outside its
    cone) and an undefined (NaN) factor give 0, so the terms that do not depend on them remain."""
    with np.errstate(over="ignore", invalid="ignore"):
        return capped(np.exp2(sum(log2_factors, np.float64(0.0))))


def _scaled(points: np.ndarray) -> np.ndarray:
    """Homogeneous points scaled by an exact power of two (the same points) so that the largest
    component of each lies in [0.5, 1); zero and non-finite rows are left as they are."""
    largest = np.max(np.abs(points), axis=-1, keepdims=True)
    usable = (largest > 0) & np.isfinite(largest)
    _, exponent = np.frexp(np.where(usable, largest, 1.0))
    return np.where(usable, np.ldexp(points, -exponent), points)


def _sign(w: np.ndarray) -> np.ndarray:
    """-1 for negative w, else 1 (w = 0 counts as positive)."""
    return np.where(w < 0, -1.0, 1.0)


def light_vector(position: np.ndarray, vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """``VP_i`` (N, 3), the unit vectors from eye-space ``vertices`` (N, 4) to the light at
    eye-space ``position`` (4,), and the distances ``||VP_i||`` (N,), None for a directional light.

    A directional light's direction is its position. Otherwise the offset ``P/w_p - V/w_v`` is
    formed in homogeneous form (see the module notes); it is infinite for a vertex with w = 0.
    With w = 1 vertices (the usual case) only the light's position is rescaled, and the offset
    is ``P - V`` rounded once, scaled by a power of two.
    """
    if position[3] == 0:
        return np.broadcast_to(safe_normalize(position[:3]), vertices[:, :3].shape), None
    p = _scaled(position)
    wp = p[3]
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        if np.all(vertices[:, 3] == 1.0):
            offset = p[:3] - vertices[:, :3] * wp  # = wp (P/wp - V)
            scale: np.ndarray | float = abs(wp)
        else:
            v = _scaled(vertices)
            wv = v[:, 3:4]
            offset = (p[:3] * wv - v[:, :3] * wp) * _sign(wv)  # = wp |wv| (P/wp - V/wv)
            scale = np.abs(wp * wv[:, 0])
        if wp < 0:
            offset = -offset
        length = np.sqrt(np.einsum("ij,ij->i", offset, offset))
        direction = offset / np.where(length > 0, length, 1.0)[:, None]
        return direction, length / scale


def eye_vector(vertices: np.ndarray) -> np.ndarray:
    """``VP_e`` of the local viewer (N, 3): unit vectors from the vertices to the eye at the
    origin; from a vertex at infinity (w = 0), the reverse of its direction."""
    if np.all(vertices[:, 3] >= 0):
        return safe_normalize(-vertices[:, :3])
    return safe_normalize(-vertices[:, :3] * _sign(vertices[:, 3:4]))


def attenuation_factor(attenuation: tuple[float, float, float], distance: np.ndarray) -> np.ndarray:
    """``att_i = 1 / (k0 + k1 d + k2 d^2)``, uncapped (infinite for a zero denominator); terms with
    a zero coefficient are left out."""
    k0, k1, k2 = attenuation
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        denominator = np.full(np.shape(distance), k0, dtype=np.float64)
        if k1 != 0:
            denominator = denominator + k1 * distance
        if k2 != 0:
            denominator = denominator + k2 * distance * distance
        return 1.0 / denominator


def falloff_factor(model: int, radius: float, distance: np.ndarray) -> np.ndarray:
    """The radius falloffs of :mod:`fixedgl.extensions` (``model`` other than GL's), in float64
    for the fast evaluator (the reference states each one literally). An infinite distance gives
    0, an undefined (NaN) one 0."""
    with np.errstate(invalid="ignore", over="ignore"):
        ratio = np.asarray(distance, dtype=np.float64) / radius
        if model == ext.FIXEDGL_ATTENUATION_LINEAR:
            factor = np.maximum(1.0 - ratio, 0.0)
        elif model == ext.FIXEDGL_ATTENUATION_QUADRATIC:
            factor = np.square(np.maximum(1.0 - ratio, 0.0))
        elif model == ext.FIXEDGL_ATTENUATION_SMOOTH:
            factor = np.square(np.maximum(1.0 - ratio * ratio, 0.0))
        else:  # FIXEDGL_ATTENUATION_GAUSSIAN
            factor = np.exp(-(ratio * ratio))
        return capped(factor)


def cutoff_cosine(cutoff: float) -> float:
    """``cos(cutoff)`` for a spot cutoff in [0, 90], as ``sin(90 - cutoff)``: exact at 0 and 90."""
    return math.sin(math.radians(90.0 - cutoff))

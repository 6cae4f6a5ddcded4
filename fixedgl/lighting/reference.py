"""The lighting equation of GL 2.1 section 2.14.1, stated literally, in float64.

Every term has a function named as the specification names it; arrays run over vertices.
This is the evaluator the fast one is measured against: clarity over speed.

    c_pri = e_cm + a_cm*a_cs
          + sum_i att_i * spot_i * [ a_cm*a_cli + (n . VP_i) d_cm*d_cli + f_i (n . h_i)^s_rm s_cm*s_cli ]

The opt-in extensions of :mod:`fixedgl.extensions` replace ``(n . h_i)`` by ``(R . E)``
(FIXEDGL_PHONG) and ``att_i`` by a radius falloff, each stated in its own function below.

The factors of each term (``att_i``, ``spot_i``, then ``n . VP_i`` or ``f_i (n . h_i)^s_rm``) are
multiplied as the sum of their log2 (:func:`~fixedgl.lighting.geometry.factor_product`): a
power that overflows (``(n . h)^s`` of an unnormalized normal) times a spot factor that underflows
is still their finite product. Only the product is capped, at ``CONTRIBUTION_LIMIT``, where it is
infinite or beyond any color (a light on the vertex with no constant attenuation); a zero factor
times an infinite one, and an undefined factor (NaN: a NaN normal or position), give 0, so the
terms that do not depend on them remain. The geometry (light vectors, distances, the eye vector, the
cone's cosine) comes from :mod:`fixedgl.lighting.geometry`, which also gives points with w = 0
the specification's meaning.
"""

from __future__ import annotations

import numpy as np

from fixedgl import extensions as ext
from fixedgl.lighting.eye_space import safe_normalize
from fixedgl.lighting.geometry import (
    EYE_AT_INFINITY,
    attenuation_factor,
    capped,
    cutoff_cosine,
    eye_vector,
    factor_product,
    light_vector,
    log2_factor,
    log2_power,
)
from fixedgl.lighting.materials import FaceMaterial
from fixedgl.lighting.result import Lit, clamp_color
from fixedgl.state import LightModelState, LightState


def dot_clamped(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The spec's ``a (.) b = max(a . b, 0)``; NaN gives 0."""
    return np.fmax(np.sum(a * b, axis=-1), 0.0)


def vertex_to_light(light: LightState, vertex: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """``VP_i`` as a unit vector, and the distance ``d_i`` (None for a directional light).

    A directional light's direction is its position; a positional light's position and the
    vertex are both points in homogeneous coordinates.
    """
    return light_vector(np.asarray(light.position, dtype=np.float64), vertex)


def attenuation(light: LightState, distance: np.ndarray | None) -> np.ndarray | float:
    """``att_i = 1 / (k0 + k1 d + k2 d^2)`` for a positional light (infinite for a zero
    denominator), 1 for a directional one.

    With a :mod:`fixedgl.extensions` attenuation model the positional light's factor is that
    model's falloff of ``d`` over the radius instead (a directional light stays 1)."""
    if distance is None:
        return 1.0
    falloff = FALLOFFS.get(light.attenuation_model)
    if falloff is not None:
        return capped(falloff(distance, light.attenuation_radius))
    return attenuation_factor(light.attenuation, distance)


# The extension falloffs (fixedgl.extensions), d the distance and r the radius.

def linear_falloff(d: np.ndarray, r: float) -> np.ndarray:
    """``max(0, 1 - d/r)``."""
    return np.maximum(0.0, 1.0 - d / r)


def quadratic_falloff(d: np.ndarray, r: float) -> np.ndarray:
    """``max(0, 1 - d/r)^2`` (the reading fixedgl takes of the notes' "quadratic")."""
    return np.maximum(0.0, 1.0 - d / r) ** 2


def smooth_falloff(d: np.ndarray, r: float) -> np.ndarray:
    """``max(0, 1 - d^2/r^2)^2``."""
    return np.maximum(0.0, 1.0 - d**2 / r**2) ** 2


def gaussian_falloff(d: np.ndarray, r: float) -> np.ndarray:
    """``exp(-d^2/r^2)``."""
    return np.exp(-(d**2) / r**2)


FALLOFFS = {
    ext.FIXEDGL_ATTENUATION_LINEAR: linear_falloff,
    ext.FIXEDGL_ATTENUATION_QUADRATIC: quadratic_falloff,
    ext.FIXEDGL_ATTENUATION_SMOOTH: smooth_falloff,
    ext.FIXEDGL_ATTENUATION_GAUSSIAN: gaussian_falloff,
}


def log2_spotlight(light: LightState, vp: np.ndarray) -> np.ndarray | float:
    """log2 of ``spot_i``: 1 with cutoff 180, else ``(-VP . s)^exponent`` inside the cone and 0
    outside (log2 0 = -inf)."""
    if not light.is_spot:
        return 0.0
    s = safe_normalize(np.asarray(light.spot_direction, dtype=np.float64))
    cosine = np.sum(-vp * s, axis=-1)
    inside = cosine >= cutoff_cosine(light.spot_cutoff)
    return np.where(inside, log2_power(np.maximum(cosine, 0.0), light.spot_exponent), -np.inf)


def half_vector(vp: np.ndarray, vertex: np.ndarray, local_viewer: bool) -> np.ndarray:
    """``h_i = VP_i + VP_e``, normalized; ``VP_e`` is (0, 0, 1) for the infinite viewer, else the
    unit vector from the vertex to the eye at the origin."""
    to_eye = eye_vector(vertex) if local_viewer else EYE_AT_INFINITY
    return safe_normalize(vp + to_eye)


def reflection_vector(n: np.ndarray, vp: np.ndarray) -> np.ndarray:
    """Extension (FIXEDGL_PHONG): ``R = 2 (L . n) n - L`` with ``L = VP_i``."""
    return 2.0 * np.sum(vp * n, axis=-1)[:, None] * n - vp


def phong_base(n: np.ndarray, vp: np.ndarray, vertex: np.ndarray, local_viewer: bool) -> np.ndarray:
    """Extension (FIXEDGL_PHONG): ``R (.) E``, ``E`` (0, 0, 1) for the infinite viewer, else the
    unit vector from the vertex to the eye. (For the back face, ``-n`` gives the same ``R``.)"""
    to_eye = eye_vector(vertex) if local_viewer else EYE_AT_INFINITY
    return dot_clamped(reflection_vector(n, vp), to_eye)


def ambient_term(light: LightState, m: FaceMaterial) -> np.ndarray:
    """``a_cm * a_cli``."""
    return m.ambient[..., :3] * np.asarray(light.ambient[:3])


def diffuse_term(light: LightState, m: FaceMaterial, n: np.ndarray, vp: np.ndarray,
                 log2_weight: np.ndarray | float) -> np.ndarray:
    """``att_i spot_i (n (.) VP_i) d_cm * d_cli``; ``log2_weight`` is log2 of ``att_i spot_i``."""
    factor = factor_product(log2_weight, log2_factor(dot_clamped(n, vp)))
    return factor[:, None] * m.diffuse[..., :3] * np.asarray(light.diffuse[:3])


def specular_term(light: LightState, m: FaceMaterial, n: np.ndarray, vp: np.ndarray,
                  base: np.ndarray, log2_weight: np.ndarray | float) -> np.ndarray:
    """``att_i spot_i f_i (n (.) h_i)^s_rm s_cm * s_cli``, with ``f_i = 1`` only where
    ``n . VP_i > 0``; ``base`` is ``n (.) h_i`` (or, under FIXEDGL_PHONG, ``R (.) E``), above 1
    for an unnormalized normal.

    ``0^0 = 1``: with shininess 0 the specular term is ``att_i spot_i f_i s_cm * s_cli``.
    """
    f = np.sum(n * vp, axis=-1) > 0
    factor = factor_product(log2_weight, log2_power(base, m.shininess))
    return np.where(f, factor, 0.0)[:, None] * m.specular[..., :3] * np.asarray(light.specular[:3])


def lit_face(lights: list[LightState], model: LightModelState, m: FaceMaterial,
             vertex: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Primary and secondary colors of one face, before clamping."""
    count = len(vertex)
    primary = np.zeros((count, 4))
    secondary = np.zeros((count, 4))
    primary[:, :3] = m.emission[..., :3] + m.ambient[..., :3] * np.asarray(model.ambient[:3])
    for light in lights:
        vp, distance = vertex_to_light(light, vertex)
        log2_weight = np.broadcast_to(log2_factor(attenuation(light, distance)) + log2_spotlight(light, vp),
                                      (count,))  # att_i * spot_i
        if model.phong:
            base = phong_base(n, vp, vertex, model.local_viewer)
        else:
            base = dot_clamped(n, half_vector(vp, vertex, model.local_viewer))
        primary[:, :3] += factor_product(log2_weight)[:, None] * ambient_term(light, m)
        primary[:, :3] += diffuse_term(light, m, n, vp, log2_weight)
        specular = specular_term(light, m, n, vp, base, log2_weight)
        (secondary if model.separate_specular else primary)[:, :3] += specular
    primary[:, 3] = m.diffuse[..., 3]  # alpha is the material's diffuse alpha
    secondary[:, 3] = 1.0
    return primary, secondary


def light_reference(lights: list[LightState], model: LightModelState, front: FaceMaterial,
                    back: FaceMaterial, vertex: np.ndarray, normal: np.ndarray) -> Lit:
    """Light eye-space vertices (N, 4) with eye-space normals (N, 3) by the enabled ``lights``.

    IEEE specials are expected on degenerate inputs (an Inf color times a zero factor is NaN);
    the final clamp maps NaN to 0 and the result is always finite.
    """
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        primary, secondary = lit_face(lights, model, front, vertex, normal)
        lit = Lit(clamp_color(primary), clamp_color(secondary))
        if model.two_side:
            back_primary, back_secondary = lit_face(lights, model, back, vertex, -normal)
            lit.back_primary, lit.back_secondary = clamp_color(back_primary), clamp_color(back_secondary)
    return lit

"""The everyday float32 evaluator: one plan per lighting key, computing only the live terms.

The result is the same equation as :mod:`fixedgl.lighting.reference`, regrouped so each
material term multiplies once per vertex:

    c_pri = e_cm + a_cm*(a_cs + sum_i w_i a_cli) + d_cm*sum_i w_i (n . VP_i) d_cli
          + s_cm*sum_i w_i f_i (n . h_i)^s_rm s_cli,        w_i = att_i * spot_i

Geometry (vertex-to-light vectors, distances, half vectors, the attenuation and the cone test)
is formed in float64 from the float64 eye-space positions (:mod:`fixedgl.lighting.geometry`), so
no cancellation happens in float32; dot products, powers and color products then run in
float32. A directional light seen by the infinite viewer has a constant half vector, computed
once. Factors are capped as in the reference (at ``CONTRIBUTION_LIMIT``; an undefined one, NaN,
is 0) before they multiply, so their products stay finite in float32.

The :mod:`fixedgl.extensions` models are in the key (``LightingKey.phong``, ``LightKey.falloff``):
Phong's ``R . E`` replaces the half vector (formed in float64, like it), a radius falloff
replaces the attenuation polynomial. GL states have the keys, and so the plans, they always had.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fixedgl.lighting.eye_space import safe_normalize
from fixedgl.lighting.geometry import (
    EYE_AT_INFINITY,
    attenuation_factor,
    cutoff_cosine,
    eye_vector,
    falloff_factor,
    light_vector,
)
from fixedgl.lighting.key import LightingKey, LightKey
from fixedgl.lighting.materials import FaceMaterial
from fixedgl.lighting.result import CONTRIBUTION_LIMIT, Lit, clamp_color
from fixedgl.state import LightingState, LightState

F32 = np.float32
LIMIT = F32(CONTRIBUTION_LIMIT)
# Normals longer than 2^this or shorter than 2^-this are rescaled before the float32 cast.
NORMAL_LIMIT_EXPONENT = 64


@dataclass
class PlanCacheStats:
    hits: int = 0
    misses: int = 0


PLAN_CACHE_STATS = PlanCacheStats()
_PLANS: dict[LightingKey, LightingPlan] = {}


def plan_for(key: LightingKey) -> LightingPlan:
    """The cached plan of ``key`` (built on first use)."""
    plan = _PLANS.get(key)
    if plan is None:
        PLAN_CACHE_STATS.misses += 1
        plan = _PLANS[key] = LightingPlan(key)
    else:
        PLAN_CACHE_STATS.hits += 1
    return plan


def _rgb(color: tuple[float, ...]) -> np.ndarray:
    return np.asarray(color[:3], dtype=F32)


def _float32_normals(normal: np.ndarray) -> np.ndarray:
    """Eye-space normals as float32. A row longer than 2^64 (beyond float32, say) or shorter than
    2^-64 (below it) is first scaled by a power of two to about that length: its direction and
    the signs of its dot products are kept exactly, and its terms still saturate or vanish as
    they do in float64 (where n . VP is then above ``CONTRIBUTION_LIMIT`` or below 1e-19)."""
    largest = np.max(np.abs(normal), axis=-1, keepdims=True)
    big = largest > 2.0**NORMAL_LIMIT_EXPONENT
    small = (largest < 2.0**-NORMAL_LIMIT_EXPONENT) & (largest > 0)
    if not (big.any() or small.any()):
        return normal.astype(F32)
    big &= np.isfinite(largest)
    _, exponent = np.frexp(np.where(big | small, largest, 1.0))
    target = np.where(big, NORMAL_LIMIT_EXPONENT, -NORMAL_LIMIT_EXPONENT)
    shift = np.where(big | small, target - exponent, 0)
    return np.ldexp(normal, shift).astype(F32)


def _power(base: np.ndarray, exponent: float) -> np.ndarray:
    """``base ** exponent`` in float32 (0^0 = 1). A NaN exponent (GL accepts one) makes the
    power undefined: 0, as in the reference, except that 1^NaN = 1."""
    power = np.power(base, F32(exponent))
    return np.where(np.isnan(power), F32(0), power) if np.isnan(exponent) else power


def _rowdot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot product; ``b`` may be one vector for all rows."""
    return a @ b if b.ndim == 1 else np.einsum("ij,ij->i", a, b)


class _Faces:
    """Per-face sums of the diffuse and specular weights times the light colors."""

    def __init__(self, count: int, two_side: bool) -> None:
        self.signs = (1.0, -1.0) if two_side else (1.0,)
        self.diffuse = [np.zeros((count, 3), F32) for _ in self.signs]
        self.specular = [np.zeros((count, 3), F32) for _ in self.signs]


class LightingPlan:
    """How to light vertices for one :class:`LightingKey`."""

    def __init__(self, key: LightingKey) -> None:
        self.key = key

    def evaluate(self, lighting: LightingState, front: FaceMaterial, back: FaceMaterial,
                 vertex: np.ndarray, normal: np.ndarray) -> Lit:
        key = self.key
        count = len(vertex)
        ambient = np.zeros(3, F32)
        faces = _Faces(count, key.two_side)
        materials = (front, back)
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            n = _float32_normals(normal)
            to_eye = eye_vector(vertex) if key.local_viewer else None  # float64
            for light_key in key.lights:
                light = lighting.lights[light_key.index]
                ambient = self._add_light(light_key, light, n, normal, vertex, to_eye, ambient, faces,
                                          materials)
            return self._combine(ambient, faces, materials, lighting)

    def _add_light(self, lk: LightKey, light: LightState, n: np.ndarray, n64: np.ndarray,
                   vertex: np.ndarray, to_eye: np.ndarray | None, ambient: np.ndarray, faces: _Faces,
                   materials: tuple[FaceMaterial, FaceMaterial]) -> np.ndarray:
        # float64: no cancellation, and w = 0 handled as the spec says
        vp64, distance = light_vector(np.asarray(light.position, dtype=np.float64), vertex)
        vp = vp64.astype(F32)
        weight = self._weight(lk, light, vp64, distance)
        if lk.ambient:
            color = _rgb(light.ambient)
            ambient = ambient + (color if weight is None else weight[:, None] * color)
        n_dot_vp = _rowdot(n, vp)
        n_dot_h = None
        if lk.specular:
            if self.key.phong:  # R . E is the same for both faces: -n reflects L to the same R
                n_dot_h = self._reflection_dot_eye(n64, vp64, to_eye)
            else:
                n_dot_h = _rowdot(n, self._half_vector(vp64, to_eye))
        for face, sign in enumerate(faces.signs):
            facing = n_dot_vp * F32(sign)
            if lk.diffuse:
                w = np.minimum(np.fmax(facing, F32(0)), LIMIT)  # > 1 for an unnormalized normal; NaN -> 0
                w = w if weight is None else np.minimum(w * weight, LIMIT)
                faces.diffuse[face] += w[:, None] * _rgb(light.diffuse)
            if lk.specular:
                base = n_dot_h if self.key.phong else n_dot_h * F32(sign)
                s = self._specular_power(facing, base, materials[face].shininess,
                                         self.key.shininess_zero[face])
                s = s if weight is None else np.minimum(s * weight, LIMIT)
                faces.specular[face] += s[:, None] * _rgb(light.specular)
        return ambient

    @staticmethod
    def _weight(lk: LightKey, light: LightState, vp64: np.ndarray,
                distance: np.ndarray | None) -> np.ndarray | None:
        """``att_i * spot_i`` per vertex, or None when it is 1 everywhere."""
        weight = None
        if lk.attenuated and lk.falloff is not None:  # an extension's radius falloff
            weight = falloff_factor(lk.falloff, light.attenuation_radius, distance).astype(F32)
        elif lk.attenuated:
            weight = attenuation_factor(light.attenuation, distance).astype(F32)
        if lk.spot:
            # The cone test is a discontinuity: decide it in float64, as the reference does.
            direction = safe_normalize(np.asarray(light.spot_direction, dtype=np.float64))
            cosine = -_rowdot(np.atleast_2d(vp64), direction)
            inside = cosine >= cutoff_cosine(light.spot_cutoff)
            power = _power(np.maximum(cosine, 0.0).astype(F32), light.spot_exponent)
            spot = np.where(inside, power, F32(0))
            weight = spot if weight is None else weight * spot
        return weight

    @staticmethod
    def _half_vector(vp64: np.ndarray, to_eye: np.ndarray | None) -> np.ndarray:
        """``h_i`` in float32, formed in float64: ``VP + VP_e`` cancels when the light faces the
        eye, and float32 would lose the direction there. Constant for a directional light seen
        by the infinite viewer."""
        return safe_normalize(vp64 + (EYE_AT_INFINITY if to_eye is None else to_eye)).astype(F32)

    @staticmethod
    def _reflection_dot_eye(n64: np.ndarray, vp64: np.ndarray, to_eye: np.ndarray | None) -> np.ndarray:
        """Extension (FIXEDGL_PHONG): ``R (.) E`` with ``R = 2 (L . n) n - L``, formed in float64
        (``R . E`` near 1 is where the power is steep) and capped as the reference caps it."""
        r = 2.0 * np.einsum("ij,ij->i", vp64, n64)[:, None] * n64 - vp64
        r_dot_e = _rowdot(r, EYE_AT_INFINITY if to_eye is None else to_eye)
        capped = np.minimum(np.fmax(r_dot_e, 0.0), CONTRIBUTION_LIMIT)
        return np.where(np.isnan(r_dot_e), 0.0, capped).astype(F32)

    @staticmethod
    def _specular_power(n_dot_vp: np.ndarray, n_dot_h: np.ndarray, shininess: float,
                        shininess_zero: bool) -> np.ndarray:
        lit = n_dot_vp > 0  # f_i: specular is gated on N.L, not on N.H
        if shininess_zero:  # 0^0 = 1
            return lit.astype(F32)
        power = np.minimum(_power(np.fmax(n_dot_h, F32(0)), shininess), LIMIT)
        return np.where(lit, power, F32(0))

    def _combine(self, ambient: np.ndarray, faces: _Faces, materials: tuple[FaceMaterial, FaceMaterial],
                 lighting: LightingState) -> Lit:
        count = len(faces.diffuse[0])
        scene_ambient = _rgb(lighting.model.ambient) + ambient
        colors = []
        for face in range(len(faces.signs)):
            m = materials[face]
            primary = np.empty((count, 4), F32)
            primary[:, :3] = (m.emission[..., :3].astype(F32) + m.ambient[..., :3].astype(F32) * scene_ambient
                              + m.diffuse[..., :3].astype(F32) * faces.diffuse[face])
            specular = m.specular[..., :3].astype(F32) * faces.specular[face]
            secondary = np.zeros((count, 4), F32)
            secondary[:, 3] = 1
            if self.key.separate_specular:
                secondary[:, :3] = specular
            else:
                primary[:, :3] += specular
            primary[:, 3] = m.diffuse[..., 3]
            colors.append((clamp_color(primary), clamp_color(secondary)))
        lit = Lit(*colors[0])
        if len(colors) == 2:
            lit.back_primary, lit.back_secondary = colors[1]
        return lit

"""The everyday float32 evaluator: one plan per lighting key, computing only the live terms.

The result is the same equation as :mod:`fixedgl.lighting.reference`, regrouped so each
material term multiplies once per vertex:

    c_pri = e_cm + a_cm*(a_cs + sum_i w_i a_cli) + d_cm*sum_i w_i (n . VP_i) d_cli
          + s_cm*sum_i w_i f_i (n . h_i)^s_rm s_cli,        w_i = att_i * spot_i

Geometry (vertex-to-light vectors, distances, half vectors, the attenuation and the cone test)
is formed in float64 from the float64 eye-space positions (:mod:`fixedgl.lighting.geometry`), so
no cancellation happens in float32. So are the per-vertex scalars: the dot products, the
factors and their products (a normal of any length keeps its terms); the colors they weight are
summed and multiplied in float32. A directional light seen by the infinite viewer has a constant
half vector, computed once. The factors of each term (``w_i``, then ``n . VP_i`` or
``f_i (n . h_i)^s_rm``) multiply as in the reference, as the sum of their log2: an overflowing power
times a vanishing spot factor is their finite product, and only that product is capped (at
``CONTRIBUTION_LIMIT``; an undefined one, NaN, is 0) before it multiplies the float32 colors.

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
    factor_product,
    falloff_factor,
    light_vector,
    log2_factor,
    log2_power,
)
from fixedgl.lighting.key import LightingKey, LightKey
from fixedgl.lighting.materials import FaceMaterial
from fixedgl.lighting.result import Lit, clamp_color
from fixedgl.state import LightingState, LightState

F32 = np.float32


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
            to_eye = eye_vector(vertex) if key.local_viewer else None  # float64
            for light_key in key.lights:
                light = lighting.lights[light_key.index]
                ambient = self._add_light(light_key, light, normal, vertex, to_eye, ambient, faces, materials)
            return self._combine(ambient, faces, materials, lighting)

    def _add_light(self, lk: LightKey, light: LightState, n64: np.ndarray, vertex: np.ndarray,
                   to_eye: np.ndarray | None, ambient: np.ndarray, faces: _Faces,
                   materials: tuple[FaceMaterial, FaceMaterial]) -> np.ndarray:
        # float64: no cancellation, and w = 0 handled as the spec says
        vp64, distance = light_vector(np.asarray(light.position, dtype=np.float64), vertex)
        log2_weight = self._log2_weight(lk, light, vp64, distance)
        if lk.ambient:
            color = _rgb(light.ambient)
            ambient = ambient + (color if log2_weight is None
                                 else factor_product(log2_weight).astype(F32)[:, None] * color)
        n_dot_vp = _rowdot(n64, vp64)
        n_dot_h = None
        if lk.specular:
            if self.key.phong:  # R . E is the same for both faces: -n reflects L to the same R
                n_dot_h = self._reflection_dot_eye(n64, vp64, to_eye)
            else:
                n_dot_h = _rowdot(n64, self._half_vector(vp64, to_eye))
        for face, sign in enumerate(faces.signs):
            facing = n_dot_vp * sign
            if lk.diffuse:
                cosine = np.fmax(facing, 0.0)  # > 1 for an unnormalized normal; NaN -> 0
                w = factor_product(log2_factor(cosine), 0.0 if log2_weight is None else log2_weight)
                w = w.astype(F32)
                faces.diffuse[face] += w[:, None] * _rgb(light.diffuse)
            if lk.specular:
                base = n_dot_h if self.key.phong else n_dot_h * sign
                log2_power_ = self._log2_specular_power(base, materials[face].shininess,
                                                        self.key.shininess_zero[face])
                s = factor_product(log2_power_, 0.0 if log2_weight is None else log2_weight)
                s = np.where(facing > 0, s, 0.0).astype(F32)  # f_i: gated on N.L, not on N.H
                faces.specular[face] += s[:, None] * _rgb(light.specular)
        return ambient

    @staticmethod
    def _log2_weight(lk: LightKey, light: LightState, vp64: np.ndarray,
                     distance: np.ndarray | None) -> np.ndarray | None:
        """log2 of ``att_i * spot_i`` per vertex (float64), or None when the weight is 1 everywhere."""
        log2_weight = None
        if lk.attenuated and lk.falloff is not None:  # an extension's radius falloff
            log2_weight = log2_factor(falloff_factor(lk.falloff, light.attenuation_radius, distance))
        elif lk.attenuated:
            log2_weight = log2_factor(attenuation_factor(light.attenuation, distance))
        if lk.spot:
            # The cone test is a discontinuity: decide it in float64, as the reference does.
            direction = safe_normalize(np.asarray(light.spot_direction, dtype=np.float64))
            cosine = -_rowdot(np.atleast_2d(vp64), direction)
            inside = cosine >= cutoff_cosine(light.spot_cutoff)
            log2_spot = np.where(inside, log2_power(np.maximum(cosine, 0.0), light.spot_exponent), -np.inf)
            log2_weight = log2_spot if log2_weight is None else log2_weight + log2_spot
        return log2_weight

    @staticmethod
    def _half_vector(vp64: np.ndarray, to_eye: np.ndarray | None) -> np.ndarray:
        """``h_i``, in float64: ``VP + VP_e`` cancels when the light faces the eye, and float32
        would lose the direction there. Constant for a directional light seen by the infinite
        viewer."""
        return safe_normalize(vp64 + (EYE_AT_INFINITY if to_eye is None else to_eye))

    @staticmethod
    def _reflection_dot_eye(n64: np.ndarray, vp64: np.ndarray, to_eye: np.ndarray | None) -> np.ndarray:
        """Extension (FIXEDGL_PHONG): ``R (.) E`` with ``R = 2 (L . n) n - L``, formed and kept in
        float64 (``R . E`` near 1 is where the power is steep); NaN gives 0, as in the reference."""
        r = 2.0 * np.einsum("ij,ij->i", vp64, n64)[:, None] * n64 - vp64
        return np.fmax(_rowdot(r, EYE_AT_INFINITY if to_eye is None else to_eye), 0.0)

    @staticmethod
    def _log2_specular_power(n_dot_h: np.ndarray, shininess: float,
                             shininess_zero: bool) -> np.ndarray | float:
        """log2 of ``(n (.) h_i)^s_rm`` (float64); 0 for shininess 0 (0^0 = 1)."""
        if shininess_zero:
            return 0.0
        return log2_power(np.fmax(n_dot_h, 0.0), shininess)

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

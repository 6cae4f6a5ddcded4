"""The everyday float32 evaluator: one plan per lighting key, computing only the live terms.

The result is the same equation as :mod:`fixedgl.lighting.reference`, regrouped so each
material term multiplies once per vertex:

    c_pri = e_cm + a_cm*(a_cs + sum_i w_i a_cli) + d_cm*sum_i w_i (n . VP_i) d_cli
          + s_cm*sum_i w_i f_i (n . h_i)^s_rm s_cli,        w_i = att_i * spot_i

Geometry (vertex-to-light vectors, distances, half vectors) is formed in float64 from the
float64 eye-space positions, so no cancellation happens in float32; dot products, powers and
color products then run in float32. A directional light seen by the infinite viewer has a
constant half vector, computed once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fixedgl.lighting.eye_space import safe_normalize
from fixedgl.lighting.key import LightingKey, LightKey
from fixedgl.lighting.materials import FaceMaterial
from fixedgl.lighting.result import CONTRIBUTION_LIMIT, Lit, clamp_color
from fixedgl.state import LightingState, LightState

F32 = np.float32
LIMIT = F32(CONTRIBUTION_LIMIT)
EYE_AT_INFINITY = np.array([0.0, 0.0, 1.0])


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
        n = normal.astype(F32)
        point = vertex[:, :3] / vertex[:, 3:4] if key.positional or key.local_viewer else None
        to_eye = safe_normalize(-point) if key.local_viewer else None  # float64
        ambient = np.zeros(3, F32)
        faces = _Faces(count, key.two_side)
        materials = (front, back)
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            for light_key in key.lights:
                light = lighting.lights[light_key.index]
                ambient = self._add_light(light_key, light, n, point, to_eye, ambient, faces, materials)
            return self._combine(ambient, faces, materials, lighting)

    def _add_light(self, lk: LightKey, light: LightState, n: np.ndarray, point: np.ndarray | None,
                   to_eye: np.ndarray | None, ambient: np.ndarray, faces: _Faces,
                   materials: tuple[FaceMaterial, FaceMaterial]) -> np.ndarray:
        position = np.asarray(light.position, dtype=np.float64)
        if lk.directional:
            vp64 = safe_normalize(position[:3])
            distance = None
        else:
            offset = position[:3] / position[3] - point  # float64: no cancellation
            distance = np.sqrt(np.einsum("ij,ij->i", offset, offset))
            vp64 = offset / np.where(distance > 0, distance, 1.0)[:, None]
        vp = vp64.astype(F32)
        weight = self._weight(lk, light, vp64, distance)
        if lk.ambient:
            color = _rgb(light.ambient)
            ambient = ambient + (color if weight is None else weight[:, None] * color)
        n_dot_vp = _rowdot(n, vp)
        n_dot_h = _rowdot(n, self._half_vector(vp64, to_eye)) if lk.specular else None
        for face, sign in enumerate(faces.signs):
            facing = n_dot_vp * F32(sign)
            if lk.diffuse:
                w = np.maximum(facing, F32(0))  # > 1 for an unnormalized normal
                w = np.minimum(w if weight is None else w * weight, LIMIT)
                faces.diffuse[face] += w[:, None] * _rgb(light.diffuse)
            if lk.specular:
                s = self._specular_power(facing, n_dot_h * F32(sign), materials[face].shininess,
                                         self.key.shininess_zero[face])
                s = s if weight is None else np.minimum(s * weight, LIMIT)
                faces.specular[face] += s[:, None] * _rgb(light.specular)
        return ambient

    @staticmethod
    def _weight(lk: LightKey, light: LightState, vp64: np.ndarray,
                distance: np.ndarray | None) -> np.ndarray | None:
        """``att_i * spot_i`` per vertex, or None when it is 1 everywhere."""
        weight = None
        if lk.attenuated:
            k0, k1, k2 = light.attenuation
            denominator = (k0 + k1 * distance + k2 * distance * distance).astype(F32)
            weight = np.minimum(F32(1) / denominator, LIMIT)
        if lk.spot:
            # The cone test is a discontinuity: decide it in float64, as the reference does.
            direction = safe_normalize(np.asarray(light.spot_direction, dtype=np.float64))
            cosine = -_rowdot(np.atleast_2d(vp64), direction)
            inside = cosine >= np.cos(np.radians(light.spot_cutoff))
            power = np.power(np.maximum(cosine, 0.0).astype(F32), F32(light.spot_exponent))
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
    def _specular_power(n_dot_vp: np.ndarray, n_dot_h: np.ndarray, shininess: float,
                        shininess_zero: bool) -> np.ndarray:
        lit = n_dot_vp > 0  # f_i: specular is gated on N.L, not on N.H
        if shininess_zero:  # 0^0 = 1
            return lit.astype(F32)
        power = np.minimum(np.power(np.maximum(n_dot_h, F32(0)), F32(shininess)), LIMIT)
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

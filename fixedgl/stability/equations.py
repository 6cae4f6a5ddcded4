"""The lighting equation of GL 2.1 section 2.14.1 evaluated on a :class:`Scene`, literally, in
IEEE float64, with no safeguard of any kind.

This is the yardstick of the stability suite, independent of fixedgl's state machine and
evaluators: matrices are composed from the scene's calls in float64 (a repeated glRotate is the
rotation by the total angle), the normal matrix is the true inverse transpose (a singular
modelview raises no fallback: its normals are NaN), and every division, power and product is
the plain IEEE operation, so an undefined case shows up as NaN or inf instead of being given a
value. The spec's rules for w = 0 (section 2.14.1, the unit vector ``P1P2``) are followed: a
vertex at infinity (w = 0) sees a positional light along the reverse of its own direction, at
infinite distance.
"""

from __future__ import annotations

import math

import numpy as np

from fixedgl.stability.scene import TRACKED_TERMS, Light, Material, Scene, compose

EYE = np.array([0.0, 0.0, 0.0, 1.0])


def _unit(v: np.ndarray) -> np.ndarray:
    with np.errstate(all="ignore"):
        return v / np.sqrt(np.sum(v * v, axis=-1, keepdims=True))


def _direction(p1: np.ndarray, p2: np.ndarray) -> np.ndarray:
    """The spec's unit vector ``P1P2`` from homogeneous points (..., 4), with its w = 0 rules."""
    w1, w2 = p1[..., 3:4], p2[..., 3:4]
    with np.errstate(all="ignore"):
        finite = p2[..., :3] / w2 - p1[..., :3] / w1
    return _unit(np.where(w1 == 0, np.where(w2 == 0, p2[..., :3] - p1[..., :3], -p1[..., :3]),
                          np.where(w2 == 0, p2[..., :3], finite)))


def _distance(p1: np.ndarray, p2: np.ndarray) -> np.ndarray:
    """``||P1P2||`` as the spec's attenuation reads it: infinite when one point is at infinity."""
    with np.errstate(all="ignore"):
        offset = p2[..., :3] / p2[..., 3:4] - p1[..., :3] / p1[..., 3:4]
        distance = np.sqrt(np.sum(offset * offset, axis=-1))
    return np.where((p1[..., 3] == 0) | (p2[..., 3] == 0), np.inf, distance)


def eye_space(s: Scene) -> dict[str, np.ndarray]:
    """Eye-space vertices (N, 4) and normals (N, 3, after GL_NORMALIZE / GL_RESCALE_NORMAL),
    per light its eye-space position (4,) and unit spot direction (3,)."""
    light_mv, draw_mv = compose(s.light_ops), compose(s.draw_ops)
    vertices = s.homogeneous_vertices() @ draw_mv.T
    upper = draw_mv[:3, :3]
    try:
        inverse = np.linalg.inv(upper)
    except np.linalg.LinAlgError:
        inverse = np.full((3, 3), np.nan)  # no inverse: the normal transform is undefined
    with np.errstate(all="ignore"):
        normals = s.array("normals") @ inverse  # rows: (M^-T n)^T = n^T M^-1
        if s.normalize:
            normals = _unit(normals)
        elif s.rescale_normal:
            normals = normals / math.sqrt(float(np.sum(inverse[2] ** 2)))
        positions = np.array([light_mv @ np.array(light.position) for light in s.lights]).reshape(-1, 4)
        directions = _unit(np.array([light_mv[:3, :3] @ np.array(light.spot_direction)
                                     for light in s.lights]).reshape(-1, 3))
    return {"vertices": vertices, "normals": normals, "light_positions": positions,
            "spot_directions": directions}


def _material(s: Scene, material: Material, colors: np.ndarray) -> dict[str, np.ndarray]:
    tracked = TRACKED_TERMS[s.color_material] if s.color_material is not None else ()
    return {term: colors if term in tracked else np.array(getattr(material, term))
            for term in ("ambient", "diffuse", "specular", "emission")}


def _light_term(s: Scene, light: Light, position: np.ndarray, spot_direction: np.ndarray,
                vertex: np.ndarray, normal: np.ndarray, m: dict[str, np.ndarray],
                shininess: float) -> np.ndarray:
    """``att_i spot_i [a_cm a_cli + (n . VP) d_cm d_cli + f_i (n . h)^s s_cm s_cli]``, (N, 3)."""
    vp = _direction(vertex, np.broadcast_to(position, vertex.shape))
    with np.errstate(all="ignore"):
        if position[3] == 0:
            att = np.ones(len(vertex))
        else:
            k0, k1, k2 = light.attenuation
            d = _distance(vertex, np.broadcast_to(position, vertex.shape))
            att = 1.0 / (k0 + k1 * d + k2 * d * d)
        spot = np.ones(len(vertex))
        if light.spot_cutoff != 180.0:
            cosine = -np.sum(vp * spot_direction, axis=-1)
            cutoff = 0.0 if light.spot_cutoff == 90.0 else math.cos(math.radians(light.spot_cutoff))
            spot = np.where(cosine >= cutoff, np.maximum(cosine, 0.0) ** light.spot_exponent, 0.0)
        to_eye = _direction(vertex, np.broadcast_to(EYE, vertex.shape)) if s.local_viewer \
            else np.array([0.0, 0.0, 1.0])
        h = _unit(vp + to_eye)
        n_dot_vp = np.sum(normal * vp, axis=-1)
        f = np.where(np.isnan(n_dot_vp), np.nan, (n_dot_vp > 0).astype(float))
        power = np.maximum(np.sum(normal * h, axis=-1), 0.0) ** shininess
        terms = (m["ambient"][..., :3] * np.array(light.ambient[:3])
                 + np.maximum(n_dot_vp, 0.0)[:, None] * m["diffuse"][..., :3] * np.array(light.diffuse[:3])
                 + (f * power)[:, None] * m["specular"][..., :3] * np.array(light.specular[:3]))
        return (att * spot)[:, None] * terms


def equations(s: Scene, face: str = "front") -> np.ndarray:
    """The unclamped primary color (N, 4) of every vertex for ``face`` ("front", or "back": the
    back material and the negated normal), NaN or inf wherever the arithmetic is undefined."""
    eye = eye_space(s)
    vertex, normal = eye["vertices"], eye["normals"] * (1.0 if face == "front" else -1.0)
    colors = s.array("colors")
    m = _material(s, s.material if face == "front" else s.back, colors)
    shininess = (s.material if face == "front" else s.back).shininess
    color = np.zeros((len(vertex), 4))
    with np.errstate(all="ignore"):
        color[:, :3] = m["emission"][..., :3] + m["ambient"][..., :3] * np.array(s.model_ambient[:3])
        for light, position, direction in zip(s.lights, eye["light_positions"], eye["spot_directions"]):
            color[:, :3] += _light_term(s, light, position, direction, vertex, normal, m, shininess)
    color[:, 3] = m["diffuse"][..., 3]
    return color


def clamped(color: np.ndarray) -> np.ndarray:
    """Clamped to [0, 1] as the spec clamps; NaN stays NaN (the equations give no value)."""
    return np.where(np.isnan(color), np.nan, np.clip(color, 0.0, 1.0))


def window_area(s: Scene) -> np.ndarray:
    """Twice the signed window-space area of each triangle of a "triangles" scene (> 0:
    counter-clockwise), from float64 window coordinates."""
    eye = eye_space(s)["vertices"]
    clip = eye @ compose(s.projection).T
    with np.errstate(all="ignore"):
        ndc = clip[:, :2] / clip[:, 3:4]
    xy = ndc.reshape(-1, 3, 2)
    a, b, c = xy[:, 0], xy[:, 1], xy[:, 2]
    return (a[:, 0] - c[:, 0]) * (b[:, 1] - c[:, 1]) - (a[:, 1] - c[:, 1]) * (b[:, 0] - c[:, 0])

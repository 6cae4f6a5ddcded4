"""The stability cases and error-growth sweeps (``fixedgl.stability``) as compat scenes, so that
they run on Mesa.

Each scene applies one case with ``fixedgl.stability.scene.apply``, draws it in GL_FEEDBACK /
GL_3D_COLOR mode and returns the raw stream, the errors GL recorded and the modelview matrix GL
ended with. Importing this module registers the scenes (the Mesa runner imports it in its
subprocess; it makes no GL call at import). ``MESA_DIVERGENCES`` names, for the vertices where
Mesa 22.3 gives another value than fixedgl, why and what Mesa gives.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, add_scene
from compat_tests.scenes.capture import feedback
from compat_tests.scenes.common import errors
from fixedgl.stability.catalogue import BASE_MATERIAL, CASES, LIGHT_OFF, NORMAL_FREE, W_VALUES
from fixedgl.stability.equations import clamped, equations, eye_space
from fixedgl.stability.growth import sweeps
from fixedgl.stability.scene import Scene, apply, draw

PREFIX = "stability: "


def _capture(s: Scene) -> Any:
    eye = eye_space(s)["vertices"]
    size = 16 + 16 * len(s.vertices)

    def capture(gl: GLModule) -> dict[str, Any]:
        apply(gl, s)
        setup_errors = errors(gl)
        captured = feedback(gl, lambda g: draw(g, s, eye), size=size)
        return {"setup_errors": setup_errors, "draw_errors": errors(gl), "feedback": captured,
                "modelview": [float(v) for v in gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX).reshape(-1)]}

    return capture


def _register(name: str, s: Scene) -> str:
    scene_name = PREFIX + name
    add_scene(scene_name, _capture(s))
    return scene_name


# Scene names by case name, and by (sweep, series, index along the sweep).
SCENE_NAMES = {name: _register(name, s) for name, s in CASES.items()}
SWEEP_SCENE_NAMES = {(sweep.name, series, k): _register(f"{sweep.name} / {series} / {x:g}", s)
                     for sweep in sweeps() for series, points in sweep.series.items()
                     for k, (x, s) in enumerate(points)}


# --- what Mesa 22.3 does differently ---------------------------------------------------------

MesaColor = Callable[[Scene, int], np.ndarray]


def _constant(rgb: tuple[float, float, float]) -> MesaColor:
    return lambda s, k: np.array(rgb)


def _nan_to_one(s: Scene, k: int) -> np.ndarray:
    """The equations' value with every undefined (NaN) channel 1: llvmpipe clamps NaN to 1."""
    color = equations(s)[k, :3]
    return np.where(np.isnan(color), 1.0, np.clip(color, 0.0, 1.0))


def _vertex_w_ignored(s: Scene, k: int) -> np.ndarray:
    """The equations' value for the vertex (x, y, z, 1) in place of (x, y, z, w); where that
    point is within 1e-18 of the eye, float32's |V|^2 underflows, the local viewer's VP_e is NaN
    and the specular term drops out."""
    affine = replace(s, vertices=tuple(v[:3] for v in s.vertices))
    if max(abs(c) for c in s.vertices[k][:3]) < 1e-18:
        affine = replace(affine, material=replace(s.material, specular=(0.0, 0.0, 0.0, 1.0)))
    return clamped(equations(affine))[k, :3]


@dataclass(frozen=True)
class MesaDivergence:
    """Where Mesa 22.3 gives another value than fixedgl: why, and the RGB Mesa gives (measured;
    a function of the scene and the vertex index)."""

    why: str
    mesa: MesaColor


_LOST_NORMAL = ("GL_NORMALIZE in float32: n . n underflows (or is flushed as a denormal) or overflows, "
                "the normal becomes 0 or NaN and only the normal-free terms remain")
_NO_INVERSE = "the float32 inverse of glScalef(1e-40) overflows: the normal is lost"
_STRICT_CONE = "the cone test is strict (-VP . s > cos(cutoff)): the cone's boundary is outside"
# (case, vertex label) -> divergence. Every other vertex of the catalogue agrees within 2e-5.
MESA_DIVERGENCES: dict[tuple[str, str], MesaDivergence] = {
    **{("normals, GL_NORMALIZE", label): MesaDivergence(_LOST_NORMAL, _constant(NORMAL_FREE))
       for label in ("denormal 1e-40", "tiny 1e-20", "huge 1e30", "float32 max 3e38")},
    ("modelview glScalef(1e-40, 1, 1)", "normal (0, 0, 1)"): MesaDivergence(
        _NO_INVERSE, _constant(NORMAL_FREE)),
    ("light at the vertex, attenuation (1, 0, 1)", "at the light"): MesaDivergence(
        "0/0 in the normalized light vector times the attenuation: NaN, clamped to 1", _nan_to_one),
    ("vertex at the eye, local viewer", "at the eye"): MesaDivergence(
        "the local viewer's VP_e is 0/0 = NaN: the specular term is dropped",
        lambda s, k: np.add(NORMAL_FREE, BASE_MATERIAL.diffuse[:3])),
    ("spot cutoff 0", "on the axis"): MesaDivergence(_STRICT_CONE, _constant(LIGHT_OFF)),
    ("spot cutoff 90, exponent 0", "90 deg"): MesaDivergence(_STRICT_CONE, _constant(LIGHT_OFF)),
    **{("vertex w", label): MesaDivergence(
        "lighting uses the vertex's x, y, z as if w were 1 (the point (x/w, y/w, z/w) only for w = 1)",
        _vertex_w_ignored) for label in W_VALUES if label != "w = 1"},
    **{("NaN and Inf in the material", label): MesaDivergence(
        "NaN (a NaN color, Inf times 0) is clamped to 1", _nan_to_one) for label in ("lit", "facing away")},
}

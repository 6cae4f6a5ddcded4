"""Per-vertex lighting: the float64 reference evaluator and the fast float32 ones.

:func:`light_arrays` is the front door (``fixedgl.light``), :func:`light_eye_space` the
pipeline's. float32 batches of 4096 vertices or more run the fused kernel of their state
(:mod:`fixedgl.lighting.fused`, docs/kernels.md), which takes object-space arrays as they are;
otherwise the vertices and normals go to eye space in float64, the material is resolved per face
(color material) and the numpy plan of the state's key (:mod:`fixedgl.lighting.fast`) or the
reference lights them.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.lighting.eye_space import eye_normals, eye_positions
from fixedgl.lighting.fast import PLAN_CACHE_STATS, plan_for
from fixedgl.lighting.kernels import FUSED_SMALL_VERTICES, fused_available
from fixedgl.lighting.key import LightingKey, lighting_key
from fixedgl.lighting.materials import face_material
from fixedgl.lighting.reference import light_reference
from fixedgl.lighting.result import Lit, clamp_color
from fixedgl.state import MAX_LIGHTS, LightingState, MaterialState

if TYPE_CHECKING:
    from fixedgl.context import Context

PRECISIONS = ("float32", "float64")
__all__ = ["Lit", "LightingKey", "PLAN_CACHE_STATS", "PRECISIONS", "light_arrays", "light_eye_space",
           "state_key"]


def _array(name: str, value: Any, widths: tuple[int, ...], count: int | None) -> np.ndarray:
    if isinstance(value, np.ndarray) and value.dtype in (np.float32, np.float64):
        array = value  # read as it is: float32 and float64 arrays are not copied
    else:
        array = convert.numeric_array(f"fixedgl.light: {name}", value, "an array of numbers")
    if array.ndim == 1 and count is not None and array.shape[0] in widths:
        array = np.broadcast_to(array, (count, array.shape[0]))  # one value for every vertex
    if array.ndim != 2 or array.shape[1] not in widths:
        shapes = " or ".join(f"(N, {w})" for w in widths)
        raise ValueError(f"fixedgl.light: {name} must have shape {shapes}, got {array.shape}")
    if count is not None and array.shape[0] != count:
        raise ValueError(f"fixedgl.light: {name} has {array.shape[0]} rows for {count} vertices")
    return array


def _homogeneous(vertices: np.ndarray) -> np.ndarray:
    if vertices.shape[1] == 4:
        return vertices
    return np.concatenate([vertices, np.ones((len(vertices), 1))], axis=1)


def _rgba(colors: np.ndarray) -> np.ndarray:
    if colors.shape[1] == 4:
        return colors
    return np.concatenate([colors, np.ones((len(colors), 1))], axis=1)


def enabled_lights(ctx: Context) -> list[int]:
    return [i for i in range(MAX_LIGHTS) if ctx.enabled[gl.GL_LIGHT0 + i]]


def state_key(ctx: Context) -> LightingKey:
    """The lighting key of ``ctx``'s current state (what the fast evaluator specialises on)."""
    return lighting_key(ctx.lighting, enabled_lights(ctx), ctx.enabled[gl.GL_COLOR_MATERIAL])


def light_arrays(ctx: Context, vertices: Any, normals: Any = None, colors: Any = None, *,
                 precision: str = "float32") -> Lit:
    """Light object-space ``vertices`` (N, 3) or (N, 4) with ``ctx``'s state and modelview.

    ``normals`` (N, 3) default to the current normal, ``colors`` (N, 3) or (N, 4) to the current
    color; a single row applies to every vertex. ``precision`` is "float32" (the fast evaluator)
    or "float64" (the reference). With lighting disabled the result is the clamped colors.
    """
    if precision not in PRECISIONS:
        raise ValueError(f"fixedgl.light: precision must be one of {PRECISIONS}, got {precision!r}")
    v = _array("vertices", vertices, (3, 4), None)
    count = len(v)
    n = _array("normals", ctx.current.normal if normals is None else normals, (3,), count)
    c = _rgba(_array("colors", ctx.current.color if colors is None else colors, (3, 4), count))
    if precision == "float32" and ctx.enabled[gl.GL_LIGHTING]:
        lit = _light_fused(ctx, ctx.lighting, v, False, n, c)
        if lit is not None:
            return lit
    eye_vertex = eye_positions(ctx.modelview, _homogeneous(v))
    return light_eye_space(ctx, eye_vertex, n, c, precision=precision)


def _normal_mode(ctx: Context) -> str:
    if ctx.enabled[gl.GL_NORMALIZE]:
        return "normalize"
    return "rescale" if ctx.enabled[gl.GL_RESCALE_NORMAL] else "none"


def _light_fused(ctx: Context, lighting: LightingState, positions: np.ndarray, eye_input: bool,
                 normals: np.ndarray, colors: np.ndarray) -> Lit | None:
    """The fused kernel's result (:mod:`fixedgl.lighting.fused`), or None where it does not apply
    (numba missing, a small batch, an extension's model, extreme state values)."""
    if not fused_available() or len(positions) < FUSED_SMALL_VERTICES:
        return None
    from fixedgl.lighting.fused import light_fused

    color_material = ctx.enabled[gl.GL_COLOR_MATERIAL]
    key = lighting_key(lighting, enabled_lights(ctx), color_material)

    def relight(rows: np.ndarray) -> Lit:
        eye = positions[rows] if eye_input else eye_positions(ctx.modelview, _homogeneous(positions[rows]))
        exact = _light_eye_space(ctx, lighting, eye, normals[rows], colors[rows], "float64")
        return Lit(*(None if c is None else c.astype(np.float32) for c in
                     (exact.primary, exact.secondary, exact.back_primary, exact.back_secondary)))

    return light_fused(key, lighting, (lighting.front, lighting.back), ctx.modelview, _normal_mode(ctx),
                       positions, eye_input, normals, colors if color_material else None, relight)


def light_eye_space(ctx: Context, eye_vertex: np.ndarray, normals: np.ndarray, colors: np.ndarray, *,
                    precision: str = "float32", materials: tuple[MaterialState, MaterialState] | None = None,
                    ) -> Lit:
    """Light vertices already in eye space (N, 4); ``normals`` (N, 3) are still in object space.

    ``materials`` replaces the (front, back) material of the state, for a run of vertices that was
    given its own material between glBegin and glEnd.
    """
    count = len(eye_vertex)
    dtype = np.float32 if precision == "float32" else np.float64
    if not ctx.enabled[gl.GL_LIGHTING]:
        secondary = np.broadcast_to(np.asarray(ctx.current.secondary_color), (count, 4))
        return Lit(clamp_color(colors).astype(dtype), clamp_color(secondary).astype(dtype))
    lighting = ctx.lighting
    if materials is not None:
        lighting = replace(lighting, front=materials[0], back=materials[1])
    if precision == "float32":
        lit = _light_fused(ctx, lighting, eye_vertex, True, normals, colors)
        if lit is not None:
            return lit
    return _light_eye_space(ctx, lighting, eye_vertex, normals, colors, precision)


def _light_eye_space(ctx: Context, lighting: LightingState, eye_vertex: np.ndarray, normals: np.ndarray,
                     colors: np.ndarray, precision: str) -> Lit:
    """The numpy evaluators: the float64 reference or the float32 plan of the state's key."""
    eye_normal = eye_normals(ctx.modelview, normals, ctx.enabled[gl.GL_NORMALIZE],
                             ctx.enabled[gl.GL_RESCALE_NORMAL])
    tracking = lighting.color_material if ctx.enabled[gl.GL_COLOR_MATERIAL] else None
    front = face_material(lighting.front, "front", tracking, colors)
    back = face_material(lighting.back, "back", tracking, colors)
    lights = enabled_lights(ctx)
    if precision == "float64":
        return light_reference([lighting.lights[i] for i in lights], lighting.model, front, back,
                               eye_vertex, eye_normal)
    key = lighting_key(lighting, lights, tracking is not None)
    return plan_for(key).evaluate(lighting, front, back, eye_vertex, eye_normal)

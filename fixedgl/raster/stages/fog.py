"""Fog (GL 2.1 section 3.10): the fog factor f from the fragment's fog coordinate c by the fog
mode, clamped to [0, 1], then C = f * C + (1 - f) * fog color for red, green and blue (alpha is
unchanged).

    GL_LINEAR: f = (end - c) / (end - start)
    GL_EXP:    f = exp(-density * c)
    GL_EXP2:   f = exp(-(density * c)^2)

c is computed per vertex (:func:`fixedgl.pipeline.vertices.fog_coordinates`: |z_eye| for
GL_FRAGMENT_DEPTH, |fog coordinate| for GL_FOG_COORD, as llvmpipe's fixed-function vertex shader
does) and interpolated perspective-correctly to the fragment."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.pipeline.batch import WindowPrimitives
from fixedgl.raster.fragments import Fragments, interpolate

if TYPE_CHECKING:
    from fixedgl.context import Context


@dataclass(frozen=True)
class Fog:
    mode: int
    density: float
    start: float
    end: float
    color: tuple[float, float, float, float]


def snapshot(ctx: Context) -> Fog | None:
    if not ctx.enabled[gl.GL_FOG]:
        return None
    fog = ctx.fog
    return Fog(fog.mode, fog.density, fog.start, fog.end, fog.color)


def coordinates(fragments: Fragments, primitives: WindowPrimitives) -> np.ndarray:
    """Each fragment's fog coordinate c, (n,) float32 (0 where the primitives carry none)."""
    per_vertex = primitives.fog
    if per_vertex is None:
        per_vertex = np.broadcast_to(np.zeros(1), (*primitives.window.shape[:2], 1))
    return interpolate(fragments, per_vertex)[:, 0].astype(np.float32)


def factors(state: Fog, c: np.ndarray) -> np.ndarray:
    """The fog factor f of each fog coordinate, clamped to [0, 1], in float32 as a shader computes it."""
    c = c.astype(np.float32)
    if state.mode == gl.GL_LINEAR:
        span = np.float32(state.end - state.start)
        with np.errstate(divide="ignore", invalid="ignore"):
            scale = np.float32(1.0) / span
        f = (np.float32(state.end) - c) * scale
    else:
        d = np.float32(state.density) * c
        f = np.exp2(-(d * d if state.mode == gl.GL_EXP2 else d) * np.float32(np.log2(np.e)))
    return np.clip(np.nan_to_num(f, nan=0.0), 0.0, 1.0).astype(np.float32)


def apply(state: Fog, fragments: Fragments, primitives: WindowPrimitives, colors: np.ndarray) -> np.ndarray:
    f = factors(state, coordinates(fragments, primitives))[:, None]
    fog_color = np.asarray(state.color[:3], dtype=np.float32)
    out = colors.copy()
    out[:, :3] = f * colors[:, :3] + (np.float32(1.0) - f) * fog_color
    return out

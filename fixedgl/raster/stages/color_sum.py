"""The color sum (GL 2.1 section 3.9): the secondary color is added to the textured color when
lighting or GL_COLOR_SUM is enabled; the sum is clamped to [0, 1] (fixed-point color buffers)."""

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
class ColorSum:
    adds_secondary: bool


def snapshot(ctx: Context) -> ColorSum:
    return ColorSum(bool(ctx.enabled[gl.GL_LIGHTING] or ctx.enabled[gl.GL_COLOR_SUM]))


def apply(state: ColorSum, fragments: Fragments, primitives: WindowPrimitives,
          colors: np.ndarray) -> np.ndarray:
    if state.adds_secondary:
        secondary = interpolate(fragments, primitives.secondary)
        colors = colors.copy()
        colors[:, :3] += secondary[:, :3].astype(np.float32)
    return np.clip(colors, 0.0, 1.0).astype(np.float32, copy=False)

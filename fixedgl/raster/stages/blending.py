"""Blending (GL 2.1 section 4.1.8): source and destination colors combined by
glBlendEquationSeparate's equations with glBlendFuncSeparate's factors and the constant color."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.state import ColorBufferState


@dataclass(frozen=True)
class Blending:
    equation_rgb: int
    equation_alpha: int
    src_rgb: int
    dst_rgb: int
    src_alpha: int
    dst_alpha: int
    constant: tuple[float, float, float, float]

    @classmethod
    def of(cls, state: ColorBufferState) -> Blending:
        return cls(state.blend_equation_rgb, state.blend_equation_alpha, state.blend_src_rgb,
                   state.blend_dst_rgb, state.blend_src_alpha, state.blend_dst_alpha, state.blend_color)

    @property
    def is_identity(self) -> bool:
        """Whether blending writes the source color unchanged (ONE, ZERO with an adding equation)."""
        terms = ((self.equation_rgb, self.src_rgb, self.dst_rgb),
                 (self.equation_alpha, self.src_alpha, self.dst_alpha))
        return all(eq in (gl.GL_FUNC_ADD, gl.GL_FUNC_SUBTRACT) and src == gl.GL_ONE and dst == gl.GL_ZERO
                   for eq, src, dst in terms)


def _factor(factor: int, src: np.ndarray, dst: np.ndarray, constant: np.ndarray) -> np.ndarray:
    """One glBlendFunc factor for every fragment, (n, 4)."""
    if factor == gl.GL_ZERO:
        return np.zeros_like(src)
    if factor == gl.GL_ONE:
        return np.ones_like(src)
    if factor == gl.GL_SRC_COLOR:
        return src
    if factor == gl.GL_ONE_MINUS_SRC_COLOR:
        return 1 - src
    if factor == gl.GL_DST_COLOR:
        return dst
    if factor == gl.GL_ONE_MINUS_DST_COLOR:
        return 1 - dst
    if factor in (gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_DST_ALPHA, gl.GL_ONE_MINUS_DST_ALPHA):
        alpha = (src if factor in (gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA) else dst)[:, 3:4]
        alpha = np.repeat(alpha, 4, axis=1)
        return alpha if factor in (gl.GL_SRC_ALPHA, gl.GL_DST_ALPHA) else 1 - alpha
    if factor == gl.GL_SRC_ALPHA_SATURATE:
        f = np.minimum(src[:, 3:4], 1 - dst[:, 3:4])
        return np.concatenate([f, f, f, np.ones_like(f)], axis=1)
    if factor == gl.GL_CONSTANT_COLOR:
        return np.broadcast_to(constant, src.shape)
    if factor == gl.GL_ONE_MINUS_CONSTANT_COLOR:
        return np.broadcast_to(1 - constant, src.shape)
    if factor == gl.GL_CONSTANT_ALPHA:
        return np.broadcast_to(constant[3], src.shape)
    return np.broadcast_to(1 - constant[3], src.shape)  # GL_ONE_MINUS_CONSTANT_ALPHA


BlendEquation = Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]
# glBlendEquation's modes: (source, destination, source factor, destination factor) -> result.
BLEND_EQUATIONS: dict[int, BlendEquation] = {
    gl.GL_FUNC_ADD: lambda s, d, sf, df: s * sf + d * df,
    gl.GL_FUNC_SUBTRACT: lambda s, d, sf, df: s * sf - d * df,
    gl.GL_FUNC_REVERSE_SUBTRACT: lambda s, d, sf, df: d * df - s * sf,
    gl.GL_MIN: lambda s, d, sf, df: np.minimum(s, d),
    gl.GL_MAX: lambda s, d, sf, df: np.maximum(s, d),
}


def blend(state: Blending, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Source colors blended with destination colors, (n, 4) in [0, 1], with the RGB and the alpha
    equations and factors."""
    constant = np.asarray(state.constant, dtype=np.float32)

    def blended(equation: int, src_factor: int, dst_factor: int) -> np.ndarray:
        return BLEND_EQUATIONS[equation](src, dst, _factor(src_factor, src, dst, constant),
                                         _factor(dst_factor, src, dst, constant))

    rgb = blended(state.equation_rgb, state.src_rgb, state.dst_rgb)
    alpha_terms = (state.equation_alpha, state.src_alpha, state.dst_alpha)
    if alpha_terms == (state.equation_rgb, state.src_rgb, state.dst_rgb):
        return rgb
    return np.concatenate([rgb[:, :3], blended(*alpha_terms)[:, 3:]], axis=1)

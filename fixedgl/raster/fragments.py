"""Fragments: what rasterization produces, and the texture lookups that color them (GL 2.1
sections 3.8 and 3.9).

A :class:`Fragments` batch holds, for each fragment, its window position, window z, the index
of the primitive it came from and perspective-correct weights of that primitive's vertices
(attribute = sum of weight_k * vertex_k attribute). Fragments are in primitive order.

:func:`textured` applies unit 0's texture to fragment colors; :mod:`fixedgl.raster.stages`
runs it, with every other fragment stage, in the order of GL 2.1 chapter 4.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.pipeline.batch import WindowPrimitives
from fixedgl.raster.state import TextureEnvState
from fixedgl.raster.textures import TextureObject, apply_env, combine, sample

if TYPE_CHECKING:
    from fixedgl.context import Context


# Perspective-correct weights of a primitive's vertices at pixel-center positions:
# (x, y, primitive index) -> (n, k).
Weigher = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]


class Fragments:
    """Fragments in primitive order: window position, window z, primitive index, and the
    vertex weights, given or computed on first use by ``weigher`` (so fragments the depth test
    rejects never pay for them). ``quad_height``: the framebuffer's height when the texture's
    level of detail is needed (derivatives are taken per 2x2 quad, see :meth:`lod_weights`)."""

    def __init__(self, x: np.ndarray, y: np.ndarray, z: np.ndarray, prim: np.ndarray,
                 weights: np.ndarray | None = None, weigher: Weigher | None = None,
                 quad_height: int | None = None) -> None:
        if weights is None and weigher is None:
            raise ValueError("Fragments need weights or a weigher")
        self.x, self.y, self.z, self.prim = x, y, z, prim
        self._weights = weights
        self.weigher = weigher
        self.quad_height = quad_height

    def __len__(self) -> int:
        return len(self.x)

    @property
    def weights(self) -> np.ndarray:
        """(n, k) perspective-correct vertex weights at the pixel centers."""
        if self._weights is None:
            assert self.weigher is not None
            self._weights = self.weigher(self.x + 0.5, self.y + 0.5, self.prim)
        return self._weights

    def lod_weights(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """Weights at the top-left pixel of each fragment's 2x2 quad and at its neighbours to the
        right and below: llvmpipe shades quads (aligned in its y-down rows) and takes each
        quad's derivatives there. None when not requested."""
        if self.quad_height is None or self.weigher is None:
            return None
        top = self.quad_height - 1
        quad_x = (self.x - (self.x & 1)) + 0.5
        quad_y = (top - ((top - self.y) & ~1)) + 0.5
        return (self.weigher(quad_x, quad_y, self.prim), self.weigher(quad_x + 1.0, quad_y, self.prim),
                self.weigher(quad_x, quad_y - 1.0, self.prim))

    def take(self, index: np.ndarray) -> Fragments:
        """The fragments ``index`` (in that order)."""
        weights = None if self._weights is None else self._weights[index]
        return Fragments(self.x[index], self.y[index], self.z[index], self.prim[index], weights,
                         self.weigher, self.quad_height)


def interpolate(fragments: Fragments, values: np.ndarray, weights: np.ndarray | None = None,
                gathered: np.ndarray | None = None) -> np.ndarray:
    """Per-fragment attribute from per-vertex ``values`` (M, k, c): (n, c) float64.
    ``weights``: other weights than the fragments' own; ``gathered``: ``values[fragments.prim]``
    if the caller already has it."""
    if values.strides[0] == 0 and values.strides[1] == 0:  # one constant for every vertex
        return np.broadcast_to(np.asarray(values[0, 0], dtype=np.float64), (len(fragments), values.shape[2]))
    weights = fragments.weights if weights is None else weights
    if gathered is None:
        gathered = values[fragments.prim]
    return np.einsum("nk,nkc->nc", weights, gathered)


# Unit 0's targets in GL's precedence (GL 2.1 section 3.8.15): the cube map over 3D over 2D over
# 1D. 2D and 1D textures are drawn; an enabled 3D or cube map texture is state only (nothing drawn).
TARGET_PRECEDENCE = (gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D)
DRAWN_TARGETS = (gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D)


def sampled_texture(ctx: Context) -> tuple[TextureObject, int] | None:
    """The texture unit 0 samples and its target, or None (no target enabled, the enabled one is
    incomplete, or it is a 3D or cube map texture). The other units are state only."""
    for target in TARGET_PRECEDENCE:
        if ctx.enabled[(0, target)]:
            if target not in DRAWN_TARGETS:
                return None
            texture = ctx.textures.get(target, ctx.texture_units[0].bindings.name(target))
            return (texture, target) if texture.complete() else None
    return None


def active_texture(ctx: Context) -> TextureObject | None:
    """The texture unit 0 samples (see :func:`sampled_texture`), or None."""
    sampled = sampled_texture(ctx)
    return None if sampled is None else sampled[0]


def needs_lod(texture: TextureObject | None) -> bool:
    """Whether sampling depends on the level of detail (minification differs from magnification)."""
    if texture is None:
        return False
    params = texture.params
    return params.min_filter != params.mag_filter


def _lod(fragments: Fragments, texcoords: np.ndarray, gathered: np.ndarray | None,
         texture: TextureObject) -> np.ndarray | None:
    """The level of detail log2(rho) per fragment (GL 2.1 eq. 3.20, with the approximation
    rho = the largest |derivative| that GL allows and llvmpipe uses); None where the rasterizer
    gives no derivatives (points, lines: magnification)."""
    lod_weights = fragments.lod_weights() if needs_lod(texture) else None
    if lod_weights is None:
        return None
    base = texture.base_image()
    assert base is not None
    scale = np.array([base.width, base.height], dtype=np.float64)
    coords = []
    for weights in lod_weights:
        at = interpolate(fragments, texcoords, weights, gathered)
        with np.errstate(divide="ignore", invalid="ignore"):
            q = np.where(at[:, 2] == 0, 1.0, at[:, 2])
            coords.append(np.stack([at[:, 0] / q, at[:, 1] / q], axis=1) * scale)
    here, right, below = coords
    rho = np.maximum(np.abs(right - here).max(axis=1), np.abs(below - here).max(axis=1))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.nan_to_num(np.log2(rho), nan=0.0, neginf=-1e9, posinf=1e9)


def textured(fragments: Fragments, primitives: WindowPrimitives, color: np.ndarray, texture: TextureObject,
             target: int, env: TextureEnvState) -> np.ndarray:
    """``color`` (n, 4) through unit 0's texture environment ``env`` with ``texture``'s texels
    (``target``: GL_TEXTURE_1D or GL_TEXTURE_2D) at the fragments' texture coordinates."""
    source = primitives.texcoords
    if source.strides[0] == 0 and source.strides[1] == 0:  # one constant coordinate
        texcoords, gathered = np.broadcast_to(source[0, 0, [0, 1, 3]], (*source.shape[:2], 3)), None
    else:  # s, t, q, gathered once for the coordinates and their derivatives
        texcoords = source[..., [0, 1, 3]]
    if target == gl.GL_TEXTURE_1D:  # one row: t at its middle (t / q = 0.5), no t derivative
        texcoords = texcoords.copy()
        texcoords[..., 1] = 0.5 * texcoords[..., 2]
    gathered = None if source.strides[0] == 0 and source.strides[1] == 0 else texcoords[fragments.prim]
    coords = interpolate(fragments, texcoords, gathered=gathered)
    with np.errstate(divide="ignore", invalid="ignore"):
        q = np.where(coords[:, 2] == 0, 1.0, coords[:, 2])
        s, t = coords[:, 0] / q, coords[:, 1] / q
    texel = sample(texture, s, t, _lod(fragments, texcoords, gathered, texture),
                   env.lod_bias + texture.params.lod_bias)
    if env.mode == gl.GL_COMBINE:
        return combine(env, color, texel, color)
    base = texture.base_image()
    assert base is not None
    return apply_env(env.mode, base.base_format, color, texel, env.color)

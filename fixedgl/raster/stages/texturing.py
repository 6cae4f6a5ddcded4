"""Texturing (GL 2.1 section 3.8): unit 0's enabled, complete texture through its environment.
The lookups themselves are :func:`fixedgl.raster.fragments.textured`'s."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from fixedgl.pipeline.batch import WindowPrimitives
from fixedgl.raster.fragments import Fragments, needs_lod, sampled_texture, textured
from fixedgl.raster.state import TextureEnvState
from fixedgl.raster.textures import TextureObject

if TYPE_CHECKING:
    from fixedgl.context import Context


@dataclass(frozen=True)
class Texturing:
    """The texture unit 0 samples, its target and environment."""

    texture: TextureObject
    target: int
    env: TextureEnvState

    @property
    def derivatives(self) -> bool:
        """Whether the rasterizer must give the weights the level of detail is computed from."""
        return needs_lod(self.texture)


def snapshot(ctx: Context) -> Texturing | None:
    """Unit 0's texturing, or None when it draws no texture."""
    sampled = sampled_texture(ctx)
    if sampled is None:
        return None
    texture, target = sampled
    return Texturing(texture, target, ctx.texture_units[0].env)


def apply(state: Texturing, fragments: Fragments, primitives: WindowPrimitives,
          colors: np.ndarray) -> np.ndarray:
    return textured(fragments, primitives, colors, state.texture, state.target, state.env)

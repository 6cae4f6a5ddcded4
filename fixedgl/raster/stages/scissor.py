"""The scissor test (GL 2.1 section 4.1.2), applied by the rasterizers: they only produce
fragments inside the region this stage gives."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from fixedgl import constants as gl
from fixedgl.raster.framebuffer import Framebuffer, Rect

if TYPE_CHECKING:
    from fixedgl.context import Context


@dataclass(frozen=True)
class Scissor:
    box: tuple[int, int, int, int] | None  # x, y, width, height; None: the test is disabled


def snapshot(ctx: Context) -> Scissor:
    return Scissor(ctx.scissor.box if ctx.enabled[gl.GL_SCISSOR_TEST] else None)


def region(state: Scissor, framebuffer: Framebuffer) -> Rect:
    """Where fragments may be written: the window, cut by the scissor box when enabled."""
    return framebuffer.rect(state.box)

"""The last stage (GL 2.1 sections 4.1.8-4.2.2): blending or the logic op, then the color mask
and the draw buffer. Colors reach the buffer in primitive order; when the written color does not
depend on the one in the buffer, only each pixel's last fragment is written."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.framebuffer import Framebuffer, color_to_unorm8
from fixedgl.raster.stages import logic_op as logic_op_stage
from fixedgl.raster.stages.blending import Blending, blend
from fixedgl.raster.stages.ordering import last_per_pixel, layers

if TYPE_CHECKING:
    from fixedgl.context import Context


@dataclass(frozen=True)
class ColorWrite:
    """What reaches the color buffer: the channels written, the logic op (None: disabled; it
    replaces blending when enabled) and the blending (None: disabled or the identity)."""

    mask: tuple[bool, bool, bool, bool]
    logic_op: int | None
    blending: Blending | None

    @property
    def reads_destination(self) -> bool:
        """Whether the color written depends on the one in the buffer."""
        return self.logic_op is not None or self.blending is not None


def snapshot(ctx: Context) -> ColorWrite | None:
    """The color write, or None when no color is written (the color mask all off, or no draw buffer)."""
    state = ctx.color_buffer
    if not any(state.color_mask) or state.draw_buffer == gl.GL_NONE:
        return None
    if ctx.enabled[gl.GL_COLOR_LOGIC_OP]:
        # GL_COPY writes the source color, as if neither logic op nor blending were enabled.
        return ColorWrite(state.color_mask, None if state.logic_op == gl.GL_COPY else state.logic_op, None)
    blending = Blending.of(state) if ctx.enabled[gl.GL_BLEND] else None
    return ColorWrite(state.color_mask, None, None if blending is None or blending.is_identity else blending)


def store(state: ColorWrite, framebuffer: Framebuffer, pixels: np.ndarray, colors: np.ndarray) -> None:
    """Write ``colors`` (n, 4 float32 in [0, 1]) of fragments at ``pixels``, in order."""
    if len(pixels) == 0:
        return
    mask = np.array(state.mask, dtype=bool)
    if not state.reads_destination:
        last = last_per_pixel(pixels)
        _store(framebuffer, pixels[last], color_to_unorm8(colors[last]), mask)
        return
    color = framebuffer.color.reshape(-1, 4)
    for layer in layers(pixels):
        where = pixels[layer]
        if state.logic_op is not None:
            values = logic_op_stage.apply(state.logic_op, color_to_unorm8(colors[layer]), color[where])
        else:
            assert state.blending is not None
            destination = color[where].astype(np.float32) / 255.0
            values = color_to_unorm8(blend(state.blending, colors[layer], destination))
        _store(framebuffer, where, values, mask)


def _store(framebuffer: Framebuffer, pixels: np.ndarray, values: np.ndarray, mask: np.ndarray) -> None:
    color = framebuffer.color.reshape(-1, 4)
    if mask.all():
        color[pixels] = values
    else:
        channels = np.flatnonzero(mask)
        color[pixels[:, None], channels[None, :]] = values[:, channels]

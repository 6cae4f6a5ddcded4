"""The alpha test (GL 2.1 section 4.1.4): the fragment's alpha against the reference value."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.stages.comparisons import COMPARISONS

if TYPE_CHECKING:
    from fixedgl.context import Context


@dataclass(frozen=True)
class AlphaTest:
    func: int
    ref: float


def snapshot(ctx: Context) -> AlphaTest | None:
    if not ctx.enabled[gl.GL_ALPHA_TEST]:
        return None
    return AlphaTest(ctx.color_buffer.alpha_func, ctx.color_buffer.alpha_ref)


def passing(state: AlphaTest, colors: np.ndarray) -> np.ndarray:
    """The indices of the fragments whose alpha passes."""
    return np.flatnonzero(COMPARISONS[state.func](colors[:, 3], np.float32(state.ref)))

"""The depth buffer test (GL 2.1 section 4.1.6): the fragment's window z, converted as the 24-bit
depth buffer stores it, against the stored value; glDepthMask decides whether a passing
fragment's z is written. With the test disabled every fragment passes and nothing is written."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.stages.comparisons import COMPARISONS

if TYPE_CHECKING:
    from fixedgl.context import Context


@dataclass(frozen=True)
class DepthTest:
    func: int
    writes: bool


def snapshot(ctx: Context) -> DepthTest | None:
    if not ctx.enabled[gl.GL_DEPTH_TEST]:
        return None
    return DepthTest(ctx.depth_buffer.func, bool(ctx.depth_buffer.mask))


def passes(state: DepthTest, z: np.ndarray, stored: np.ndarray) -> np.ndarray:
    """Whether each fragment's depth ``z`` passes against the ``stored`` one."""
    return COMPARISONS[state.func](z, stored)

"""The color logic operation (GL 2.1 section 4.1.10) on 8-bit source and destination components;
when enabled it replaces blending."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from fixedgl import constants as gl

LOGIC_OPS: dict[int, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    gl.GL_CLEAR: lambda s, d: np.zeros_like(d),
    gl.GL_AND: lambda s, d: s & d,
    gl.GL_AND_REVERSE: lambda s, d: s & ~d,
    gl.GL_COPY: lambda s, d: s,
    gl.GL_AND_INVERTED: lambda s, d: ~s & d,
    gl.GL_NOOP: lambda s, d: d,
    gl.GL_XOR: lambda s, d: s ^ d,
    gl.GL_OR: lambda s, d: s | d,
    gl.GL_NOR: lambda s, d: ~(s | d),
    gl.GL_EQUIV: lambda s, d: ~(s ^ d),
    gl.GL_INVERT: lambda s, d: ~d,
    gl.GL_OR_REVERSE: lambda s, d: s | ~d,
    gl.GL_COPY_INVERTED: lambda s, d: ~s,
    gl.GL_OR_INVERTED: lambda s, d: ~s | d,
    gl.GL_NAND: lambda s, d: ~(s & d),
    gl.GL_SET: lambda s, d: np.full_like(d, 255),
}


def apply(op: int, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """``op`` on (n, 4) uint8 source and destination colors."""
    return LOGIC_OPS[op](src, dst)

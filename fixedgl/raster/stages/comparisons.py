"""The eight comparison functions the alpha, stencil and depth tests share (GL 2.1 sections
4.1.4-4.1.6): ``COMPARISONS[func](incoming, stored)`` is true where a fragment passes."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from fixedgl import constants as gl

Comparison = Callable[[np.ndarray, np.ndarray], np.ndarray]

COMPARISONS: dict[int, Comparison] = {
    gl.GL_NEVER: lambda a, b: np.zeros(np.shape(a), dtype=bool),
    gl.GL_LESS: np.less,
    gl.GL_EQUAL: np.equal,
    gl.GL_LEQUAL: np.less_equal,
    gl.GL_GREATER: np.greater,
    gl.GL_NOTEQUAL: np.not_equal,
    gl.GL_GEQUAL: np.greater_equal,
    gl.GL_ALWAYS: lambda a, b: np.ones(np.shape(a), dtype=bool),
}

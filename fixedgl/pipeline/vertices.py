"""Per-vertex processing: lighting, eye and clip coordinates, texture coordinates.

The result is one float64 row per vertex holding every attribute that clipping interpolates,
so clipping and flat shading treat them all alike.
"""

from __future__ import annotations

import numpy as np

from fixedgl import constants as gl
from fixedgl.context import Context
from fixedgl.lighting import light_eye_space
from fixedgl.lighting.eye_space import eye_positions
from fixedgl.pipeline.batch import VertexBatch

# Column slices of a vertex row.
CLIP = slice(0, 4)
EYE = slice(4, 8)
FRONT = slice(8, 12)
FRONT_SECONDARY = slice(12, 16)
BACK = slice(16, 20)
BACK_SECONDARY = slice(20, 24)
TEXCOORD = slice(24, 28)
ROW_WIDTH = 28


def process_vertices(ctx: Context, batch: VertexBatch, precision: str = "float32") -> np.ndarray:
    """(N, ROW_WIDTH) rows: clip and eye coordinates, lit colors of both faces, texcoords."""
    rows = np.empty((len(batch), ROW_WIDTH))
    eye = eye_positions(ctx.modelview, batch.positions)
    rows[:, EYE] = eye
    rows[:, CLIP] = eye @ ctx.projection.T
    rows[:, TEXCOORD] = batch.texcoords @ ctx.stacks[gl.GL_TEXTURE].top.T
    runs = batch.material_runs or [(0, None, None)]
    bounds = [start for start, _, _ in runs] + [len(batch)]
    for (start, front, back), stop in zip(runs, bounds[1:]):
        part = slice(start, stop)
        materials = None if front is None else (front, back)
        lit = light_eye_space(ctx, eye[part], batch.normals[part], batch.colors[part],
                              precision=precision, materials=materials)
        rows[part, FRONT] = lit.primary
        rows[part, FRONT_SECONDARY] = lit.secondary
        rows[part, BACK] = lit.primary if lit.back_primary is None else lit.back_primary
        rows[part, BACK_SECONDARY] = lit.secondary if lit.back_secondary is None else lit.back_secondary
    return rows

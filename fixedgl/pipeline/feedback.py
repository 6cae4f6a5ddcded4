"""The feedback and selection render modes (GL 2.1 sections 5.2 and 5.3).

Feedback appends GL's token stream (a list of floats, copied into the caller's buffer when the
render mode changes); selection keeps the name stack and turns primitives into hit records.
"""

from __future__ import annotations

import numpy as np

from fixedgl import constants as gl
from fixedgl.context import Context

DEPTH_SCALE = float(2**32 - 1)  # hit-record depths are window z scaled to an unsigned int

# Per feedback type: (position components, has color, has texture coordinates).
FEEDBACK_LAYOUT = {
    gl.GL_2D: (2, False, False),
    gl.GL_3D: (3, False, False),
    gl.GL_3D_COLOR: (3, True, False),
    gl.GL_3D_COLOR_TEXTURE: (3, True, True),
    gl.GL_4D_COLOR_TEXTURE: (4, True, True),
}


def feedback_vertices(ctx: Context, window: np.ndarray, colors: np.ndarray,
                      texcoords: np.ndarray) -> np.ndarray:
    """(M, values per vertex) feedback data of M vertices, in the buffer's layout."""
    size, has_color, has_texture = FEEDBACK_LAYOUT[ctx.feedback.type]
    parts = [window[:, :size]]
    if has_color:
        parts.append(colors)
    if has_texture:
        parts.append(texcoords)
    return np.concatenate(parts, axis=1)


def emit_feedback(ctx: Context, token: int, vertices: np.ndarray, with_count: bool = False) -> None:
    values = ctx.feedback.values
    values.append(float(token))
    if with_count:
        values.append(float(len(vertices)))
    values.extend(vertices.reshape(-1).tolist())


def note_hit(ctx: Context, window_z: np.ndarray) -> None:
    """A primitive reached the selection stage: the current name stack has a hit."""
    selection = ctx.selection
    selection.hit = True
    selection.min_z = min(selection.min_z, float(np.min(window_z)))
    selection.max_z = max(selection.max_z, float(np.max(window_z)))


def write_hit_record(ctx: Context) -> None:
    """Close the pending hit (on a name-stack change or when leaving GL_SELECT)."""
    selection = ctx.selection
    if not selection.hit:
        return
    depth = [int(round(np.clip(z, 0.0, 1.0) * DEPTH_SCALE)) for z in (selection.min_z, selection.max_z)]
    selection.records.extend([len(selection.names), *depth, *selection.names])
    selection.hits += 1
    selection.hit, selection.min_z, selection.max_z = False, 1.0, 0.0

"""From processed vertices to the render mode's sink: assembly, flat shading, clipping,
window coordinates, facing, culling and two-sided color selection."""

from __future__ import annotations

import numpy as np

from fixedgl import constants as gl
from fixedgl.context import Context
from fixedgl.pipeline import assembly, clipping
from fixedgl.pipeline.batch import VertexBatch, WindowPrimitives
from fixedgl.pipeline.feedback import emit_feedback, feedback_vertices, note_hit
from fixedgl.pipeline.vertices import (
    BACK,
    BACK_SECONDARY,
    CLIP,
    FRONT,
    FRONT_SECONDARY,
    TEXCOORD,
    process_vertices,
)

COLORS = slice(FRONT.start, BACK_SECONDARY.stop)  # every color column, for flat shading


def draw_batch(ctx: Context, batch: VertexBatch) -> None:
    """Run one batch through the pipeline into the current render mode."""
    if len(batch) == 0:
        return
    rows = process_vertices(ctx, batch)
    mode, count = batch.mode, len(batch)
    if mode in assembly.POINT_MODES:
        _points(ctx, rows[assembly.points(count)])
    elif mode in assembly.LINE_MODES:
        found = assembly.lines(mode, count)
        _lines(ctx, rows[found.segments])
    else:
        found = assembly.triangles(mode, count)
        _triangles(ctx, rows[found.corners], found, batch.edge_flags)


def _user_planes(ctx: Context) -> list[np.ndarray]:
    return [np.asarray(plane) for i, plane in enumerate(ctx.clip_planes)
            if ctx.enabled[gl.GL_CLIP_PLANE0 + i]]


def _flat_shade(ctx: Context, primitives: np.ndarray) -> np.ndarray:
    """With GL_FLAT, every vertex of a primitive takes the provoking (last) vertex's colors."""
    if ctx.lighting.shade_model == gl.GL_FLAT and primitives.shape[1] > 1:
        primitives = primitives.copy()
        primitives[:, :, COLORS] = primitives[:, -1:, COLORS]
    return primitives


def _window(ctx: Context, clip: np.ndarray) -> np.ndarray:
    """Window x, y, z and the clip w of (..., 4) clip coordinates."""
    v = ctx.viewport
    w = clip[..., 3:4]
    with np.errstate(divide="ignore", invalid="ignore"):
        ndc = clip[..., :3] / w
    window = np.empty(clip.shape)
    window[..., 0] = (ndc[..., 0] + 1.0) * (v.width / 2.0) + v.x
    window[..., 1] = (ndc[..., 1] + 1.0) * (v.height / 2.0) + v.y
    window[..., 2] = ndc[..., 2] * ((v.far - v.near) / 2.0) + (v.far + v.near) / 2.0
    window[..., 3] = clip[..., 3]
    return window


def _split_by_clipping(primitives: np.ndarray, planes: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """(kept, crossing) index arrays: wholly inside, and crossing a plane."""
    inside, outside = clipping.classify(clipping.plane_distances(primitives, planes))
    return np.flatnonzero(inside), np.flatnonzero(~inside & ~outside)


def _points(ctx: Context, rows: np.ndarray) -> None:
    planes = _user_planes(ctx)
    inside = np.all(clipping.plane_distances(rows, planes) >= 0, axis=1)
    kept = rows[inside][:, None, :]
    _emit(ctx, "points", kept, kept[:, :, FRONT], kept[:, :, FRONT_SECONDARY])


def _lines(ctx: Context, segments: np.ndarray) -> None:
    segments = _flat_shade(ctx, segments)
    planes = _user_planes(ctx)
    kept, crossing = _split_by_clipping(segments, planes)
    out = [(i, segments[i]) for i in kept]
    for i in crossing:
        clipped = clipping.clip_line(segments[i], planes)
        if clipped is not None:
            out.append((i, clipped))
    out.sort(key=lambda item: item[0])
    if not out:
        return
    lines = np.array([segment for _, segment in out])
    _emit(ctx, "lines", lines, lines[:, :, FRONT], lines[:, :, FRONT_SECONDARY])


def _fan(polygon: np.ndarray) -> list[np.ndarray]:
    """A clipped polygon back into triangles ``(p[i-1], p[i], p[0])``, as Mesa's clipper emits them."""
    return [np.array([polygon[i - 1], polygon[i], polygon[0]]) for i in range(2, len(polygon))]


def _front_facing(ctx: Context, window: np.ndarray) -> np.ndarray:
    """Per triangle: front-facing by the sign of its window-space area and glFrontFace.
    A zero-area triangle is back-facing whichever winding is front (as in Mesa)."""
    x, y = window[..., 0], window[..., 1]
    det = (x[:, 0] - x[:, 2]) * (y[:, 1] - y[:, 2]) - (y[:, 0] - y[:, 2]) * (x[:, 1] - x[:, 2])
    return det > 0 if ctx.polygon.front_face == gl.GL_CCW else det < 0


def _triangles(ctx: Context, triangles: np.ndarray, found: assembly.Triangles,
               edge_flags: np.ndarray) -> None:
    """Facing and culling are decided per assembled triangle (clipped pieces inherit them);
    then each triangle is filled, or drawn as its boundary edges or vertices (glPolygonMode)."""
    triangles = _flat_shade(ctx, triangles)
    front_facing = _front_facing(ctx, _window(ctx, triangles[:, :, CLIP]))
    keep = ~_culled(ctx, front_facing)
    triangles, front_facing = triangles[keep], front_facing[keep]
    # A polygon edge is drawn in line/point mode if it lies on the boundary and its first vertex
    # has its edge flag set.
    boundary = found.edges[keep] & edge_flags[found.corners[keep]]
    starts = found.starts[keep]
    planes = _user_planes(ctx)
    kept, crossing = _split_by_clipping(triangles, planes)
    pieces: list[tuple[int, int, np.ndarray, np.ndarray, bool]] = [
        (int(i), 0, triangles[i], boundary[i], bool(starts[i])) for i in kept]
    for i in crossing:
        polygon, edges = clipping.clip_polygon(triangles[i], planes, boundary[i])
        last = len(polygon) - 1
        for k, piece in enumerate(_fan(polygon)):
            # piece k is (p[k+1], p[k+2], p[0]): its last two edges are on the boundary only at the ends
            piece_edges = np.array([edges[k + 1], k + 2 == last and edges[last], k == 0 and edges[0]])
            pieces.append((int(i), k, piece, piece_edges, k == 0))
    if not pieces:
        return
    pieces.sort(key=lambda item: (item[0], item[1]))
    source = np.array([p[0] for p in pieces])
    out = np.array([p[2] for p in pieces])
    facing = front_facing[source]
    use_back = ~facing if (ctx.enabled[gl.GL_LIGHTING] and ctx.lighting.model.two_side) else None
    primary, secondary = out[:, :, FRONT], out[:, :, FRONT_SECONDARY]
    if use_back is not None:
        primary = np.where(use_back[:, None, None], out[:, :, BACK], primary)
        secondary = np.where(use_back[:, None, None], out[:, :, BACK_SECONDARY], secondary)
    modes = np.where(facing, ctx.polygon.front_mode, ctx.polygon.back_mode)
    if np.all(modes == gl.GL_FILL):
        _emit(ctx, "triangles", out, primary, secondary)
        return
    for n, (_, _, piece, edges, starts_polygon) in enumerate(pieces):
        _emit_unfilled(ctx, int(modes[n]), piece, primary[n], secondary[n], edges, starts_polygon)


def _emit_unfilled(ctx: Context, mode: int, piece: np.ndarray, primary: np.ndarray, secondary: np.ndarray,
                   edges: np.ndarray, starts_polygon: bool) -> None:
    """One triangle in GL_LINE or GL_POINT mode: its boundary edges c->a, a->b, b->c, or the
    vertices starting them, in Mesa's order; GL_FILL pieces in between are filled."""
    one = piece[None]
    if mode == gl.GL_FILL:
        _emit(ctx, "triangles", one, primary[None], secondary[None])
        return
    if starts_polygon:
        ctx.feedback.line_reset_pending = True
    if mode == gl.GL_POINT:
        for corner in (0, 1, 2):
            if edges[corner]:
                _emit(ctx, "points", piece[[corner]][None], primary[[corner]][None],
                      secondary[[corner]][None])
        return
    for start in (2, 0, 1):
        if edges[start]:
            ends = [start, (start + 1) % 3]
            reset = ctx.feedback.line_reset_pending
            ctx.feedback.line_reset_pending = False
            _emit(ctx, "lines", piece[ends][None], primary[ends][None], secondary[ends][None],
                  resets=np.array([reset]))


def _culled(ctx: Context, front_facing: np.ndarray) -> np.ndarray:
    if not ctx.enabled[gl.GL_CULL_FACE]:
        return np.zeros(len(front_facing), dtype=bool)
    mode = ctx.polygon.cull_face_mode
    if mode == gl.GL_FRONT_AND_BACK:
        return np.ones(len(front_facing), dtype=bool)
    return front_facing if mode == gl.GL_FRONT else ~front_facing


TOKENS = {"points": gl.GL_POINT_TOKEN, "lines": gl.GL_LINE_TOKEN, "triangles": gl.GL_POLYGON_TOKEN}


def _emit(ctx: Context, kind: str, primitives: np.ndarray, primary: np.ndarray, secondary: np.ndarray,
          resets: np.ndarray | None = None) -> None:
    if len(primitives) == 0:
        return
    window = _window(ctx, primitives[:, :, CLIP])
    texcoords = primitives[:, :, TEXCOORD]
    if ctx.render_mode == gl.GL_FEEDBACK:
        if kind == "lines" and resets is None and ctx.feedback.line_reset_pending:
            # A pending stipple reset from an unfilled polygon marks the next line (Mesa).
            ctx.feedback.line_reset_pending = False
            resets = np.zeros(len(primitives), dtype=bool)
            resets[0] = True
        per_vertex = primitives.shape[1]
        data = feedback_vertices(ctx, window.reshape(-1, 4), primary.reshape(-1, 4),
                                 texcoords.reshape(-1, 4)).reshape(len(primitives), per_vertex, -1)
        for i, vertices in enumerate(data):
            token = TOKENS[kind]
            if resets is not None and resets[i]:
                token = gl.GL_LINE_RESET_TOKEN
            emit_feedback(ctx, token, vertices, with_count=kind == "triangles")
    elif ctx.render_mode == gl.GL_SELECT:
        note_hit(ctx, window[:, :, 2])
    elif ctx.raster is not None:
        ctx.raster.draw(WindowPrimitives(kind, window, primary, secondary, texcoords))

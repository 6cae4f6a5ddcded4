"""From processed vertices to the render mode's sink: assembly, culling, clipping, flat
shading and two-sided color selection.

Everything is decided for all primitives of a batch at once from per-vertex data (outcodes,
window coordinates); only primitives that cross a clip plane are clipped one by one. Output
keeps the primitives' order, as feedback requires.
"""

from __future__ import annotations

from dataclasses import dataclass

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
    COLORS,
    FOG,
    FRONT,
    FRONT_SECONDARY,
    TEXCOORD,
    UNUSABLE,
    Vertices,
    process_vertices,
    window_coordinates,
)
from fixedgl.raster import offset


@dataclass
class Emitted:
    """Primitives ready for the sink, (M, k, ...) arrays; ``source`` orders them.

    Fog coordinates are given only with fog enabled.
    Triangles also carry their back-face colors (two-sided lighting, chosen once the facing of
    each emitted triangle is known), their boundary edges and whether they start a polygon.
    """

    source: np.ndarray  # (M,) index of the assembled primitive each came from
    window: np.ndarray
    primary: np.ndarray
    secondary: np.ndarray
    texcoords: np.ndarray
    back_primary: np.ndarray | None = None
    back_secondary: np.ndarray | None = None
    edges: np.ndarray | None = None  # (M, 3) bool
    starts: np.ndarray | None = None  # (M,) bool
    fog: np.ndarray | None = None  # (M, k, 1) fog coordinates, with fog enabled

    FIELDS = ("source", "window", "primary", "secondary", "texcoords", "back_primary", "back_secondary",
              "edges", "starts", "fog")

    def select(self, index: np.ndarray | slice) -> Emitted:
        return Emitted(*(None if getattr(self, f) is None else getattr(self, f)[index] for f in self.FIELDS))

    @staticmethod
    def join(parts: list[Emitted]) -> Emitted | None:
        parts = [p for p in parts if len(p.source)]
        if not parts:
            return None
        if len(parts) == 1:
            return parts[0]
        joined = Emitted(*(None if getattr(parts[0], f) is None else
                           np.concatenate([getattr(p, f) for p in parts]) for f in Emitted.FIELDS))
        return joined.select(np.argsort(joined.source, kind="stable"))


def draw_batch(ctx: Context, batch: VertexBatch) -> None:
    """Run one batch through the pipeline into the current render mode."""
    if len(batch) == 0:
        return
    planes = [np.asarray(plane) for i, plane in enumerate(ctx.clip_planes)
              if ctx.enabled[gl.GL_CLIP_PLANE0 + i]]
    verts = process_vertices(ctx, batch, planes)
    mode, count = batch.mode, len(batch)
    if mode in assembly.POINT_MODES:
        _points(ctx, verts, assembly.points(count)[:, None])
    elif mode in assembly.LINE_MODES:
        found_lines = assembly.lines(mode, count)
        _lines(ctx, verts, found_lines.segments, planes, found_lines.resets)
    else:
        # Mesa (llvmpipe) splits quads along v1-v3 when a draw goes through its draw pipeline
        # (feedback, unfilled polygons, or any vertex outside the view volume) and along v0-v2
        # when it rasterizes a draw directly; colors are not planar over a quad, so it shows.
        # Each primitive of a batch of several (``batch.runs``) decides on its own vertices, as
        # it would drawn alone.
        filled = ctx.polygon.front_mode == gl.GL_FILL and ctx.polygon.back_mode == gl.GL_FILL
        direct = ctx.render_mode == gl.GL_RENDER and filled
        found = assembly.concatenate([
            (first, assembly.triangles(run_mode, run_count, raster_order=direct and not verts.outcodes[
                first:first + run_count].any()))
            for run_mode, first, run_count in batch.runs or ((mode, 0, count),)])
        _triangles(ctx, verts, found, batch.edge_flags, planes)


def _flat(ctx: Context) -> bool:
    return ctx.lighting.shade_model == gl.GL_FLAT


def _two_sided(ctx: Context) -> bool:
    return ctx.enabled[gl.GL_LIGHTING] and ctx.lighting.model.two_side


def _split(verts: Vertices, corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(inside, crossing) primitive indices by outcodes; the others are wholly outside a plane."""
    codes = verts.outcodes[corners]
    any_out, all_out = codes[:, 0].copy(), codes[:, 0].copy()
    for k in range(1, corners.shape[1]):
        any_out |= codes[:, k]
        all_out &= codes[:, k]
    crossing = (any_out != 0) & (all_out == 0) & (any_out & UNUSABLE == 0)
    return np.flatnonzero(any_out == 0), np.flatnonzero(crossing)


def _gather(values: np.ndarray, index: np.ndarray) -> np.ndarray:
    """``values[index]``, without copying when every row is the same (a broadcast constant)."""
    if values.strides[0] == 0:
        return np.broadcast_to(values[0], (*index.shape, *values.shape[1:]))
    return values[index]


def _from_vertices(ctx: Context, verts: Vertices, corners: np.ndarray, source: np.ndarray,
                   both_faces: bool = False, window: np.ndarray | None = None,
                   provoking: np.ndarray | None = None) -> Emitted:
    """Unclipped primitives, gathered from the vertex arrays (``window``: already gathered).
    ``provoking``: each primitive's provoking vertex, by default its last corner."""
    if _flat(ctx):
        provoking = corners[:, -1] if provoking is None else provoking
        colored = np.repeat(provoking[:, None], corners.shape[1], axis=1)
    else:
        colored = corners
    lit_separately = ctx.enabled[gl.GL_LIGHTING] and ctx.lighting.model.separate_specular
    separate = verts.secondary_varies or lit_separately

    def face(primary_column: int) -> tuple[np.ndarray, np.ndarray]:
        primary = verts.colors[colored, primary_column]
        # Without separate specular or per-vertex secondary colors, it is one for the whole batch.
        secondary = (verts.colors[colored, primary_column + 1] if separate
                     else np.broadcast_to(verts.colors[0, 1], primary.shape))
        return primary, secondary

    front = face(0)
    back = face(2) if both_faces else (None, None)
    return Emitted(source, verts.window[corners] if window is None else window, *front,
                   _gather(verts.texcoords, corners), *back,
                   fog=_gather(verts.fog, corners) if ctx.enabled[gl.GL_FOG] else None)


def _from_rows(ctx: Context, pieces: list[np.ndarray], source: list[int],
               both_faces: bool = False) -> Emitted:
    """Clipped primitives, from their interpolated attribute rows."""
    if not pieces:
        empty_back = (np.zeros((0, 3, 4)),) * 2 if both_faces else (None, None)
        return Emitted(*(np.zeros((0,)),) * 5, *empty_back)
    rows = np.array(pieces)
    back = (rows[:, :, BACK], rows[:, :, BACK_SECONDARY]) if both_faces else (None, None)
    return Emitted(np.array(source), window_coordinates(ctx, rows[:, :, CLIP]), rows[:, :, FRONT],
                   rows[:, :, FRONT_SECONDARY], rows[:, :, TEXCOORD], *back,
                   fog=rows[:, :, FOG] if ctx.enabled[gl.GL_FOG] else None)


def _clip_rows(ctx: Context, verts: Vertices, corners: np.ndarray,
               provoking: int | None = None) -> np.ndarray:
    """Attribute rows of one primitive; flat shading first spreads the provoking vertex's colors
    (by default the last corner)."""
    rows = verts.rows(corners)
    if _flat(ctx):
        rows[:, COLORS] = rows[-1, COLORS] if provoking is None else verts.rows(provoking)[COLORS]
    return rows


def _points(ctx: Context, verts: Vertices, corners: np.ndarray) -> None:
    inside = np.flatnonzero(verts.outcodes[corners[:, 0]] == 0)
    _emit(ctx, "points", _from_vertices(ctx, verts, corners[inside], inside))


def _lines(ctx: Context, verts: Vertices, segments: np.ndarray, planes: list[np.ndarray],
           resets: np.ndarray) -> None:
    """``resets``: which segments restart the line stipple (each of GL_LINES, a strip's first)."""
    inside, crossing = _split(verts, segments)
    pieces, source = [], []
    for i in crossing:
        clipped = clipping.clip_line(_clip_rows(ctx, verts, segments[i]), planes)
        if clipped is not None:
            pieces.append(clipped)
            source.append(int(i))
    emitted = Emitted.join([_from_vertices(ctx, verts, segments[inside], inside),
                            _from_rows(ctx, pieces, source)])
    if emitted is not None:
        _emit(ctx, "lines", emitted, stipple_resets=resets[emitted.source])


def _determinant(window: np.ndarray) -> np.ndarray:
    """Twice the signed window-space area of each triangle (> 0: counter-clockwise)."""
    x, y = window[..., 0], window[..., 1]
    with np.errstate(invalid="ignore", over="ignore"):  # unusable vertices, dropped later
        return (x[:, 0] - x[:, 2]) * (y[:, 1] - y[:, 2]) - (y[:, 0] - y[:, 2]) * (x[:, 1] - x[:, 2])


def _fan(polygon: np.ndarray) -> list[np.ndarray]:
    """A clipped polygon back into triangles ``(p[i-1], p[i], p[0])``, as Mesa's clipper emits them."""
    return [np.array([polygon[i - 1], polygon[i], polygon[0]]) for i in range(2, len(polygon))]


def _triangles(ctx: Context, verts: Vertices, found: assembly.Triangles, edge_flags: np.ndarray,
               planes: list[np.ndarray]) -> None:
    """Clip, then decide for each emitted triangle from its own window-space area, as Mesa does:
    culling (a zero-area triangle counts as back-facing), the two-sided color (zero area takes
    the front color) and the polygon mode; then fill it or draw its edges or vertices."""
    corners = found.corners
    inside, crossing = _split(verts, corners)
    two_sided = _two_sided(ctx)
    # A polygon edge is drawn in line/point mode if it is on the boundary and its first vertex
    # has its edge flag set.
    boundary = found.edges & edge_flags[corners]
    pieces, source, piece_edges, piece_starts = [], [], [], []
    for i in crossing:
        rows = _clip_rows(ctx, verts, corners[i], int(found.provoking[i]))
        polygon, edges = clipping.clip_polygon(rows, planes, boundary[i])
        last = len(polygon) - 1
        for k, piece in enumerate(_fan(polygon)):
            pieces.append(piece)
            source.append(int(i))
            # piece k is (p[k+1], p[k+2], p[0]); its last two edges are boundary only at the ends
            piece_edges.append([edges[k + 1], k + 2 == last and edges[last], k == 0 and edges[0]])
            piece_starts.append(k == 0)
    unclipped = _from_vertices(ctx, verts, corners[inside], inside, two_sided,
                               provoking=found.provoking[inside])
    clipped = _from_rows(ctx, pieces, source, two_sided)
    # A triangle whose vertices all have the edge flag off is dropped before the unfilled
    # stage in Mesa, so it restarts no line stipple; one whose edges were all clipped away does.
    visible = edge_flags[corners].any(axis=1)
    unclipped.edges, unclipped.starts = boundary[inside], found.starts[inside] & visible[inside]
    clipped.edges = np.array(piece_edges, dtype=bool).reshape(-1, 3)
    clipped.starts = np.array(piece_starts, dtype=bool) & visible[np.array(source, dtype=np.intp)]
    emitted = Emitted.join([unclipped, clipped])
    if emitted is None:
        return
    det = _determinant(emitted.window)
    counter_clockwise_front = ctx.polygon.front_face == gl.GL_CCW
    front_facing = det > 0 if counter_clockwise_front else det < 0
    if ctx.enabled[gl.GL_CULL_FACE]:
        mode = ctx.polygon.cull_face_mode
        culled = (np.ones(len(det), dtype=bool) if mode == gl.GL_FRONT_AND_BACK
                  else front_facing if mode == gl.GL_FRONT else ~front_facing)
        if culled.any():
            emitted, det, front_facing = emitted.select(~culled), det[~culled], front_facing[~culled]
    if two_sided:
        back = (det < 0 if counter_clockwise_front else det > 0)[:, None, None]
        emitted.primary = np.where(back, emitted.back_primary, emitted.primary)
        emitted.secondary = np.where(back, emitted.back_secondary, emitted.secondary)
    modes = np.where(front_facing, ctx.polygon.front_mode, ctx.polygon.back_mode)
    if np.all(modes == gl.GL_FILL):
        _emit(ctx, "triangles", emitted, front_facing)
        return
    for n in range(len(emitted.source)):  # unfilled polygons are rare and small: one by one
        one = emitted.select(slice(n, n + 1))
        _emit_unfilled(ctx, int(modes[n]), one, one.edges[0], bool(one.starts[0]), front_facing[n:n + 1])


def _corner(one: Emitted, corners: list[int]) -> Emitted:
    return Emitted(one.source, one.window[:, corners], one.primary[:, corners], one.secondary[:, corners],
                   one.texcoords[:, corners], fog=None if one.fog is None else one.fog[:, corners])


def _offset(ctx: Context, mode: int, triangles: Emitted) -> Emitted:
    """``triangles`` with their vertices moved by the polygon offset of ``mode``, for what does not
    reach the rasterizer's per-fragment offset: the edges and vertices of unfilled polygons, and
    feedback (:mod:`fixedgl.raster.offset`). Selection is not offset."""
    polygon_offset = offset.snapshot(ctx, mode, feedback=ctx.render_mode == gl.GL_FEEDBACK)
    if polygon_offset is None or ctx.render_mode == gl.GL_SELECT:
        return triangles
    moved = triangles.select(slice(None))
    moved.window = moved.window.copy()
    moved.window[..., 2] = offset.offset_z(moved.window[..., 2],
                                           offset.depth_offsets(polygon_offset, moved.window)[:, None])
    return moved


def _emit_unfilled(ctx: Context, mode: int, one: Emitted, edges: np.ndarray, starts_polygon: bool,
                   front_facing: np.ndarray) -> None:
    """One triangle in GL_LINE or GL_POINT mode: its boundary edges c->a, a->b, b->c, or the
    vertices starting them, in Mesa's order. The filled triangle keeps its facing for the stencil
    test; its edges and vertices are front facing, as llvmpipe draws them (GL gives them the
    polygon's facing)."""
    if mode == gl.GL_FILL:
        _emit(ctx, "triangles", one, front_facing)
        return
    if starts_polygon and mode == gl.GL_LINE:
        ctx.feedback.line_reset_pending = True  # consumed by the next line record, wherever it is
    one = _offset(ctx, mode, one)  # on the vertices, before they become lines or points
    if mode == gl.GL_POINT:
        for corner in (0, 1, 2):
            if edges[corner]:
                _emit(ctx, "points", _corner(one, [corner]))
        return
    restart = starts_polygon  # the polygon's first edge restarts the line stipple
    for start in (2, 0, 1):
        if edges[start]:
            _emit(ctx, "lines", _corner(one, [start, (start + 1) % 3]), stipple_resets=np.array([restart]))
            restart = False


FLOAT32_MAX = float(np.finfo(np.float32).max)
TOKENS = {"points": gl.GL_POINT_TOKEN, "lines": gl.GL_LINE_TOKEN, "triangles": gl.GL_POLYGON_TOKEN}


def _emit(ctx: Context, kind: str, out: Emitted | None, front_facing: np.ndarray | None = None,
          stipple_resets: np.ndarray | None = None) -> None:
    """Hand ``out`` to the render mode's sink; ``front_facing``: the facing of each of its
    primitives, or of the polygon they are the edges or vertices of (None: front);
    ``stipple_resets``: which of its lines restart the line stipple (None: all)."""
    if out is None or len(out.source) == 0:
        return
    # A clipped vertex whose w cancelled to (nearly) 0 has no window position GL's float32 can hold.
    finite = np.all(np.abs(out.window) <= FLOAT32_MAX, axis=(1, 2))
    if not finite.all():
        out = out.select(finite)
        if front_facing is not None:
            front_facing = front_facing[finite]
        if stipple_resets is not None:
            stipple_resets = stipple_resets[finite]
        if len(out.source) == 0:
            return
    if ctx.render_mode == gl.GL_FEEDBACK:
        if kind == "triangles":
            out = _offset(ctx, gl.GL_FILL, out)
        count, per_vertex = out.window.shape[:2]
        data = feedback_vertices(ctx, out.window.reshape(-1, 4), out.primary.reshape(-1, 4),
                                 out.texcoords.reshape(-1, 4)).reshape(count, per_vertex, -1)
        for vertices in data:
            token = TOKENS[kind]
            if kind == "lines" and ctx.feedback.line_reset_pending:
                # The first line after an unfilled polygon starts restarts the stipple (Mesa).
                ctx.feedback.line_reset_pending = False
                token = gl.GL_LINE_RESET_TOKEN
            emit_feedback(ctx, token, vertices, with_count=kind == "triangles")
    elif ctx.render_mode == gl.GL_SELECT:
        note_hit(ctx, out.window[:, :, 2])
    elif ctx.raster is not None and not ctx.enabled[gl.GL_RASTERIZER_DISCARD]:
        ctx.raster.draw(WindowPrimitives(kind, out.window, out.primary, out.secondary, out.texcoords,
                                         fog=out.fog, front_facing=front_facing,
                                         stipple_resets=stipple_resets))

"""glRenderMode, glFeedbackBuffer, glPassThrough, glSelectBuffer and the name stack
(GL 2.1 sections 5.2, 5.3), returning what PyOpenGL returns when a mode ends: parsed feedback
records or selection hit records, with the raw values in the caller's buffer."""

from __future__ import annotations

from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import GLError, GLFailure, invalid_enum, invalid_operation, invalid_value
from fixedgl.pipeline.feedback import DEPTH_SCALE, FEEDBACK_LAYOUT, emit_feedback, write_hit_record
from fixedgl.pipeline.state import MAX_NAME_STACK_DEPTH

__all__ = ["glFeedbackBuffer", "glInitNames", "glLoadName", "glPassThrough", "glPopName", "glPushName",
    "glRenderMode", "glSelectBuffer"]

RENDER_MODES = (gl.GL_RENDER, gl.GL_SELECT, gl.GL_FEEDBACK)


class FeedbackVertex:
    """One vertex of a parsed feedback record, as PyOpenGL's ``OpenGL.GL.feedback.Vertex``."""

    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex: np.ndarray, color: np.ndarray | None = None,
                 texture: np.ndarray | None = None) -> None:
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self) -> str:
        return f"FeedbackVertex(vertex={self.vertex}, color={self.color}, texture={self.texture})"


class SelectRecord:
    """One hit record, as PyOpenGL's ``GLSelectRecord``: near and far depths in [0, 1], names."""

    __slots__ = ("near", "far", "names")

    def __init__(self, near: int, far: int, names: list[int]) -> None:
        self.near, self.far, self.names = near / DEPTH_SCALE, far / DEPTH_SCALE, names

    def __getitem__(self, key: int) -> Any:
        return (self.near, self.far, self.names)[key]

    def __len__(self) -> int:
        return 3

    def __repr__(self) -> str:
        return f"SelectRecord(near={self.near}, far={self.far}, names={self.names})"


def parse_feedback(values: np.ndarray, feedback_type: int) -> list[tuple[Any, ...]]:
    """Feedback values as PyOpenGL's ``parseFeedback`` returns them."""
    size, has_color, has_texture = FEEDBACK_LAYOUT[feedback_type]
    width = size + 4 * has_color + 4 * has_texture
    records: list[tuple[Any, ...]] = []
    i = 0

    def vertex(at: int) -> FeedbackVertex:
        v = values[at:at + width]
        return FeedbackVertex(v[:size], v[size:size + 4] if has_color else None,
                              v[size + 4:size + 8] if has_texture else None)

    while i < len(values):
        token = int(values[i])
        i += 1
        if token in (gl.GL_POINT_TOKEN, gl.GL_BITMAP_TOKEN, gl.GL_DRAW_PIXEL_TOKEN, gl.GL_COPY_PIXEL_TOKEN):
            records.append((convert.named(token, FEEDBACK_TOKENS), vertex(i)))
            i += width
        elif token in (gl.GL_LINE_TOKEN, gl.GL_LINE_RESET_TOKEN):
            records.append((convert.named(token, FEEDBACK_TOKENS), vertex(i), vertex(i + width)))
            i += 2 * width
        elif token == gl.GL_POLYGON_TOKEN:
            count = int(values[i])
            i += 1
            records.append((gl.GL_POLYGON_TOKEN, *(vertex(i + k * width) for k in range(count))))
            i += count * width
        elif token == gl.GL_PASS_THROUGH_TOKEN:
            records.append((gl.GL_PASS_THROUGH_TOKEN, values[i]))
            i += 1
        else:
            raise ValueError(f"unrecognised token {token} in the feedback stream")
    return records


FEEDBACK_TOKENS = (gl.GL_POINT_TOKEN, gl.GL_LINE_TOKEN, gl.GL_LINE_RESET_TOKEN, gl.GL_POLYGON_TOKEN,
                   gl.GL_BITMAP_TOKEN, gl.GL_DRAW_PIXEL_TOKEN, gl.GL_COPY_PIXEL_TOKEN,
                   gl.GL_PASS_THROUGH_TOKEN)


def parse_hits(records: list[int], hits: int) -> list[SelectRecord]:
    out, i = [], 0
    for _ in range(hits):
        count = records[i]
        out.append(SelectRecord(records[i + 1], records[i + 2], records[i + 3:i + 3 + count]))
        i += 3 + count
    return out


def _leave_mode(ctx: Context) -> tuple[int, Any]:
    """Finish the current mode: (GL's return value, what PyOpenGL returns)."""
    if ctx.render_mode == gl.GL_FEEDBACK:
        feedback = ctx.feedback
        written = min(len(feedback.values), feedback.size)
        stream = np.asarray(feedback.values[:written], dtype=np.float32)
        if feedback.buffer is not None:
            feedback.buffer[:written] = stream
        count = -1 if feedback.overflowed else written
        feedback.values = []
        return count, (None if count < 0 else parse_feedback(stream, feedback.type))
    if ctx.render_mode == gl.GL_SELECT:
        write_hit_record(ctx)
        selection = ctx.selection
        written = min(len(selection.records), selection.size)
        if selection.buffer is not None:
            selection.buffer[:written] = np.asarray(selection.records[:written], dtype=np.uint32)
        count = -1 if selection.overflowed else selection.hits
        records = parse_hits(selection.records, selection.hits) if count >= 0 else None
        selection.records, selection.hits = [], 0
        selection.names.clear()  # as Mesa: the name stack is empty again outside selection
        return count, records
    return 0, 0


@entry_point(listable=False, on_error=0)
def glRenderMode(ctx: Context, mode: int) -> Any:
    """Switch render mode. Leaving GL_FEEDBACK or GL_SELECT returns, as PyOpenGL does, the parsed
    records (a buffer too small raises GLError GL_STACK_OVERFLOW, again as PyOpenGL)."""
    if mode not in RENDER_MODES:
        raise invalid_enum(f"{mode!r} is not GL_RENDER, GL_SELECT or GL_FEEDBACK")
    if mode == gl.GL_FEEDBACK and ctx.feedback.buffer is None:
        raise invalid_operation("glRenderMode(GL_FEEDBACK) before glFeedbackBuffer")
    if mode == gl.GL_SELECT and ctx.selection.buffer is None:
        raise invalid_operation("glRenderMode(GL_SELECT) before glSelectBuffer")
    previous = ctx.render_mode
    count, result = _leave_mode(ctx)
    ctx.render_mode = convert.named(mode, RENDER_MODES)
    if mode == gl.GL_SELECT:
        ctx.selection.hit, ctx.selection.min_z, ctx.selection.max_z = False, 1.0, 0.0
    if count < 0:
        raise GLError(gl.GL_STACK_OVERFLOW, glRenderMode, (mode,),
                      f"the {'selection' if previous == gl.GL_SELECT else 'feedback'} buffer is too small")
    return result


@entry_point(listable=False)
def glFeedbackBuffer(ctx: Context, size: int, type: int, buffer: Any = None) -> np.ndarray:
    """Set the feedback buffer (a float32 array of ``size``, made if not given) and its type."""
    size = convert.integer("glFeedbackBuffer", size)
    if type not in FEEDBACK_LAYOUT:
        raise invalid_enum(f"{type!r} is not a feedback type")
    if size < 0:
        raise invalid_value(f"glFeedbackBuffer: negative size {size}")
    if ctx.render_mode == gl.GL_FEEDBACK:
        raise invalid_operation("glFeedbackBuffer in feedback mode")
    if buffer is None:
        buffer = np.zeros(size, dtype=np.float32)
    ctx.feedback.size, ctx.feedback.type, ctx.feedback.buffer = size, convert.named(
        type, FEEDBACK_LAYOUT), buffer
    return buffer


@entry_point(listable=False)
def glSelectBuffer(ctx: Context, size: int, buffer: Any = None) -> np.ndarray:
    size = convert.integer("glSelectBuffer", size)
    if size < 0:
        raise invalid_value(f"glSelectBuffer: negative size {size}")
    if ctx.render_mode == gl.GL_SELECT:
        raise invalid_operation("glSelectBuffer in selection mode")
    if buffer is None:
        buffer = np.zeros(size, dtype=np.uint32)
    ctx.selection.size, ctx.selection.buffer = size, buffer
    return buffer


@entry_point()
def glPassThrough(ctx: Context, token: float) -> None:
    if ctx.render_mode == gl.GL_FEEDBACK:
        emit_feedback(ctx, gl.GL_PASS_THROUGH_TOKEN, np.array([convert.scalar("glPassThrough", token)]))


def _in_select(ctx: Context) -> bool:
    """Name-stack commands act only in selection mode (elsewhere GL ignores them)."""
    if ctx.render_mode != gl.GL_SELECT:
        return False
    write_hit_record(ctx)
    return True


@entry_point()
def glInitNames(ctx: Context) -> None:
    if _in_select(ctx):
        ctx.selection.names.clear()


@entry_point()
def glPushName(ctx: Context, name: int) -> None:
    if ctx.render_mode == gl.GL_SELECT and len(ctx.selection.names) >= MAX_NAME_STACK_DEPTH:
        raise GLFailure(gl.GL_STACK_OVERFLOW, f"name stack is full ({MAX_NAME_STACK_DEPTH})")
    if _in_select(ctx):
        ctx.selection.names.append(convert.integer("glPushName", name) & 0xFFFFFFFF)


@entry_point()
def glPopName(ctx: Context) -> None:
    if ctx.render_mode == gl.GL_SELECT and not ctx.selection.names:
        raise GLFailure(gl.GL_STACK_UNDERFLOW, "glPopName on an empty name stack")
    if _in_select(ctx):
        ctx.selection.names.pop()


@entry_point()
def glLoadName(ctx: Context, name: int) -> None:
    if ctx.render_mode == gl.GL_SELECT and not ctx.selection.names:
        raise invalid_operation("glLoadName on an empty name stack")
    if _in_select(ctx):
        ctx.selection.names[-1] = convert.integer("glLoadName", name) & 0xFFFFFFFF

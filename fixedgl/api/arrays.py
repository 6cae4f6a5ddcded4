"""Vertex arrays: gl*Pointer, glEnable/DisableClientState, glDrawArrays, glDrawElements,
glDrawRangeElements, glArrayElement, glInterleavedArrays (GL 2.1 section 2.8).

A draw reads the enabled arrays for all its vertices at once and runs them through the pipeline
as one batch. Inside a display list being compiled the arrays are read at compile time, as GL
specifies, and the list keeps the vertices.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.immediate import primitive_mode
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_value
from fixedgl.pipeline import reuse
from fixedgl.pipeline.arrays import ARRAY_DTYPES, ArrayPointer, as_bytes
from fixedgl.pipeline.batch import VertexBatch
from fixedgl.pipeline.output import draw_batch

INDEX_TYPES = {gl.GL_UNSIGNED_BYTE: np.uint8, gl.GL_UNSIGNED_SHORT: np.uint16,
               gl.GL_UNSIGNED_INT: np.uint32}


def _set_pointer(ctx: Context, call: str, which: str, size: int, sizes: tuple[int, ...],
                 type_: int, types: tuple[int, ...], stride: int, data: Any) -> None:
    if type_ not in types:
        raise invalid_enum(f"{call}: {type_!r} is not an allowed array type")
    if size not in sizes:
        raise invalid_value(f"{call}: size {size} is not one of {sizes}")
    if stride < 0:
        raise invalid_value(f"{call}: negative stride {stride}")
    pointer: ArrayPointer = getattr(ctx.arrays, which)
    raw = as_bytes(call, data, ARRAY_DTYPES[type_])
    setattr(ctx.arrays, which, replace(pointer, size=size, type=convert.named(type_, types),
                                       stride=stride, data=raw))


ALL_TYPES = tuple(ARRAY_DTYPES)
VERTEX_TYPES = (gl.GL_SHORT, gl.GL_INT, gl.GL_FLOAT, gl.GL_DOUBLE)
NORMAL_TYPES = (gl.GL_BYTE, gl.GL_SHORT, gl.GL_INT, gl.GL_FLOAT, gl.GL_DOUBLE)


@entry_point(listable=False)
def glVertexPointer(ctx: Context, size: int, type: int, stride: int, pointer: Any) -> None:
    _set_pointer(ctx, "glVertexPointer", "vertex", int(size), (2, 3, 4), type, VERTEX_TYPES, int(stride),
                 pointer)


@entry_point(listable=False)
def glNormalPointer(ctx: Context, type: int, stride: int, pointer: Any) -> None:
    _set_pointer(ctx, "glNormalPointer", "normal", 3, (3,), type, NORMAL_TYPES, int(stride), pointer)


@entry_point(listable=False)
def glColorPointer(ctx: Context, size: int, type: int, stride: int, pointer: Any) -> None:
    _set_pointer(ctx, "glColorPointer", "color", int(size), (3, 4), type, ALL_TYPES, int(stride), pointer)


@entry_point(listable=False)
def glTexCoordPointer(ctx: Context, size: int, type: int, stride: int, pointer: Any) -> None:
    _set_pointer(ctx, "glTexCoordPointer", "texcoord", int(size), (1, 2, 3, 4), type, VERTEX_TYPES,
                 int(stride), pointer)


def _typed_pointer(name: str, which: str, gl_type: int, dtype: type, sizes: tuple[int, ...]) -> Any:
    """PyOpenGL's gl*Pointer{f,d,i,s,b,ub} conveniences: the size is the array's last dimension."""

    def impl(ctx: Context, array: Any) -> None:
        values = np.asarray(convert.numeric_array(name, array), dtype=dtype)
        size = 3 if which == "normal" else int(values.shape[-1]) if values.ndim > 1 else 1
        _set_pointer(ctx, name, which, size, sizes, gl_type, (gl_type,), 0, values)

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"Point the {which} array at a numpy-convertible array of {dtype.__name__}."
    return entry_point(listable=False)(impl)


TYPED_POINTERS = {
    f"gl{label}Pointer{suffix}": _typed_pointer(f"gl{label}Pointer{suffix}", which, gl_type, dtype, sizes)
    for label, which, sizes in (("Vertex", "vertex", (2, 3, 4)), ("Normal", "normal", (3,)),
                                ("Color", "color", (3, 4)), ("TexCoord", "texcoord", (1, 2, 3, 4)))
    for suffix, gl_type, dtype in (("f", gl.GL_FLOAT, np.float32), ("d", gl.GL_DOUBLE, np.float64),
                                   ("i", gl.GL_INT, np.int32), ("s", gl.GL_SHORT, np.int16),
                                   ("b", gl.GL_BYTE, np.int8), ("ub", gl.GL_UNSIGNED_BYTE, np.uint8))
}
globals().update(TYPED_POINTERS)


def _client_pointer(ctx: Context, array: int) -> ArrayPointer:
    pointers = ctx.arrays.by_capability()
    if array not in pointers:
        raise invalid_enum(f"{array!r} is not a client array")
    return pointers[array]


@entry_point(listable=False)
def glEnableClientState(ctx: Context, array: int) -> None:
    _client_pointer(ctx, array).enabled = True


@entry_point(listable=False)
def glDisableClientState(ctx: Context, array: int) -> None:
    _client_pointer(ctx, array).enabled = False


def array_batch(ctx: Context, mode: int, indices: np.ndarray) -> VertexBatch:
    """The vertices ``indices`` of the enabled arrays; disabled ones take the current values."""
    arrays, current, count = ctx.arrays, ctx.current, len(indices)

    def attribute(pointer: ArrayPointer, default: tuple[float, ...], width: int) -> np.ndarray:
        constant = np.broadcast_to(np.asarray(default, dtype=np.float64), (count, width))
        if not pointer.enabled or pointer.data is None:
            return constant  # a read-only view: one value for every vertex
        values = pointer.read(indices)
        if values.shape[1] == width:
            return values
        filled = constant.copy()
        filled[:, :values.shape[1]] = values
        return filled

    edge = (arrays.edge_flag.read(indices)[:, 0] != 0 if arrays.edge_flag.enabled and arrays.edge_flag.data
            is not None else np.full(count, current.edge_flag))
    return VertexBatch(
        mode=mode,
        positions=attribute(arrays.vertex, (0.0, 0.0, 0.0, 1.0), 4),
        normals=attribute(arrays.normal, current.normal, 3),
        colors=attribute(arrays.color, current.color[:3] + (1.0,), 4) if arrays.color.enabled
        else attribute(arrays.color, current.color, 4),
        texcoords=attribute(arrays.texcoord, (0.0, 0.0, 0.0, 1.0), 4) if arrays.texcoord.enabled
        else attribute(arrays.texcoord, current.texture_coords, 4),
        edge_flags=edge,
    )


@entry_point(inside_begin=True)
def replay_batch(ctx: Context, batch: VertexBatch) -> None:
    """Draw vertices a display list captured from arrays at compile time."""
    draw_batch(ctx, batch)


def _draw(ctx: Context, mode: int, indices: np.ndarray, first: int | None = None) -> None:
    """Draw elements ``indices`` of the enabled arrays (``first``: they are first, first + 1, ...)."""
    if not ctx.arrays.vertex.enabled:
        return  # without the vertex array nothing is drawn
    batch = array_batch(ctx, mode, indices)
    compiling = ctx.lists.compiling
    if compiling is not None:
        compiling.commands.append((replay_batch, (batch.freeze(),)))  # static: its colors can be reused
        if compiling.mode == gl.GL_COMPILE:
            return
    else:
        batch.source = reuse.array_source(ctx, indices, first)  # None: too small to be worth checking
    draw_batch(ctx, batch)


@entry_point(listable=False)
def glDrawArrays(ctx: Context, mode: int, first: int, count: int) -> None:
    mode = primitive_mode(mode)
    first, count = convert.integer("glDrawArrays", first), convert.integer("glDrawArrays", count)
    if count < 0 or first < 0:
        raise invalid_value(f"glDrawArrays: first {first} and count {count} must be >= 0")
    _draw(ctx, mode, np.arange(first, first + count), first)


def _indices(call: str, count: int, type_: int, indices: Any) -> np.ndarray:
    if type_ not in INDEX_TYPES:
        raise invalid_enum(f"{call}: {type_!r} is not GL_UNSIGNED_BYTE, _SHORT or _INT")
    if count < 0:
        raise invalid_value(f"{call}: negative count {count}")
    raw = as_bytes(call, indices, np.dtype(INDEX_TYPES[type_]))
    values = raw.view(INDEX_TYPES[type_])
    if len(values) < count:
        raise ValueError(f"{call}: {count} indices requested, {len(values)} given")
    return values[:count].astype(np.intp)


@entry_point(listable=False)
def glDrawElements(ctx: Context, mode: int, count: int, type: int, indices: Any) -> None:
    mode = primitive_mode(mode)
    _draw(ctx, mode, _indices("glDrawElements", int(count), type, indices))


@entry_point(listable=False)
def glDrawRangeElements(ctx: Context, mode: int, start: int, end: int, count: int, type: int,
                        indices: Any) -> None:
    mode = primitive_mode(mode)
    if end < start:
        raise invalid_value(f"glDrawRangeElements: end {end} < start {start}")
    _draw(ctx, mode, _indices("glDrawRangeElements", int(count), type, indices))


@entry_point(inside_begin=True, listable=False)
def glArrayElement(ctx: Context, i: int) -> None:
    """Inside glBegin/glEnd: one vertex from element ``i`` of the enabled arrays."""
    batch = array_batch(ctx, ctx.begin_mode or gl.GL_POINTS, np.array([convert.integer("glArrayElement", i)]))
    arrays = ctx.arrays
    changes: dict[str, Any] = {}
    if arrays.normal.enabled:
        changes["normal"] = tuple(batch.normals[0])
    if arrays.texcoord.enabled:
        changes["texture_coords"] = tuple(batch.texcoords[0])
    if changes:
        ctx.current = ctx.current._replace(**changes)
    if arrays.color.enabled:
        ctx.set_current_color(tuple(batch.colors[0]))  # type: ignore[arg-type]
    if arrays.vertex.enabled and ctx.immediate is not None:
        ctx.immediate.add_vertex(tuple(batch.positions[0]), ctx.current)  # type: ignore[arg-type]


# glInterleavedArrays formats: (texcoord size, color size and type, normal, vertex size).
INTERLEAVED = {
    gl.GL_V2F: (0, 0, None, False, 2), gl.GL_V3F: (0, 0, None, False, 3),
    gl.GL_C4UB_V2F: (0, 4, gl.GL_UNSIGNED_BYTE, False, 2),
    gl.GL_C4UB_V3F: (0, 4, gl.GL_UNSIGNED_BYTE, False, 3),
    gl.GL_C3F_V3F: (0, 3, gl.GL_FLOAT, False, 3), gl.GL_N3F_V3F: (0, 0, None, True, 3),
    gl.GL_C4F_N3F_V3F: (0, 4, gl.GL_FLOAT, True, 3), gl.GL_T2F_V3F: (2, 0, None, False, 3),
    gl.GL_T4F_V4F: (4, 0, None, False, 4), gl.GL_T2F_C4UB_V3F: (2, 4, gl.GL_UNSIGNED_BYTE, False, 3),
    gl.GL_T2F_C3F_V3F: (2, 3, gl.GL_FLOAT, False, 3), gl.GL_T2F_N3F_V3F: (2, 0, None, True, 3),
    gl.GL_T2F_C4F_N3F_V3F: (2, 4, gl.GL_FLOAT, True, 3), gl.GL_T4F_C4F_N3F_V4F: (4, 4, gl.GL_FLOAT, True, 4),
}


@entry_point(listable=False)
def glInterleavedArrays(ctx: Context, format: int, stride: int, pointer: Any) -> None:
    """Set and enable the arrays of one interleaved layout (the others are disabled)."""
    if format not in INTERLEAVED:
        raise invalid_enum(f"{format!r} is not an interleaved array format")
    if stride < 0:
        raise invalid_value(f"glInterleavedArrays: negative stride {stride}")
    tex, colors, color_type, has_normal, vertex = INTERLEAVED[format]
    raw = as_bytes("glInterleavedArrays", pointer, np.dtype(np.float32))
    color_bytes = colors if color_type == gl.GL_UNSIGNED_BYTE else 4 * colors
    sizes = (4 * tex, color_bytes, 12 * has_normal, 4 * vertex)
    stride = stride or sum(sizes)
    offsets = np.cumsum((0, *sizes[:-1]))
    arrays = ctx.arrays
    layout = ((arrays.texcoord, tex, gl.GL_FLOAT), (arrays.color, colors, color_type),
              (arrays.normal, 3 if has_normal else 0, gl.GL_FLOAT), (arrays.vertex, vertex, gl.GL_FLOAT))
    for (pointer_state, size, type_), offset in zip(layout, offsets):
        pointer_state.enabled = size > 0
        if size:
            pointer_state.size, pointer_state.type, pointer_state.stride = size, type_, stride
            pointer_state.data = raw[int(offset):]
    arrays.edge_flag.enabled = False


__all__ = ["glArrayElement", "glColorPointer", "glDisableClientState", "glDrawArrays", "glDrawElements",
           "glDrawRangeElements", "glEnableClientState", "glInterleavedArrays", "glNormalPointer",
           "glTexCoordPointer", "glVertexPointer", *TYPED_POINTERS]

"""Vertex arrays: gl*Pointer (vertex, normal, color, secondary color, fog coordinate, index,
texture coordinate, edge flag), glEnable/DisableClientState, glGetPointerv, glDrawArrays,
glDrawElements, glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements, glArrayElement,
glInterleavedArrays (GL 2.1 sections 2.8, 2.9.1), and the arrays' glGet state.

With a buffer bound to GL_ARRAY_BUFFER at a gl*Pointer call, the pointer is a byte offset into
that buffer (None, an int, a ctypes c_void_p, as PyOpenGL passes one); with one bound to
GL_ELEMENT_ARRAY_BUFFER, glDrawElements' indices are. A draw reads the enabled arrays for all its
vertices at once and runs them through the pipeline as one batch. Inside a display list being
compiled the arrays are read at compile time, as GL specifies, and the list keeps the vertices.
The fog coordinate array gives each vertex its fog coordinate; the index array is state (and
sets the current index through glArrayElement), as in an RGBA visual.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.immediate import primitive_mode
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_value
from fixedgl.pipeline import reuse
from fixedgl.pipeline.arrays import ARRAY_DTYPES, CAPABILITY_ARRAYS, ArrayPointer, as_bytes, byte_offset
from fixedgl.pipeline.batch import VertexBatch
from fixedgl.pipeline.output import draw_batch

INDEX_TYPES = {gl.GL_UNSIGNED_BYTE: np.uint8, gl.GL_UNSIGNED_SHORT: np.uint16,
               gl.GL_UNSIGNED_INT: np.uint32}


def pointer_source(ctx: Context, call: str, data: Any, dtype: np.dtype) -> dict[str, Any]:
    """Where an array's elements are: with a buffer bound to GL_ARRAY_BUFFER, ``data`` is a byte
    offset into it; else the caller's memory (a ``None`` / 0 pointer: no memory)."""
    buffer = ctx.buffer_bindings.array
    offset = byte_offset(call, data)
    if buffer is not None:
        if offset is None:
            raise TypeError(f"{call}: a buffer is bound to GL_ARRAY_BUFFER, so the pointer is a byte offset "
                            f"(an int, None or c_void_p), got {type(data).__name__}")
        return {"buffer": buffer, "offset": offset, "client_data": None}
    if offset == 0:
        return {"buffer": None, "offset": 0, "client_data": None}
    if offset is not None:
        raise TypeError(f"{call}: an address ({offset}) needs a buffer bound to GL_ARRAY_BUFFER; pass the "
                        "array itself")
    return {"buffer": None, "offset": 0, "client_data": as_bytes(call, data, dtype)}


def _set_pointer(ctx: Context, call: str, which: str, size: int, sizes: tuple[int, ...],
                 type_: int, types: tuple[int, ...], stride: int, data: Any) -> None:
    """Validate as Mesa does (stride, then type, then size), then replace the array's pointer."""
    if stride < 0:
        raise invalid_value(f"{call}: negative stride {stride}")
    if type_ not in types:
        raise invalid_enum(f"{call}: {type_!r} is not an allowed array type")
    if size not in sizes:
        raise invalid_value(f"{call}: size {size} is not one of {sizes}")
    source = pointer_source(ctx, call, data, ARRAY_DTYPES[type_])
    ctx.arrays.replace(which, size=size, type=convert.named(type_, types), stride=stride, **source)


ALL_TYPES = tuple(ARRAY_DTYPES)
VERTEX_TYPES = (gl.GL_SHORT, gl.GL_INT, gl.GL_FLOAT, gl.GL_DOUBLE)
NORMAL_TYPES = (gl.GL_BYTE, gl.GL_SHORT, gl.GL_INT, gl.GL_FLOAT, gl.GL_DOUBLE)
FOG_COORD_TYPES = (gl.GL_FLOAT, gl.GL_DOUBLE)
INDEX_ARRAY_TYPES = (gl.GL_UNSIGNED_BYTE, gl.GL_SHORT, gl.GL_INT, gl.GL_FLOAT, gl.GL_DOUBLE)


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


@entry_point(listable=False)
def glSecondaryColorPointer(ctx: Context, size: int, type: int, stride: int, pointer: Any) -> None:
    """Size 3 as GL 2.1 specifies, or 4 as Mesa also accepts (the alpha is not used)."""
    _set_pointer(ctx, "glSecondaryColorPointer", "secondary_color", int(size), (3, 4), type, ALL_TYPES,
                 int(stride), pointer)


@entry_point(listable=False)
def glFogCoordPointer(ctx: Context, type: int, stride: int, pointer: Any) -> None:
    _set_pointer(ctx, "glFogCoordPointer", "fog_coord", 1, (1,), type, FOG_COORD_TYPES, int(stride), pointer)


@entry_point(listable=False)
def glIndexPointer(ctx: Context, type: int, stride: int, pointer: Any) -> None:
    _set_pointer(ctx, "glIndexPointer", "index", 1, (1,), type, INDEX_ARRAY_TYPES, int(stride), pointer)


@entry_point(listable=False)
def glEdgeFlagPointer(ctx: Context, stride: int, pointer: Any) -> None:
    """Edge flags are GLboolean (one unsigned byte each)."""
    _set_pointer(ctx, "glEdgeFlagPointer", "edge_flag", 1, (1,), gl.GL_UNSIGNED_BYTE, (gl.GL_UNSIGNED_BYTE,),
                 int(stride), pointer)


def _address(buffer: Any) -> int:
    """Where a numpy buffer's memory is (0: no buffer)."""
    return int(buffer.__array_interface__["data"][0]) if isinstance(buffer, np.ndarray) else 0


# glGetPointerv's pnames: the arrays', and the feedback and selection buffers'.
POINTER_PNAMES = {
    gl.GL_VERTEX_ARRAY_POINTER: "vertex", gl.GL_NORMAL_ARRAY_POINTER: "normal",
    gl.GL_COLOR_ARRAY_POINTER: "color", gl.GL_SECONDARY_COLOR_ARRAY_POINTER: "secondary_color",
    gl.GL_FOG_COORD_ARRAY_POINTER: "fog_coord", gl.GL_INDEX_ARRAY_POINTER: "index",
    gl.GL_TEXTURE_COORD_ARRAY_POINTER: "texcoord", gl.GL_EDGE_FLAG_ARRAY_POINTER: "edge_flag",
}
POINTER_READERS: dict[int, Callable[[Context], int]] = {
    **{pname: (lambda c, which=which: c.arrays.pointer(which).pointer)
       for pname, which in POINTER_PNAMES.items()},
    gl.GL_FEEDBACK_BUFFER_POINTER: lambda c: _address(c.feedback.buffer),
    gl.GL_SELECTION_BUFFER_POINTER: lambda c: _address(c.selection.buffer),
}


@entry_point(listable=False)
def glGetPointerv(ctx: Context, pname: int) -> np.uint64:
    """A pointer as PyOpenGL 3.1+/4.0 returns it: a numpy uint64, the byte offset for an array in a
    buffer object, else the address of the memory it names (0: none)."""
    if pname not in POINTER_READERS:
        raise invalid_enum(f"glGetPointerv: {pname!r} is not a pointer")
    return np.uint64(POINTER_READERS[pname](ctx))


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


def _client_array(array: int) -> str:
    if array not in CAPABILITY_ARRAYS:
        raise invalid_enum(f"{array!r} is not a client array")
    return CAPABILITY_ARRAYS[array]


@entry_point(listable=False)
def glEnableClientState(ctx: Context, array: int) -> None:
    ctx.arrays.replace(_client_array(array), enabled=True)


@entry_point(listable=False)
def glDisableClientState(ctx: Context, array: int) -> None:
    ctx.arrays.replace(_client_array(array), enabled=False)


def array_batch(ctx: Context, mode: int, indices: np.ndarray) -> VertexBatch:
    """The vertices ``indices`` of the enabled arrays; disabled ones take the current values."""
    arrays, current, count = ctx.arrays, ctx.current, len(indices)

    def attribute(pointer: ArrayPointer, default: tuple[float, ...], width: int) -> np.ndarray:
        constant = np.broadcast_to(np.asarray(default, dtype=np.float64), (count, width))
        if not pointer.readable:
            return constant  # a read-only view: one value for every vertex
        values = pointer.read(indices)
        if values.shape[1] == width:
            return values
        filled = constant.copy()
        filled[:, :values.shape[1]] = values
        return filled

    texcoord = arrays.texcoords[0]  # the pipeline draws with unit 0's coordinates
    secondary = None
    if arrays.secondary_color.readable:
        secondary = np.ones((count, 4))
        secondary[:, :3] = arrays.secondary_color.read(indices)[:, :3]
    fog = arrays.fog_coord.read(indices)[:, 0].astype(np.float64) if arrays.fog_coord.readable else None
    edge = (arrays.edge_flag.read(indices)[:, 0] != 0 if arrays.edge_flag.readable
            else np.full(count, current.edge_flag))
    return VertexBatch(
        mode=mode,
        positions=attribute(arrays.vertex, (0.0, 0.0, 0.0, 1.0), 4),
        normals=attribute(arrays.normal, current.normal, 3),
        colors=attribute(arrays.color, current.color[:3] + (1.0,), 4) if arrays.color.enabled
        else attribute(arrays.color, current.color, 4),
        texcoords=attribute(texcoord, (0.0, 0.0, 0.0, 1.0), 4) if texcoord.enabled
        else attribute(texcoord, current.texture_coords, 4),
        edge_flags=edge,
        secondary_colors=secondary,
        fog_coords=fog,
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
        # None: too small to be worth checking, or it reads the secondary color array (which
        # the reuse check does not look at).
        batch.source = None if batch.secondary_colors is not None else reuse.array_source(ctx, indices, first)
    draw_batch(ctx, batch)


@entry_point(listable=False)
def glDrawArrays(ctx: Context, mode: int, first: int, count: int) -> None:
    mode = primitive_mode(mode)
    first, count = convert.integer("glDrawArrays", first), convert.integer("glDrawArrays", count)
    if count < 0 or first < 0:
        raise invalid_value(f"glDrawArrays: first {first} and count {count} must be >= 0")
    _draw(ctx, mode, np.arange(first, first + count), first)


def _indices(ctx: Context, call: str, count: int, type_: int, indices: Any) -> np.ndarray:
    """The element indices: from the buffer bound to GL_ELEMENT_ARRAY_BUFFER (``indices`` is then a
    byte offset into it), else from ``indices`` itself."""
    if type_ not in INDEX_TYPES:
        raise invalid_enum(f"{call}: {type_!r} is not GL_UNSIGNED_BYTE, _SHORT or _INT")
    if count < 0:
        raise invalid_value(f"{call}: negative count {count}")
    dtype = np.dtype(INDEX_TYPES[type_])
    buffer = ctx.buffer_bindings.element_array
    if buffer is not None:
        offset = byte_offset(call, indices)
        if offset is None:
            raise TypeError(f"{call}: a buffer is bound to GL_ELEMENT_ARRAY_BUFFER: indices is a byte offset")
        raw = buffer.data[offset:offset + count * dtype.itemsize]
    else:
        raw = as_bytes(call, indices, dtype, count * dtype.itemsize)
    values = raw[:len(raw) // dtype.itemsize * dtype.itemsize].view(dtype)
    if len(values) < count:
        raise ValueError(f"{call}: {count} indices requested, {len(values)} given")
    return values[:count].astype(np.intp)


@entry_point(listable=False)
def glDrawElements(ctx: Context, mode: int, count: int, type: int, indices: Any) -> None:
    mode = primitive_mode(mode)
    _draw(ctx, mode, _indices(ctx, "glDrawElements", int(count), type, indices))


@entry_point(listable=False)
def glDrawRangeElements(ctx: Context, mode: int, start: int, end: int, count: int, type: int,
                        indices: Any) -> None:
    mode = primitive_mode(mode)
    if end < start:
        raise invalid_value(f"glDrawRangeElements: end {end} < start {start}")
    _draw(ctx, mode, _indices(ctx, "glDrawRangeElements", int(count), type, indices))


def _draw_count(call: str, primcount: Any) -> int:
    count = convert.integer(call, primcount)
    if count < 0:
        raise invalid_value(f"{call}: negative primcount {count}")
    return count


@entry_point(listable=False)
def glMultiDrawArrays(ctx: Context, mode: int, first: Any, count: Any, primcount: Any) -> None:
    """glDrawArrays(mode, first[i], count[i]) for each i < primcount, each its own primitive."""
    mode = primitive_mode(mode)
    draws = _draw_count("glMultiDrawArrays", primcount)
    firsts = convert.numeric_array("glMultiDrawArrays", first).astype(np.int64).reshape(-1)[:draws]
    counts = convert.numeric_array("glMultiDrawArrays", count).astype(np.int64).reshape(-1)[:draws]
    if len(firsts) < draws or len(counts) < draws:
        raise ValueError(f"glMultiDrawArrays: {draws} draws need {draws} firsts and counts")
    if (counts < 0).any() or (firsts < 0).any():
        raise invalid_value("glMultiDrawArrays: every first and count must be >= 0")
    for start, n in zip(firsts.tolist(), counts.tolist()):
        _draw(ctx, mode, np.arange(start, start + n), start)


@entry_point(listable=False)
def glMultiDrawElements(ctx: Context, mode: int, count: Any, type: int, indices: Any, primcount: Any) -> None:
    """glDrawElements(mode, count[i], type, indices[i]) for each i < primcount."""
    mode = primitive_mode(mode)
    draws = _draw_count("glMultiDrawElements", primcount)
    counts = convert.numeric_array("glMultiDrawElements", count).astype(np.int64).reshape(-1)[:draws]
    if len(counts) < draws:
        raise ValueError(f"glMultiDrawElements: {draws} draws need {draws} counts")
    if (counts < 0).any():
        raise invalid_value("glMultiDrawElements: every count must be >= 0")
    lists = list(indices) if isinstance(indices, (list, tuple)) else [indices[i] for i in range(draws)]
    if len(lists) < draws:
        raise ValueError(f"glMultiDrawElements: {draws} draws need {draws} index arrays")
    if ctx.buffer_bindings.element_array is None:
        # An array of pointers, as C passes it (numpy uintp addresses, c_void_p values): each an address.
        lists = [ctypes.c_void_p(int(p)) if isinstance(p, (int, np.integer)) and not isinstance(p, bool)
                 else p for p in lists]
    elements = [_indices(ctx, "glMultiDrawElements", int(n), type, lists[i]) for i, n in enumerate(counts)]
    for values in elements:
        _draw(ctx, mode, values)


Element = tuple[dict[str, Any], tuple[float, ...] | None, tuple[float, ...] | None]


def _element(ctx: Context, i: int) -> Element:
    """Element ``i`` of the enabled arrays: the current attributes it sets, its color (which goes
    through glColor's path, for GL_COLOR_MATERIAL), and its position (None: no vertex array)."""
    arrays = ctx.arrays
    batch = array_batch(ctx, ctx.begin_mode or gl.GL_POINTS, np.array([i]))
    element = np.array([i], dtype=np.intp)
    changes: dict[str, Any] = {}
    if arrays.normal.readable:
        changes["normal"] = tuple(batch.normals[0])
    if arrays.texcoords[0].readable:
        changes["texture_coords"] = tuple(batch.texcoords[0])
    if arrays.secondary_color.readable:
        changes["secondary_color"] = (*arrays.secondary_color.read(element)[0, :3], 1.0)
    if arrays.fog_coord.readable:
        changes["fog_coord"] = float(arrays.fog_coord.read(element)[0, 0])
    if arrays.index.readable:
        changes["index"] = float(arrays.index.read(element)[0, 0])
    if arrays.edge_flag.readable:
        changes["edge_flag"] = bool(batch.edge_flags[0])
    color = tuple(batch.colors[0]) if arrays.color.readable else None
    position = tuple(batch.positions[0]) if arrays.vertex.readable else None
    return changes, color, position


@entry_point(inside_begin=True)
def replay_element(ctx: Context, changes: dict[str, Any], color: tuple[float, ...] | None,
                   position: tuple[float, ...] | None) -> None:
    """An array element as a display list captured it at compile time."""
    if changes:
        ctx.current = ctx.current._replace(**changes)
        if "secondary_color" in changes and ctx.immediate is not None:
            ctx.immediate.secondary_varies = True
        if "fog_coord" in changes and ctx.immediate is not None:
            ctx.immediate.fog_varies = True
    if color is not None:
        ctx.set_current_color(color)  # type: ignore[arg-type]
    if position is not None and ctx.immediate is not None:
        ctx.immediate.add_vertex(position, ctx.current)  # type: ignore[arg-type]


@entry_point(inside_begin=True, listable=False)
def glArrayElement(ctx: Context, i: int) -> None:
    """One vertex from element ``i`` of the enabled arrays (inside glBegin/glEnd; outside, only
    the current attributes change). A display list keeps the values the arrays hold when it is
    compiled."""
    element = _element(ctx, convert.integer("glArrayElement", i))
    compiling = ctx.lists.compiling
    if compiling is not None:
        compiling.commands.append((replay_element, element))
        if compiling.mode == gl.GL_COMPILE:
            return
    replay_element.impl(ctx, *element)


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
    source = pointer_source(ctx, "glInterleavedArrays", pointer, np.dtype(np.float32))
    color_bytes = colors if color_type == gl.GL_UNSIGNED_BYTE else 4 * colors
    sizes = (4 * tex, color_bytes, 12 * has_normal, 4 * vertex)
    stride = stride or sum(sizes)
    offsets = np.cumsum((0, *sizes[:-1]))
    layout = (("texcoord", tex, gl.GL_FLOAT), ("color", colors, color_type),
              ("normal", 3 if has_normal else 0, gl.GL_FLOAT), ("vertex", vertex, gl.GL_FLOAT))
    for (which, size, type_), offset in zip(layout, offsets):
        if not size:
            ctx.arrays.replace(which, enabled=False)
            continue
        client = source["client_data"]
        ctx.arrays.replace(which, enabled=True, size=size, type=type_, stride=stride, buffer=source["buffer"],
                           offset=source["offset"] + int(offset),
                           client_data=None if client is None else client[int(offset):])
    for which in ("edge_flag", "index"):  # as Mesa: the secondary color and fog arrays stay as they are
        ctx.arrays.replace(which, enabled=False)


def _array_query(which: str, field: str) -> Any:
    return (lambda c: getattr(c.arrays.pointer(which), field)), "exact"


# Array state (GL 2.1 tables 6.6-6.9): enables, sizes, types, strides and buffer bindings.
ARRAY_PNAMES = {"VERTEX": "vertex", "NORMAL": "normal", "COLOR": "color",
                "SECONDARY_COLOR": "secondary_color", "FOG_COORD": "fog_coord", "INDEX": "index",
                "TEXTURE_COORD": "texcoord", "EDGE_FLAG": "edge_flag"}
SIZED_ARRAYS = ("VERTEX", "COLOR", "SECONDARY_COLOR", "TEXTURE_COORD")
QUERIES = {
    **{getattr(gl, f"GL_{label}_ARRAY"): _array_query(which, "enabled")
       for label, which in ARRAY_PNAMES.items()},
    **{getattr(gl, f"GL_{label}_ARRAY_STRIDE"): _array_query(which, "stride")
       for label, which in ARRAY_PNAMES.items()},
    **{getattr(gl, f"GL_{label}_ARRAY_TYPE"): _array_query(which, "type")
       for label, which in ARRAY_PNAMES.items() if label != "EDGE_FLAG"},
    **{getattr(gl, f"GL_{label}_ARRAY_SIZE"): _array_query(ARRAY_PNAMES[label], "size")
       for label in SIZED_ARRAYS},
    **{getattr(gl, f"GL_{label}_ARRAY_BUFFER_BINDING"): _array_query(which, "buffer_name")
       for label, which in ARRAY_PNAMES.items()},
}


__all__ = ["glArrayElement", "glColorPointer", "glDisableClientState", "glDrawArrays", "glDrawElements",
           "glDrawRangeElements", "glEdgeFlagPointer", "glEnableClientState", "glFogCoordPointer",
           "glGetPointerv", "glIndexPointer", "glInterleavedArrays", "glMultiDrawArrays",
           "glMultiDrawElements", "glNormalPointer", "glSecondaryColorPointer",
           "glTexCoordPointer", "glVertexPointer", *TYPED_POINTERS]

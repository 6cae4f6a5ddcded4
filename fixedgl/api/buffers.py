"""Buffer objects (GL 1.5): glGenBuffers, glBindBuffer, glBufferData, glMapBuffer, ...

Errors are Mesa 22.3's: a target that is not a buffer target is GL_INVALID_ENUM, a call on a
target with no buffer bound GL_INVALID_OPERATION. None of these are compiled into display lists
(GL 2.1 section 5.4: they are client state or return values).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.pipeline.arrays import as_bytes
from fixedgl.pipeline.buffers import ACCESSES, BUFFER_TARGETS, TARGET_BINDINGS, USAGES, BufferObject

__all__ = ["glBindBuffer", "glBufferData", "glBufferSubData", "glDeleteBuffers", "glGenBuffers",
           "glGetBufferParameteriv", "glGetBufferPointerv", "glGetBufferSubData", "glIsBuffer",
           "glMapBuffer", "glUnmapBuffer"]


def _target(call: str, target: int) -> int:
    if target not in BUFFER_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a buffer target")
    return convert.named(target, BUFFER_TARGETS)


def bound_buffer(ctx: Context, call: str, target: int) -> BufferObject:
    """The buffer bound to ``target``: GL_INVALID_ENUM for a bad target, GL_INVALID_OPERATION
    when none is bound."""
    buffer = ctx.buffer_bindings.bound(_target(call, target))
    if buffer is None:
        raise invalid_operation(f"{call}: no buffer is bound to {target!r}")
    return buffer


def names_argument(call: str, n: Any, names: Any) -> list[int]:
    """PyOpenGL's (n, names) or (names) argument forms, as a list of names."""
    if names is None:
        values = np.atleast_1d(convert.numeric_array(call, n, "buffer names")).astype(np.int64)
        return [int(v) for v in values.reshape(-1)]
    count = convert.integer(call, n)
    if count < 0:
        raise invalid_value(f"{call}: negative count {count}")
    values = np.atleast_1d(convert.numeric_array(call, names, "buffer names")).astype(np.int64).reshape(-1)
    if len(values) < count:
        raise ValueError(f"{call}: {count} names requested, {len(values)} given")
    return [int(v) for v in values[:count]]


def name_count(call: str, n: Any) -> int:
    """How many names glGen* is asked for (negative: GL_INVALID_VALUE)."""
    count = convert.integer(call, n)
    if count < 0:
        raise invalid_value(f"{call}: negative count {count}")
    return count


@entry_point(listable=False)
def glGenBuffers(ctx: Context, n: int, buffers: Any = None) -> Any:
    """``n`` unused names: one numpy uint32 for n == 1, else an array (PyOpenGL's return)."""
    names = np.array(ctx.buffers.generate(name_count("glGenBuffers", n)), dtype=np.uint32)
    return names[0] if len(names) == 1 else names


@entry_point(listable=False)
def glDeleteBuffers(ctx: Context, n: Any, buffers: Any = None) -> None:
    """Delete buffers; each is first unbound wherever this context binds it (and unmapped)."""
    for name in names_argument("glDeleteBuffers", n, buffers):
        buffer = ctx.buffers.delete(name) if name > 0 else None
        if buffer is not None:
            buffer.mapped_access = None
            ctx.buffer_bindings = ctx.buffer_bindings.without(buffer)
            ctx.arrays.unbind(buffer)


@entry_point(on_error=gl.GL_FALSE, listable=False)
def glIsBuffer(ctx: Context, buffer: int) -> int:
    return gl.GL_TRUE if convert.integer("glIsBuffer", buffer) in ctx.buffers.objects else gl.GL_FALSE


@entry_point(listable=False)
def glBindBuffer(ctx: Context, target: int, buffer: int) -> None:
    target = _target("glBindBuffer", target)
    name = convert.integer("glBindBuffer", buffer)
    ctx.buffer_bindings = ctx.buffer_bindings.with_binding(
        target, ctx.buffers.get_or_create(name) if name else None)


@entry_point(listable=False)
def glBufferData(ctx: Context, target: int, size: Any, data: Any = None, usage: Any = None) -> None:
    """Replace the bound buffer's store: ``size`` bytes, copied from ``data`` (None: undefined,
    zeros here). PyOpenGL's short form ``glBufferData(target, data, usage)`` is accepted too."""
    if usage is None:
        size, data, usage = None, size, data
    buffer = bound_buffer(ctx, "glBufferData", target)
    count = None if size is None else convert.integer("glBufferData", size)
    raw = None if data is None else as_bytes("glBufferData", data, np.dtype(np.uint8),
                                             None if count is None or count < 0 else count)
    count = len(raw) if count is None else count
    if count < 0:
        raise invalid_value(f"glBufferData: negative size {count}")
    if usage not in USAGES:
        raise invalid_enum(f"glBufferData: {usage!r} is not a buffer usage")
    if raw is not None and len(raw) < count:
        raise ValueError(f"glBufferData: {count} bytes requested, {len(raw)} given")
    store = np.zeros(count, dtype=np.uint8)
    if raw is not None:
        store[:] = raw[:count]
    buffer.data, buffer.usage, buffer.mapped_access = store, convert.named(usage, USAGES), None


def _range(call: str, buffer: BufferObject, offset: Any, size: Any) -> tuple[int, int]:
    start, count = convert.integer(call, offset), convert.integer(call, size)
    if start < 0 or count < 0:
        raise invalid_value(f"{call}: offset {start} and size {count} must be >= 0")
    if start + count > buffer.size:
        raise invalid_value(f"{call}: bytes {start}..{start + count} are outside the buffer's {buffer.size}")
    if buffer.mapped:
        raise invalid_operation(f"{call}: the buffer is mapped")
    return start, count


@entry_point(listable=False)
def glBufferSubData(ctx: Context, target: int, offset: Any, size: Any = None, data: Any = None) -> None:
    """Copy ``size`` bytes of ``data`` into the bound buffer at ``offset``; PyOpenGL's short form
    ``glBufferSubData(target, offset, data)`` is accepted too."""
    if data is None:
        size, data = None, size
    buffer = bound_buffer(ctx, "glBufferSubData", target)
    wanted = None if size is None else max(convert.integer("glBufferSubData", size), 0)
    raw = as_bytes("glBufferSubData", data, np.dtype(np.uint8), wanted)
    start, count = _range("glBufferSubData", buffer, offset, len(raw) if size is None else size)
    if len(raw) < count:
        raise ValueError(f"glBufferSubData: {count} bytes requested, {len(raw)} given")
    buffer.data[start:start + count] = raw[:count]


@entry_point(listable=False)
def glGetBufferSubData(ctx: Context, target: int, offset: Any, size: Any, data: Any = None) -> Any:
    """The bound buffer's bytes ``offset .. offset + size`` as a uint8 array (PyOpenGL's return);
    with ``data`` (a writable array), copied into it as well."""
    buffer = bound_buffer(ctx, "glGetBufferSubData", target)
    start, count = _range("glGetBufferSubData", buffer, offset, size)
    result = buffer.data[start:start + count].copy()
    if data is not None:
        as_bytes("glGetBufferSubData", data, np.dtype(np.uint8), count)[:count] = result
    return result


@entry_point(on_error=None, listable=False)
def glMapBuffer(ctx: Context, target: int, access: int) -> int | None:
    """The address of the bound buffer's bytes (an int, as PyOpenGL returns it); they stay there
    until glUnmapBuffer, and writes through the address land in the buffer."""
    buffer = bound_buffer(ctx, "glMapBuffer", target)
    if access not in ACCESSES:
        raise invalid_enum(f"glMapBuffer: {access!r} is not GL_READ_ONLY, GL_WRITE_ONLY or GL_READ_WRITE")
    if buffer.mapped:
        raise invalid_operation("glMapBuffer: the buffer is already mapped")
    if buffer.size == 0:
        raise invalid_operation("glMapBuffer: the buffer has no bytes to map")  # as Mesa
    buffer.mapped_access = convert.named(access, ACCESSES)
    return buffer.address


@entry_point(on_error=gl.GL_FALSE, listable=False)
def glUnmapBuffer(ctx: Context, target: int) -> int:
    buffer = bound_buffer(ctx, "glUnmapBuffer", target)
    if not buffer.mapped:
        raise invalid_operation("glUnmapBuffer: the buffer is not mapped")
    buffer.mapped_access = None
    return gl.GL_TRUE


BUFFER_PARAMETERS = {
    gl.GL_BUFFER_SIZE: lambda b: b.size,
    gl.GL_BUFFER_USAGE: lambda b: b.usage,
    gl.GL_BUFFER_ACCESS: lambda b: b.access,
    gl.GL_BUFFER_MAPPED: lambda b: int(b.mapped),
}


@entry_point(listable=False)
def glGetBufferParameteriv(ctx: Context, target: int, pname: int, params: Any = None) -> Any:
    buffer = bound_buffer(ctx, "glGetBufferParameteriv", target)
    if pname not in BUFFER_PARAMETERS:
        raise invalid_enum(f"glGetBufferParameteriv: {pname!r} is not a buffer parameter")
    return np.int32(BUFFER_PARAMETERS[pname](buffer))


@entry_point(listable=False)
def glGetBufferPointerv(ctx: Context, target: int, pname: int, params: Any = None) -> int | None:
    """GL_BUFFER_MAP_POINTER: the mapped address, None while the buffer is not mapped."""
    buffer = bound_buffer(ctx, "glGetBufferPointerv", target)
    if pname != gl.GL_BUFFER_MAP_POINTER:
        raise invalid_enum(f"glGetBufferPointerv: {pname!r} is not GL_BUFFER_MAP_POINTER")
    return buffer.address if buffer.mapped else None


QUERIES = {binding: ((lambda c, target=target: c.buffer_bindings.name(target)), "exact")
           for target, binding in TARGET_BINDINGS.items()}

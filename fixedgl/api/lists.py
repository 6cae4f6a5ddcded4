"""Display lists: glGenLists, glNewList, glEndList, glCallList(s), glListBase, glDeleteLists,
glIsList (GL 2.1 section 5.4).

A list records the commands (with their arguments as they were) that :mod:`fixedgl.entry`
intercepts while it is compiled; calling it executes them again through the same entry points,
so errors, Begin/End rules and color-material semantics replay exactly as GL's do. At glEndList
the glBegin/glEnd blocks of per-vertex commands become recorded batches
(:mod:`fixedgl.api.recorded`) that draw the same vertices at once and leave the same state.
"""

from __future__ import annotations

import builtins  # the GL parameter name ``range`` hides the builtin
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.recorded import record_primitives
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.pipeline.state import MAX_LIST_NESTING, DisplayList

__all__ = ["glCallList", "glCallLists", "glDeleteLists", "glEndList", "glGenLists", "glIsList",
    "glListBase", "glNewList"]

LIST_MODES = (gl.GL_COMPILE, gl.GL_COMPILE_AND_EXECUTE)
# glCallLists name types, and how many bytes the GL_n_BYTES ones combine (big-endian).
NAME_DTYPES = {gl.GL_BYTE: np.int8, gl.GL_UNSIGNED_BYTE: np.uint8, gl.GL_SHORT: np.int16,
               gl.GL_UNSIGNED_SHORT: np.uint16, gl.GL_INT: np.int32, gl.GL_UNSIGNED_INT: np.uint32,
               gl.GL_FLOAT: np.float32}
BYTE_GROUPS = {gl.GL_2_BYTES: 2, gl.GL_3_BYTES: 3, gl.GL_4_BYTES: 4}


@entry_point(listable=False)
def glGenLists(ctx: Context, range: int) -> int:
    """Reserve ``range`` consecutive unused list names and return the first (0 if range is 0)."""
    count = convert.integer("glGenLists", range)
    if count < 0:
        raise invalid_value(f"glGenLists: negative range {count}")
    if count == 0:
        return 0
    used = ctx.lists.reserved | set(ctx.lists.lists)
    first = 1
    while any(first + i in used for i in builtins.range(count)):
        first = max(name for name in used if first <= name < first + count) + 1
    ctx.lists.reserved.update(first + i for i in builtins.range(count))
    return first


@entry_point(listable=False)
def glNewList(ctx: Context, list: int, mode: int) -> None:
    name = convert.integer("glNewList", list)
    if name == 0:
        raise invalid_value("glNewList: list name 0")
    if mode not in LIST_MODES:
        raise invalid_enum(f"{mode!r} is not GL_COMPILE or GL_COMPILE_AND_EXECUTE")
    if ctx.lists.compiling is not None:
        raise invalid_operation("glNewList while a list is being compiled")
    ctx.lists.compiling = DisplayList(mode=convert.named(mode, LIST_MODES))
    ctx.lists.compiling_name = name


@entry_point(listable=False)
def glEndList(ctx: Context) -> None:
    lists = ctx.lists
    if lists.compiling is None:
        raise invalid_operation("glEndList without glNewList")
    # glBegin/glEnd blocks become batches drawn at once (and reusable: their geometry is immutable)
    lists.compiling.commands = record_primitives(lists.compiling.commands)
    lists.lists[lists.compiling_name] = lists.compiling
    lists.reserved.add(lists.compiling_name)
    lists.compiling, lists.compiling_name = None, 0


def execute_list(ctx: Context, name: int) -> None:
    """Run list ``name`` (nothing if it does not exist), at most MAX_LIST_NESTING deep."""
    display_list = ctx.lists.lists.get(name)
    if display_list is None or ctx.lists.nesting >= MAX_LIST_NESTING:
        return
    ctx.lists.nesting += 1
    try:
        for command, args in display_list.commands:
            command.execute(ctx, args)
    finally:
        ctx.lists.nesting -= 1


@entry_point(inside_begin=True)
def glCallList(ctx: Context, list: int) -> None:
    execute_list(ctx, convert.integer("glCallList", list))


def _names(args: tuple[Any, ...]) -> list[int]:
    """PyOpenGL's two forms: glCallLists(sequence) and glCallLists(n, type, lists)."""
    if len(args) == 1:
        (names,) = args
        if isinstance(names, (bytes, bytearray, str)):
            data = names.encode("latin-1") if isinstance(names, str) else bytes(names)
            return list(data)
        return [int(v) for v in convert.numeric_array("glCallLists", names).reshape(-1)]
    if len(args) != 3:
        raise TypeError(f"glCallLists takes (lists) or (n, type, lists), got {len(args)} arguments")
    n, type_, names = args
    n = convert.integer("glCallLists", n)
    if n < 0:
        raise invalid_value(f"glCallLists: negative count {n}")
    if type_ in BYTE_GROUPS:
        group = BYTE_GROUPS[type_]
        data = np.frombuffer(bytes(names) if not isinstance(names, str) else names.encode("latin-1"),
                             dtype=np.uint8)[: n * group].reshape(n, group).astype(np.int64)
        return [int(v) for v in (data * (256 ** np.arange(group - 1, -1, -1))).sum(axis=1)]
    if type_ not in NAME_DTYPES:
        raise invalid_enum(f"{type_!r} is not a glCallLists name type")
    dtype = np.dtype(NAME_DTYPES[type_])
    if isinstance(names, (bytes, bytearray, str)):  # raw memory of that type, as C reads it
        data = names.encode("latin-1") if isinstance(names, str) else bytes(names)
        values = np.frombuffer(data[: len(data) // dtype.itemsize * dtype.itemsize], dtype=dtype)[:n]
    else:
        values = np.asarray(names).astype(dtype).reshape(-1)[:n]
    return [int(v) for v in values]


@entry_point(inside_begin=True)
def glCallLists(ctx: Context, *args: Any) -> None:
    """Call each list ``base + name`` in order (``glListBase`` sets base)."""
    for name in _names(args):
        execute_list(ctx, ctx.lists.base + name)


@entry_point()
def glListBase(ctx: Context, base: int) -> None:
    ctx.lists.base = convert.integer("glListBase", base)


@entry_point(listable=False)
def glDeleteLists(ctx: Context, list: int, range: int) -> None:
    first, count = convert.integer("glDeleteLists", list), convert.integer("glDeleteLists", range)
    if count < 0:
        raise invalid_value(f"glDeleteLists: negative range {count}")
    for name in builtins.range(count):
        ctx.lists.lists.pop(first + name, None)
        ctx.lists.reserved.discard(first + name)


@entry_point(listable=False, on_error=gl.GL_FALSE)
def glIsList(ctx: Context, list: int) -> int:
    return gl.GL_TRUE if convert.integer("glIsList", list) in ctx.lists.lists else gl.GL_FALSE

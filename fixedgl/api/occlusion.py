"""Occlusion queries (GL 1.5): glGenQueries, glBeginQuery / glEndQuery, glGetQuery*.

glBeginQuery and glEndQuery are compiled into display lists (as in Mesa), the others execute
at once. A GL_SAMPLES_PASSED query counts the fragments that pass the depth test between its glBeginQuery
and glEndQuery (:mod:`fixedgl.pipeline.queries`; the rasterizer does the counting). Errors are
Mesa 22.3's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.buffers import name_count, names_argument
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation
from fixedgl.pipeline.queries import QUERY_COUNTER_BITS, QueryObject

__all__ = ["glBeginQuery", "glDeleteQueries", "glEndQuery", "glGenQueries", "glGetQueryObjectiv",
           "glGetQueryObjectuiv", "glGetQueryiv", "glIsQuery"]


def _target(call: str, target: int) -> None:
    if target != gl.GL_SAMPLES_PASSED:
        raise invalid_enum(f"{call}: {target!r} is not GL_SAMPLES_PASSED")


@entry_point(listable=False)
def glGenQueries(ctx: Context, n: int, ids: Any = None) -> np.ndarray:
    """``n`` unused names, as a uint32 array (PyOpenGL's return, also for n == 1)."""
    return np.array(ctx.queries.generate(name_count("glGenQueries", n)), dtype=np.uint32)


@entry_point(listable=False)
def glDeleteQueries(ctx: Context, n: Any, ids: Any = None) -> None:
    """Delete queries; an active one is ended first."""
    for name in names_argument("glDeleteQueries", n, ids):
        query = ctx.queries.objects.pop(name, None)
        ctx.queries.reserved.discard(name)
        if query is not None and query is ctx.queries.active:
            ctx.queries.active = None


@entry_point(on_error=gl.GL_FALSE, listable=False)
def glIsQuery(ctx: Context, id: int) -> int:
    return gl.GL_TRUE if convert.integer("glIsQuery", id) in ctx.queries.objects else gl.GL_FALSE


@entry_point()
def glBeginQuery(ctx: Context, target: int, id: int) -> None:
    _target("glBeginQuery", target)
    name = convert.integer("glBeginQuery", id)
    if name == 0:
        raise invalid_operation("glBeginQuery: query 0")
    if ctx.queries.active is not None:
        raise invalid_operation("glBeginQuery: a GL_SAMPLES_PASSED query is already active")
    query = ctx.queries.objects.get(name) or QueryObject(name)
    ctx.queries.reserved.discard(name)
    ctx.queries.objects[name] = query
    query.result = 0
    ctx.queries.active = query


@entry_point()
def glEndQuery(ctx: Context, target: int) -> None:
    _target("glEndQuery", target)
    if ctx.queries.active is None:
        raise invalid_operation("glEndQuery: no GL_SAMPLES_PASSED query is active")
    ctx.queries.active = None


@entry_point(listable=False)
def glGetQueryiv(ctx: Context, target: int, pname: int, params: Any = None) -> np.int32:
    _target("glGetQueryiv", target)
    if pname == gl.GL_QUERY_COUNTER_BITS:
        return np.int32(QUERY_COUNTER_BITS)
    if pname == gl.GL_CURRENT_QUERY:
        active = ctx.queries.active
        return np.int32(0 if active is None else active.name)
    raise invalid_enum(f"glGetQueryiv: {pname!r} is not GL_QUERY_COUNTER_BITS or GL_CURRENT_QUERY")


def _result(ctx: Context, call: str, id: int, pname: int) -> int:
    query = ctx.queries.objects.get(convert.integer(call, id))
    if query is None:
        raise invalid_operation(f"{call}: {id!r} is not a query object")
    if query is ctx.queries.active:
        raise invalid_operation(f"{call}: query {id!r} is active")
    if pname == gl.GL_QUERY_RESULT:
        return query.result
    if pname == gl.GL_QUERY_RESULT_AVAILABLE:
        return gl.GL_TRUE  # rendering is synchronous: every ended query has its result
    raise invalid_enum(f"{call}: {pname!r} is not GL_QUERY_RESULT or GL_QUERY_RESULT_AVAILABLE")


@entry_point(listable=False)
def glGetQueryObjectiv(ctx: Context, id: int, pname: int, params: Any = None) -> np.int32:
    return np.int32(min(_result(ctx, "glGetQueryObjectiv", id, pname), convert.INT32_MAX))


@entry_point(listable=False)
def glGetQueryObjectuiv(ctx: Context, id: int, pname: int, params: Any = None) -> np.uint32:
    return np.uint32(min(_result(ctx, "glGetQueryObjectuiv", id, pname), 2**32 - 1))

"""The wrapper every public GL function goes through.

It finds the current context, records the command into a display list being compiled,
enforces the Begin/End rule, turns a :class:`GLFailure` raised by the implementation into GL's
error behaviour, and keeps the public signature free of the context argument.
Implementations stay plain functions of ``(ctx, *args)``.
"""

from __future__ import annotations

import array
import copy
import ctypes
import functools
import inspect
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np

from fixedgl import constants as gl
from fixedgl.context import Context, current_context
from fixedgl.errors import GLError, GLFailure, invalid_operation

F = TypeVar("F", bound=Callable[..., Any])


def _frozen(value: Any) -> Any:
    """An argument as it is when the command is compiled (later edits by the caller don't leak in)."""
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, (list, dict, bytearray, array.array)):
        return copy.deepcopy(value)
    if isinstance(value, ctypes.Array):
        return type(value).from_buffer_copy(value)
    return value


class EntryPoint:
    """A public GL function. ``execute`` runs it on a given context without list recording;
    calling it runs it on the current context (recording it when a list is being compiled)."""

    def __init__(self, impl: Callable[..., Any], inside_begin: bool, on_error: Any,
                 reports_pending: bool, listable: bool,
                 record: Callable[[tuple[Any, ...]], tuple[Any, ...]] | None = None) -> None:
        functools.update_wrapper(self, impl)
        del self.__wrapped__  # the public signature is the one without ctx
        signature = inspect.signature(impl)
        self.__signature__ = signature.replace(parameters=list(signature.parameters.values())[1:])
        self.impl = impl
        self.inside_begin = inside_begin
        self.on_error = on_error
        self.reports_pending = reports_pending
        self.listable = listable
        self.record = record
        # Whether the command first draws the immediate-mode primitives glEnd queued
        # (Context.flush_vertices): every command but glBegin, glEnd and per-vertex attributes.
        self.flushes_vertices = True

    def __repr__(self) -> str:
        return f"<GL function {self.__name__}>"

    def __get__(self, instance: Any, owner: Any = None) -> Any:
        return self  # behave like a plain function stored on a class

    # A shortcut for the well-formed calls of a per-vertex command (``fast(ctx, args)`` does the
    # whole job and returns True, or returns False and the call takes the general path); see
    # :mod:`fixedgl.api.immediate`. None: every call takes the general path.
    fast: Callable[[Context, tuple[Any, ...]], bool] | None = None

    def __call__(self, *args: Any) -> Any:
        ctx = current_context()
        compiling = ctx.lists.compiling
        if compiling is None and self.fast is not None and self.fast(ctx, args):
            return None
        if compiling is not None and self.listable:
            recorded = self.record(args) if self.record else tuple(_frozen(a) for a in args)
            compiling.commands.append((self, recorded))
            if compiling.mode == gl.GL_COMPILE:
                return None
        return self.execute(ctx, args)

    def execute(self, ctx: Context, args: tuple[Any, ...]) -> Any:
        if ctx.deferred_draws and self.flushes_vertices:
            ctx.flush_vertices()
        try:
            if not self.inside_begin and ctx.begin_mode is not None:
                raise invalid_operation(f"{self.__name__} is not allowed between glBegin and glEnd")
            result = self.impl(ctx, *args)
        except GLFailure as failure:
            ctx.errors.record(GLError(failure.code, self, args, failure.detail))
            if ctx.begin_mode is None:
                ctx.errors.raise_pending()
            return self.on_error
        if self.reports_pending:
            ctx.errors.raise_pending(self)
        return result


def entry_point(
    *, inside_begin: bool = False, on_error: Any = None, reports_pending: bool = False,
    listable: bool = True, record: Callable[[tuple[Any, ...]], tuple[Any, ...]] | None = None,
) -> Callable[[F], EntryPoint]:
    """Make ``impl(ctx, *args)`` a public GL function.

    ``inside_begin``: whether GL allows the command between glBegin and glEnd (else
    GL_INVALID_OPERATION). ``on_error``: what the call returns when it fails with checking off.
    ``reports_pending``: raise errors recorded inside glBegin/glEnd after this call (glEnd).
    ``listable``: whether a display list being compiled records the command (GL 2.1 section
    5.4 lists those that execute immediately instead: queries, client state, list management).
    ``record``: the arguments a display list keeps, from the call's (default: copies of them);
    for commands whose list entry holds data taken at compile time in a form of its own (glMap*).
    """

    def decorate(impl: F) -> EntryPoint:
        return EntryPoint(impl, inside_begin, on_error, reports_pending, listable, record)

    return decorate

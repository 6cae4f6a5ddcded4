"""The wrapper every public GL function goes through.

It finds the current context, enforces the Begin/End rule, turns a :class:`GLFailure` raised by
the implementation into GL's error behaviour, and keeps the public signature free of the
context argument. Implementations stay plain functions of ``(ctx, *args)``.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from typing import Any, TypeVar

from fixedgl.context import current_context
from fixedgl.errors import GLError, GLFailure, invalid_operation

F = TypeVar("F", bound=Callable[..., Any])


def entry_point(
    *, inside_begin: bool = False, on_error: Any = None, reports_pending: bool = False
) -> Callable[[F], Callable[..., Any]]:
    """Make ``impl(ctx, *args)`` a public GL function.

    ``inside_begin``: whether GL allows the command between glBegin and glEnd (else
    GL_INVALID_OPERATION). ``on_error``: what the call returns when it fails with checking off.
    ``reports_pending``: raise errors recorded inside glBegin/glEnd after this call (glEnd).
    """

    def decorate(impl: F) -> Callable[..., Any]:
        @functools.wraps(impl)
        def call(*args: Any) -> Any:
            ctx = current_context()
            try:
                if not inside_begin and ctx.begin_mode is not None:
                    raise invalid_operation(f"{impl.__name__} is not allowed between glBegin and glEnd")
                result = impl(ctx, *args)
            except GLFailure as failure:
                ctx.errors.record(GLError(failure.code, call, args, failure.detail))
                if ctx.begin_mode is None:
                    ctx.errors.raise_pending()
                return on_error
            if reports_pending:
                ctx.errors.raise_pending(call)
            return result

        signature = inspect.signature(impl)
        call.__signature__ = signature.replace(parameters=list(signature.parameters.values())[1:])
        del call.__wrapped__  # the public signature is the one without ctx
        return call

    return decorate

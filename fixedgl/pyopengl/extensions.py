"""``OpenGL.extensions`` for fixedgl: which GL extensions and versions fixedgl provides.

An extension is available when fixedgl implements every function PyOpenGL declares for it and it
either has functions or fixedgl advertises it in ``glGetString(GL_EXTENSIONS)`` (an extension of
constants only, such as GL_EXT_rescale_normal, is known only from that string). A version
``GL_VERSION_GL_1_3`` is available when fixedgl implements every function of GL 1.3. This is what
``glInitMultitextureARB()`` and the other ``glInit*`` checks answer.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import Any

VERSION_PREFIX = "GL_VERSION_"


@cache
def _functions_by_extension() -> dict[str, dict[str, str | None]]:
    from fixedgl.pyopengl.modules import table

    return {extension: functions for extension, _constants, functions in table().values()}


def advertised() -> list[str]:
    """The extensions fixedgl's ``glGetString(GL_EXTENSIONS)`` lists."""
    from fixedgl import constants as gl
    from fixedgl.api.strings import STRINGS

    return STRINGS[gl.GL_EXTENSIONS].decode().split()


def hasGLExtension(specifier: str | bytes) -> bool:  # noqa: N802 - PyOpenGL's name
    """Whether fixedgl provides the GL extension (``"GL_ARB_multitexture"``) or version
    (``"GL_VERSION_GL_1_5"``) named ``specifier``."""
    from fixedgl.pyopengl.modules import core_function

    name = specifier.decode() if isinstance(specifier, bytes) else str(specifier)
    functions = _functions_by_extension().get(name)
    if functions is None:
        return name in advertised()
    implemented = all(core and core_function(core) is not None for core in functions.values())
    if name.startswith(VERSION_PREFIX):
        return implemented
    return implemented and (bool(functions) or name in advertised())


hasExtension = hasGLExtension  # noqa: N816 - PyOpenGL's name


def available(function: Any) -> bool:
    """Whether a GL function object can be called (PyOpenGL's ``extensions.available``)."""
    return bool(function)


def alternate(name: str, *functions: Callable[..., Any]) -> Callable[..., Any]:
    """The first available of ``functions`` (PyOpenGL's way of picking core or ARB), or a null
    function named ``name`` when none is."""
    from fixedgl.pyopengl.error import NullFunction

    for function in functions:
        if function:
            return function
    names = ", ".join(getattr(f, "__name__", repr(f)) for f in functions)
    return NullFunction(getattr(name, "__name__", str(name)), f"none of {names} is available")


__all__ = ["advertised", "alternate", "available", "hasExtension", "hasGLExtension"]

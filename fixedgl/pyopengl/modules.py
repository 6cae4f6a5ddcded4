"""PyOpenGL's extension and version modules (``OpenGL.GL.ARB.multitexture``,
``OpenGL.GL.VERSION.GL_1_5`` ...) as ``fixedgl.GL.ARB.multitexture`` and so on.

Each module is built on import from :data:`fixedgl.pyopengl.extension_table.MODULES` (generated
from PyOpenGL's own declarations): its constants with their values, and its functions. A function
is fixedgl's core entry point when fixedgl has it (``glActiveTextureARB`` *is* ``glActiveTexture``;
a version module's ``glBindBuffer`` is ``fixedgl.GL.glBindBuffer``), else PyOpenGL's null
function (falsy, raising ``NullFunctionError`` when called), so ``if glGenBuffersARB:`` works.
The core function is looked up by name when the module is built, so an alias works as soon as
fixedgl implements its core function. ``glInit<Name><VENDOR>()`` says whether fixedgl provides
the extension (:func:`fixedgl.pyopengl.extensions.hasGLExtension`).

An extension PyOpenGL has but the table leaves out, or a GL version above 2.1, fails to import
with an error naming it and what fixedgl covers.
"""

from __future__ import annotations

import functools
import importlib.abc
import importlib.machinery
import sys
import types
from collections.abc import Callable
from typing import Any

from fixedgl._constant import Constant
from fixedgl.pyopengl.error import NullFunction

PACKAGE = "fixedgl.GL"
# The module families of the table (the generator's VENDORS, and VERSION).
VENDORS = ("ARB", "EXT", "MESA", "SGIS", "VERSION")
COVERAGE = (f"fixedgl provides {', '.join(f'OpenGL.GL.{v}.*' for v in VENDORS if v != 'VERSION')} "
            f"as PyOpenGL names them, and OpenGL.GL.VERSION.GL_1_0 .. GL_2_1")


@functools.cache
def table() -> dict[str, tuple[str, dict[str, int], dict[str, str | None]]]:
    """:data:`fixedgl.pyopengl.extension_table.MODULES`, loaded on first use (it is large)."""
    from fixedgl.pyopengl.extension_table import MODULES

    return MODULES


def absent_name(module: str, name: str) -> AttributeError:
    """The error for a name ``module`` (``OpenGL.GL``, ``fixedgl.GL`` ...) does not have: it names it
    and says what fixedgl's GL namespace holds."""
    return AttributeError(
        f"fixedgl does not provide {module}.{name} (yet): its GL namespace has the GL 1.x functions "
        f"fixedgl implements, PyOpenGL's generic, typed and ctypes names, and the GL 1.0-2.1 enums; "
        f"extension names are in {module}.ARB / .EXT / .MESA / .SGIS modules", name=name)


def module_getattr(module: str) -> Callable[[str], Any]:
    """A module ``__getattr__`` that raises :func:`absent_name` (dunder names stay plain)."""

    def __getattr__(name: str) -> Any:  # noqa: N807
        if name.startswith("__"):
            raise AttributeError(name)
        raise absent_name(module, name)

    return __getattr__


def core_function(name: str) -> Callable[..., Any] | None:
    """fixedgl's GL function ``name``, or None when fixedgl does not provide it (yet)."""
    import fixedgl.GL

    function = vars(fixedgl.GL).get(name)
    return function if callable(function) and not isinstance(function, NullFunction) else None


def init_function_name(key: str) -> str:
    """PyOpenGL's availability check for a module: ``ARB.vertex_buffer_object`` ->
    ``glInitVertexBufferObjectARB``, ``VERSION.GL_1_5`` -> ``glInitGl15VERSION``."""
    vendor, _, name = key.partition(".")
    return "glInit" + "".join(part.title() for part in name.split("_")) + vendor


def resolve(name: str, core: str | None) -> Callable[..., Any]:
    """The object a module binds to ``name``: the core function it aliases, or a null function."""
    function = core_function(core) if core else None
    if function is not None:
        return function
    why = (f"fixedgl does not provide {core} yet" if core
           else "it has no GL 1.0-2.1 counterpart in fixedgl")
    return NullFunction(name, why)


def build(key: str, fullname: str) -> types.ModuleType:
    """The module for table entry ``key`` (``"ARB.multitexture"``) named ``fullname``."""
    from fixedgl.pyopengl import extensions

    extension, constants, functions = table()[key]
    module = types.ModuleType(fullname, f"fixedgl's {extension}: PyOpenGL's OpenGL.GL.{key}")
    namespace: dict[str, Any] = {name: Constant(name, value) for name, value in constants.items()}
    namespace.update({name: resolve(name, core) for name, core in functions.items()})
    init_name = init_function_name(key)

    def available() -> bool:
        return extensions.hasGLExtension(extension)

    available.__name__ = available.__qualname__ = init_name
    available.__doc__ = f"Whether fixedgl provides {extension} (PyOpenGL's availability check)."
    namespace[init_name] = available
    module.__dict__.update(namespace)
    module.__all__ = sorted(namespace)
    module._EXTENSION_NAME = extension  # as PyOpenGL's modules have it
    return module


def _unknown(fullname: str) -> ImportError:
    return ImportError(f"fixedgl does not provide {fullname}; {COVERAGE}", name=fullname)


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Answers for ``fixedgl.GL.<VENDOR>`` packages and their modules, nothing else."""

    def find_spec(self, fullname: str, path: Any,
                  target: Any = None) -> importlib.machinery.ModuleSpec | None:
        if not fullname.startswith(PACKAGE + "."):
            return None
        parts = fullname[len(PACKAGE) + 1:].split(".")
        if len(parts) == 1 and parts[0] in VENDORS:
            return importlib.machinery.ModuleSpec(fullname, self, is_package=True)
        if len(parts) == 2 and ".".join(parts) in table():
            return importlib.machinery.ModuleSpec(fullname, self)
        raise _unknown(fullname)

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        key = spec.name[len(PACKAGE) + 1:]
        if key in VENDORS:
            package = types.ModuleType(spec.name, f"PyOpenGL's OpenGL.GL.{key} extension modules")
            package.__path__ = []
            return package
        return build(key, spec.name)

    def exec_module(self, module: types.ModuleType) -> None:
        parent, _, child = module.__name__.rpartition(".")
        setattr(sys.modules[parent], child, module)


FINDER = _Finder()
if FINDER not in sys.meta_path:
    sys.meta_path.append(FINDER)

"""Make ``import OpenGL.GL`` (and the rest of PyOpenGL's module surface) load fixedgl, for legacy
programs run unmodified by ``python -m fixedgl run``.

A finder on ``sys.meta_path`` answers for the ``OpenGL`` package and its modules (:data:`MODULES`,
and ``OpenGL.GL.<VENDOR>.<name>`` / ``OpenGL.GL.VERSION.GL_x_y`` from :mod:`fixedgl.pyopengl.modules`).
Every import style works: ``from OpenGL import GL, GLU, GLUT``, ``import OpenGL.GL as gl``,
``from OpenGL.GL import *``. The ``OpenGL`` package carries PyOpenGL's configuration flags with
their defaults (and ``PYOPENGL_<FLAG>`` environment variables, as PyOpenGL reads them);
``ERROR_CHECKING`` is fixedgl's own flag, the others are accepted and have no effect.

Names fixedgl does not provide raise an AttributeError that says so, and a module it does not
provide raises an ImportError that says what it covers, so a program stops with a message
naming what it needed. PyOpenGL itself is never imported while the hook is installed.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import os
import sys
import types
from typing import Any

import fixedgl
from fixedgl.pyopengl.modules import absent_name

# The PyOpenGL release whose module surface fixedgl mirrors (3.1's; 4.0 keeps it).
PYOPENGL_VERSION = "3.1.7"

# PyOpenGL's configuration flags (3.1 and 4.0) and their defaults.
FLAGS: dict[str, bool] = {
    "ERROR_CHECKING": True, "ERROR_LOGGING": False, "ERROR_ON_COPY": False, "ARRAY_SIZE_CHECKING": True,
    "STORE_POINTERS": True, "WARN_ON_FORMAT_UNAVAILABLE": False, "FORWARD_COMPATIBLE_ONLY": False,
    "SIZE_1_ARRAY_UNPACK": True, "USE_ACCELERATE": True, "CONTEXT_CHECKING": False,
    "ERROR_DEBUG_OUTPUT": True, "FULL_LOGGING": False, "ALLOW_NUMPY_SCALARS": False,
    "UNSIGNED_BYTE_IMAGES_AS_STRING": True, "MODULE_ANNOTATIONS": False, "TYPE_ANNOTATIONS": False,
}

# OpenGL module name -> the fixedgl module that stands in for it.
MODULES = {
    "OpenGL.GL": "fixedgl.GL",
    "OpenGL.GLU": "fixedgl.GLU",
    "OpenGL.GLUT": "fixedgl.GLUT",
    "OpenGL.GL.exceptional": "fixedgl.GL",  # PyOpenGL's own GL submodules: fixedgl.GL has their names
    "OpenGL.GL.glget": "fixedgl.GL",
    "OpenGL.GL.images": "fixedgl.GL",
    "OpenGL.GL.pointers": "fixedgl.GL",
    "OpenGL.GLU.projection": "fixedgl.GLU",  # PyOpenGL's GLU and GLUT submodules: fixedgl's
    "OpenGL.GLU.quadrics": "fixedgl.GLU",    # modules have all their names
    "OpenGL.GLU.tess": "fixedgl.GLU",
    "OpenGL.GLUT.fonts": "fixedgl.GLUT",
    "OpenGL.GLUT.freeglut": "fixedgl.GLUT",
    "OpenGL.GLUT.special": "fixedgl.GLUT",
    "OpenGL.error": "fixedgl.pyopengl.error",
    "OpenGL.constants": "fixedgl.pyopengl.constants",
    "OpenGL._bytes": "fixedgl.pyopengl._bytes",
    "OpenGL.arrays": "fixedgl.pyopengl.arrays",
    "OpenGL.arrays.arraydatatype": "fixedgl.pyopengl.arrays.arraydatatype",
    "OpenGL.arrays.vbo": "fixedgl.pyopengl.arrays.vbo",
    "OpenGL.extensions": "fixedgl.pyopengl.extensions",
}
# PyOpenGL modules fixedgl deliberately has no stand-in for, and why.
NOT_PROVIDED = {
    "OpenGL.GL.shaders": "GLSL shaders are not part of fixedgl, which implements the fixed-function "
                         "pipeline (GL 1.0-1.5)",
    "OpenGL.GL.framebufferobjects": "framebuffer objects (GL 3.0) are not part of fixedgl",
    "OpenGL.GLU.glunurbs": "GLU NURBS are not implemented",
    "OpenGL.raw": "PyOpenGL's raw ctypes bindings have no stand-in; OpenGL.GL has every function",
}
COVERAGE = (f"fixedgl stands in for {', '.join(sorted(MODULES))} and OpenGL.GL.ARB.*, OpenGL.GL.EXT.*, "
            "OpenGL.GL.MESA.*, OpenGL.GL.SGIS.*, OpenGL.GL.VERSION.GL_1_0 .. GL_2_1")


def _flag(name: str, default: bool) -> bool:
    """A flag as PyOpenGL reads it: ``PYOPENGL_<NAME>`` is true for "1" / "true", else false."""
    value = os.environ.get(f"PYOPENGL_{name}")
    return default if value is None else value.lower() in ("1", "true")


def target(name: str) -> str | None:
    """The fixedgl module standing in for ``OpenGL`` module ``name``, or None."""
    if name in MODULES:
        return MODULES[name]
    if name.startswith("OpenGL.GL."):  # extension and version modules
        return "fixedgl.GL." + name.removeprefix("OpenGL.GL.")
    return None


class Unsupported(AttributeError):
    """A name a legacy program uses that fixedgl does not provide."""


class _Proxy(types.ModuleType):
    """``OpenGL.X`` as a module: fixedgl's names, and a clear error for the others."""

    def __init__(self, name: str, target: types.ModuleType) -> None:
        super().__init__(name, target.__doc__)
        self.__dict__.update({k: v for k, v in vars(target).items() if not k.startswith("__")})
        self.__all__ = list(getattr(target, "__all__", [k for k in vars(target) if not k.startswith("_")]))
        self._fixedgl_target = target.__name__
        self.__path__: list[str] = []  # so ``import OpenGL.GL.x`` asks the finder

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        if self.__name__ == "OpenGL.GL":
            raise Unsupported(str(absent_name(self.__name__, name)), name=name, obj=self)
        raise Unsupported(f"fixedgl does not provide {self.__name__}.{name} (yet)", name=name, obj=self)


class _OpenGLPackage(types.ModuleType):
    """The ``OpenGL`` package. ``ERROR_CHECKING`` is ``fixedgl.ERROR_CHECKING`` itself."""

    @property
    def ERROR_CHECKING(self) -> bool:  # noqa: N802 - PyOpenGL's flag
        return bool(fixedgl.ERROR_CHECKING)

    @ERROR_CHECKING.setter
    def ERROR_CHECKING(self, value: Any) -> None:  # noqa: N802
        fixedgl.ERROR_CHECKING = bool(value)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        # An AttributeError also makes ``from OpenGL import GL`` import the submodule.
        raise Unsupported(f"fixedgl does not provide OpenGL.{name}; {COVERAGE}", name=name, obj=self)


def _package() -> _OpenGLPackage:
    package = _OpenGLPackage("OpenGL", "fixedgl standing in for PyOpenGL")
    package.__path__ = []  # a package, so that ``import OpenGL.GL`` works
    package.__version__ = PYOPENGL_VERSION
    for name, default in FLAGS.items():
        if name != "ERROR_CHECKING":
            setattr(package, name, _flag(name, default))
    if "PYOPENGL_ERROR_CHECKING" in os.environ:
        package.ERROR_CHECKING = _flag("ERROR_CHECKING", True)
    return package


def _not_provided(name: str) -> ImportError:
    why = NOT_PROVIDED.get(name)
    return ImportError(f"fixedgl does not provide {name}" + (f": {why}" if why else "") + f"; {COVERAGE}",
                       name=name)


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, fullname: str, path: Any,
                  target: Any = None) -> importlib.machinery.ModuleSpec | None:
        if fullname == "OpenGL" or fullname.startswith("OpenGL."):
            return importlib.machinery.ModuleSpec(fullname, self, is_package=True)
        return None

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        name = spec.name
        if name == "OpenGL":
            return _package()
        module = target(name)
        if module is None or name in NOT_PROVIDED:
            raise _not_provided(name)
        try:
            return _Proxy(name, importlib.import_module(module))
        except ImportError as error:
            if not (error.name and module.startswith(error.name)):
                raise  # a failure inside fixedgl, not a missing module
            raise _not_provided(name) from None

    def exec_module(self, module: types.ModuleType) -> None:
        parent, _, child = module.__name__.rpartition(".")
        if parent:
            setattr(sys.modules[parent], child, module)


_finder = _Finder()
# One entry per install() not yet undone: fixedgl.ERROR_CHECKING as it was before the first.
_installs: list[bool] = []


def _take_openGL_modules() -> dict[str, types.ModuleType]:  # noqa: N802
    """Remove the ``OpenGL`` modules from ``sys.modules`` and return them."""
    names = [n for n in sys.modules if n == "OpenGL" or n.startswith("OpenGL.")]
    return {name: sys.modules.pop(name) for name in names}


# PyOpenGL's own modules, imported before the first install: put back after the last uninstall,
# so that classes taken from them before (fixedgl.GLError's base, OpenGL.error.GLError) stay the
# ones ``import OpenGL.error`` gives afterwards.
_pyopengl_modules: dict[str, types.ModuleType] = {}


def install() -> None:
    """From now on ``OpenGL`` imports load fixedgl (already imported PyOpenGL modules are dropped).

    Installs nest: a tool that installs and uninstalls the hook while a program runs under it
    (``fixedgl compare --calls``) leaves the program's hook in place.
    """
    if not _installs:
        _pyopengl_modules.update(_take_openGL_modules())
        sys.meta_path.insert(0, _finder)
    _installs.append(fixedgl.ERROR_CHECKING)


def uninstall() -> None:
    """Undo one :func:`install`; after the last, ``OpenGL`` is PyOpenGL again and
    ``fixedgl.ERROR_CHECKING`` is as it was before the first."""
    if not _installs:
        return
    checking = _installs.pop()
    if not _installs:
        sys.meta_path.remove(_finder)
        fixedgl.ERROR_CHECKING = checking
        _take_openGL_modules()  # the stand-ins
        sys.modules.update(_pyopengl_modules)
        _pyopengl_modules.clear()

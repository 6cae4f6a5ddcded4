"""Make ``import OpenGL.GL`` (and GLU, GLUT, ``OpenGL.error``) load fixedgl, for legacy programs
run unmodified by ``python -m fixedgl run``.

A finder on ``sys.meta_path`` answers for the ``OpenGL`` package and its modules. Names fixedgl
does not provide raise an AttributeError that says so (a missing ``OpenGL.X`` module raises an
ImportError that says so), so a program stops with a message naming what it needed.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import types
from typing import Any

import fixedgl

# OpenGL module name -> the fixedgl module that stands in for it.
MODULES = {
    "OpenGL.GL": "fixedgl.GL",
    "OpenGL.GLU": "fixedgl.GLU",
    "OpenGL.GLUT": "fixedgl.GLUT",
    "OpenGL.error": "fixedgl.errors",
}


class Unsupported(AttributeError):
    """A name a legacy program uses that fixedgl does not provide."""


class _Proxy(types.ModuleType):
    """``OpenGL.X`` as a module: fixedgl's names, and a clear error for the others."""

    def __init__(self, name: str, target: types.ModuleType) -> None:
        super().__init__(name, target.__doc__)
        self.__dict__.update({k: v for k, v in vars(target).items() if not k.startswith("__")})
        self.__all__ = list(getattr(target, "__all__", [k for k in vars(target) if not k.startswith("_")]))
        self._fixedgl_target = target.__name__
        self.__path__: list[str] = []  # so ``import OpenGL.GL.x`` asks the finder, which says no

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        raise Unsupported(f"fixedgl does not provide {self.__name__}.{name} (yet)")


class _OpenGLPackage(types.ModuleType):
    """The ``OpenGL`` package: its flags live on fixedgl so both see the same value."""

    def __getattr__(self, name: str) -> Any:
        if name in ("ERROR_CHECKING",):
            return getattr(fixedgl, name)
        if name.isupper():  # PyOpenGL's other configuration flags: accepted, no effect
            return False
        raise Unsupported(f"fixedgl does not provide OpenGL.{name}")

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "ERROR_CHECKING":
            fixedgl.ERROR_CHECKING = bool(value)
        super().__setattr__(name, value)


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, fullname: str, path: Any,
                  target: Any = None) -> importlib.machinery.ModuleSpec | None:
        if fullname == "OpenGL" or fullname.startswith("OpenGL."):
            return importlib.machinery.ModuleSpec(fullname, self, is_package=True)
        return None

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        name = spec.name
        if name == "OpenGL":
            package = _OpenGLPackage("OpenGL", "fixedgl standing in for PyOpenGL")
            package.__path__ = []  # a package, so that ``import OpenGL.GL`` works
            return package
        target = MODULES.get(name)
        if target is None:
            raise ImportError(f"fixedgl does not provide {name}; it covers {', '.join(sorted(MODULES))}",
                              name=name)
        return _Proxy(name, importlib.import_module(target))

    def exec_module(self, module: types.ModuleType) -> None:
        if module.__name__ != "OpenGL":
            setattr(sys.modules["OpenGL"], module.__name__.rpartition(".")[2], module)


_finder = _Finder()


def install() -> None:
    """From now on ``OpenGL`` imports load fixedgl (already imported PyOpenGL modules are dropped)."""
    for name in [n for n in sys.modules if n == "OpenGL" or n.startswith("OpenGL.")]:
        del sys.modules[name]
    if _finder not in sys.meta_path:
        sys.meta_path.insert(0, _finder)


def uninstall() -> None:
    if _finder in sys.meta_path:
        sys.meta_path.remove(_finder)
    for name in [n for n in sys.modules if n == "OpenGL" or n.startswith("OpenGL.")]:
        del sys.modules[name]

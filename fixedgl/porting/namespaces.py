"""Which PyOpenGL names fixedgl provides, asked of fixedgl itself.

Names are asked per PyOpenGL module (``OpenGL.GL``, ``OpenGL.GLU``, ``OpenGL.GLUT``,
``OpenGL.GL.ARB.multitexture`` ...). A name is provided when the module the import hook puts in
place of that module has it, or, for the three libraries, when ``fixedgl.GL`` / ``fixedgl.GLU`` /
``fixedgl.GLUT`` has it; and it is not one of PyOpenGL's null functions (false, raising when
called), which is how a stand-in module names a function fixedgl does not have. Nothing is listed
here: every name is looked up, so what fixedgl gains is counted as soon as it exists.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterable, Mapping
from types import ModuleType
from typing import Any

LIBRARIES = {"OpenGL.GL": "fixedgl.GL", "OpenGL.GLU": "fixedgl.GLU", "OpenGL.GLUT": "fixedgl.GLUT"}


def _has(module: ModuleType, name: str) -> bool:
    """Whether ``module`` provides ``name``: a constant (0 included), or a function that is not
    PyOpenGL's falsy null-function stand-in."""
    value: Any = getattr(module, name, None)
    if value is None:
        return False
    return bool(value) if callable(value) else True


def provided(names: Mapping[str, Iterable[str]]) -> dict[str, set[str]]:
    """Of ``names`` (PyOpenGL module -> names), the ones fixedgl provides, per module.

    The import hook is installed for the look-up and removed after it, which drops any
    ``OpenGL`` modules already imported from ``sys.modules`` (objects taken from them stay usable).
    """
    from fixedgl import pyopengl_hook

    wanted = {module: set(module_names) for module, module_names in names.items()}
    found = {module: {name for name in wanted[module]
                      if module in LIBRARIES and _has(importlib.import_module(LIBRARIES[module]), name)}
             for module in wanted}
    pyopengl_hook.install()
    try:
        for module in wanted:
            try:
                stand_in = importlib.import_module(module)
            except ImportError:  # fixedgl has no such module: none of its names
                continue
            found[module] |= {name for name in wanted[module] - found[module] if _has(stand_in, name)}
    finally:
        pyopengl_hook.uninstall()
    return found


def missing(names: Mapping[str, Iterable[str]]) -> dict[str, set[str]]:
    """Of ``names`` (PyOpenGL module -> names), the ones fixedgl does not provide, per module."""
    have = provided(names)
    return {module: set(module_names) - have[module] for module, module_names in names.items()}

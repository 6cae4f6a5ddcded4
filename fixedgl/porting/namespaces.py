"""Which GL, GLU and GLUT names fixedgl provides, asked of fixedgl itself.

A name is provided when ``fixedgl.GL`` / ``fixedgl.GLU`` / ``fixedgl.GLUT`` has it, or when the
module the import hook puts in place of ``OpenGL.GL`` / ``OpenGL.GLU`` / ``OpenGL.GLUT`` answers
for it (the hook may add PyOpenGL's generic names and aliases). Nothing is listed here: every
name is looked up, so what fixedgl gains is counted as soon as it exists.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterable, Mapping

LIBRARIES = ("GL", "GLU", "GLUT")


def provided(names: Mapping[str, Iterable[str]]) -> dict[str, set[str]]:
    """Of ``names`` (library -> names, libraries of LIBRARIES), the ones fixedgl provides.

    The import hook is installed for the look-up and removed after it, which drops any
    ``OpenGL`` modules already imported from ``sys.modules`` (objects taken from them stay usable).
    """
    from fixedgl import pyopengl_hook

    wanted = {library: set(names.get(library, ())) for library in LIBRARIES}
    found = {library: {name for name in wanted[library]
                       if hasattr(importlib.import_module(f"fixedgl.{library}"), name)}
             for library in LIBRARIES}
    pyopengl_hook.install()
    try:
        for library in LIBRARIES:
            stand_in = importlib.import_module(f"OpenGL.{library}")
            found[library] |= {name for name in wanted[library] - found[library] if hasattr(stand_in, name)}
    finally:
        pyopengl_hook.uninstall()
    return found


def missing(names: Mapping[str, Iterable[str]]) -> dict[str, set[str]]:
    """Of ``names`` (library -> names), the ones fixedgl does not provide."""
    have = provided(names)
    return {library: set(names.get(library, ())) - have[library] for library in LIBRARIES}

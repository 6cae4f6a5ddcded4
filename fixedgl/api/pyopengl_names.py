"""PyOpenGL's own names in ``OpenGL.GL``: the ctypes types, the generic functions that pick a
typed call from their arguments (``glColor``, ``glVertex``, ``glMaterial`` ...), the short aliases
(``glRotate`` is ``glRotated``, ``glGetFloat`` is ``glGetFloatv``), the typed image functions
(``glTexImage2Dub``, ``glReadPixelsf``, ``glDrawPixelsub``, ``glDrawElementsui``), the version
checks (``glInitGl15VERSION``) and the error classes.

They behave as PyOpenGL 3.1 / 4.0 define them (``OpenGL/GL/__init__.py``, ``exceptional.py``,
``images.py``, ``pointers.py``) and call fixedgl's core entry points, found by name when called:
a name whose core function fixedgl does not provide yet raises an AttributeError naming that
function (so ``fixedgl run`` reports it).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl.pyopengl import error as _error
from fixedgl.pyopengl.arrays.arraydatatype import GL_CONSTANT_TO_ARRAY_TYPE, ArrayDatatype
from fixedgl.pyopengl.types import *  # noqa: F403
from fixedgl.pyopengl.types import __all__ as _type_names

Error = _error.Error
GLerror = _error.GLerror
GLUError = _error.GLUError
GLUerror = _error.GLUerror
GLUTError = _error.GLUTError
GLUTerror = _error.GLUTerror
ArgumentError = _error.ArgumentError


def _core(name: str) -> Callable[..., Any]:
    """fixedgl's core function ``name``, or an AttributeError naming it."""
    from fixedgl.pyopengl.modules import core_function

    function = core_function(name)
    if function is None:
        raise AttributeError(f"fixedgl does not provide {name} yet", name=name)
    return function


class Alias:
    """A PyOpenGL short name for one core function (``glRotate`` -> ``glRotated``)."""

    def __init__(self, name: str, core: str) -> None:
        self.__name__ = self.__qualname__ = name
        self.core = core
        self.__doc__ = f"PyOpenGL's {name}: {core}."

    def __call__(self, *args: Any) -> Any:
        return _core(self.core)(*args)

    def __repr__(self) -> str:
        return f"<GL function {self.__name__} = {self.core}>"


ALIASES = {
    "glRotate": "glRotated", "glTranslate": "glTranslated", "glScale": "glScaled",
    "glNormal": "glNormal3d", "glTexCoord": "glTexCoord2d", "glLight": "glLightfv",
    "glGetBoolean": "glGetBooleanv", "glGetDouble": "glGetDoublev", "glGetFloat": "glGetFloatv",
    "glGetInteger": "glGetIntegerv", "glGetPolygonStippleub": "glGetPolygonStipple",
}
globals().update({name: Alias(name, core) for name, core in ALIASES.items()})


def _by_count(call: str, family: str, args: tuple[Any, ...]) -> Any:
    """``glVertex(x, y, z)`` / ``glVertex((x, y, z))``: the ``d`` call of that many components."""
    values = tuple(args[0]) if len(args) == 1 and np.ndim(args[0]) > 0 else args
    count = len(values)
    if count not in (2, 3, 4):
        raise ValueError(f"{call}: expected 2, 3 or 4 values, got {count}")
    return _core(f"{family}{count}d")(*values)


def glVertex(*args: Any) -> Any:  # noqa: N802
    """glVertex2d/3d/4d by the number of values (given separately or as one sequence)."""
    return _by_count("glVertex", "glVertex", args)


def glRasterPos(*args: Any) -> Any:  # noqa: N802
    """glRasterPos2d/3d/4d by the number of values (given separately or as one sequence)."""
    return _by_count("glRasterPos", "glRasterPos", args)


def glColor(*args: Any) -> Any:  # noqa: N802
    """One sequence of 3 or 4 values: glColor3fv/4fv; 3 or 4 numbers: glColor3d/4d."""
    if len(args) == 1:
        values = ArrayDatatype.asArray(args[0], gl.GL_FLOAT).reshape(-1)
        if values.size not in (3, 4):
            raise ValueError(f"glColor: expected 3 or 4 values, got {values.size}")
        return _core(f"glColor{values.size}fv")(values)
    if len(args) in (3, 4):
        return _core(f"glColor{len(args)}d")(*args)
    raise ValueError(f"glColor: don't know how to handle arguments {args!r}")


def glMaterial(faces: int, constant: int, *args: Any) -> Any:  # noqa: N802
    """One value argument that is a sequence: glMaterialfv; a number: glMaterialf."""
    if len(args) == 1 and np.ndim(args[0]) > 0:
        return _core("glMaterialfv")(faces, constant, ArrayDatatype.asArray(args[0], gl.GL_FLOAT))
    return _core("glMaterialf")(faces, constant, *args)


def glTexParameter(target: int, pname: int, parameter: Any) -> Any:  # noqa: N802
    """A float: glTexParameterf; an int: glTexParameteri; a sequence: glTexParameterfv."""
    if isinstance(parameter, float):
        return _core("glTexParameterf")(target, pname, parameter)
    if isinstance(parameter, int):
        return _core("glTexParameteri")(target, pname, parameter)
    return _core("glTexParameterfv")(target, pname, ArrayDatatype.asArray(parameter, gl.GL_FLOAT))


# --- typed image and index functions (PyOpenGL's images.py, GL_1_2_images.py, pointers.py) -------
# The suffix fixes the GL type; the image's width (and height) come from the array's shape, first
# dimension first, exactly as PyOpenGL takes them.
TYPE_SUFFIXES = {"b": gl.GL_BYTE, "d": gl.GL_DOUBLE, "f": gl.GL_FLOAT, "i": gl.GL_INT, "s": gl.GL_SHORT,
                 "ub": gl.GL_UNSIGNED_BYTE, "ui": gl.GL_UNSIGNED_INT, "us": gl.GL_UNSIGNED_SHORT}
IMAGE_SUFFIXES = [s for s in TYPE_SUFFIXES if s != "d"]  # PyOpenGL has no glTexImage2Dd / glDrawPixelsd
INDEX_SUFFIXES = ["ub", "ui", "us"]


def _pixels(gl_type: int, pixels: Any, rank: int, call: str) -> tuple[np.ndarray, tuple[int, ...]]:
    array = GL_CONSTANT_TO_ARRAY_TYPE[gl_type].asArray(pixels)
    if array.ndim < rank:
        raise ValueError(f"{call}: expected an image array of at least {rank} dimensions, "
                         f"got shape {array.shape}")
    return array, tuple(int(n) for n in array.shape[:rank])


def _typed_images(suffix: str, gl_type: int) -> dict[str, Callable[..., Any]]:
    def tex_image_1d(target: int, level: int, internalformat: int, border: int, format: int,
                     pixels: Any) -> Any:
        array, (width,) = _pixels(gl_type, pixels, 1, f"glTexImage1D{suffix}")
        return _core("glTexImage1D")(target, level, internalformat, width, border, format, gl_type, array)

    def tex_image_2d(target: int, level: int, internalformat: int, border: int, format: int,
                     pixels: Any) -> Any:
        array, (width, height) = _pixels(gl_type, pixels, 2, f"glTexImage2D{suffix}")
        return _core("glTexImage2D")(target, level, internalformat, width, height, border, format, gl_type,
                                     array)

    def tex_sub_image_1d(target: int, level: int, xoffset: int, format: int, pixels: Any) -> Any:
        array, (width,) = _pixels(gl_type, pixels, 1, f"glTexSubImage1D{suffix}")
        return _core("glTexSubImage1D")(target, level, xoffset, width, format, gl_type, array)

    def tex_sub_image_2d(target: int, level: int, xoffset: int, yoffset: int, format: int,
                         pixels: Any) -> Any:
        array, (width, height) = _pixels(gl_type, pixels, 2, f"glTexSubImage2D{suffix}")
        return _core("glTexSubImage2D")(target, level, xoffset, yoffset, width, height, format, gl_type,
                                        array)

    def tex_image_3d(target: int, level: int, internalformat: int, border: int, format: int,
                     pixels: Any) -> Any:
        array, (width, height, depth) = _pixels(gl_type, pixels, 3, f"glTexImage3D{suffix}")
        return _core("glTexImage3D")(target, level, internalformat, width, height, depth, border, format,
                                     gl_type, array)

    def tex_sub_image_3d(target: int, level: int, xoffset: int, yoffset: int, zoffset: int, format: int,
                         pixels: Any) -> Any:
        array, (width, height, depth) = _pixels(gl_type, pixels, 3, f"glTexSubImage3D{suffix}")
        return _core("glTexSubImage3D")(target, level, xoffset, yoffset, zoffset, width, height, depth,
                                        format, gl_type, array)

    def draw_pixels(format: int, pixels: Any) -> Any:
        array, (width, height) = _pixels(gl_type, pixels, 2, f"glDrawPixels{suffix}")
        return _core("glDrawPixels")(width, height, format, gl_type, array)

    return {"glTexImage1D": tex_image_1d, "glTexImage2D": tex_image_2d, "glTexSubImage1D": tex_sub_image_1d,
            "glTexSubImage2D": tex_sub_image_2d, "glTexImage3D": tex_image_3d,
            "glTexSubImage3D": tex_sub_image_3d, "glDrawPixels": draw_pixels}


def _typed_reads(gl_type: int) -> dict[str, Callable[..., Any]]:
    def read_pixels(x: int, y: int, width: int, height: int, format: int, type: int = gl_type,
                    array: Any = None, outputType: Any = bytes) -> Any:  # noqa: N803
        return _core("glReadPixels")(x, y, width, height, format, type, array, outputType)

    def get_tex_image(target: int, level: int, format: int, type: int = gl_type, array: Any = None,
                      outputType: Any = bytes) -> Any:  # noqa: N803
        return _core("glGetTexImage")(target, level, format, type, array, outputType)

    return {"glReadPixels": read_pixels, "glGetTexImage": get_tex_image}


def _typed_elements(suffix: str, gl_type: int) -> Callable[..., Any]:
    def draw_elements(mode: int, indices: Any) -> Any:
        array = GL_CONSTANT_TO_ARRAY_TYPE[gl_type].asArray(indices)
        return _core("glDrawElements")(mode, int(array.size), gl_type, array)

    return draw_elements


def _named(function: Callable[..., Any], name: str, doc: str) -> Callable[..., Any]:
    function.__name__ = function.__qualname__ = name
    function.__doc__ = doc
    return function


TYPED: dict[str, Callable[..., Any]] = {}
for _suffix, _gl_type in TYPE_SUFFIXES.items():
    _type_name = _gl_type.name
    for _base, _function in _typed_reads(_gl_type).items():
        TYPED[_base + _suffix] = _named(_function, _base + _suffix, f"{_base} of {_type_name} data.")
    if _suffix in IMAGE_SUFFIXES:
        for _base, _function in _typed_images(_suffix, _gl_type).items():
            TYPED[_base + _suffix] = _named(_function, _base + _suffix,
                                            f"{_base} of a {_type_name} array; its shape gives the size.")
    if _suffix in INDEX_SUFFIXES:
        TYPED["glDrawElements" + _suffix] = _named(
            _typed_elements(_suffix, _gl_type), "glDrawElements" + _suffix,
            f"glDrawElements of {_type_name} indices, counted.")
globals().update(TYPED)


def _version_check(major: int, minor: int) -> Callable[[], bool]:
    from fixedgl.pyopengl.extensions import hasGLExtension

    def check() -> bool:
        return hasGLExtension(f"GL_VERSION_GL_{major}_{minor}")

    return _named(check, f"glInitGl{major}{minor}VERSION",
                  f"Whether fixedgl provides all of GL {major}.{minor} (PyOpenGL's version check).")


# Every GL version PyOpenGL knows; those above 2.1 are never provided.
GL_VERSIONS = [(1, 0), (1, 1), (1, 2), (1, 3), (1, 4), (1, 5), (2, 0), (2, 1), (3, 0), (3, 1), (3, 2),
               (3, 3), (4, 0), (4, 1), (4, 2), (4, 3), (4, 4), (4, 5), (4, 6)]
VERSION_CHECKS = {f"glInitGl{a}{b}VERSION": _version_check(a, b) for a, b in GL_VERSIONS}
globals().update(VERSION_CHECKS)

__all__ = [
    *_type_names, *ALIASES, *TYPED, *VERSION_CHECKS,
    "ArgumentError", "ArrayDatatype", "Error", "GLUError", "GLUTError", "GLUTerror", "GLUerror", "GLerror",
    "glColor", "glMaterial", "glRasterPos", "glTexParameter",
    "glVertex",
]

"""gluErrorString, gluGetString, gluCheckExtension (libGLU ``error.c``, ``registry.c``).

Strings are ``bytes`` and unknown codes give ``None``, as PyOpenGL returns them from libGLU.
"""

from __future__ import annotations

from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.errors import DESCRIPTIONS
from fixedgl.glu import constants as glu

# libGLU 9.0's messages for GL errors, GLU errors and the tessellator and NURBS errors.
_GL_ERRORS = {
    gl.GL_NO_ERROR: b"no error",
    **DESCRIPTIONS,  # the GL errors, as GLError describes them
    0x0506: b"invalid framebuffer operation",  # GL_INVALID_FRAMEBUFFER_OPERATION
    0x8031: b"table too large",  # GL_TABLE_TOO_LARGE
    glu.GLU_INVALID_ENUM: b"invalid enumerant",
    glu.GLU_INVALID_VALUE: b"invalid value",
    glu.GLU_OUT_OF_MEMORY: b"out of memory",
    glu.GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    glu.GLU_INVALID_OPERATION: b"invalid operation",
}
_TESS_ERRORS = [  # GLU_TESS_ERROR1 .. GLU_TESS_ERROR6
    b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    b"gluTessBeginContour() must precede a gluTessEndContour()",
    b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    b"gluTessEndContour() must follow a gluTessBeginContour()",
    b"a coordinate is too large",
    b"need combine callback",
]
_NURBS_ERRORS = [  # GLU_NURBS_ERROR1 .. GLU_NURBS_ERROR37 (typos are libGLU's)
    b"spline order un-supported",
    b"too few knots",
    b"valid knot range is empty",
    b"decreasing knot sequence knot",
    b"knot multiplicity greater than order of spline",
    b"gluEndCurve() must follow gluBeginCurve()",
    b"gluBeginCurve() must precede gluEndCurve()",
    b"missing or extra geometric data",
    b"can't draw piecewise linear trimming curves",
    b"missing or extra domain data",
    b"missing or extra domain data",
    b"gluEndTrim() must precede gluEndSurface()",
    b"gluBeginSurface() must precede gluEndSurface()",
    b"curve of improper type passed as trim curve",
    b"gluBeginSurface() must precede gluBeginTrim()",
    b"gluEndTrim() must follow gluBeginTrim()",
    b"gluBeginTrim() must precede gluEndTrim()",
    b"invalid or missing trim curve",
    b"gluBeginTrim() must precede gluPwlCurve()",
    b"piecewise linear trimming curve referenced twice",
    b"piecewise linear trimming curve and nurbs curve mixed",
    b"improper usage of trim data type",
    b"nurbs curve referenced twice",
    b"nurbs curve and piecewise linear trimming curve mixed",
    b"nurbs surface referenced twice",
    b"invalid property",
    b"gluEndSurface() must follow gluBeginSurface()",
    b"intersecting or misoriented trim curves",
    b"intersecting trim curves",
    b"UNUSED",
    b"unconnected trim curves",
    b"unknown knot error",
    b"negative vertex count encountered",
    b"negative byte-stride encounteed",
    b"unknown type descriptor",
    b"null control point reference",
    b"duplicate point on piecewise linear trimming curve",
]
ERROR_STRINGS: dict[int, bytes] = {
    **{int(code): text for code, text in _GL_ERRORS.items()},
    **{int(glu.GLU_TESS_ERROR1) + k: text for k, text in enumerate(_TESS_ERRORS)},
    **{int(glu.GLU_NURBS_ERROR1) + k: text for k, text in enumerate(_NURBS_ERRORS)},
}

VERSION = b"1.3"
# fixedgl implements neither the NURBS nor the tessellator extension libGLU lists.
EXTENSIONS = b""


def gluErrorString(error: int) -> bytes | None:
    """The message for a GL or GLU error code (``b'invalid enumerant'``), ``None`` if unknown."""
    return ERROR_STRINGS.get(convert.integer("gluErrorString", error))


def gluGetString(name: int) -> bytes | None:
    """GLU_VERSION (``b'1.3'``) or GLU_EXTENSIONS (empty: fixedgl has no GLU extensions)."""
    name = convert.integer("gluGetString", name)
    if name == glu.GLU_VERSION:
        return VERSION
    if name == glu.GLU_EXTENSIONS:
        return EXTENSIONS
    return None


def _as_bytes(call: str, value: Any) -> bytes:
    if isinstance(value, str):
        return value.encode()
    if isinstance(value, (bytes, bytearray)):
        return bytes(value)
    raise TypeError(f"{call}: expected bytes or str, got {value!r}")


def gluCheckExtension(extName: Any, extString: Any) -> int:
    """GL_TRUE if ``extName`` is one of the space-separated words of ``extString``."""
    if extString is None:
        return gl.GL_FALSE
    name = _as_bytes("gluCheckExtension", extName)
    words = [w for w in _as_bytes("gluCheckExtension", extString).split(b" ") if w]  # strtok(" ")
    return gl.GL_TRUE if name in words else gl.GL_FALSE

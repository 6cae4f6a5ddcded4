"""Texture coordinate generation (GL 2.1 section 2.11.4): glTexGen{i,f,d}[v], glGetTexGen{iv,fv,dv}.

Each texture unit generates s, t, r and q by its own modes and planes (``TextureUnitState.texgen``),
enabled per unit by GL_TEXTURE_GEN_S/T/R/Q. An eye plane is stored as GL specifies: multiplied by
the inverse of the modelview matrix current when it is given.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.textures import active_unit, as_integers, query_result, replace_active_unit
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum

COORDS = (gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q)
# The modes each coordinate accepts (sphere maps make s and t only; reflection and normal maps
# s, t and r), as Mesa's texgen.c checks them.
_LINEAR = (gl.GL_OBJECT_LINEAR, gl.GL_EYE_LINEAR)
MODES: dict[int, tuple[int, ...]] = {
    gl.GL_S: (*_LINEAR, gl.GL_SPHERE_MAP, gl.GL_REFLECTION_MAP, gl.GL_NORMAL_MAP),
    gl.GL_T: (*_LINEAR, gl.GL_SPHERE_MAP, gl.GL_REFLECTION_MAP, gl.GL_NORMAL_MAP),
    gl.GL_R: (*_LINEAR, gl.GL_REFLECTION_MAP, gl.GL_NORMAL_MAP),
    gl.GL_Q: _LINEAR,
}
PLANES = {gl.GL_OBJECT_PLANE: "object_plane", gl.GL_EYE_PLANE: "eye_plane"}


def _coord(call: str, coord: int) -> int:
    if coord not in COORDS:
        raise invalid_enum(f"{call}: {coord!r} is not GL_S, GL_T, GL_R or GL_Q")
    return COORDS.index(coord)


def _set_texgen(ctx: Context, call: str, coord: int, pname: int, values: tuple[float, ...]) -> None:
    index = _coord(call, coord)
    texgen = active_unit(ctx).texgen[index]
    if pname == gl.GL_TEXTURE_GEN_MODE:
        mode = int(values[0])
        if mode not in MODES[COORDS[index]]:
            raise invalid_enum(f"{call}: {mode:#x} is not a generation mode of {COORDS[index]!r}")
        texgen = replace(texgen, mode=convert.named(mode, MODES[COORDS[index]]))
    elif pname in PLANES:
        # The scalar forms give a plane too: (param, 0, 0, 0), as Mesa's glTexGenf makes it.
        plane = np.array([convert.as_gl_float(v) for v in (*values, 0.0, 0.0, 0.0)[:4]])
        if pname == gl.GL_EYE_PLANE:
            with np.errstate(all="ignore"):  # a singular modelview gives what its inverse gives
                plane = plane @ _inverse(ctx.modelview)
        texgen = replace(texgen, **{PLANES[pname]: tuple(convert.as_gl_float(v) for v in plane)})
    else:
        raise invalid_enum(f"{call}: {pname!r} is not a texture generation parameter")
    planes = list(active_unit(ctx).texgen)
    planes[index] = texgen
    replace_active_unit(ctx, texgen=tuple(planes))


def _inverse(matrix: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.inv(matrix)
    except np.linalg.LinAlgError:
        return np.eye(4)  # Mesa keeps the identity as the inverse of a singular matrix


def _scalar_form(name: str, integer: bool) -> Callable[..., None]:
    def impl(ctx: Context, coord: int, pname: int, param: Any) -> None:
        value = float(convert.integer(name, param)) if integer else convert.scalar(name, param)
        _set_texgen(ctx, name, coord, pname, (value,))

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = "Set GL_TEXTURE_GEN_MODE of a coordinate of the active unit (a plane: (param, 0, 0, 0))."
    return entry_point()(impl)


def _vector_form(name: str) -> Callable[..., None]:
    def impl(ctx: Context, coord: int, pname: int, params: Any) -> None:
        count = 4 if pname in PLANES else 1
        _set_texgen(ctx, name, coord, pname, convert.vector(name, params, count))

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = "Set GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE or GL_EYE_PLANE of a coordinate (active unit)."
    return entry_point()(impl)


def _get_texgen(ctx: Context, call: str, coord: int, pname: int) -> tuple[np.ndarray, str]:
    texgen = active_unit(ctx).texgen[_coord(call, coord)]
    if pname == gl.GL_TEXTURE_GEN_MODE:
        return np.array([float(texgen.mode)]), "exact"
    if pname in PLANES:
        return np.array(getattr(texgen, PLANES[pname]), dtype=np.float64), "exact"  # Mesa truncates
    raise invalid_enum(f"{call}: {pname!r} is not a texture generation parameter")


def _getter(name: str, dtype: type, integer: bool) -> Callable[..., Any]:
    def impl(ctx: Context, coord: int, pname: int) -> Any:
        values, rule = _get_texgen(ctx, name, coord, pname)
        return query_result(as_integers(values, rule) if integer else values, dtype)

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = "A texture generation parameter of the active unit (PyOpenGL's return shape)."
    return entry_point(listable=False)(impl)


TEXGEN_FUNCTIONS = {
    "glTexGeni": _scalar_form("glTexGeni", True),
    "glTexGenf": _scalar_form("glTexGenf", False),
    "glTexGend": _scalar_form("glTexGend", False),
    "glTexGeniv": _vector_form("glTexGeniv"),
    "glTexGenfv": _vector_form("glTexGenfv"),
    "glTexGendv": _vector_form("glTexGendv"),
    "glGetTexGeniv": _getter("glGetTexGeniv", np.int32, True),
    "glGetTexGenfv": _getter("glGetTexGenfv", np.float32, False),
    "glGetTexGendv": _getter("glGetTexGendv", np.float64, False),
}
globals().update(TEXGEN_FUNCTIONS)
__all__ = sorted(TEXGEN_FUNCTIONS)

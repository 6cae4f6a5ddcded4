"""glColor*, glSecondaryColor3*, glNormal3*, glTexCoord*, glFogCoord*, glIndex*: the current
vertex attributes, in every GL type.

Integer components map to floats as GL specifies (Table 2.9): signed types by
``(2c + 1) / (2^b - 1)``, unsigned by ``c / (2^b - 1)``. Each variant is one small function
made by a factory, so the PyOpenGL names exist with their real argument lists.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point

FLOAT_KINDS = ("f", "d")
ALL_KINDS = ("b", "s", "i", "f", "d", "ub", "us", "ui")


def to_float(call: str, values: tuple[float, ...], kind: str, normalized: bool) -> tuple[float, ...]:
    """Values of GL type ``kind`` ("b", "ub", ... "f", "d") as floats; integers mapped to [-1, 1] /
    [0, 1] as GL 2.1 Table 2.9 says when ``normalized``, range-checked in any case."""
    if kind in FLOAT_KINDS:
        return values
    convert.check_integer_range(call, values, kind)
    if not normalized:
        return values
    if kind in convert.SIGNED_BITS:
        return convert.normalized_signed(values, convert.SIGNED_BITS[kind])
    return convert.normalized_unsigned(values, convert.UNSIGNED_BITS[kind])


def _make(name: str, size: int, kind: str, vector_form: bool, normalized: bool,
          store: Callable[[Context, tuple[float, ...]], None]) -> Callable[..., None]:
    def impl(ctx: Context, *args: Any) -> None:
        store(ctx, to_float(name, convert.components(name, args, size, vector_form), kind, normalized))

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"Set the current attribute from {size} GL{kind} values{' (a sequence)' * vector_form}."
    return entry_point(inside_begin=True)(impl)


def _store_color(ctx: Context, rgba: tuple[float, ...]) -> None:
    ctx.set_current_color((*rgba, 1.0) if len(rgba) == 3 else rgba)  # type: ignore[arg-type]


def _store_normal(ctx: Context, normal: tuple[float, ...]) -> None:
    ctx.set_current_normal(normal)  # type: ignore[arg-type]


def _store_texcoord(ctx: Context, coords: tuple[float, ...]) -> None:
    """Missing coordinates take the defaults of (s, t, r, q) = (0, 0, 0, 1)."""
    ctx.set_current_texture_coords(coords + (0.0, 0.0, 0.0, 1.0)[len(coords):])  # type: ignore[arg-type]


def _variants(prefix: str, sizes: tuple[int, ...], kinds: tuple[str, ...], normalized: bool,
              store: Callable[[Context, tuple[float, ...]], None]) -> dict[str, Callable[..., None]]:
    functions = {}
    for size in sizes:
        for kind in kinds:
            for vector_form in (False, True):
                name = f"{prefix}{size}{kind}{'v' * vector_form}"
                functions[name] = _make(name, size, kind, vector_form, normalized, store)
    return functions


def _store_secondary_color(ctx: Context, rgb: tuple[float, ...]) -> None:
    """The secondary color's alpha is always 1 (GL 2.1 section 2.7). Inside glBegin/glEnd the
    primitive then carries a secondary color per vertex."""
    ctx.current = ctx.current._replace(secondary_color=(*rgb, 1.0))
    if ctx.immediate is not None:
        ctx.immediate.secondary_varies = True


def _store_fog_coord(ctx: Context, coord: tuple[float, ...]) -> None:
    """Inside glBegin/glEnd the primitive then carries a fog coordinate per vertex."""
    ctx.current = ctx.current._replace(fog_coord=coord[0])
    if ctx.immediate is not None:
        ctx.immediate.fog_varies = True


def _store_index(ctx: Context, index: tuple[float, ...]) -> None:
    """The current color index: stored as given (an RGBA context keeps it, unused, as Mesa)."""
    ctx.current = ctx.current._replace(index=index[0])


def _single_variants(prefix: str, kinds: tuple[str, ...],
                     store: Callable[[Context, tuple[float, ...]], None]) -> dict[str, Callable[..., None]]:
    """glFogCoord / glIndex: one value, no size in the name (glFogCoordf, glIndexsv ...)."""
    return {f"{prefix}{kind}{'v' * vector_form}": _make(f"{prefix}{kind}{'v' * vector_form}", 1, kind,
                                                        vector_form, False, store)
            for kind in kinds for vector_form in (False, True)}


# Colors and normals given as integers are normalized; texture coordinates, fog coordinates
# and color indexes are not.
COLOR_FUNCTIONS = _variants("glColor", (3, 4), ALL_KINDS, True, _store_color)
SECONDARY_COLOR_FUNCTIONS = _variants("glSecondaryColor", (3,), ALL_KINDS, True, _store_secondary_color)
NORMAL_FUNCTIONS = _variants("glNormal", (3,), ("b", "s", "i", "f", "d"), True, _store_normal)
TEXCOORD_FUNCTIONS = _variants("glTexCoord", (1, 2, 3, 4), ("s", "i", "f", "d"), False, _store_texcoord)
# They leave the primitives glEnd queued as they are (each vertex carries its own color, normal
# and texture coordinates; Context.flush_vertices). The secondary color is not per vertex in
# every batch, so glSecondaryColor does draw the queue first.
for _command in (*COLOR_FUNCTIONS.values(), *NORMAL_FUNCTIONS.values(), *TEXCOORD_FUNCTIONS.values()):
    _command.flushes_vertices = False


def _fast(size: int, store: Callable[[Context, tuple[float, ...]], None]) -> Callable[..., bool]:
    """The float forms given Python floats (what nearly every call is): stored without the
    general path's conversions, which would return them unchanged."""
    def fast(ctx: Context, args: tuple[Any, ...]) -> bool:
        if len(args) != size:
            return False
        for a in args:
            if type(a) is not float:
                return False
        store(ctx, args)
        return True

    return fast


for _functions, _store in ((COLOR_FUNCTIONS, _store_color), (NORMAL_FUNCTIONS, _store_normal),
                           (TEXCOORD_FUNCTIONS, _store_texcoord)):
    for _name, _command in _functions.items():
        if _name[-1] in FLOAT_KINDS:
            _command.fast = _fast(int(_name[-2]), _store)
FOG_COORD_FUNCTIONS = _single_variants("glFogCoord", FLOAT_KINDS, _store_fog_coord)
INDEX_FUNCTIONS = _single_variants("glIndex", ("s", "i", "f", "d", "ub"), _store_index)

globals().update(COLOR_FUNCTIONS, **SECONDARY_COLOR_FUNCTIONS, **NORMAL_FUNCTIONS, **TEXCOORD_FUNCTIONS,
                 **FOG_COORD_FUNCTIONS, **INDEX_FUNCTIONS)
__all__ = sorted([*COLOR_FUNCTIONS, *SECONDARY_COLOR_FUNCTIONS, *NORMAL_FUNCTIONS, *TEXCOORD_FUNCTIONS,
                  *FOG_COORD_FUNCTIONS, *INDEX_FUNCTIONS])

QUERIES = {
    gl.GL_CURRENT_FOG_COORD: ((lambda c: c.current.fog_coord), "rounded"),
    gl.GL_CURRENT_INDEX: ((lambda c: c.current.index), "rounded"),
}

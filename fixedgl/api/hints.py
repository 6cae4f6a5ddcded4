"""glHint: implementation hints (GL 2.1 section 5.6), kept and queryable; fixedgl renders the same
way whatever they say, as GL allows."""

from __future__ import annotations

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum
from fixedgl.raster.state import HINT_TARGETS

__all__ = ["glHint"]

HINT_MODES = (gl.GL_FASTEST, gl.GL_NICEST, gl.GL_DONT_CARE)


@entry_point()
def glHint(ctx: Context, target: int, mode: int) -> None:
    """Set ``target``'s hint to GL_FASTEST, GL_NICEST or GL_DONT_CARE (the mode is checked first, as
    Mesa does; either error is GL_INVALID_ENUM)."""
    if mode not in HINT_MODES:
        raise invalid_enum(f"glHint: {mode!r} is not GL_FASTEST, GL_NICEST or GL_DONT_CARE")
    if target not in HINT_TARGETS:
        raise invalid_enum(f"glHint: {target!r} is not a hint target")
    target = convert.named(target, HINT_TARGETS)
    ctx.hints = ctx.hints.with_mode(target, convert.named(mode, HINT_MODES))


QUERIES = {target: ((lambda c, target=target: c.hints.mode(target)), "exact") for target in HINT_TARGETS}

"""glPushAttrib / glPopAttrib over the attribute groups fixedgl keeps.

Each group is a pair (save, restore). State records are immutable, so saving is taking
references; only the enable table and the matrix mode need copying. Bits of groups fixedgl does
not keep yet (e.g. GL_COLOR_BUFFER_BIT before the rasterizer exists) are accepted and ignored,
so GL_ALL_ATTRIB_BITS works.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, fields
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import GLFailure
from fixedgl.state import (
    LIGHTING_CAPABILITIES,
    MAX_ATTRIB_STACK_DEPTH,
    POLYGON_CAPABILITIES,
    TRANSFORM_CAPABILITIES,
    LightingState,
)


@dataclass(frozen=True)
class AttribGroup:
    save: Callable[[Context], Any]
    restore: Callable[[Context, Any], None]


def _enables(caps: frozenset[int] | None) -> tuple[Callable[[Context], Any], Callable[[Context, Any], None]]:
    def save(ctx: Context) -> dict[int, bool]:
        return {cap: on for cap, on in ctx.enabled.items() if caps is None or cap in caps}

    def restore(ctx: Context, saved: dict[int, bool]) -> None:
        was_tracking = ctx.enabled[gl.GL_COLOR_MATERIAL]
        ctx.enabled.update(saved)
        if ctx.enabled[gl.GL_COLOR_MATERIAL] and not was_tracking:
            ctx.apply_color_material()  # re-enabling copies the current color, as glEnable does

    return save, restore


def _with_enables(caps: frozenset[int], save: Callable[[Context], Any],
                  restore: Callable[[Context, Any], None]) -> AttribGroup:
    save_enables, restore_enables = _enables(caps)
    # Enables first, as Mesa pops them: re-enabling GL_COLOR_MATERIAL copies the current color,
    # and the group's saved state restored after it has the last word.
    return AttribGroup(
        save=lambda ctx: (save(ctx), save_enables(ctx)),
        restore=lambda ctx, saved: (restore_enables(ctx, saved[1]), restore(ctx, saved[0])),
    )


def _copy_lighting(state: LightingState) -> LightingState:
    """A shallow copy: the records inside are immutable, only the container is not."""
    return LightingState(**{f.name: getattr(state, f.name) for f in fields(LightingState)})


def _restore_lighting(ctx: Context, saved: LightingState) -> None:
    ctx.lighting = _copy_lighting(saved)


def _restore_transform(ctx: Context, saved: tuple[int, list[tuple[float, ...]]]) -> None:
    ctx.matrix_mode, planes = saved
    ctx.clip_planes = list(planes)


def _set_attr(name: str) -> Callable[[Context, Any], None]:
    return lambda ctx, value: setattr(ctx, name, value)


GROUPS: dict[int, AttribGroup] = {
    gl.GL_CURRENT_BIT: AttribGroup(lambda ctx: ctx.current, _set_attr("current")),
    gl.GL_ENABLE_BIT: AttribGroup(*_enables(None)),
    gl.GL_LIGHTING_BIT: _with_enables(LIGHTING_CAPABILITIES, lambda ctx: _copy_lighting(ctx.lighting),
                                    _restore_lighting),
    gl.GL_TRANSFORM_BIT: _with_enables(TRANSFORM_CAPABILITIES,
                                       lambda ctx: (ctx.matrix_mode, list(ctx.clip_planes)),
                                       _restore_transform),
    gl.GL_VIEWPORT_BIT: AttribGroup(lambda ctx: ctx.viewport, _set_attr("viewport")),
    gl.GL_POLYGON_BIT: _with_enables(POLYGON_CAPABILITIES, lambda ctx: ctx.polygon,
                                     _set_attr("polygon")),
}


@entry_point()
def glPushAttrib(ctx: Context, mask: int) -> None:
    """Save the attribute groups named by ``mask`` (GL_LIGHTING_BIT | GL_ENABLE_BIT ...)."""
    bits = convert.integer("glPushAttrib", mask)
    if len(ctx.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        raise GLFailure(gl.GL_STACK_OVERFLOW, f"attribute stack is full ({MAX_ATTRIB_STACK_DEPTH})")
    ctx.attrib_stack.append([(bit, group.save(ctx)) for bit, group in GROUPS.items() if bits & bit])


@entry_point()
def glPopAttrib(ctx: Context) -> None:
    if not ctx.attrib_stack:
        raise GLFailure(gl.GL_STACK_UNDERFLOW, "glPopAttrib without a matching glPushAttrib")
    for bit, saved in ctx.attrib_stack.pop():
        GROUPS[bit].restore(ctx, saved)
    ctx.touch()

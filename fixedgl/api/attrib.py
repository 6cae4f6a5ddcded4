"""glPushAttrib / glPopAttrib over the attribute groups fixedgl keeps.

Each group is a pair (save, restore). State records are immutable, so saving is taking
references; only the enable table and the matrix mode need copying. Bits of groups fixedgl does
not keep are accepted and ignored, so GL_ALL_ATTRIB_BITS works.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import GLFailure
from fixedgl.pipeline.evaluator_state import EVAL_CAPABILITIES
from fixedgl.raster.state import TEXTURE_UNIT_CAPABILITIES
from fixedgl.raster.textures import TextureParams
from fixedgl.state import (
    LIGHTING_CAPABILITIES,
    MAX_ATTRIB_STACK_DEPTH,
    MAX_TEXTURE_UNITS,
    POLYGON_CAPABILITIES,
    TRANSFORM_CAPABILITIES,
    UNSAVED_CAPABILITIES,
    LightingState,
)

__all__ = ["glPopAttrib", "glPushAttrib"]

COLOR_BUFFER_CAPABILITIES = frozenset(
    {gl.GL_BLEND, gl.GL_ALPHA_TEST, gl.GL_DITHER, gl.GL_COLOR_LOGIC_OP, gl.GL_INDEX_LOGIC_OP})
MULTISAMPLE_CAPABILITIES = frozenset(
    {gl.GL_MULTISAMPLE, gl.GL_SAMPLE_ALPHA_TO_COVERAGE, gl.GL_SAMPLE_ALPHA_TO_ONE, gl.GL_SAMPLE_COVERAGE})
# Every unit's texture enables (``ctx.enabled`` keys them by unit).
TEXTURE_CAPABILITIES = frozenset(
    (unit, cap) for unit in range(MAX_TEXTURE_UNITS) for cap in TEXTURE_UNIT_CAPABILITIES)


@dataclass(frozen=True)
class AttribGroup:
    save: Callable[[Context], Any]
    restore: Callable[[Context, Any], None]


def _enables(caps: frozenset[int] | None) -> tuple[Callable[[Context], Any], Callable[[Context, Any], None]]:
    """Save and restore the enables ``caps`` (None: every one GL_ENABLE_BIT saves)."""
    def save(ctx: Context) -> dict[int, bool]:
        return {cap: on for cap, on in ctx.enabled.items()
                if (cap in caps if caps is not None else cap not in UNSAVED_CAPABILITIES)}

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


def _restore_lighting(ctx: Context, saved: LightingState) -> None:
    ctx.lighting = saved  # immutable: the saved record itself


def _restore_transform(ctx: Context, saved: tuple[int, list[tuple[float, ...]]]) -> None:
    ctx.matrix_mode, planes = saved
    ctx.clip_planes = list(planes)


def _set_attr(name: str) -> Callable[[Context, Any], None]:
    return lambda ctx, value: setattr(ctx, name, value)


def _set_attrs(*names: str) -> tuple[Callable[[Context], Any], Callable[[Context, Any], None]]:
    """Save and restore the (immutable) records ``names`` of the context together."""

    def save(ctx: Context) -> tuple[Any, ...]:
        return tuple(getattr(ctx, name) for name in names)

    def restore(ctx: Context, saved: tuple[Any, ...]) -> None:
        for name, value in zip(names, saved):
            setattr(ctx, name, value)

    return save, restore


TexturingState = tuple[int, tuple[Any, ...], dict[tuple[int, int], TextureParams]]


def _save_texturing(ctx: Context) -> TexturingState:
    """The active unit, every unit's record (bindings, environment, coordinate generation) and
    the parameters of every texture object bound on any unit."""
    params = {(target, name): ctx.textures.get(target, name).params
              for unit in ctx.texture_units for target, name in unit.bindings.bound}
    return ctx.active_texture, ctx.texture_units, params


def _restore_texturing(ctx: Context, saved: TexturingState) -> None:
    active, units, params = saved
    for (target, name), value in params.items():
        if name == 0 or name in ctx.textures.objects:  # objects deleted since stay deleted
            ctx.textures.get(target, name).params = value
    restored = []
    for unit, now in zip(units, ctx.texture_units):
        bindings = unit.bindings
        for target, name in bindings.bound:
            if name != 0 and name not in ctx.textures.objects:
                bindings = bindings.with_binding(target, 0)
        # GL_COORD_REPLACE belongs to GL_POINT_BIT: this group leaves it as it is.
        restored.append(replace(unit, bindings=bindings, coord_replace=now.coord_replace))
    ctx.texture_units = tuple(restored)
    ctx.active_texture = active
    ctx.stacks[gl.GL_TEXTURE] = ctx.texture_stacks[active]


def _save_point(ctx: Context) -> tuple[Any, tuple[bool, ...]]:
    """The point record and every unit's GL_COORD_REPLACE."""
    return ctx.point, tuple(unit.coord_replace for unit in ctx.texture_units)


def _restore_point(ctx: Context, saved: tuple[Any, tuple[bool, ...]]) -> None:
    ctx.point, coord_replace = saved
    ctx.texture_units = tuple(replace(unit, coord_replace=on)
                              for unit, on in zip(ctx.texture_units, coord_replace))


GROUPS: dict[int, AttribGroup] = {
    gl.GL_CURRENT_BIT: AttribGroup(*_set_attrs("current", "raster_position")),
    gl.GL_ENABLE_BIT: AttribGroup(*_enables(None)),
    gl.GL_LIGHTING_BIT: _with_enables(LIGHTING_CAPABILITIES, lambda ctx: ctx.lighting,
                                    _restore_lighting),
    gl.GL_TRANSFORM_BIT: _with_enables(TRANSFORM_CAPABILITIES,
                                       lambda ctx: (ctx.matrix_mode, list(ctx.clip_planes)),
                                       _restore_transform),
    gl.GL_VIEWPORT_BIT: AttribGroup(lambda ctx: ctx.viewport, _set_attr("viewport")),
    gl.GL_POLYGON_BIT: _with_enables(POLYGON_CAPABILITIES, lambda ctx: ctx.polygon,
                                     _set_attr("polygon")),
    gl.GL_COLOR_BUFFER_BIT: _with_enables(COLOR_BUFFER_CAPABILITIES, *_set_attrs("color_buffer")),
    gl.GL_DEPTH_BUFFER_BIT: _with_enables(frozenset({gl.GL_DEPTH_TEST}), *_set_attrs("depth_buffer")),
    gl.GL_SCISSOR_BIT: _with_enables(frozenset({gl.GL_SCISSOR_TEST}), *_set_attrs("scissor")),
    gl.GL_POINT_BIT: _with_enables(frozenset({gl.GL_POINT_SMOOTH}), _save_point, _restore_point),
    gl.GL_LINE_BIT: _with_enables(frozenset({gl.GL_LINE_SMOOTH, gl.GL_LINE_STIPPLE}), *_set_attrs("line")),
    gl.GL_EVAL_BIT: _with_enables(EVAL_CAPABILITIES, *_set_attrs("eval_grid")),
    gl.GL_TEXTURE_BIT: _with_enables(TEXTURE_CAPABILITIES, _save_texturing, _restore_texturing),
    gl.GL_LIST_BIT: AttribGroup(lambda ctx: ctx.lists.base,
                                lambda ctx, base: setattr(ctx.lists, "base", base)),
    gl.GL_HINT_BIT: AttribGroup(*_set_attrs("hints")),
    gl.GL_FOG_BIT: _with_enables(frozenset({gl.GL_FOG}), *_set_attrs("fog")),
    gl.GL_STENCIL_BUFFER_BIT: _with_enables(frozenset({gl.GL_STENCIL_TEST}), *_set_attrs("stencil")),
    gl.GL_ACCUM_BUFFER_BIT: AttribGroup(*_set_attrs("accum")),
    gl.GL_MULTISAMPLE_BIT: _with_enables(MULTISAMPLE_CAPABILITIES, *_set_attrs("multisample")),
    gl.GL_POLYGON_STIPPLE_BIT: AttribGroup(*_set_attrs("polygon_stipple")),  # the enable is not in it
    gl.GL_PIXEL_MODE_BIT: AttribGroup(*_set_attrs("read_buffer", "pixel_transfer")),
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

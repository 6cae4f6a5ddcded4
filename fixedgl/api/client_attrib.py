"""glPushClientAttrib / glPopClientAttrib (GL 2.1 section 6.1.14): the client attribute stack.

GL_CLIENT_PIXEL_STORE_BIT saves the pixel store modes and the pixel buffer bindings;
GL_CLIENT_VERTEX_ARRAY_BIT every array (pointer, layout, enable, buffer binding) and the client
active texture unit (all of ``ctx.arrays``), and the GL_ARRAY_BUFFER / GL_ELEMENT_ARRAY_BUFFER
bindings. Both commands
execute immediately instead of being compiled into a display list (GL 2.1 section 5.4).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.attrib import AttribGroup, _set_attrs
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import GLFailure
from fixedgl.pipeline.arrays import ClientArrays
from fixedgl.pipeline.buffers import BufferObject

__all__ = ["glPopClientAttrib", "glPushClientAttrib"]

MAX_CLIENT_ATTRIB_STACK_DEPTH = 16  # Mesa 22.3


def _bindings(*targets: int) -> tuple[Callable[[Context], Any], Callable[[Context, Any], None]]:
    """Save and restore the buffer bindings of ``targets``. Mesa rebinds them by name, so a buffer
    deleted since comes back as a new, empty buffer of that name."""

    def save(ctx: Context) -> dict[int, BufferObject | None]:
        return {target: ctx.buffer_bindings.bound(target) for target in targets}

    def restore(ctx: Context, saved: dict[int, BufferObject | None]) -> None:
        bindings = ctx.buffer_bindings
        for target, buffer in saved.items():
            rebound = None if buffer is None else ctx.buffers.get_or_create(buffer.name)
            bindings = bindings.with_binding(target, rebound)
        ctx.buffer_bindings = bindings

    return save, restore


def _group(*parts: tuple[Callable[[Context], Any], Callable[[Context, Any], None]]) -> AttribGroup:
    """One group made of several (save, restore) parts."""

    def restore_all(ctx: Context, saved: tuple[Any, ...]) -> None:
        for (_, restore), value in zip(parts, saved):
            restore(ctx, value)

    return AttribGroup(save=lambda ctx: tuple(save(ctx) for save, _ in parts), restore=restore_all)


def _restore_arrays(ctx: Context, saved: ClientArrays) -> None:
    """The saved arrays as they were, with the buffers they referenced (deleted ones included, as
    in Mesa, whose saved arrays hold references), and the element array buffer with them."""
    ctx.arrays = saved


def _restore_element_array(ctx: Context, saved: BufferObject | None) -> None:
    ctx.buffer_bindings = ctx.buffer_bindings.with_binding(gl.GL_ELEMENT_ARRAY_BUFFER, saved)


CLIENT_GROUPS: dict[int, AttribGroup] = {
    gl.GL_CLIENT_PIXEL_STORE_BIT: _group(
        _set_attrs("pixel_store"), _bindings(gl.GL_PIXEL_PACK_BUFFER, gl.GL_PIXEL_UNPACK_BUFFER)),
    gl.GL_CLIENT_VERTEX_ARRAY_BIT: _group(
        (lambda ctx: ctx.arrays.snapshot(), _restore_arrays),
        (lambda ctx: ctx.buffer_bindings.element_array, _restore_element_array),
        _bindings(gl.GL_ARRAY_BUFFER)),
}


@entry_point(listable=False)
def glPushClientAttrib(ctx: Context, mask: int) -> None:
    """Save the client attribute groups named by ``mask`` (GL_CLIENT_ALL_ATTRIB_BITS: all)."""
    bits = convert.integer("glPushClientAttrib", mask)
    if len(ctx.client_attrib_stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        raise GLFailure(gl.GL_STACK_OVERFLOW,
                        f"client attribute stack is full ({MAX_CLIENT_ATTRIB_STACK_DEPTH})")
    ctx.client_attrib_stack.append([(bit, group.save(ctx)) for bit, group in CLIENT_GROUPS.items()
                                    if bits & bit])


@entry_point(listable=False)
def glPopClientAttrib(ctx: Context) -> None:
    if not ctx.client_attrib_stack:
        raise GLFailure(gl.GL_STACK_UNDERFLOW, "glPopClientAttrib without a matching glPushClientAttrib")
    for bit, saved in ctx.client_attrib_stack.pop():
        CLIENT_GROUPS[bit].restore(ctx, saved)


QUERIES = {
    gl.GL_CLIENT_ATTRIB_STACK_DEPTH: ((lambda c: len(c.client_attrib_stack)), "exact"),
    gl.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: ((lambda c: MAX_CLIENT_ATTRIB_STACK_DEPTH), "exact"),
}

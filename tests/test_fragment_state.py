"""Per-fragment and framebuffer state where Mesa cannot be compared through glGet: the contents of
the stencil and accumulation buffers, the polygon stipple's pack modes, Python argument errors,
and the results' PyOpenGL shapes. Expected values come from the GL 2.1 specification."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl.GL as gl
from fixedgl.errors import GLError


def framebuffer(ctx):
    return ctx.raster.framebuffer


def test_stencil_clear_goes_through_the_write_mask_and_the_scissor_box(ctx):
    """GL 2.1 section 4.2.3: glClear writes the clear value's bits the stencil write mask selects,
    inside the scissor box only."""
    gl.glClearStencil(0xFF)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(2, 3, 4, 5)
    gl.glStencilMask(0x0F)
    gl.glClearStencil(0x1A5)  # bits above the buffer's 8 are ignored
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    stencil = framebuffer(ctx).stencil
    inside = stencil[3:8, 2:6]
    assert (inside == 0xF5).all()  # high nibble kept (0xF0), low nibble from 0xA5
    outside = stencil.copy()
    outside[3:8, 2:6] = 0xFF
    assert (outside == 0xFF).all()


def test_stencil_clear_with_a_zero_write_mask_changes_nothing(ctx):
    gl.glClearStencil(7)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glStencilMask(0)
    gl.glClearStencil(200)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    assert (framebuffer(ctx).stencil == 7).all()


def test_accumulation_saturates_outside_minus_one_to_one(ctx):
    """GL leaves values outside [-1, 1] undefined; fixedgl saturates them, so adding 1 to a buffer
    holding 0.75 returns 1.0, and taking 1 away twice from 0 stays at -1."""
    gl.glClearAccum(0.75, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glAccum(gl.GL_ADD, 1.0)
    assert (framebuffer(ctx).accumulation[..., 0] == 32767).all()
    gl.glAccum(gl.GL_ADD, -1.0)
    gl.glAccum(gl.GL_ADD, -1.0)
    gl.glAccum(gl.GL_ADD, -1.0)
    assert (framebuffer(ctx).accumulation[..., 1] == -32767).all()
    assert (framebuffer(ctx).accumulation[..., 0] == -32767).all()  # 1 - 3 saturates too
    gl.glAccum(gl.GL_RETURN, -1.0)
    pixel = gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert list(pixel) == [255, 255, 255, 255]  # every component: 0 or 0.75, +1, -3: -1


def test_polygon_stipple_round_trip_through_pack_alignment_8(ctx):
    """With GL_PACK_ALIGNMENT 8, each 32-bit row of the stipple starts on an 8-byte boundary."""
    pattern = bytes(range(128))
    gl.glPolygonStipple(pattern)
    assert bytes(gl.glGetPolygonStipple()) == pattern
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 8)
    packed = gl.glGetPolygonStipple()
    assert packed.dtype == np.uint8 and packed.size == 31 * 8 + 4
    rows = np.asarray(packed).tolist()
    assert all(bytes(rows[8 * r:8 * r + 4]) == pattern[4 * r:4 * r + 4] for r in range(32))


def test_polygon_stipple_needs_128_bytes(ctx):
    with pytest.raises(ValueError, match="glPolygonStipple"):
        gl.glPolygonStipple(bytes(100))
    with pytest.raises(TypeError, match="glPolygonStipple"):
        gl.glPolygonStipple("not a pattern")


def test_polygon_stipple_accepts_numpy_and_ctypes_arrays(ctx):
    import ctypes

    pattern = np.arange(128, dtype=np.uint8)[::-1].copy()
    gl.glPolygonStipple(pattern)
    assert (gl.glGetPolygonStipple() == pattern).all()
    gl.glPolygonStipple((ctypes.c_ubyte * 128)(*range(128)))
    assert gl.glGetPolygonStipple().tolist() == list(range(128))


def test_errors_raise_with_checking_on():
    with pytest.raises(GLError) as raised:
        gl.glHint(gl.GL_FOG_HINT, 0x1234)
    assert raised.value.err == gl.GL_INVALID_ENUM
    with pytest.raises(GLError) as raised:
        gl.glDrawBuffer(gl.GL_AUX0)
    assert raised.value.err == gl.GL_INVALID_OPERATION
    assert gl.glGetIntegerv(gl.GL_DRAW_BUFFER) == gl.GL_FRONT


def test_malformed_arguments_name_the_call():
    with pytest.raises(TypeError, match="glFogfv"):
        gl.glFogfv(gl.GL_FOG_COLOR, "red")
    with pytest.raises(ValueError, match="glFogfv"):
        gl.glFogfv(gl.GL_FOG_COLOR, (0.1, 0.2))
    with pytest.raises(ValueError, match="glPointParameterfv"):
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 2.0))


def test_query_results_have_pyopengl_shapes():
    gl.glFogfv(gl.GL_FOG_COLOR, np.array([0.25, 0.5, 0.75, 1.0]))
    color = gl.glGetFloatv(gl.GL_FOG_COLOR)
    assert color.dtype == np.float32 and color.shape == (4,)
    bits = gl.glGetIntegerv(gl.GL_STENCIL_BITS)
    assert isinstance(bits, np.int32) and bits == 8
    assert gl.glGetIntegerv(gl.GL_POINT_DISTANCE_ATTENUATION).shape == (3,)


def test_blending_uses_the_alpha_factors_for_alpha(ctx):
    """glBlendFuncSeparate(ONE, ZERO, ZERO, ONE): the color is the source's, the alpha the buffer's."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 1, 0, 1, -1, 1)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFuncSeparate(gl.GL_ONE, gl.GL_ZERO, gl.GL_ZERO, gl.GL_ONE)
    gl.glColor4f(1.0, 0.0, 1.0, 1.0)
    gl.glRectf(0, 0, 1, 1)
    assert list(gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)) == [255, 0, 255, 128]


def test_a_context_without_stencil_and_accumulation_buffers():
    """As Mesa's OSMesa context made with 0 stencil and accumulation bits: the sizes read 0,
    glAccum is GL_INVALID_OPERATION (after its GL_INVALID_ENUM check), glClear of the missing
    buffers is no error, and the stencil reference reads back clamped to 0."""
    import fixedgl

    fixedgl.make_current(fixedgl.Context(8, 8, stencil=False, accum=False))
    assert gl.glGetIntegerv(gl.GL_STENCIL_BITS) == 0
    assert (gl.glGetIntegerv(gl.GL_ACCUM_RED_BITS), gl.glGetIntegerv(gl.GL_ACCUM_ALPHA_BITS)) == (0, 0)
    with pytest.raises(GLError) as raised:
        gl.glAccum(gl.GL_LOAD, 1.0)
    assert raised.value.err == gl.GL_INVALID_OPERATION
    with pytest.raises(GLError) as raised:
        gl.glAccum(0x1234, 1.0)
    assert raised.value.err == gl.GL_INVALID_ENUM
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_ACCUM_BUFFER_BIT)
    gl.glStencilFunc(gl.GL_LESS, 5, 0xFF)
    assert gl.glGetIntegerv(gl.GL_STENCIL_REF) == 0


def test_a_double_buffered_context_draws_and_reads_the_back_buffer():
    """GL 2.1 table 6.21: the initial draw and read buffers are GL_BACK in a double-buffered
    context; GL_FRONT stays selectable, and the draw buffer is saved by GL_COLOR_BUFFER_BIT."""
    import fixedgl

    fixedgl.make_current(fixedgl.Context(8, 8, double_buffered=True))
    assert gl.glGetBooleanv(gl.GL_DOUBLEBUFFER)
    assert gl.glGetIntegerv(gl.GL_DRAW_BUFFER) == gl.GL_BACK
    assert gl.glGetIntegerv(gl.GL_READ_BUFFER) == gl.GL_BACK
    gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT)
    gl.glDrawBuffer(gl.GL_FRONT)
    assert gl.glGetIntegerv(gl.GL_DRAW_BUFFER) == gl.GL_FRONT
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.GL_DRAW_BUFFER) == gl.GL_BACK


def test_draw_buffer_none_writes_no_color(ctx):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 1, 0, 1, -1, 1)
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glClearColor(1.0, 1.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glRectf(0, 0, 1, 1)
    assert list(gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)) == [0, 0, 0, 0]

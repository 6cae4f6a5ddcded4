"""The raster position and pixel rectangles where Mesa cannot be the reference: Python argument
errors, queries PyOpenGL cannot size, combinations Mesa 22.3 crashes or loops on (stencil images of
GL_BITMAP type), and the exact pixels of bitmaps, zoom and display-list images, from the spec."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from fixedgl.raster.rectangles import zoomed_span

W = H = 16


@pytest.fixture(autouse=True)
def small_context():
    """A 16x16 context with pixel-exact orthographic coordinates."""
    context = fixedgl.Context(W, H)
    fixedgl.make_current(context)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    yield context
    fixedgl.make_current(None)


def frame() -> np.ndarray:
    """(H, W, 4) uint8, bottom row first."""
    data = gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, dtype=np.uint8).reshape(H, W, 4)


def lit(image: np.ndarray) -> set[tuple[int, int]]:
    """The (x, y) of pixels that are not black."""
    ys, xs = np.nonzero(image[..., :3].any(axis=-1))
    return set(zip(xs.tolist(), ys.tolist()))


# --- Python argument errors name the call ------------------------------------------------------

@pytest.mark.parametrize("call, error", [
    (lambda: gl.glRasterPos2f("x", 1.0), TypeError),
    (lambda: gl.glRasterPos3fv((1.0, 2.0)), ValueError),
    (lambda: gl.glRasterPos2i(1), TypeError),
    (lambda: gl.glWindowPos2fv(None), TypeError),
    (lambda: gl.glDrawPixels(2, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"\0" * 11), ValueError),
    (lambda: gl.glBitmap(8, 2, 0, 0, 0, 0, b"\0"), ValueError),
    (lambda: gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, (0.5, 0.5)), ValueError),
    (lambda: gl.glPixelTransferf(gl.GL_RED_SCALE, "big"), TypeError),
])
def test_malformed_arguments_raise_python_errors_naming_the_call(call, error):
    with pytest.raises(error) as raised:
        call()
    assert "gl" in str(raised.value) and raised.value.args[0].split(":")[0].startswith("gl")


def test_get_pixel_map_of_an_unknown_map_is_invalid_enum():
    with pytest.raises(gl.GLError) as raised:
        gl.glGetPixelMapfv(0x1234)
    assert raised.value.err == gl.GL_INVALID_ENUM


def test_secondary_raster_color_is_the_current_one_unlit_and_clamped_by_window_pos():
    gl.glSecondaryColor3f(0.25, 2.0, -1.0)
    gl.glRasterPos2f(1.0, 1.0)
    assert gl.glGetFloatv(gl.GL_CURRENT_RASTER_SECONDARY_COLOR)[:3].tolist() == [0.25, 2.0, -1.0]
    gl.glWindowPos2f(1.0, 1.0)
    assert gl.glGetFloatv(gl.GL_CURRENT_RASTER_SECONDARY_COLOR)[:3].tolist() == [0.25, 1.0, 0.0]


# --- what is drawn, pixel by pixel ---------------------------------------------------------------

def test_bitmap_lower_left_corner_is_the_floor_of_position_minus_origin():
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2f(5.6, 3.2)
    gl.glBitmap(3, 2, 1.0, 0.5, 0.0, 0.0, bytes([0b10100000, 0b01000000]))  # rows bottom first
    # floor(5.6 - 1) = 4, floor(3.2 - 0.5) = 2: row 0 has bits 0 and 2, row 1 has bit 1.
    assert lit(frame()) == {(4, 2), (6, 2), (5, 3)}


def test_bitmap_color_is_the_raster_color_and_it_passes_the_depth_test():
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glRasterPos3f(2.0, 2.0, 0.5)  # window z 0.25
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, b"\xff")
    image = frame()
    assert image[2, 2:10].tolist() == [[0, 255, 0, 255]] * 8
    gl.glRasterPos3f(2.0, 2.0, -0.5)  # window z 0.75: behind what is there
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, b"\xff")
    assert frame()[2, 2:10].tolist() == [[0, 255, 0, 255]] * 8


@pytest.mark.parametrize("origin, zoom, count, expected", [
    (0, 2.0, 3, ([0, 1, 2, 3, 4, 5], [0, 0, 1, 1, 2, 2])),
    (10, -1.0, 3, ([7, 8, 9], [2, 1, 0])),
    (0, 0.5, 4, ([0, 1], [1, 3])),  # pixel centers 0.5, 1.5: image pixels 1 and 3
    (0, 0.0, 4, ([], [])),
    (14, 1.0, 4, ([14, 15], [0, 1])),  # cut at the window's edge
])
def test_zoomed_spans_cover_the_pixels_whose_centers_are_inside(origin, zoom, count, expected):
    window, source = zoomed_span(origin, zoom, count, 0, W)
    assert (window.tolist(), source.tolist()) == expected


def test_draw_pixels_with_zoom_replicates_each_pixel():
    gl.glRasterPos2i(2, 3)
    gl.glPixelZoom(2.0, 3.0)
    gl.glDrawPixels(2, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes([255, 0, 0, 0, 0, 255]))
    assert lit(frame()) == {(x, y) for x in range(2, 6) for y in range(3, 6)}
    assert frame()[4, 2].tolist() == [255, 0, 0, 255] and frame()[4, 5].tolist() == [0, 0, 255, 255]


def test_stencil_images_of_bitmap_type_write_each_bit_and_read_back_as_bits():
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(8, 1, gl.GL_STENCIL_INDEX, gl.GL_BITMAP, bytes([0b10110001]))
    stencil = gl.glReadPixels(0, 0, 8, 1, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    assert list(stencil) == [1, 0, 1, 1, 0, 0, 0, 1]
    bits = gl.glReadPixels(0, 0, 8, 1, gl.GL_STENCIL_INDEX, gl.GL_BITMAP)
    assert bits.reshape(-1)[0] == 0b10110001


def test_a_display_list_keeps_the_image_as_it_was_compiled():
    image = np.full((1, 1, 3), 255, dtype=np.uint8)
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glRasterPos2i(1, 1)
    gl.glDrawPixels(1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glEndList()
    assert lit(frame()) == set()  # compiled, not executed
    image[...] = 0
    gl.glCallList(name)
    assert lit(frame()) == {(1, 1)}


def test_feedback_of_an_invalid_raster_position_is_empty():
    buffer = gl.glFeedbackBuffer(64, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glRasterPos2f(-5.0, 0.0)
    gl.glBitmap(0, 0, 0.0, 0.0, 1.0, 1.0, None)
    gl.glDrawPixels(1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"\0\0\0")
    assert gl.glRenderMode(gl.GL_RENDER) == [] and not np.asarray(buffer).any()


def test_a_display_list_unpacks_a_bitmap_with_the_unpack_state_of_its_compilation():
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glBitmap(8, 2, 0.0, 0.0, 0.0, 0.0, bytes([0x80, 0x01]))  # 2 bytes: only with alignment 1
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glRasterPos2i(3, 5)
    gl.glCallList(name)
    assert lit(frame()) == {(3, 5), (10, 6)}


def test_an_erroring_image_command_in_a_list_reports_its_error_when_executed():
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glDrawPixels(1, 1, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_4_4_4_4, b"\0\0")
    gl.glEndList()
    with pytest.raises(gl.GLError) as raised:
        gl.glCallList(name)
    assert raised.value.err == gl.GL_INVALID_OPERATION

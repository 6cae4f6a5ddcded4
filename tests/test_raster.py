"""The software rasterizer: coverage rules, interpolation, per-fragment operations, textures,
glReadPixels, state queries and attribute groups, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from fixedgl import frames
from fixedgl.pipeline.batch import WindowPrimitives

W = H = 32


@pytest.fixture(autouse=True)
def small_context():
    """A 32x32 context with pixel-exact orthographic coordinates."""
    context = fixedgl.Context(W, H)
    fixedgl.make_current(context)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    yield context
    fixedgl.make_current(None)


def pixels() -> np.ndarray:
    """The frame as (H, W, 4) uint8, bottom row first (row y is window y)."""
    data = gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, dtype=np.uint8).reshape(H, W, 4)


def covered() -> np.ndarray:
    return pixels()[..., :3].any(axis=-1)


def triangle(*vertices, color=(1.0, 1.0, 1.0)):
    gl.glColor3f(*color)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in vertices:
        gl.glVertex3f(*v) if len(v) == 3 else gl.glVertex2f(*v)
    gl.glEnd()


def quad(x0, y0, x1, y1, z=0.0, color=(1.0, 1.0, 1.0), alpha=1.0):
    gl.glColor4f(*color, alpha)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def gl_error(call, *args) -> int:
    with pytest.raises(fixedgl.GLError) as raised:
        call(*args)
    return raised.value.err


# --- coverage ------------------------------------------------------------------------------------

def test_half_pixel_offset_triangle_follows_the_bottom_left_rule():
    """Vertices on pixel centers: centers on the bottom and left edges are in, on the
    hypotenuse out (Mesa llvmpipe's rule in GL's y-up window coordinates)."""
    triangle((2.5, 2.5), (10.5, 2.5), (2.5, 10.5))
    y, x = np.indices((H, W))
    expected = (x >= 2) & (y >= 2) & (x + y < 12)
    assert np.array_equal(covered(), expected)


def test_top_and_right_edges_are_excluded_left_ones_included():
    triangle((10.5, 10.5), (2.5, 10.5), (10.5, 2.5))
    y, x = np.indices((H, W))
    expected = (x <= 9) & (y <= 9) & (x + y >= 12)  # the hypotenuse is a left edge here
    assert np.array_equal(covered(), expected)


@pytest.mark.parametrize("seed", range(5))
def test_shared_edges_are_hit_exactly_once(seed):
    """A fan around an off-center point and a grid of quads, each pixel adding 1/4 with
    GL_ONE, GL_ONE: inside the union every pixel is drawn once, no gaps, no double hits."""
    rng = np.random.default_rng(seed)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(0.25, 0.25, 0.25)
    center = rng.uniform(12, 20, 2)
    angles = np.arange(9) * 2 * math.pi / 9 + rng.uniform(-0.25, 0.25, 9)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glVertex2f(*center)
    for a in [*angles, angles[0]]:
        gl.glVertex2f(center[0] + 40 * math.cos(a), center[1] + 40 * math.sin(a))
    gl.glEnd()
    values = pixels()[..., 0]
    assert set(np.unique(values)) <= {0, 64}
    assert (values == 64).all()  # the fan covers the whole window: no gaps


def test_quad_grid_has_no_double_hits_or_gaps():
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    xs, ys = np.linspace(1.3, 30.7, 7), np.linspace(2.2, 29.9, 6)
    for x0, x1 in zip(xs, xs[1:]):
        for y0, y1 in zip(ys, ys[1:]):
            quad(x0, y0, x1, y1, color=(0.25, 0.25, 0.25))
    values = pixels()[..., 0]
    y, x = np.indices((H, W))
    inside = (x + 0.5 >= xs[0]) & (x + 0.5 < xs[-1]) & (y + 0.5 >= ys[0]) & (y + 0.5 < ys[-1])
    assert np.array_equal(values == 64, inside)
    assert set(np.unique(values)) <= {0, 64}


def test_points_cover_squares_of_their_size():
    for size, (x, y) in ((1, (3.2, 3.7)), (2, (10.0, 4.0)), (3, (20.5, 5.5)), (4, (10.5, 20.5)),
                         (2.5, (25.2, 25.2))):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(x, y)
        gl.glEnd()
    mask = covered()
    assert mask[3, 3] and mask.sum() == 1 + 4 + 9 + 16 + 9
    assert mask[24:27, 24:27].all()  # 2.5 rounds to 3 (GL 2.1; Mesa uses 2.5 unrounded)
    assert mask[3:5, 9:11].all()  # size 2 at a pixel corner: the 2x2 around it
    assert mask[4:7, 19:22].all()  # size 3 at a pixel center: 3x3 centered on it
    assert mask[19:23, 9:13].all()  # size 4 at a pixel center (10.5): columns 9..12


def test_horizontal_and_vertical_lines_on_pixel_edges():
    """Mesa's measured choices: a horizontal line at y = 4 lights row 3, a vertical line at
    x = 4 column 3; the start column is drawn, the end one is not (diamond exit)."""
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(2, 4)
    gl.glVertex2f(12, 4)
    gl.glVertex2f(4, 6)
    gl.glVertex2f(4, 14)
    gl.glEnd()
    mask = covered()
    assert np.flatnonzero(mask[3]).tolist() == list(range(2, 12))
    assert np.flatnonzero(mask[:, 3]).tolist() == [3, *range(6, 14)]
    assert mask.sum() == 10 + 8


@pytest.mark.parametrize("width", [1, 2, 3])
def test_line_width_gives_columns_of_that_many_pixels(width):
    gl.glLineWidth(width)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(3.0, 10.3)
    gl.glVertex2f(27.0, 18.1)
    gl.glEnd()
    counts = covered().sum(axis=0)
    assert set(counts[4:26].tolist()) == {width}


def test_diagonal_line_pixels_once_per_column():
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(1.5, 1.5)
    gl.glVertex2f(20.5, 10.5)
    gl.glEnd()
    mask = covered()
    assert mask.sum(axis=0)[1:20].tolist() == [1] * 19
    assert mask[1, 1] and not mask[:, 20].any()


# --- interpolation ---------------------------------------------------------------------------------

def test_perspective_correct_interpolation_uses_clip_w(ctx=None):
    """Colors are interpolated with 1/w: a pixel at screen-space barycentrics (l0, l1, l2) gets
    sum(l_i c_i / w_i) / sum(l_i / w_i)."""
    raster = fixedgl.current_context().raster
    window = np.array([[[0.0, 0.0, 0.5, 1.0], [32.0, 0.0, 0.5, 4.0], [0.0, 32.0, 0.5, 1.0]]])
    primary = np.array([[[0.0, 0, 0, 1], [1.0, 0, 0, 1], [0.0, 0, 0, 1]]])
    zeros = np.zeros_like(primary)
    raster.draw(WindowPrimitives("triangles", window, primary, zeros, zeros))
    l1 = 16.5 / 32.0  # pixel (16, 4)
    expected = (l1 / 4.0) / ((1 - l1) / 1.0 + l1 / 4.0)
    assert abs(pixels()[4, 16, 0] - round(expected * 255)) <= 1
    assert pixels()[4, 16, 0] < 100  # screen-linear would give 131


def test_flat_shading_uses_the_provoking_vertex():
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(0, 0)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(32, 0)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(0, 32)
    gl.glEnd()
    colors = pixels()[covered()]
    assert (colors == [0, 0, 255, 255]).all()


def test_smooth_shading_interpolates():
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(0, 0)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(64, 0)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(0, 64)
    gl.glEnd()
    r, g, b = pixels()[8, 16, :3].astype(int)
    assert abs(g - round(16.5 / 64 * 255)) <= 1 and abs(b - round(8.5 / 64 * 255)) <= 1
    assert abs(r + g + b - 255) <= 2


# --- depth, scissor, blending, masks ----------------------------------------------------------------

def test_depth_test_keeps_the_nearest():
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    quad(0, 0, 20, 20, z=-0.5, color=(1, 0, 0))  # window z 0.75
    quad(10, 10, 30, 30, z=0.5, color=(0, 1, 0))  # window z 0.25: in front
    quad(5, 5, 25, 25, z=0.0, color=(0, 0, 1))
    p = pixels()
    assert tuple(p[15, 15, :3]) == (0, 255, 0)
    assert tuple(p[7, 7, :3]) == (0, 0, 255)
    assert tuple(p[2, 2, :3]) == (255, 0, 0)
    depth = gl.glReadPixels(0, 0, W, H, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    assert depth.shape == (W, H) and depth.dtype == np.float32
    depth = depth.reshape(H, W)
    assert depth[15, 15] == np.float32(round(0.25 * (2**24 - 1)) / (2**24 - 1))
    assert depth[31, 0] == 1.0


@pytest.mark.parametrize("func, expected", [
    (gl.GL_NEVER, (255, 0, 0)), (gl.GL_LESS, (0, 255, 0)), (gl.GL_EQUAL, (255, 0, 0)),
    (gl.GL_LEQUAL, (0, 255, 0)), (gl.GL_GREATER, (255, 0, 0)), (gl.GL_NOTEQUAL, (0, 255, 0)),
    (gl.GL_GEQUAL, (255, 0, 0)), (gl.GL_ALWAYS, (0, 255, 0)),
])
def test_depth_functions(func, expected):
    gl.glEnable(gl.GL_DEPTH_TEST)
    quad(0, 0, 32, 32, z=0.0, color=(1, 0, 0))  # depth 0.5 (passes LESS against 1.0)
    gl.glDepthFunc(func)
    quad(0, 0, 32, 32, z=0.5, color=(0, 1, 0))  # depth 0.25
    assert tuple(pixels()[16, 16, :3]) == expected


def test_equal_depth_passes_lequal_but_not_less():
    gl.glEnable(gl.GL_DEPTH_TEST)
    quad(0, 0, 32, 32, z=0.2, color=(1, 0, 0))
    quad(0, 0, 32, 32, z=0.2, color=(0, 1, 0))
    assert tuple(pixels()[16, 16, :3]) == (255, 0, 0)
    gl.glDepthFunc(gl.GL_LEQUAL)
    quad(0, 0, 32, 32, z=0.2, color=(0, 0, 1))
    assert tuple(pixels()[16, 16, :3]) == (0, 0, 255)


def test_depth_mask_off_leaves_the_depth_buffer():
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthMask(gl.GL_FALSE)
    quad(0, 0, 32, 32, z=0.5, color=(1, 0, 0))
    quad(0, 0, 32, 32, z=-0.5, color=(0, 1, 0))  # farther, but nothing was written
    assert tuple(pixels()[16, 16, :3]) == (0, 255, 0)
    gl.glClearDepth(0.0)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)  # the mask also protects glClear
    assert gl.glReadPixels(16, 16, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT).item() == 1.0


def test_depth_is_not_written_without_the_depth_test():
    quad(0, 0, 32, 32, z=0.5)
    assert gl.glReadPixels(3, 3, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT).item() == 1.0


def test_overlap_within_one_batch_is_resolved_in_order():
    """Later primitives of the same glBegin/glEnd win (no depth test) and blend over earlier ones."""
    gl.glBegin(gl.GL_QUADS)
    for color in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
        gl.glColor3f(*color)
        for x, y in ((0, 0), (32, 0), (32, 32), (0, 32)):
            gl.glVertex2f(x, y)
    gl.glEnd()
    assert tuple(pixels()[5, 5, :3]) == (0, 0, 255)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBegin(gl.GL_QUADS)
    for color in ((1, 0, 0, 0.5), (0, 1, 0, 0.5)):
        gl.glColor4f(*color)
        for x, y in ((0, 0), (32, 0), (32, 32), (0, 32)):
            gl.glVertex2f(x, y)
    gl.glEnd()
    # blue, then half red, then half green
    r, g, b = pixels()[5, 5, :3].astype(int)
    assert abs(r - 64) <= 1 and abs(g - 128) <= 1 and abs(b - 64) <= 1


def test_scissor_limits_clear_and_drawing():
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(4, 8, 10, 6)
    gl.glClearColor(0, 0, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    p = pixels()
    assert (p[8:14, 4:14, 2] == 255).all() and p[..., 2].sum() == 255 * 60
    gl.glScissor(0, 0, 3, 32)
    quad(0, 0, 32, 32, color=(1, 0, 0))
    assert covered()[:, :3].all() and covered()[:, 3:].sum() == 60
    assert gl.glGetIntegerv(gl.GL_SCISSOR_BOX).tolist() == [0, 0, 3, 32]


def test_blend_factors():
    gl.glClearColor(0.0, 0.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    quad(0, 0, 16, 32, color=(1, 0, 0), alpha=0.25)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    quad(16, 0, 32, 32, color=(0.5, 0.5, 0), alpha=1.0)
    p = pixels()
    assert np.abs(p[5, 5].astype(int) - [64, 0, 191, 207]).max() <= 1  # alpha blends too
    assert np.abs(p[5, 20].astype(int) - [128, 128, 255, 255]).max() <= 1


def test_alpha_test():
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    quad(0, 0, 16, 32, color=(1, 0, 0), alpha=0.4)
    quad(16, 0, 32, 32, color=(0, 1, 0), alpha=0.6)
    assert not covered()[:, :16].any() and covered()[:, 16:].all()
    assert gl.glGetIntegerv(gl.GL_ALPHA_TEST_FUNC) == gl.GL_GREATER
    assert gl.glGetFloatv(gl.GL_ALPHA_TEST_REF) == 0.5


def test_color_mask():
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE)
    quad(0, 0, 32, 32, color=(1, 1, 1))
    assert tuple(pixels()[3, 3]) == (255, 0, 255, 0)
    assert gl.glGetBooleanv(gl.GL_COLOR_WRITEMASK).tolist() == [1, 0, 1, 0]


# --- textures --------------------------------------------------------------------------------------

TEXELS = np.array([[[255, 0, 0, 255], [0, 255, 0, 128]],
                   [[0, 0, 255, 0], [255, 255, 255, 255]]], dtype=np.uint8)  # row 0 is t = 0


def textured_square(mode, fmt=gl.GL_RGBA, filt=gl.GL_NEAREST, color=(0.5, 0.5, 0.5, 1.0), data=TEXELS):
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, filt)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor4f(*color)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), (s, t) in zip(((0, 0), (32, 0), (32, 32), (0, 32)), ((0, 0), (1, 0), (1, 1), (0, 1))):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()
    return pixels()


def test_replace_modulate_decal():
    p = textured_square(gl.GL_REPLACE)
    assert tuple(p[4, 4]) == (255, 0, 0, 255) and tuple(p[4, 28]) == (0, 255, 0, 128)
    assert tuple(p[28, 4]) == (0, 0, 255, 0)
    p = textured_square(gl.GL_MODULATE)
    assert np.abs(p[4, 28].astype(int) - [0, 128, 0, 128]).max() <= 1
    p = textured_square(gl.GL_DECAL)
    # RGBA decal: C = Cf (1 - At) + Ct At, A = Af
    assert np.abs(p[4, 28].astype(int) - [64, 192, 64, 255]).max() <= 1
    assert np.abs(p[28, 4].astype(int) - [128, 128, 128, 255]).max() <= 1


def test_luminance_and_rgb_internal_formats():
    p = textured_square(gl.GL_REPLACE, fmt=gl.GL_LUMINANCE)
    assert tuple(p[4, 28]) == (0, 0, 0, 255)  # L = R of the data; A from the fragment
    assert tuple(p[28, 28]) == (255, 255, 255, 255)
    p = textured_square(gl.GL_REPLACE, fmt=gl.GL_RGB)
    assert tuple(p[28, 4]) == (0, 0, 255, 255)


def test_linear_filter_blends_neighbours():
    p = textured_square(gl.GL_REPLACE, filt=gl.GL_LINEAR)
    # at the center all four texels weigh 1/4
    assert np.abs(p[15, 15].astype(int) - TEXELS.reshape(4, 4).mean(axis=0)).max() <= 9


def test_incomplete_texture_disables_texturing():
    """The default minification filter needs mipmaps: with level 0 only, no texturing."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, TEXELS)
    gl.glEnable(gl.GL_TEXTURE_2D)
    quad(0, 0, 32, 32, color=(0.2, 0.4, 0.6))
    assert np.abs(pixels()[3, 3].astype(int) - [51, 102, 153, 255]).max() <= 1


def test_wrap_modes():
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, TEXELS)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for wrap, expected in ((gl.GL_REPEAT, (255, 0, 0)), (gl.GL_CLAMP_TO_EDGE, (0, 255, 0))):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, wrap)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((0, 0), (32, 0), (32, 32), (0, 32)):
            gl.glTexCoord2f(2.2, 0.2)  # s = 2.2: texel 0 repeated, texel 1 clamped
            gl.glVertex2f(x, y)
        gl.glEnd()
        assert tuple(pixels()[5, 5, :3]) == expected


def test_unpack_alignment_pads_rows():
    """With the default alignment of 4, each 3-texel RGB row of 9 bytes is read from 12."""
    rows = np.zeros((2, 12), dtype=np.uint8)
    rows[0, :9] = [255, 0, 0] * 3
    rows[1, :9] = [0, 0, 255] * 3
    gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 3, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, rows.tobytes())
    texels = fixedgl.current_context().textures.objects[5].levels[0].texels
    assert (texels[0, :, 0] == 1).all() and (texels[1, :, 2] == 1).all()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    with pytest.raises(ValueError):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        rows.tobytes())


def test_float_texture_data_is_clamped_and_quantized():
    data = np.array([[[-1.0, 0.3, 2.0, 1.0]]], dtype=np.float32)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_FLOAT, data)
    texel = fixedgl.current_context().textures.objects[3].levels[0].texels[0, 0]
    assert texel.tolist() == pytest.approx([0.0, 77 / 255, 1.0, 1.0])


def test_separate_specular_is_added_after_texturing():
    """A black texture with GL_MODULATE leaves only the secondary (specular) color."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.25, 0.0, 1.0))
    black = np.zeros((2, 2, 4), dtype=np.uint8)
    p = textured_square(gl.GL_MODULATE, data=black)
    assert np.abs(p[10, 10, :3].astype(int) - [128, 64, 0]).max() <= 1
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SINGLE_COLOR)
    p = textured_square(gl.GL_MODULATE, data=black)
    assert tuple(p[10, 10, :3]) == (0, 0, 0)


def test_generated_mipmaps_and_level_of_detail():
    """GL_GENERATE_MIPMAP builds the pyramid; a minified quad samples the coarse levels."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, 9)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
    checker = (np.indices((64, 64)).sum(axis=0) % 2 * 255).astype(np.uint8)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 64, 64, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE,
                    checker)
    texture = fixedgl.current_context().textures.objects[9]
    assert sorted(texture.levels) == list(range(7)) and texture.complete()
    assert texture.levels[6].texels[0, 0, 0] == pytest.approx(128 / 255, abs=1 / 255)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), (s, t) in zip(((0, 0), (8, 0), (8, 8), (0, 8)), ((0, 0), (1, 0), (1, 1), (0, 1))):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()
    grey = pixels()[:8, :8, 0].astype(int)
    assert np.abs(grey - 128).max() <= 2  # 8 texels per pixel: level 3 is uniform grey


# --- texture objects ------------------------------------------------------------------------------

def test_texture_names_binding_and_deletion():
    one = gl.glGenTextures(1)
    three = gl.glGenTextures(3)
    assert isinstance(one, np.uint32) and three.dtype == np.uint32 and len(set(three.tolist())) == 3
    assert gl.glIsTexture(one) == gl.GL_FALSE  # not a texture until bound
    gl.glBindTexture(gl.GL_TEXTURE_2D, one)
    assert gl.glIsTexture(one) == gl.GL_TRUE
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == one
    gl.glDeleteTextures([one])
    assert gl.glIsTexture(one) == gl.GL_FALSE and gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 0
    gl.glDeleteTextures(3, three)
    assert gl_error(gl.glGenTextures, -1) == gl.GL_INVALID_VALUE


def test_texture_parameters_and_environment_queries():
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER) == gl.GL_NEAREST_MIPMAP_LINEAR
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER) == gl.GL_LINEAR
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.5, 1, 0, 1))
    assert gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR).tolist() == [0.5, 1, 0, 1]
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_MODULATE
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.25, 0.5, 0.75, 1.0))
    assert gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR).tolist() == [0.25, 0.5, 0.75, 1.0]


# --- glReadPixels ---------------------------------------------------------------------------------

def test_read_pixels_types_and_shapes():
    gl.glClearColor(1.0, 0.5, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    rgba = gl.glReadPixels(0, 0, 3, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert isinstance(rgba, bytes) and len(rgba) == 24 and rgba[:4] == bytes([255, 128, 0, 255])
    rgb = gl.glReadPixels(0, 0, 3, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    assert isinstance(rgb, bytes) and len(rgb) == 18  # PyOpenGL packs rows tightly
    assert gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT) == 1
    floats = gl.glReadPixels(0, 0, 3, 2, gl.GL_RGB, gl.GL_FLOAT)
    assert floats.shape == (3, 2, 3) and floats.dtype == np.float32  # (width, height, components)
    assert floats.reshape(-1, 3)[0].tolist() == pytest.approx([1.0, 128 / 255, 0.0])
    red = gl.glReadPixels(0, 0, 3, 2, gl.GL_RED, gl.GL_FLOAT)
    assert red.shape == (3, 2)
    array = gl.glReadPixels(0, 0, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, outputType=None)
    assert isinstance(array, np.ndarray) and array.shape == (2, 2, 4) and array.dtype == np.uint8
    out = np.zeros(16, dtype=np.uint8)
    assert gl.glReadPixels(0, 0, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, out) is out and out[0] == 255
    depth = gl.glReadPixels(0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT)
    assert depth.item() == 0xFFFFFFFF
    # bottom row first: draw into row 0 only
    quad(0, 0, 32, 1, color=(0, 0, 1))
    data = np.frombuffer(gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert tuple(data[:4]) == (0, 0, 255, 255)
    image = fixedgl.image()
    assert image.shape == (H, W, 4) and tuple(image[-1, 0]) == (0, 0, 255, 255)


def test_read_pixels_outside_the_window_reads_zero():
    gl.glClearColor(1, 1, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    data = np.frombuffer(gl.glReadPixels(-1, 0, 2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert data.tolist() == [0, 0, 0, 0, 255, 255, 255, 255]


def test_save_png(tmp_path):
    from PIL import Image

    gl.glClearColor(0, 1, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    fixedgl.save_png(tmp_path / "frame.png")
    assert Image.open(tmp_path / "frame.png").getpixel((0, 0)) == (0, 255, 0, 255)


def test_flush_and_finish_report_finished_frames():
    seen = []
    listener = lambda ctx, how: seen.append(how)  # noqa: E731
    frames.add_listener(listener)
    try:
        gl.glFlush()
        gl.glFinish()
    finally:
        frames.remove_listener(listener)
    assert seen == ["glFlush", "glFinish"]


# --- state: defaults, queries, attribute groups ------------------------------------------------------

def test_defaults():
    assert gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == gl.GL_LESS
    assert gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK) == 1
    assert gl.glGetFloatv(gl.GL_DEPTH_CLEAR_VALUE) == 1.0
    assert gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE).tolist() == [0, 0, 0, 0]
    assert (gl.glGetIntegerv(gl.GL_BLEND_SRC), gl.glGetIntegerv(gl.GL_BLEND_DST)) == (gl.GL_ONE, gl.GL_ZERO)
    assert gl.glGetIntegerv(gl.GL_SCISSOR_BOX).tolist() == [0, 0, W, H]
    assert gl.glGetFloatv(gl.GL_POINT_SIZE) == 1.0 and gl.glGetFloatv(gl.GL_LINE_WIDTH) == 1.0
    assert gl.glGetIntegerv(gl.GL_DEPTH_BITS) == 24 and gl.glGetIntegerv(gl.GL_RED_BITS) == 8
    assert gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT) == 4
    assert gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE) == 16384


def test_point_size_query_rounds_for_integers():
    gl.glPointSize(2.6)
    assert gl.glGetFloatv(gl.GL_POINT_SIZE) == pytest.approx(2.6) and gl.glGetIntegerv(gl.GL_POINT_SIZE) == 3


def test_attribute_groups_restore_raster_state():
    gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_SCISSOR_BIT | gl.GL_POINT_BIT
                    | gl.GL_LINE_BIT | gl.GL_TEXTURE_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
    gl.glClearColor(1, 1, 1, 1)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_GREATER)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(1, 2, 3, 4)
    gl.glPointSize(5)
    gl.glLineWidth(3)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 7)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    gl.glPopAttrib()
    assert not gl.glIsEnabled(gl.GL_BLEND) and gl.glGetIntegerv(gl.GL_BLEND_DST) == gl.GL_ZERO
    assert gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE).tolist() == [0, 0, 0, 0]
    assert not gl.glIsEnabled(gl.GL_DEPTH_TEST) and gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == gl.GL_LESS
    assert gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK) == 1
    assert not gl.glIsEnabled(gl.GL_SCISSOR_TEST)
    assert gl.glGetIntegerv(gl.GL_SCISSOR_BOX).tolist() == [0, 0, W, H]
    assert gl.glGetFloatv(gl.GL_POINT_SIZE) == 1.0 and gl.glGetFloatv(gl.GL_LINE_WIDTH) == 1.0
    assert not gl.glIsEnabled(gl.GL_TEXTURE_2D) and gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 0
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_MODULATE


def test_texture_bit_restores_parameters_of_the_bound_texture():
    gl.glBindTexture(gl.GL_TEXTURE_2D, 4)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP)
    gl.glPopAttrib()
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S) == gl.GL_REPEAT


# --- errors ----------------------------------------------------------------------------------------

BAD_CALLS = [
    ("glTexImage2D", (gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None),
     gl.GL_INVALID_ENUM),
    ("glTexImage2D", (gl.GL_TEXTURE_2D, 0, gl.GL_RGB, -2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None),
     gl.GL_INVALID_VALUE),
    ("glTexImage2D", (gl.GL_TEXTURE_2D, -1, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None),
     gl.GL_INVALID_VALUE),
    ("glTexImage2D", (gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None),
     gl.GL_INVALID_VALUE),
    ("glTexImage2D", (gl.GL_TEXTURE_2D, 0, 12345, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None),
     gl.GL_INVALID_VALUE),
    ("glTexImage2D", (gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, 12345, gl.GL_UNSIGNED_BYTE, None),
     gl.GL_INVALID_ENUM),
    ("glTexImage2D", (gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_DOUBLE, None),
     gl.GL_INVALID_ENUM),
    ("glTexSubImage2D", (gl.GL_TEXTURE_2D, 0, 0, 0, 1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"abc"),
     gl.GL_INVALID_OPERATION),
    ("glTexParameteri", (gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_REPEAT), gl.GL_INVALID_ENUM),
    ("glTexParameteri", (gl.GL_TEXTURE_2D, 12345, gl.GL_REPEAT), gl.GL_INVALID_ENUM),
    ("glTexParameteri", (12345, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR), gl.GL_INVALID_ENUM),
    ("glTexEnvi", (gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPEAT), gl.GL_INVALID_ENUM),
    ("glTexEnvi", (gl.GL_TEXTURE_2D, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE), gl.GL_INVALID_ENUM),
    ("glBindTexture", (gl.GL_LIGHT0, 1), gl.GL_INVALID_ENUM),
    ("glDepthFunc", (gl.GL_REPEAT,), gl.GL_INVALID_ENUM),
    ("glBlendFunc", (gl.GL_REPEAT, gl.GL_ONE), gl.GL_INVALID_ENUM),
    ("glClear", (0x10,), gl.GL_INVALID_VALUE),
    ("glScissor", (0, 0, -1, 2), gl.GL_INVALID_VALUE),
    ("glPointSize", (0.0,), gl.GL_INVALID_VALUE),
    ("glLineWidth", (-1.0,), gl.GL_INVALID_VALUE),
    ("glPixelStorei", (gl.GL_UNPACK_ALIGNMENT, 3), gl.GL_INVALID_VALUE),
    ("glPixelStorei", (gl.GL_LIGHT0, 1), gl.GL_INVALID_ENUM),
    ("glReadPixels", (0, 0, -1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), gl.GL_INVALID_VALUE),
    ("glReadPixels", (0, 0, 1, 1, gl.GL_LIGHT0, gl.GL_UNSIGNED_BYTE), gl.GL_INVALID_ENUM),
    ("glReadPixels", (0, 0, 1, 1, gl.GL_RGBA, gl.GL_LIGHT0), gl.GL_INVALID_ENUM),
]


@pytest.mark.parametrize("name, args, code", BAD_CALLS, ids=[f"{c[0]}-{i}" for i, c in enumerate(BAD_CALLS)])
def test_errors(name, args, code):
    assert gl_error(getattr(gl, name), *args) == code


def test_binding_a_texture_to_another_target_is_an_invalid_operation():
    gl.glBindTexture(gl.GL_TEXTURE_2D, 11)
    assert gl_error(gl.glBindTexture, gl.GL_TEXTURE_1D, 11) == gl.GL_INVALID_OPERATION
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_1D) == 0


def test_failed_calls_change_nothing():
    gl_error(gl.glDepthFunc, 0x1234)
    gl_error(gl.glPointSize, -2.0)
    assert gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == gl.GL_LESS and gl.glGetFloatv(gl.GL_POINT_SIZE) == 1.0


def test_raster_calls_inside_begin_end_are_invalid():
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    with pytest.raises(fixedgl.GLError) as raised:
        gl.glEnd()
    assert raised.value.err == gl.GL_INVALID_OPERATION


def test_display_lists_record_state_and_texture_images():
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, TEXELS)
    gl.glEndList()
    assert gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == gl.GL_LESS
    gl.glCallList(name)
    assert gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == gl.GL_ALWAYS
    assert 0 in fixedgl.current_context().textures.objects[3].levels

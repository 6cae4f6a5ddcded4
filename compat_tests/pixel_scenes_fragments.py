"""Pixel scenes of the fragment stages: fog, the stencil test and polygon offset, drawn by
fixedgl's rasterizer and compared with Mesa's frames (registered in
:data:`compat_tests.pixel_scenes.PIXEL_SCENES`, which imports this module last)."""

from __future__ import annotations

import numpy as np

from compat_tests.mesa import GLModule
from compat_tests.pixel_scenes import (
    checkerboard,
    clear,
    flat_quad,
    glu_of,
    light_setup,
    material,
    ortho,
    perspective,
    pixel_scene,
    texture,
)

# --- fog -----------------------------------------------------------------------------------------

FOG_COLOR = (0.6, 0.65, 0.7, 1.0)


def _fog(gl: GLModule, mode: str, **params: float) -> None:
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
    gl.glFogfv(gl.GL_FOG_COLOR, FOG_COLOR)
    for name, value in params.items():
        gl.glFogf(getattr(gl, f"GL_FOG_{name.upper()}"), value)


def _receding_scene(gl: GLModule) -> None:
    """A floor of colored tiles from z = -1 to z = -19, a tilted strip, lines and points at
    several depths, in perspective."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    perspective(gl, 50.0, 1.0, 1.0, 30.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_QUADS)
    for row in range(9):
        z0, z1 = -1.0 - 2.0 * row, -3.0 - 2.0 * row
        for column in range(4):
            x0 = -4.0 + 2.0 * column
            gl.glColor3f(0.9 if (row + column) % 2 else 0.2, 0.3 + 0.07 * row, 0.9 - 0.2 * column)
            gl.glVertex3f(x0, -1.5, z0)
            gl.glVertex3f(x0 + 2.0, -1.5, z0)
            gl.glVertex3f(x0 + 2.0, -1.5, z1)
            gl.glVertex3f(x0, -1.5, z1)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k in range(8):
        gl.glColor3f(1.0, 0.8 - 0.1 * k, 0.1 * k)
        gl.glVertex3f(-2.0 + 0.6 * k, 0.5, -2.0 - 2.5 * k)
        gl.glVertex3f(-2.0 + 0.6 * k, 1.5, -2.0 - 2.5 * k)
    gl.glEnd()
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(0.2, 1.0, 0.3)
    gl.glVertex3f(-3.0, 2.5, -2.0)
    gl.glVertex3f(3.0, 2.5, -18.0)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(6):
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glVertex3f(3.0, -0.5, -2.0 - 3.0 * k)
    gl.glEnd()


@pixel_scene()
def fog_linear(gl: GLModule) -> None:
    """GL_LINEAR fog from 3 to 15 (the eye distance), over polygons, a line and points."""
    _fog(gl, "GL_LINEAR", start=3.0, end=15.0)
    _receding_scene(gl)


@pixel_scene()
def fog_exp(gl: GLModule) -> None:
    """GL_EXP fog, density 0.15."""
    _fog(gl, "GL_EXP", density=0.15)
    _receding_scene(gl)


@pixel_scene()
def fog_exp2(gl: GLModule) -> None:
    """GL_EXP2 fog, density 0.1."""
    _fog(gl, "GL_EXP2", density=0.1)
    _receding_scene(gl)


@pixel_scene()
def fog_after_texture_and_lighting(gl: GLModule) -> None:
    """Fog applies after texturing and the color sum: a lit, textured (GL_MODULATE) floor with
    separate specular, and linear fog ending inside the floor (fully fogged far away)."""
    _fog(gl, "GL_LINEAR", start=1.0, end=12.0)
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    perspective(gl, 50.0, 1.0, 1.0, 30.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    light_setup(gl, (0.0, 4.0, 2.0, 0.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    material(gl, (0.9, 0.9, 0.9, 1.0), 20.0)
    texture(gl, checkerboard(8), "GL_RGB")
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 1.0, 0.0)
    for (s, t, x, z) in ((0, 0, -4, -1), (4, 0, 4, -1), (4, 8, 4, -16), (0, 8, -4, -16)):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, -1.5, z)
    gl.glEnd()


@pixel_scene()
def fog_coordinates(gl: GLModule) -> None:
    """GL_FOG_COORD_SRC = GL_FOG_COORD: quads fogged by the current fog coordinate (0, 2, 5, 9,
    and a negative one), whatever their depth; in each fog mode."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    ortho(gl)
    gl.glFogfv(gl.GL_FOG_COLOR, FOG_COLOR)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glEnable(gl.GL_FOG)
    for row, (mode, params) in enumerate((("GL_LINEAR", {"GL_FOG_START": 1.0, "GL_FOG_END": 8.0}),
                                          ("GL_EXP", {"GL_FOG_DENSITY": 0.3}),
                                          ("GL_EXP2", {"GL_FOG_DENSITY": 0.2}))):
        gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
        for name, value in params.items():
            gl.glFogf(getattr(gl, name), value)
        for column, coord in enumerate((0.0, 2.0, 5.0, 9.0, -3.0)):
            gl.glFogCoordf(coord)
            x, y = 4 + 24 * column, 8 + 40 * row
            flat_quad(gl, x, y, x + 20, y + 32, (0.9, 0.2, 0.1, 1.0))


@pixel_scene()
def fog_depth_through_the_eye_plane(gl: GLModule) -> None:
    """GL_FRAGMENT_DEPTH under an orthographic projection, on quads whose eye z goes from -6 to
    +6 across them (the fog distance is |z_eye|, taken per vertex or per fragment)."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 128, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glFogfv(gl.GL_FOG_COLOR, FOG_COLOR)
    gl.glEnable(gl.GL_FOG)
    for row, (mode, density) in enumerate((("GL_LINEAR", 0.0), ("GL_EXP", 0.3), ("GL_EXP2", 0.25))):
        gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
        gl.glFogf(gl.GL_FOG_DENSITY, density)
        gl.glFogf(gl.GL_FOG_START, 0.5)
        gl.glFogf(gl.GL_FOG_END, 7.0)
        y = 6 + 40 * row
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.2, 0.9, 0.3)
        for x, z in ((4, 6.0), (124, -6.0)):
            gl.glVertex3f(x, y, z)
        for x, z in ((124, -6.0), (4, 6.0)):
            gl.glVertex3f(x, y + 32, z)
        gl.glEnd()


# --- the stencil test ----------------------------------------------------------------------------

PALETTE = ((0.1, 0.1, 0.1), (0.9, 0.2, 0.2), (0.2, 0.9, 0.2), (0.2, 0.3, 0.9), (0.9, 0.9, 0.2),
           (0.9, 0.3, 0.9), (0.2, 0.9, 0.9), (1.0, 0.6, 0.2), (0.6, 0.4, 0.2))


def _show_stencil(gl: GLModule, values: tuple[int, ...] = tuple(range(9)) + (253, 254, 255)) -> None:
    """Paint each pixel by its stencil index: index ``values[k]`` in a color of its own (others stay)."""
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilMask(0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glColorMask(True, True, True, True)
    ortho(gl)
    for k, value in enumerate(values):
        gl.glStencilFunc(gl.GL_EQUAL, value, 0xFF)
        red, green, blue = PALETTE[k % len(PALETTE)]
        flat_quad(gl, 0, 0, 128, 128, (red, green, blue * (1.0 if k < len(PALETTE) else 0.5), 1.0))
    gl.glDisable(gl.GL_STENCIL_TEST)


def _clear_all(gl: GLModule, stencil: int = 0) -> None:
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClearStencil(stencil)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def _diamond(gl: GLModule, cx: float, cy: float, r: float) -> None:
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((cx, cy - r), (cx + r, cy), (cx, cy + r), (cx - r, cy)):
        gl.glVertex2f(x, y)
    gl.glEnd()


@pixel_scene()
def stencil_masked_quads(gl: GLModule) -> None:
    """A diamond drawn into the stencil buffer only (color mask off, GL_REPLACE 1), then striped
    quads drawn where the index is 1 (GL_EQUAL) and others where it is not (GL_NOTEQUAL)."""
    _clear_all(gl)
    ortho(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glColorMask(False, False, False, False)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    _diamond(gl, 64, 64, 50)
    gl.glColorMask(True, True, True, True)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    for k in range(8):
        gl.glStencilFunc(gl.GL_EQUAL if k % 2 else gl.GL_NOTEQUAL, 1, 0xFF)
        flat_quad(gl, 16 * k, 0, 16 * k + 16, 128, (*PALETTE[k + 1], 1.0))


@pixel_scene()
def stencil_counting_overlaps(gl: GLModule) -> None:
    """Overlapping diamonds counted in the stencil buffer with each operation, the counts shown
    as colors: GL_INCR and GL_INCR_WRAP from 0, GL_DECR and GL_DECR_WRAP from 2 (wrapping to 255),
    GL_INVERT, GL_ZERO, in four quarters (the scissor box) and a glStencilMask of 0x03."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ortho(gl)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    quarters = (("GL_INCR", 0, 0xFF, 0, 0), ("GL_INCR_WRAP", 254, 0xFF, 64, 0),
                ("GL_DECR", 2, 0xFF, 0, 64), ("GL_DECR_WRAP", 1, 0xFF, 64, 64))
    for op, start, mask, x, y in quarters:
        gl.glScissor(x, y, 64, 64)
        gl.glClearStencil(start)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilMask(mask)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, getattr(gl, op))
        gl.glColorMask(False, False, False, False)
        for cx, cy in ((24, 24), (40, 24), (32, 40), (32, 30)):
            _diamond(gl, x + cx, y + cy, 18)
        gl.glColorMask(True, True, True, True)
    gl.glScissor(0, 0, 128, 128)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glStencilMask(0x03)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INVERT)
    gl.glColorMask(False, False, False, False)
    _diamond(gl, 64, 64, 14)
    gl.glStencilMask(0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_ZERO)
    _diamond(gl, 64, 64, 5)
    _show_stencil(gl)


@pixel_scene()
def stencil_functions_and_masks(gl: GLModule) -> None:
    """Each stencil function against indices 0..7 in columns (drawn with GL_REPLACE), with a
    reference of 3 or 5 and value masks 0xFF and 0x06, one row per function."""
    _clear_all(gl)
    ortho(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glColorMask(False, False, False, False)
    for column in range(8):
        gl.glStencilFunc(gl.GL_ALWAYS, column, 0xFF)
        flat_quad(gl, 16 * column, 0, 16 * column + 16, 128, (1.0, 1.0, 1.0, 1.0))
    gl.glColorMask(True, True, True, True)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    functions = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL",
                 "GL_ALWAYS")
    for row, func in enumerate(functions):
        for half, (ref, mask) in enumerate(((3, 0xFF), (5, 0x06))):
            gl.glStencilFunc(getattr(gl, func), ref, mask)
            y = 16 * row + 8 * half
            flat_quad(gl, 0, y, 128, y + 8, (*PALETTE[row + 1], 1.0))


@pixel_scene()
def stencil_depth_fail_and_reflection(gl: GLModule) -> None:
    """A reflection, as the Red Book and NeHe do it: a floor marks the stencil buffer, the
    mirrored object is drawn only there, the floor blended over it, then the object; and the
    depth-fail operation (GL_INCR on zfail, GL_DECR on zpass) counting a sphere's hidden parts."""
    _clear_all(gl)
    perspective(gl, 45.0, 1.0, 1.0, 30.0)
    gl.glTranslatef(0.0, -0.8, -6.0)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    glu = glu_of(gl)
    quadric = glu.gluNewQuadric()
    gl.glEnable(gl.GL_DEPTH_TEST)

    def floor(rgba: tuple[float, ...]) -> None:
        gl.glColor4f(*rgba)
        gl.glBegin(gl.GL_QUADS)
        for x, z in ((-2, 2), (2, 2), (2, -2), (-2, -2)):
            gl.glVertex3f(x, 0.0, z)
        gl.glEnd()

    def ball(color: tuple[float, ...]) -> None:
        gl.glColor3f(*color)
        gl.glPushMatrix()
        gl.glTranslatef(0.0, 0.9, 0.0)
        glu.gluSphere(quadric, 0.7, 20, 14)
        gl.glPopMatrix()

    gl.glColorMask(False, False, False, False)
    gl.glDepthMask(False)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
    floor((1.0, 1.0, 1.0, 1.0))
    gl.glColorMask(True, True, True, True)
    gl.glDepthMask(True)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glPushMatrix()
    gl.glScalef(1.0, -1.0, 1.0)
    ball((0.3, 0.5, 0.9))
    gl.glPopMatrix()
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    floor((0.8, 0.8, 0.8, 0.6))
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_DECR)
    ball((0.9, 0.6, 0.2))
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glColorMask(False, False, False, False)
    gl.glPushMatrix()
    gl.glTranslatef(0.6, 0.0, 0.3)
    ball((0.0, 0.0, 0.0))  # hidden in part behind the first ball
    gl.glPopMatrix()
    gl.glColorMask(True, True, True, True)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    _show_stencil(gl, (2, 3, 255))
    gl.glDisable(gl.GL_BLEND)
    glu.gluDeleteQuadric(quadric)


@pixel_scene()
def stencil_two_sided(gl: GLModule) -> None:
    """glStencilFuncSeparate / glStencilOpSeparate / glStencilMaskSeparate: front faces increment,
    back faces decrement (wrapping) with a write mask of 0x0F, on a fan of triangles of both
    windings, filled and (back faces) in GL_LINE and GL_POINT modes, whose edges and vertices
    llvmpipe draws as front facing; then front-only and back-only tests."""
    _clear_all(gl, 4)
    ortho(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_KEEP, gl.GL_DECR_WRAP)
    gl.glStencilMaskSeparate(gl.GL_BACK, 0x0F)
    gl.glColorMask(False, False, False, False)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(6):
        x = 8 + 20 * k
        if k % 2:  # clockwise: back facing
            gl.glVertex2f(x, 10)
            gl.glVertex2f(x + 10, 60)
            gl.glVertex2f(x + 30, 10)
        else:
            gl.glVertex2f(x, 10)
            gl.glVertex2f(x + 30, 10)
            gl.glVertex2f(x + 10, 60)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(3):
        x = 10 + 40 * k
        gl.glVertex2f(x, 70)
        gl.glVertex2f(x + 10, 120)
        gl.glVertex2f(x + 30, 70)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in ((20, 100), (30, 124), (50, 100)):
        gl.glVertex2f(x + 50, y)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    gl.glColorMask(True, True, True, True)
    gl.glStencilMaskSeparate(gl.GL_BACK, 0xFF)
    _show_stencil(gl, (3, 4, 5, 6, 15, 14, 13, 12, 11, 0))
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_LESS, 4, 0xFF)  # front faces where 4 < index
    gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_GREATER, 4, 0xFF)  # back faces where 4 > index
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(0.0, 0.0, 0.5)
    gl.glRectf(0, 0, 128, 64)  # counter-clockwise: front
    gl.glColor3f(0.5, 0.0, 0.0)
    gl.glRectf(128, 0, 0, 64)  # clockwise: back


@pixel_scene()
def stencil_pixel_rectangles(gl: GLModule) -> None:
    """glDrawPixels and glBitmap fragments go through the stencil test (front facing) and its
    operations: an image drawn where a diamond marked the buffer, bitmaps that increment it."""
    _clear_all(gl)
    ortho(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glColorMask(False, False, False, False)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    _diamond(gl, 64, 64, 40)
    gl.glColorMask(True, True, True, True)
    gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_NEVER, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    rows, columns = np.indices((96, 96))
    image = np.stack([rows * 2, columns * 2, np.full((96, 96), 128)], axis=-1).astype(np.uint8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2i(16, 16)
    gl.glDrawPixels(96, 96, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_ALWAYS, 0, 0xFF)
    gl.glColor3f(1.0, 1.0, 1.0)
    glyph = bytes([0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF])
    for k in range(6):
        gl.glRasterPos2i(40 + 6 * k, 40 + 6 * k)
        gl.glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, glyph)
    _show_stencil(gl, (2, 3))


# --- polygon offset ------------------------------------------------------------------------------

@pixel_scene()
def polygon_offset_outlines(gl: GLModule) -> None:
    """The Red Book's polyoff: a lit sphere filled with GL_POLYGON_OFFSET_FILL pushed back, its
    wireframe (GL_LINE mode) drawn over it without z-fighting; beside it, a tilted quad's outline
    drawn with GL_POLYGON_OFFSET_LINE pulled forward, and its vertices with GL_POLYGON_OFFSET_POINT."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    perspective(gl, 40.0, 1.0, 1.0, 20.0)
    glu = glu_of(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glTranslatef(-0.9, 0.0, -6.0)
    gl.glRotatef(30.0, 1.0, 0.0, 0.0)
    quadric = glu.gluNewQuadric()
    light_setup(gl)
    material(gl, (0.8, 0.3, 0.2, 1.0))
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(1.0, 1.0)
    glu.gluSphere(quadric, 1.0, 16, 10)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    glu.gluSphere(quadric, 1.0, 16, 10)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    glu.gluDeleteQuadric(quadric)
    gl.glLoadIdentity()
    gl.glTranslatef(1.3, 0.0, -6.0)
    gl.glRotatef(60.0, 0.0, 1.0, 0.0)
    corners = ((-0.6, -1.0, 0.0), (0.6, -1.0, 0.0), (0.6, 1.0, 0.0), (-0.6, 1.0, 0.0))

    def quad() -> None:
        gl.glBegin(gl.GL_QUADS)
        for corner in corners:
            gl.glVertex3f(*corner)
        gl.glEnd()

    gl.glColor3f(0.2, 0.4, 0.8)
    quad()
    gl.glPolygonOffset(-1.0, -2.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    quad()
    gl.glDisable(gl.GL_POLYGON_OFFSET_LINE)
    gl.glEnable(gl.GL_POLYGON_OFFSET_POINT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(5.0)
    gl.glColor3f(1.0, 0.2, 1.0)
    quad()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)


@pixel_scene()
def fog_and_pixel_rectangles(gl: GLModule) -> None:
    """With fog enabled, glDrawPixels and glBitmap fragments are not fogged by Mesa (llvmpipe
    draws them with its own fragment shaders), though a quad at the same depth is."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 128, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    _fog(gl, "GL_LINEAR", start=0.0, end=8.0)
    gl.glTranslatef(0.0, 0.0, -4.0)
    flat_quad(gl, 4, 4, 60, 60, (0.9, 0.2, 0.1, 1.0))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2i(68, 4)
    image = np.full((56, 56, 3), (230, 51, 26), dtype=np.uint8)
    gl.glDrawPixels(56, 56, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glColor3f(0.9, 0.2, 0.1)
    gl.glRasterPos2i(4, 70)
    gl.glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, bytes([0xFF] * 8))


@pixel_scene()
def fog_coordinates_per_vertex(gl: GLModule) -> None:
    """glFogCoord between vertices and the fog coordinate array: the coordinate is interpolated
    across each primitive (quads from -6 to +6: Mesa takes |c| per vertex), smooth-shaded
    triangles with a coordinate per vertex (drawn from a display list), lines and points from the
    array."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    ortho(gl)
    gl.glFogfv(gl.GL_FOG_COLOR, FOG_COLOR)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 0.0)
    gl.glFogf(gl.GL_FOG_END, 8.0)
    gl.glColor3f(0.9, 0.2, 0.1)
    gl.glBegin(gl.GL_QUADS)
    for x, y, c in ((4, 4, -6.0), (124, 4, 6.0), (124, 30, 6.0), (4, 30, -6.0)):
        gl.glFogCoordf(c)
        gl.glVertex2f(x, y)
    gl.glEnd()
    triangles = gl.glGenLists(1)
    gl.glNewList(triangles, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y, c in ((4, 36, 0.0), (60, 36, 8.0), (30, 76, 3.0),
                    (64, 36, 1.0), (124, 36, 7.0), (94, 76, 10.0)):
        gl.glFogCoordf(c)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEndList()
    gl.glFogCoordf(0.0)
    gl.glCallList(triangles)
    vertices = np.array([[4, 84], [124, 100], [4, 110], [124, 124]], dtype=np.float32)
    coords = np.array([0.0, 8.0, 8.0, 0.0], dtype=np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, vertices)
    gl.glFogCoordPointer(gl.GL_FLOAT, 0, coords)
    gl.glLineWidth(3.0)
    gl.glDrawArrays(gl.GL_LINES, 0, 4)
    gl.glPointSize(6.0)
    gl.glDrawArrays(gl.GL_POINTS, 0, 4)
    gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@pixel_scene()
def fragment_stages_from_a_display_list(gl: GLModule) -> None:
    """Fog, stencil and polygon offset state set inside a compiled display list takes effect when
    the list is called, not when it is compiled: the list marks the stencil buffer, sets fog and
    an offset, and draws; the frame is drawn after glCallList with the state the list left."""
    _clear_all(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 128, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    scene_list = gl.glGenLists(1)
    gl.glNewList(scene_list, gl.GL_COMPILE)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_REPLACE, gl.GL_REPLACE)  # marked behind the first quad too
    gl.glColorMask(False, False, False, False)
    _diamond(gl, 64, 64, 50)
    gl.glColorMask(True, True, True, True)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 0.0)
    gl.glFogf(gl.GL_FOG_END, 10.0)
    gl.glFogfv(gl.GL_FOG_COLOR, FOG_COLOR)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(0.0, -2500000.0)  # window z moved by -0.298
    gl.glEndList()
    gl.glEnable(gl.GL_DEPTH_TEST)
    flat_quad(gl, 0, 0, 128, 128, (0.2, 0.2, 0.9, 1.0))  # compiling changed nothing: drawn everywhere
    gl.glCallList(scene_list)
    gl.glTranslatef(0.0, 0.0, -5.0)  # window z 0.75, behind the first quad's 0.5 but for the offset
    flat_quad(gl, 0, 0, 128, 128, (0.9, 0.2, 0.1, 1.0))  # inside the diamond, fogged halfway


# --- polygon stipple -------------------------------------------------------------------------------

# The Red Book's fly and a half-tone, as 128 bytes each (rows bottom first, most significant bit left).
FLY = bytes([0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x80, 0x01, 0xC0, 0x06, 0xC0, 0x03, 0x60,
             0x04, 0x60, 0x06, 0x20, 0x04, 0x30, 0x0C, 0x20, 0x04, 0x18, 0x18, 0x20, 0x04, 0x0C, 0x30, 0x20,
             0x04, 0x06, 0x60, 0x20, 0x44, 0x03, 0xC0, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
             0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
             0x66, 0x01, 0x80, 0x66, 0x33, 0x01, 0x80, 0xCC, 0x19, 0x81, 0x81, 0x98, 0x0C, 0xC1, 0x83, 0x30,
             0x07, 0xE1, 0x87, 0xE0, 0x03, 0x3F, 0xFC, 0xC0, 0x03, 0x31, 0x8C, 0xC0, 0x03, 0x33, 0xCC, 0xC0,
             0x06, 0x64, 0x26, 0x60, 0x0C, 0xCC, 0x33, 0x30, 0x18, 0xCC, 0x33, 0x18, 0x10, 0xC4, 0x23, 0x08,
             0x10, 0x63, 0xC6, 0x08, 0x10, 0x30, 0x0C, 0x08, 0x10, 0x18, 0x18, 0x08, 0x10, 0x00, 0x00, 0x08])
HALFTONE = bytes([0xAA, 0xAA, 0xAA, 0xAA, 0x55, 0x55, 0x55, 0x55] * 16)


@pixel_scene()
def polygon_stipple(gl: GLModule) -> None:
    """Stippled filled polygons (two patterns, one from a display list, one lit and smooth), a
    plain one, and a stippled polygon in GL_LINE mode (its edges are lines: not stippled)."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    ortho(gl)
    flat_quad(gl, 4, 4, 60, 60, (1.0, 1.0, 1.0, 1.0))
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(FLY)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.2, 0.2)
    gl.glVertex2f(66, 3)
    gl.glColor3f(0.2, 1.0, 0.2)
    gl.glVertex2f(125, 10)
    gl.glColor3f(0.2, 0.2, 1.0)
    gl.glVertex2f(90, 61)
    gl.glEnd()
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glPolygonStipple(HALFTONE)
    gl.glEndList()
    gl.glCallList(1)
    flat_quad(gl, 5, 66, 61, 124, (0.3, 0.8, 1.0, 1.0))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    flat_quad(gl, 70, 70, 120, 120, (1.0, 1.0, 0.0, 1.0))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    flat_quad(gl, 80, 80, 110, 110, (1.0, 0.5, 0.0, 1.0))


# --- line stipple ----------------------------------------------------------------------------------

@pixel_scene()
def line_stipple(gl: GLModule) -> None:
    """Stippled lines: patterns and repeat factors, GL_LINES (each restarts the pattern), a strip
    and a loop (they carry it on), a wide line, smooth colors, and a polygon in GL_LINE mode."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    ortho(gl)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    for k, (factor, pattern) in enumerate(((1, 0x0101), (1, 0x00FF), (2, 0x1C47), (3, 0xAAAA))):
        gl.glLineStipple(factor, pattern)
        gl.glBegin(gl.GL_LINES)
        gl.glColor3f(1.0, 0.3 * k, 0.2)
        gl.glVertex2f(4.5, 6.5 + 8 * k)
        gl.glColor3f(0.2, 0.5, 1.0)
        gl.glVertex2f(120.5, 10.5 + 9 * k)
        gl.glVertex2f(8.0 + 3 * k, 45.0)
        gl.glVertex2f(30.0 + 5 * k, 120.0)
        gl.glEnd()
    gl.glLineStipple(1, 0x0F0F)
    gl.glBegin(gl.GL_LINE_STRIP)
    for x, y in ((50, 50), (70, 58), (62, 80), (90, 90), (120, 60)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glLineWidth(3.0)
    gl.glLineStipple(2, 0x3F07)
    gl.glBegin(gl.GL_LINE_LOOP)
    for x, y in ((60, 100), (120, 100), (110, 124), (70, 120)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glLineStipple(1, 0x5555)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    flat_quad(gl, 80, 66, 124, 94, (1.0, 1.0, 0.0, 1.0))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)

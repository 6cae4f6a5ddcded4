"""Pixel scenes of the fragment stages: fog, the stencil test and polygon offset, drawn by
fixedgl's rasterizer and compared with Mesa's frames (registered in
:data:`compat_tests.pixel_scenes.PIXEL_SCENES`, which imports this module last)."""

from __future__ import annotations

from compat_tests.mesa import GLModule
from compat_tests.pixel_scenes import (
    checkerboard,
    clear,
    flat_quad,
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

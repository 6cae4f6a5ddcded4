"""Scenes drawn into the framebuffer and read back with glReadPixels, for Mesa and fixedgl.

Each scene draws with the ``gl`` module it is given (``OpenGL.GL`` on OSMesa/llvmpipe, or
``fixedgl.GL``) and returns ``{"width", "height", "rgba"}``: the frame as base64 RGBA bytes,
bottom row first. :func:`compare_frames` is the comparison: edges may differ by a pixel and
colors by rounding, so it asks that at least :data:`MIN_AGREEMENT` of the pixels agree within
:data:`CHANNEL_TOLERANCE` in every channel, and reports the mean absolute difference. On a
failure it writes a diff image (a PNG under the temporary directory) and names it.

Like every scene module, this one imports neither ``OpenGL`` nor ``fixedgl`` at module level.
"""

from __future__ import annotations

import base64
import math
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, Scene, add_scene

CHANNEL_TOLERANCE = 3  # of 255, per channel
MIN_AGREEMENT = 0.99  # share of pixels within the tolerance
SIZE = 128

PIXEL_SCENES: list[Scene] = []


def glu_of(gl: GLModule) -> Any:
    """The GLU module that goes with ``gl``: fixedgl.GLU for fixedgl, else PyOpenGL's OpenGL.GLU."""
    if gl.__name__.startswith("fixedgl"):
        import fixedgl.GLU as glu
    else:
        from OpenGL import GLU as glu
    return glu


def frame(gl: GLModule, width: int, height: int) -> dict[str, Any]:
    data = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    if not isinstance(data, bytes):
        data = np.asarray(data, dtype=np.uint8).tobytes()
    return {"width": width, "height": height, "rgba": base64.b64encode(data).decode("ascii")}


def decode(value: dict[str, Any]) -> np.ndarray:
    """A scene's frame as (height, width, 4) uint8, top row first."""
    rgba = np.frombuffer(base64.b64decode(value["rgba"]), dtype=np.uint8)
    return rgba.reshape(value["height"], value["width"], 4)[::-1]


def agreement(mesa: np.ndarray, fixed: np.ndarray) -> tuple[float, float, int]:
    """(share of pixels within the tolerance, mean absolute difference per channel, worst channel
    difference)."""
    diff = np.abs(mesa.astype(np.int16) - fixed.astype(np.int16))
    within = (diff <= CHANNEL_TOLERANCE).all(axis=-1)
    return float(within.mean()), float(diff.mean()), int(diff.max())


def write_diff(name: str, mesa: np.ndarray, fixed: np.ndarray) -> Path:
    """Mesa | fixedgl | the difference (magnified x8, pixels outside the tolerance in red)."""
    from PIL import Image

    diff = np.abs(mesa.astype(np.int16) - fixed.astype(np.int16))
    shown = np.clip(diff[..., :3] * 8, 0, 255).astype(np.uint8)
    shown[(diff > CHANNEL_TOLERANCE).any(axis=-1)] = (255, 0, 0)
    opaque = np.full(mesa.shape[:2] + (1,), 255, dtype=np.uint8)
    row = np.concatenate([np.concatenate([mesa[..., :3], opaque], -1),
                          np.concatenate([fixed[..., :3], opaque], -1),
                          np.concatenate([shown, opaque], -1)], axis=1)
    directory = Path(tempfile.gettempdir()) / "fixedgl-pixel-diffs"
    directory.mkdir(exist_ok=True)
    path = directory / f"{name}.png"
    Image.fromarray(row).save(path)
    return path


def compare_frames(name: str) -> Any:
    def compare(mesa: Any, fixed: Any) -> list[str]:
        if (mesa["width"], mesa["height"]) != (fixed["width"], fixed["height"]):
            return [f"frame sizes differ: Mesa {mesa['width']}x{mesa['height']}, "
                    f"fixedgl {fixed['width']}x{fixed['height']}"]
        a, b = decode(mesa), decode(fixed)
        share, mean, worst = agreement(a, b)
        if share >= MIN_AGREEMENT:
            return []
        path = write_diff(name, a, b)
        return [f"{share:.2%} of pixels within {CHANNEL_TOLERANCE}/255 (need {MIN_AGREEMENT:.0%}); "
                f"mean absolute difference {mean:.3f}, worst {worst}; diff image: {path}"]

    return compare


def pixel_scene(width: int = SIZE, height: int = SIZE) -> Any:
    """Register ``draw(gl)`` as a pixel scene: it draws, the harness reads the frame back."""

    def register(draw: Any) -> Any:
        name = f"px_{draw.__name__}"

        def scene(gl: GLModule) -> dict[str, Any]:
            draw(gl)
            gl.glFinish()
            return frame(gl, width, height)

        scene.__name__ = name
        scene.__module__ = __name__
        globals()[name] = scene
        PIXEL_SCENES.append(add_scene(name, scene, width=width, height=height, compare=compare_frames(name)))
        return draw

    return register


# --- helpers -------------------------------------------------------------------------------------

def perspective(gl: GLModule, fovy: float = 40.0, aspect: float = 1.0, near: float = 1.0,
                far: float = 20.0) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu_of(gl).gluPerspective(fovy, aspect, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def ortho(gl: GLModule, width: float = SIZE, height: float = SIZE) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def clear(gl: GLModule, rgba: tuple[float, float, float, float] = (0.1, 0.1, 0.15, 1.0)) -> None:
    gl.glClearColor(*rgba)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def light_setup(gl: GLModule, position: tuple[float, ...] = (2.0, 3.0, 4.0, 0.0)) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, position)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.15, 0.15, 0.15, 1.0))


def material(gl: GLModule, diffuse: tuple[float, ...], shininess: float = 40.0,
             face: str = "GL_FRONT_AND_BACK") -> None:
    side = getattr(gl, face)
    gl.glMaterialfv(side, gl.GL_AMBIENT_AND_DIFFUSE, diffuse)
    gl.glMaterialfv(side, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(side, gl.GL_SHININESS, shininess)


def checkerboard(size: int = 8, colors: tuple[tuple[int, ...], ...] = ((230, 40, 40), (40, 60, 220)),
                 channels: int = 3) -> np.ndarray:
    """A (size, size, channels) uint8 checkerboard, 1-texel squares."""
    i, j = np.indices((size, size))
    image = np.where(((i + j) % 2 == 0)[..., None], np.array(colors[0][:channels]),
                     np.array(colors[1][:channels]))
    return image.astype(np.uint8)


def texture(gl: GLModule, image: np.ndarray, fmt: str, filt: str = "GL_NEAREST",
            wrap: str = "GL_REPEAT", min_filter: str | None = None) -> int:
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter or filt))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, filt))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, getattr(gl, wrap))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, getattr(gl, wrap))
    height, width = image.shape[:2]
    dtype = "GL_FLOAT" if image.dtype.kind == "f" else "GL_UNSIGNED_BYTE"
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, fmt), width, height, 0, getattr(gl, fmt),
                    getattr(gl, dtype), image)
    return int(name)


def textured_quad(gl: GLModule, corners: list[tuple[float, ...]], st: list[tuple[float, float]],
                  colors: list[tuple[float, ...]] | None = None) -> None:
    gl.glBegin(gl.GL_QUADS)
    for k, (corner, coord) in enumerate(zip(corners, st)):
        if colors is not None:
            gl.glColor4f(*colors[k])
        gl.glTexCoord2f(*coord)
        gl.glVertex3f(*corner)
    gl.glEnd()


# --- scenes --------------------------------------------------------------------------------------

@pixel_scene(192, 192)
def lit_sphere(gl: GLModule) -> None:
    """gluSphere, one directional light with specular, perspective, depth test, smooth shading."""
    clear(gl)
    perspective(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    light_setup(gl)
    material(gl, (0.8, 0.3, 0.2, 1.0))
    gl.glTranslatef(0.0, 0.0, -6.0)
    glu = glu_of(gl)
    quadric = glu.gluNewQuadric()
    glu.gluSphere(quadric, 1.6, 40, 24)
    glu.gluDeleteQuadric(quadric)


@pixel_scene(192, 192)
def lit_spheres_overlapping(gl: GLModule) -> None:
    """Two interpenetrating spheres and a local light with attenuation: the depth test decides."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    perspective(gl, 45.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    light_setup(gl, (1.0, 2.0, 1.0, 1.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.1)
    gl.glEnable(gl.GL_NORMALIZE)
    glu = glu_of(gl)
    quadric = glu.gluNewQuadric()
    for offset, color in ((-0.6, (0.2, 0.7, 0.3, 1.0)), (0.6, (0.3, 0.4, 0.9, 1.0))):
        gl.glPushMatrix()
        gl.glTranslatef(offset, 0.1 * offset, -5.0 + offset)
        material(gl, color, 20.0)
        glu.gluSphere(quadric, 1.0, 32, 16)
        gl.glPopMatrix()
    glu.gluDeleteQuadric(quadric)


@pixel_scene()
def depth_tested_triangles(gl: GLModule) -> None:
    """Three mutually interpenetrating triangles (every one in front somewhere), GL_LESS."""
    clear(gl)
    ortho(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    for k, color in enumerate(((1.0, 0.2, 0.2), (0.2, 1.0, 0.2), (0.3, 0.3, 1.0))):
        angle = 2 * math.pi * k / 3
        gl.glColor3f(*color)
        for j in range(3):
            a = angle + 2 * math.pi * j / 3
            z = 0.9 if j == 0 else -0.9
            gl.glVertex3f(64 + 60 * math.cos(a), 64 + 60 * math.sin(a), z)
    gl.glEnd()


@pixel_scene()
def depth_functions(gl: GLModule) -> None:
    """Quads at several depths under GL_GREATER (cleared to 0), GL_LEQUAL, GL_EQUAL, GL_ALWAYS and
    a read-only depth buffer."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClearDepth(0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glClearDepth(1.0)
    ortho(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)

    def quad(x0: float, y0: float, x1: float, y1: float, z: float, color: tuple[float, ...]) -> None:
        gl.glColor3f(*color)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            gl.glVertex3f(x, y, z)
        gl.glEnd()

    gl.glDepthFunc(gl.GL_GREATER)
    quad(8, 8, 80, 80, 0.2, (0.8, 0.2, 0.2))
    quad(40, 40, 120, 120, -0.2, (0.2, 0.8, 0.2))  # nearer: fails GREATER where red was drawn
    gl.glDepthFunc(gl.GL_LEQUAL)
    quad(30, 60, 100, 90, -0.2, (0.2, 0.2, 0.9))  # equal depth to green: passes LEQUAL
    gl.glDepthFunc(gl.GL_EQUAL)
    quad(0, 0, 128, 20, 0.2, (0.9, 0.9, 0.1))  # only where red's depth is
    gl.glDepthMask(gl.GL_FALSE)
    gl.glDepthFunc(gl.GL_ALWAYS)
    quad(100, 0, 128, 128, 0.9, (0.9, 0.5, 0.1))
    gl.glDepthMask(gl.GL_TRUE)
    gl.glDepthFunc(gl.GL_LESS)
    quad(90, 10, 128, 60, 0.5, (0.6, 0.1, 0.8))  # the ALWAYS quad did not write depth


@pixel_scene()
def textured_quad_nearest(gl: GLModule) -> None:
    """An 8x8 RGB checkerboard, GL_NEAREST, GL_MODULATE with per-vertex colors, tilted in
    perspective (perspective-correct texture coordinates)."""
    clear(gl)
    perspective(gl, 50.0)
    gl.glEnable(gl.GL_TEXTURE_2D)
    texture(gl, checkerboard(8), "GL_RGB", "GL_NEAREST")
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glTranslatef(0.0, -0.3, -4.0)
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    textured_quad(gl, [(-1.5, -1.5, 0), (1.5, -1.5, 0), (1.5, 1.5, 0), (-1.5, 1.5, 0)],
                  [(0, 0), (2, 0), (2, 2), (0, 2)],
                  [(1, 1, 1, 1), (1, 1, 0.5, 1), (0.6, 1, 1, 1), (1, 0.7, 1, 1)])


@pixel_scene()
def textured_quad_linear(gl: GLModule) -> None:
    """A 4x4 RGBA texture magnified with GL_LINEAR and GL_REPEAT, GL_REPLACE, rotated."""
    clear(gl)
    ortho(gl)
    rng = np.random.default_rng(7)
    gl.glEnable(gl.GL_TEXTURE_2D)
    texture(gl, rng.integers(0, 256, (4, 4, 4)).astype(np.uint8), "GL_RGBA", "GL_LINEAR")
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTranslatef(64, 64, 0)
    gl.glRotatef(20.0, 0, 0, 1)
    textured_quad(gl, [(-50, -50, 0), (50, -50, 0), (50, 50, 0), (-50, 50, 0)],
                  [(-0.25, -0.25), (1.5, -0.25), (1.5, 1.5), (-0.25, 1.5)])


@pixel_scene()
def texture_formats_and_wraps(gl: GLModule) -> None:
    """GL_LUMINANCE with GL_MODULATE and GL_CLAMP_TO_EDGE, GL_RGBA with GL_DECAL and GL_CLAMP
    (linear: half the border at the edges), float data."""
    clear(gl, (0.3, 0.3, 0.3, 1.0))
    ortho(gl)
    gl.glEnable(gl.GL_TEXTURE_2D)
    ramp = np.linspace(0.0, 1.0, 16, dtype=np.float32).reshape(4, 4)
    texture(gl, ramp, "GL_LUMINANCE", "GL_LINEAR", "GL_CLAMP_TO_EDGE")
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    textured_quad(gl, [(4, 4, 0), (60, 4, 0), (60, 124, 0), (4, 124, 0)],
                  [(-0.5, -0.5), (1.5, -0.5), (1.5, 1.5), (-0.5, 1.5)],
                  [(1, 0.5, 0.2, 1)] * 4)
    rgba = checkerboard(4, ((255, 255, 0, 255), (0, 200, 255, 90)), channels=4)
    texture(gl, rgba, "GL_RGBA", "GL_LINEAR", "GL_CLAMP")
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    textured_quad(gl, [(68, 4, 0), (124, 4, 0), (124, 124, 0), (68, 124, 0)],
                  [(-0.25, -0.25), (1.25, -0.25), (1.25, 1.25), (-0.25, 1.25)],
                  [(0.9, 0.1, 0.4, 1)] * 4)


@pixel_scene()
def flat_and_smooth_strips(gl: GLModule) -> None:
    """The same colored triangle strip with GL_SMOOTH (top) and GL_FLAT (bottom), and a fan."""
    clear(gl)
    ortho(gl)
    colors = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (0.5, 0.2, 0.1)]
    for shade, y0 in (("GL_SMOOTH", 70), ("GL_FLAT", 10)):
        gl.glShadeModel(getattr(gl, shade))
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k, color in enumerate(colors):
            gl.glColor3f(*color)
            gl.glVertex2f(6 + 16.5 * k, y0 + (45 if k % 2 else 0))
        gl.glEnd()
    gl.glShadeModel(gl.GL_SMOOTH)


@pixel_scene()
def points_of_sizes(gl: GLModule) -> None:
    """Points of size 1, 3 and 4 (and 2) at integer, half-integer and random positions."""
    clear(gl)
    ortho(gl)
    rng = np.random.default_rng(3)
    for size, row in ((1, 8), (2, 40), (3, 72), (4, 104)):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for k in range(14):
            gl.glColor3f(0.3 + 0.05 * k, 1.0 - 0.06 * k, 0.5)
            x = 6 + 8.5 * k + (rng.uniform(-1, 1) if k % 3 == 2 else 0.0)
            y = row + (0.5 if k % 3 == 1 else 0.0) + (rng.uniform(-2, 2) if k % 3 == 2 else 0.0)
            gl.glVertex2f(x, y)
        gl.glEnd()


@pixel_scene()
def lines_of_widths(gl: GLModule) -> None:
    """Line strips, loops and segments of width 1 and 2 in every direction, smooth colors."""
    clear(gl)
    ortho(gl)
    rng = np.random.default_rng(5)
    for width, (cx, cy) in ((1, (34, 34)), (2, (94, 34)), (1, (34, 94)), (2, (94, 94))):
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        for k in range(16):
            a = 2 * math.pi * k / 16 + 0.1
            gl.glColor3f(1.0, 0.2 + 0.05 * k, 0.2)
            gl.glVertex2f(cx + 4 * math.cos(a), cy + 4 * math.sin(a))
            gl.glColor3f(0.2, 0.4, 1.0)
            gl.glVertex2f(cx + 26 * math.cos(a), cy + 26 * math.sin(a))
        gl.glEnd()
    gl.glLineWidth(1)
    gl.glBegin(gl.GL_LINE_LOOP)
    for _ in range(6):
        gl.glColor3f(*rng.uniform(0.3, 1.0, 3))
        gl.glVertex2f(*rng.uniform(2, 126, 2))
    gl.glEnd()


@pixel_scene()
def blending(gl: GLModule) -> None:
    """Alpha blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) of overlapping translucent quads, then
    additive blending (ONE, ONE) and GL_DST_COLOR, GL_ZERO."""
    clear(gl, (0.2, 0.2, 0.2, 1.0))
    ortho(gl)
    gl.glEnable(gl.GL_BLEND)

    def quad(x0: float, y0: float, x1: float, y1: float, rgba: tuple[float, ...]) -> None:
        gl.glColor4f(*rgba)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            gl.glVertex2f(x, y)
        gl.glEnd()

    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    quad(10, 10, 80, 80, (1.0, 0.0, 0.0, 0.6))
    quad(40, 40, 110, 110, (0.0, 0.0, 1.0, 0.4))
    quad(25, 60, 95, 100, (0.0, 1.0, 0.0, 0.3))
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    quad(60, 5, 120, 35, (0.3, 0.3, 0.1, 1.0))
    gl.glBlendFunc(gl.GL_DST_COLOR, gl.GL_ZERO)
    quad(5, 90, 50, 125, (0.5, 1.0, 0.5, 1.0))


@pixel_scene()
def scissor(gl: GLModule) -> None:
    """glScissor limits glClear and drawing; a color mask keeps green out of the last quad."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    ortho(gl)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(16, 24, 80, 64)
    gl.glClearColor(0.2, 0.3, 0.8, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glScissor(40, 8, 70, 100)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0.8, 0)
    gl.glVertex2f(0, 0)
    gl.glColor3f(1, 0, 0.5)
    gl.glVertex2f(128, 20)
    gl.glColor3f(0, 1, 0.5)
    gl.glVertex2f(60, 128)
    gl.glEnd()
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glColor3f(0.9, 0.9, 0.9)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((90, 90), (126, 90), (126, 126), (90, 126)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)


@pixel_scene(160, 160)
def two_sided_separate_specular(gl: GLModule) -> None:
    """An open, textured cylinder seen from above: front and back faces lit with different
    materials (two-sided lighting), specular in the secondary color, added after texturing."""
    clear(gl)
    perspective(gl, 45.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    light_setup(gl, (-1.0, 0.5, 1.0, 0.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    material(gl, (0.9, 0.9, 0.9, 1.0), 8.0, "GL_FRONT")
    material(gl, (0.9, 0.5, 0.1, 1.0), 4.0, "GL_BACK")
    gl.glEnable(gl.GL_TEXTURE_2D)
    texture(gl, checkerboard(8, ((60, 60, 200), (230, 230, 230))), "GL_RGB", "GL_NEAREST")
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glTranslatef(0.0, 0.0, -6.0)
    gl.glRotatef(-55.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.0, 0.0, -1.0)
    glu = glu_of(gl)
    quadric = glu.gluNewQuadric()
    glu.gluQuadricTexture(quadric, gl.GL_TRUE)
    glu.gluCylinder(quadric, 1.2, 1.0, 2.0, 32, 4)
    glu.gluDeleteQuadric(quadric)


@pixel_scene(160, 120)
def perspective_floor(gl: GLModule) -> None:
    """A long checkerboard floor in perspective (4:3 viewport), GL_NEAREST magnification, colors
    interpolated perspective-correctly across it, fading with glFrustum depth."""
    clear(gl, (0.5, 0.7, 0.9, 1.0))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    texture(gl, checkerboard(2, ((250, 250, 250), (40, 40, 40))), "GL_RGB", "GL_NEAREST")
    textured_quad(gl, [(-4, -1.5, -1.5), (4, -1.5, -1.5), (4, -1.5, -30), (-4, -1.5, -30)],
                  [(0, 0), (4, 0), (4, 28), (0, 28)],
                  [(1, 0.3, 0.3, 1), (0.3, 1, 0.3, 1), (0.3, 0.3, 1, 1), (1, 1, 0.3, 1)])


@pixel_scene()
def mipmapped_floor(gl: GLModule) -> None:
    """A floor receding to the horizon with a GL_GENERATE_MIPMAP texture and
    GL_LINEAR_MIPMAP_NEAREST: the level of detail picks coarser levels with distance."""
    clear(gl, (0.5, 0.7, 0.9, 1.0))
    perspective(gl, 50.0, 1.0, 0.5, 60.0)
    gl.glEnable(gl.GL_TEXTURE_2D)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    image = checkerboard(16, ((255, 230, 40), (30, 90, 200)))
    image = np.repeat(np.repeat(image, 4, axis=0), 4, axis=1)  # 64x64, 4-texel squares
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 64, 64, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    textured_quad(gl, [(-6, -1, -1), (6, -1, -1), (6, -1, -50), (-6, -1, -50)],
                  [(0, 0), (3, 0), (3, 12), (0, 12)])


@pixel_scene()
def polygon_edges_shared(gl: GLModule) -> None:
    """A fan of thin triangles around one vertex and a grid of quads, blended with ONE, ONE so
    that a pixel drawn twice (or missed) on a shared edge shows."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    ortho(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(0.25, 0.25, 0.25)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glVertex2f(40.3, 40.7)
    for k in range(25):
        a = 2 * math.pi * k / 24
        gl.glVertex2f(40.3 + 36 * math.cos(a), 40.7 + 36 * math.sin(a))
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for i in range(6):
        for j in range(6):
            x, y = 80 + 7.5 * i, 80 + 7.25 * j
            for dx, dy in ((0, 0), (7.5, 0), (7.5, 7.25), (0, 7.25)):
                gl.glVertex2f(x + dx, y + dy)
    gl.glEnd()


@pixel_scene()
def alpha_test(gl: GLModule) -> None:
    """A linearly filtered RGBA texture whose alpha ramps across, cut by GL_ALPHA_TEST
    (GL_GEQUAL 0.5), over a smooth-shaded background."""
    clear(gl)
    ortho(gl)
    gl.glBegin(gl.GL_POLYGON)
    for (x, y), color in zip(((0, 0), (128, 0), (128, 128), (0, 128)),
                             ((0.2, 0.2, 0.6), (0.6, 0.2, 0.2), (0.2, 0.6, 0.2), (0.5, 0.5, 0.5))):
        gl.glColor3f(*color)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GEQUAL, 0.5)
    gl.glEnable(gl.GL_TEXTURE_2D)
    image = checkerboard(4, ((250, 250, 40, 255), (250, 120, 40, 255)), channels=4)
    image[..., 3] = np.array([0, 100, 160, 255], dtype=np.uint8)[None, :]
    texture(gl, image, "GL_RGBA", "GL_LINEAR", "GL_CLAMP_TO_EDGE")
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTranslatef(64, 64, 0)
    gl.glRotatef(-15.0, 0, 0, 1)
    textured_quad(gl, [(-55, -45, 0), (55, -45, 0), (55, 45, 0), (-55, 45, 0)],
                  [(0, 0), (1, 0), (1, 1), (0, 1)])


@pixel_scene()
def smooth_quads(gl: GLModule) -> None:
    """GL_QUADS with a different color at each corner: the diagonal a quad is split along shows.
    llvmpipe splits (v0, v1, v2), (v0, v2, v3) when rasterizing, like GL_POLYGON."""
    clear(gl)
    ortho(gl)
    rng = np.random.default_rng(11)
    gl.glBegin(gl.GL_QUADS)
    for i in range(4):
        for j in range(4):
            for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1)):
                gl.glColor3f(*rng.uniform(0.0, 1.0, 3))
                gl.glVertex2f(4 + 30 * (i + dx), 4 + 30 * (j + dy))
    gl.glEnd()


# --- blend equations, separate blend functions, logic ops, the accumulation buffer -----------------

def flat_quad(gl: GLModule, x0: float, y0: float, x1: float, y1: float, rgba: tuple[float, ...]) -> None:
    gl.glColor4f(*rgba)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex2f(x, y)
    gl.glEnd()


def _stripes(gl: GLModule) -> None:
    """A background of four vertical color stripes for the blending scenes to blend with."""
    clear(gl, (0.2, 0.2, 0.2, 0.5))
    ortho(gl)
    for i, rgba in enumerate(((0.9, 0.2, 0.1, 1.0), (0.1, 0.8, 0.3, 0.25), (0.2, 0.3, 0.9, 0.75),
                              (0.6, 0.6, 0.6, 0.0))):
        flat_quad(gl, 32 * i, 0, 32 * i + 32, SIZE, rgba)


@pixel_scene()
def blend_equations(gl: GLModule) -> None:
    """Horizontal bands blended onto the stripes with each glBlendEquation mode."""
    _stripes(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
    for i, mode in enumerate(("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN",
                              "GL_MAX")):
        gl.glBlendEquation(getattr(gl, mode))
        flat_quad(gl, 0, 4 + 24 * i, SIZE, 24 + 24 * i, (0.7, 0.4, 0.5, 0.6))


@pixel_scene()
def blend_separate(gl: GLModule) -> None:
    """glBlendFuncSeparate and glBlendEquationSeparate: RGB and alpha blended differently, then the
    alpha made visible by a GL_DST_ALPHA blend over white."""
    _stripes(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO)
    flat_quad(gl, 0, 8, SIZE, 40, (1.0, 0.9, 0.2, 0.4))
    gl.glBlendFuncSeparate(gl.GL_ONE, gl.GL_ONE, gl.GL_ZERO, gl.GL_ONE_MINUS_SRC_ALPHA)
    flat_quad(gl, 0, 48, SIZE, 80, (0.2, 0.1, 0.3, 0.5))
    gl.glBlendEquationSeparate(gl.GL_FUNC_REVERSE_SUBTRACT, gl.GL_MAX)
    gl.glBlendFuncSeparate(gl.GL_CONSTANT_COLOR, gl.GL_ONE, gl.GL_ONE, gl.GL_ONE)
    gl.glBlendColor(0.5, 0.25, 1.0, 0.0)
    flat_quad(gl, 0, 88, SIZE, 120, (0.4, 0.4, 0.4, 0.7))
    gl.glBlendEquation(gl.GL_FUNC_ADD)
    gl.glBlendFunc(gl.GL_DST_ALPHA, gl.GL_ZERO)
    flat_quad(gl, 64, 0, SIZE, SIZE, (1.0, 1.0, 1.0, 1.0))


@pixel_scene()
def logic_ops(gl: GLModule) -> None:
    """Each of the sixteen glLogicOp operations on a band over the stripes."""
    _stripes(gl)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    for i, op in enumerate(("GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP",
                            "GL_XOR", "GL_OR", "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE",
                            "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND", "GL_SET")):
        gl.glLogicOp(getattr(gl, op))
        flat_quad(gl, 0, 8 * i, SIZE, 8 * i + 6, (0.35, 0.7, 0.55, 0.8))


@pixel_scene()
def accumulation(gl: GLModule) -> None:
    """A motion-blur style average of four shifted frames in the accumulation buffer, then a
    scissored GL_RETURN through a color mask."""
    ortho(gl)
    gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for i in range(4):
        clear(gl, (0.1, 0.1, 0.2, 1.0))
        flat_quad(gl, 20 + 12 * i, 30, 60 + 12 * i, 90, (0.9, 0.6 - 0.1 * i, 0.2 + 0.2 * i, 1.0))
        gl.glAccum(gl.GL_LOAD if i == 0 else gl.GL_ACCUM, 0.25)
    gl.glAccum(gl.GL_RETURN, 1.0)
    gl.glAccum(gl.GL_MULT, 0.5)
    gl.glAccum(gl.GL_ADD, 0.125)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(0, 0, 64, 64)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glAccum(gl.GL_RETURN, 2.0)


# The control points of the Red Book's bezsurf / bezmesh (a 4 x 4 bicubic patch over [-1.5, 1.5]^2).
BEZIER_PATCH = [[[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
                [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
                [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
                [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]]


@pixel_scene(192, 192)
def bezier_surface_lit(gl: GLModule) -> None:
    """A filled bicubic Bézier patch (glMap2f, glMapGrid2f, glEvalMesh2(GL_FILL)) lit with
    GL_AUTO_NORMAL normals, two-sided, depth tested (the Red Book's bezmesh)."""
    clear(gl)
    perspective(gl, 40.0, 1.0, 1.0, 30.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    light_setup(gl, (0.0, 0.0, 2.0, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    # glEvalMesh2's strips wind clockwise around du x dv, the GL_AUTO_NORMAL normal.
    gl.glFrontFace(gl.GL_CW)
    material(gl, (0.6, 0.6, 0.2, 1.0), 50.0, "GL_FRONT")
    material(gl, (0.2, 0.5, 0.8, 1.0), 30.0, "GL_BACK")
    gl.glTranslatef(0.5, 0.0, -7.0)
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, np.array(BEZIER_PATCH, dtype=np.float32))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)


@pixel_scene()
def bezier_curves_and_colored_mesh(gl: GLModule) -> None:
    """A colored patch (GL_MAP2_COLOR_4) as lines and points over a filled one, and a Bézier curve
    drawn with glEvalCoord1f in a line strip (the Red Book's bezcurve)."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    ortho(gl, 2.0, 2.0)
    gl.glTranslatef(1.0, 1.0, 0.0)
    net = np.array(BEZIER_PATCH, dtype=np.float32) * np.float32(0.5)
    net[..., 2] = 0.0
    colors = np.array([[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [1, 1, 0, 1]]], dtype=np.float32)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, net)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, colors)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    gl.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 8)
    gl.glEvalMesh2(gl.GL_LINE, 4, 8, 0, 8)
    gl.glPointSize(3.0)
    gl.glEvalMesh2(gl.GL_POINT, 0, 8, 0, 8)
    curve = np.array([[-0.9, -0.9, 0.0], [-0.4, 0.9, 0.0], [0.4, -0.9, 0.0], [0.9, 0.9, 0.0]], "f")
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, curve)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(31):
        gl.glEvalCoord1f(i / 30.0)
    gl.glEnd()


# --- pixel rectangles: glBitmap, glDrawPixels, glCopyPixels ----------------------------------------

# An 8x13 glyph ("A"), rows bottom first, one byte per row (GLUT's bitmap font layout).
GLYPH_A = bytes([0x00, 0x00, 0xC3, 0xC3, 0xC3, 0xC3, 0xFF, 0xC3, 0xC3, 0xC3, 0x66, 0x3C, 0x18])


@pixel_scene()
def bitmap_glyphs(gl: GLModule) -> None:
    """Text as glBitmap draws it: glyphs advancing the raster position, the color taken at
    glRasterPos, an origin offset, a glyph moved partly off the window, depth-tested glyphs."""
    clear(gl)
    ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glColor3f(1.0, 0.9, 0.2)
    gl.glRasterPos2i(8, 100)
    gl.glColor3f(0.0, 0.0, 1.0)  # after glRasterPos: the raster color stays yellow
    for _ in range(10):
        gl.glBitmap(8, 13, 0.0, 0.0, 10.0, 0.0, GLYPH_A)
    gl.glColor3f(0.3, 1.0, 0.4)
    gl.glRasterPos2f(20.5, 70.25)
    for k in range(6):
        gl.glBitmap(8, 13, 2.0, 3.0, 9.0, -4.0 + k, GLYPH_A)
    gl.glColor3f(1.0, 0.3, 0.3)
    gl.glRasterPos2i(4, 40)
    gl.glBitmap(0, 0, 0.0, 0.0, -8.0, 0.0, None)  # the position may leave the window (still valid)
    for _ in range(4):
        gl.glBitmap(8, 13, 0.0, 0.0, 8.0, 0.0, GLYPH_A)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.5, 0.5, 0.5)
    gl.glRectf(60.0, 10.0, 100.0, 30.0)  # at z = 0
    gl.glColor3f(0.2, 0.8, 1.0)
    gl.glRasterPos3f(56.0, 14.0, 0.5)  # behind the rectangle (glOrtho's z is negated)
    for _ in range(5):
        gl.glBitmap(8, 13, 0.0, 0.0, 9.0, 0.0, GLYPH_A)


def _gradient(width: int, height: int, channels: int, dtype: Any = np.uint8) -> np.ndarray:
    i, j = np.indices((height, width))
    layers = [i / (height - 1), j / (width - 1), ((i + j) % 5) / 4.0, 0.25 + 0.75 * (i % 2)][:channels]
    image = np.stack(layers, axis=-1)
    return (image * 255).astype(np.uint8) if dtype == np.uint8 else image.astype(dtype)


@pixel_scene()
def drawpixels_formats_zoom(gl: GLModule) -> None:
    """glDrawPixels of RGB, RGBA, LUMINANCE and LUMINANCE_ALPHA bytes and RGBA floats, zoomed by
    2, mirrored (-1), stretched (1.6 x 0.4: no pixel center falls on an image pixel's edge, where
    Mesa's sampling rounds either way), blended, with an unpack row length and skips."""
    clear(gl)
    ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2i(4, 4)
    gl.glDrawPixels(16, 12, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _gradient(16, 12, 3))
    gl.glPixelZoom(2.0, 2.0)
    gl.glRasterPos2i(30, 4)
    gl.glDrawPixels(16, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _gradient(16, 12, 4))
    gl.glPixelZoom(-1.0, 1.0)
    gl.glRasterPos2i(100, 4)
    gl.glDrawPixels(16, 12, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, _gradient(16, 12, 1))
    gl.glPixelZoom(1.6, 0.4)
    gl.glRasterPos2f(4.0, 50.0)
    gl.glDrawPixels(20, 20, gl.GL_RGBA, gl.GL_FLOAT, _gradient(20, 20, 4, np.float32))
    gl.glPixelZoom(1.0, 1.0)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glRasterPos2i(40, 40)
    luminance_alpha = _gradient(24, 24, 4)[..., [0, 3]].copy()
    gl.glDrawPixels(24, 24, gl.GL_LUMINANCE_ALPHA, gl.GL_UNSIGNED_BYTE, luminance_alpha)
    gl.glDisable(gl.GL_BLEND)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 16)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 4)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
    gl.glRasterPos2i(80, 80)
    gl.glDrawPixels(10, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _gradient(16, 12, 3))
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
    gl.glRasterPos2i(100, 100)
    packed = (_gradient(8, 8, 3).astype(np.uint16) >> np.array([3, 2, 3], dtype=np.uint16))
    words = (packed[..., 0] << 11) | (packed[..., 1] << 5) | packed[..., 2]
    gl.glPixelZoom(3.0, 3.0)
    gl.glDrawPixels(8, 8, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5, words.astype(np.uint16))


@pixel_scene()
def drawpixels_transfer_and_depth(gl: GLModule) -> None:
    """Pixel transfer on glDrawPixels (scales and biases, color indices through the I_TO_* maps),
    depth-tested rectangles, and depth images (GL_DEPTH_COMPONENT) that hide a quad. Not here:
    GL_MAP_COLOR and GL_INDEX_OFFSET, which llvmpipe's glDrawPixels does not apply as the spec says
    (its color maps are 2D texture look-ups that mix channels); glReadPixels covers them
    (compat_tests/scenes/pixels_state.py, read-transfer)."""
    clear(gl)
    ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    image = _gradient(24, 24, 3)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.25)
    gl.glRasterPos2i(4, 4)
    gl.glDrawPixels(24, 24, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glPixelTransferf(gl.GL_GREEN_SCALE, -1.0)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 1.0)
    gl.glRasterPos2i(34, 4)
    gl.glDrawPixels(24, 24, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glPixelTransferf(gl.GL_GREEN_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.0)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 4, (1.0, 0.0, 0.0, 1.0))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_G, 4, (0.0, 1.0, 0.0, 1.0))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_B, 4, (0.0, 0.0, 1.0, 0.5))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_A, 1, (1.0,))
    i, j = np.indices((16, 16))
    indices = ((i // 4 + j // 4) % 4).astype(np.uint8)
    gl.glPixelZoom(2.0, 2.0)
    gl.glRasterPos2i(64, 4)
    gl.glDrawPixels(16, 16, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, indices)
    gl.glPixelZoom(1.0, 1.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.9, 0.5, 0.1)
    gl.glBegin(gl.GL_QUADS)  # a quad at window z 0.5
    for x, y in ((4, 40), (124, 40), (124, 120), (4, 120)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glRasterPos3f(10.0, 50.0, 0.5)  # window z 0.25: in front
    gl.glDrawPixels(24, 24, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glRasterPos3f(40.0, 50.0, -0.5)  # window z 0.75: hidden
    gl.glDrawPixels(24, 24, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    depth = np.where((i + j) % 8 < 4, 0.2, 0.9).astype(np.float32)
    gl.glColor3f(0.2, 0.3, 1.0)  # the color of depth images' fragments
    gl.glRasterPos2i(70, 50)
    gl.glPixelZoom(3.0, 3.0)
    gl.glDrawPixels(16, 16, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depth)


@pixel_scene()
def copypixels_zoom(gl: GLModule) -> None:
    """glCopyPixels of a drawn triangle: as it is, zoomed, mirrored, with a color scale, and an
    overlapping copy onto itself."""
    clear(gl)
    ortho(gl)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(4.0, 4.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(36.0, 4.0)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex2f(20.0, 36.0)
    gl.glEnd()
    gl.glRasterPos2i(44, 4)
    gl.glCopyPixels(0, 0, 40, 40, gl.GL_COLOR)
    gl.glPixelZoom(2.0, 1.6)
    gl.glRasterPos2i(4, 44)
    gl.glCopyPixels(0, 0, 40, 40, gl.GL_COLOR)
    gl.glPixelZoom(-1.0, -1.0)
    gl.glRasterPos2i(124, 124)
    gl.glCopyPixels(0, 0, 40, 40, gl.GL_COLOR)
    gl.glPixelZoom(1.0, 1.0)
    gl.glPixelTransferf(gl.GL_GREEN_SCALE, 0.25)
    gl.glPixelTransferf(gl.GL_RED_BIAS, 0.5)
    gl.glRasterPos2i(88, 4)
    gl.glCopyPixels(0, 0, 40, 40, gl.GL_COLOR)
    gl.glPixelTransferf(gl.GL_GREEN_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_RED_BIAS, 0.0)
    gl.glRasterPos2i(10, 10)
    gl.glCopyPixels(0, 0, 30, 30, gl.GL_COLOR)  # overlapping: the source is read first


@pixel_scene()
def draw_buffers_and_logic_over_blend(gl: GLModule) -> None:
    """Quads drawn to GL_BACK and GL_FRONT_AND_BACK (OSMesa's front and back are one buffer), one to
    GL_NONE (not drawn), read from GL_BACK; then a logic op with blending also enabled (the logic
    op replaces blending)."""
    clear(gl, (0.1, 0.2, 0.3, 1.0))
    ortho(gl)
    gl.glDrawBuffer(gl.GL_BACK)
    flat_quad(gl, 8, 8, 60, 60, (0.9, 0.3, 0.2, 1.0))
    gl.glDrawBuffer(gl.GL_NONE)
    flat_quad(gl, 30, 30, 100, 100, (1.0, 1.0, 1.0, 1.0))
    gl.glDrawBuffer(gl.GL_FRONT_AND_BACK)
    gl.glColorMask(gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    flat_quad(gl, 70, 8, 120, 60, (0.9, 0.8, 0.7, 1.0))
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(gl.GL_XOR)
    flat_quad(gl, 20, 70, 110, 120, (0.5, 0.75, 0.25, 0.3))
    gl.glReadBuffer(gl.GL_BACK)


@pixel_scene()
def pixel_rectangles_in_display_lists(gl: GLModule) -> None:
    """Glyphs and an image compiled into display lists with one unpack state and called with
    another: lists hold the data as it was unpacked at compile time."""
    clear(gl)
    ortho(gl)
    base = gl.glGenLists(2)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glNewList(base, gl.GL_COMPILE)
    for _ in range(6):
        gl.glBitmap(8, 13, 0.0, 0.0, 10.0, 0.0, GLYPH_A)
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 2)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 16)
    gl.glNewList(base + 1, gl.GL_COMPILE)
    gl.glDrawPixels(10, 12, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _gradient(16, 12, 3))
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    for k in range(4):
        gl.glColor3f(1.0, 0.25 * k, 0.5)
        gl.glRasterPos2i(6, 10 + 28 * k)
        gl.glCallList(base)
        gl.glPixelZoom(1.0 + k, 1.0 + 0.5 * k)
        gl.glRasterPos2i(70, 6 + 30 * k)
        gl.glCallList(base + 1)
    gl.glPixelZoom(1.0, 1.0)


@pixel_scene()
def textured_pixel_rectangles(gl: GLModule) -> None:
    """With GL_TEXTURE_2D on, glDrawPixels, glCopyPixels and glBitmap fragments take the texel at
    the raster position's texture coordinates through the texture environment (MODULATE, then
    REPLACE). The bitmaps share one coordinate: Mesa draws cached bitmaps with the coordinate of
    the moment it flushes them."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    ortho(gl)
    texture(gl, checkerboard(2, ((255, 60, 60), (60, 120, 255))), "GL_RGB")
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    image = _gradient(24, 24, 3)
    for k, (s, t) in enumerate(((0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75))):
        gl.glTexCoord2f(s, t)
        gl.glRasterPos2i(4 + 30 * k, 4)
        gl.glDrawPixels(24, 24, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexCoord4f(1.5, 0.5, 0.0, 2.0)  # q divides: (0.75, 0.25)
    gl.glRasterPos2i(4, 34)
    gl.glCopyPixels(4, 4, 24, 24, gl.GL_COLOR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTexCoord2f(0.25, 0.75)
    gl.glRasterPos2i(34, 34)
    gl.glDrawPixels(24, 24, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glTexCoord2f(0.75, 0.25)
    gl.glColor3f(1.0, 1.0, 0.5)
    gl.glRasterPos2i(64, 34)
    gl.glDrawPixels(24, 24, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, np.full((24, 24), 0.5, dtype=np.float32))
    for row in range(3):
        gl.glRasterPos2i(8, 70 + 16 * row)
        for _ in range(10):
            gl.glBitmap(8, 13, 0.0, 0.0, 11.0, 0.0, GLYPH_A)


# Scenes of other modules register here too: the fragment stages' (fog, stencil, polygon offset)
# and the GLU tessellator's (the Red Book's tess.c and tesswind.c).
from compat_tests import pixel_scenes_fragments, pixel_scenes_tess  # noqa: E402, F401

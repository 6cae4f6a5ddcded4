"""The geometry pipeline seen through feedback mode, against Mesa 22.3's feedback stream.

Each scene draws in GL_FEEDBACK and returns the raw float stream and glRenderMode's return values
(``compat_tests.scenes.capture``); the comparison wants the same token sequence, window x/y within
1e-3 px, z within 1e-5, colors within 2e-5 and texture coordinates within 1e-6 (the reasons are at
the tolerances in ``capture``). The rules the streams follow are written up, with examples, in
docs/mesa-feedback.md.

Where the spec leaves room (triangle decomposition order, LINE_TOKEN for glBegin lines, glRect as
GL_QUADS, zero-area facing) the scenes expect Mesa. Where Mesa's output is broken, or departs
from the spec in a way fixedgl does not copy (docs/divergences.md: flat shading in GL_FILL, the
texture matrix without texturing), the scene is in ``MESA_DIVERGENCES`` and xfails strictly.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from compat_tests.mesa import JSON, GLModule, SceneFunction, add_scene
from compat_tests.scenes.capture import Draw, compare_captures, feedback
from compat_tests.scenes.common import errors

WIDTH = HEIGHT = 100
Position = Sequence[float]
Color = tuple[float, float, float, float]

PRIMITIVES = ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
              "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
POLYGONAL = PRIMITIVES[4:]
FEEDBACK_TYPES = ("GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE")

# Scenes where fixedgl follows the spec and Mesa does not (docs/divergences.md): name -> reason.
MESA_DIVERGENCES = {
    "fb_mesa_bug_b_back_color_material": (
        "Mesa bug B (REFERENCE.md section 2, fixed in Mesa 23.1): two-sided lighting with per-vertex "
        "back materials (glColorMaterial(GL_BACK, ...)) leaves the back color's G, B, A stale"),
    "fb_size_zero": (
        "Mesa 22.3: glRenderMode(GL_FEEDBACK) with a 0-size buffer sets GL_INVALID_OPERATION and "
        "still enters feedback mode (an erroring command must have no effect)"),
    "fb_edge_flags_per_vertex": (
        "Mesa 22.3: any per-vertex edge flag (glEdgeFlag between glBegin/glEnd, even GL_TRUE, or an "
        "edge-flag array) makes GL_LINE/GL_POINT polygons emit nothing in feedback"),
    "fb_clip_flat_colors": (
        "Mesa 22.3: flat shading + clipping leaves the clipper's new vertices with uninitialised "
        "colors (seen (0,0,0,0) and stale colors) and copies the provoking color to one vertex only"),
    "fb_texture_matrix_without_texturing": (
        "Mesa 22.3 applies the texture matrix only for an enabled, complete texture unit; the spec "
        "(and fixedgl) always does"),
    **{f"fb_{mode[3:].lower()}_flat": (
        "Mesa 22.3 keeps every vertex's own color in feedback under GL_FLAT while both polygon modes "
        "are GL_FILL (llvmpipe flat-shades in its rasterizer); the spec (2.14.7, before feedback) "
        "and fixedgl give all vertices the provoking color") for mode in PRIMITIVES[1:]},
}

# Scattered, unclipped positions with distinct z; strips and fans over them mix both windings.
SCATTER: tuple[tuple[float, float, float], ...] = (
    (-0.8, -0.7, -0.3), (0.7, -0.8, 0.1), (0.6, 0.75, 0.25), (-0.7, 0.6, -0.1), (0.1, -0.3, 0.4),
    (-0.2, 0.4, -0.45), (0.85, 0.1, 0.05), (-0.5, -0.1, 0.3), (0.3, 0.5, -0.2), (-0.9, 0.2, 0.15),
)
CCW = ((-0.5, -0.5), (0.5, -0.5), (0.0, 0.5))
CW = ((-0.5, -0.5), (0.0, 0.5), (0.5, -0.5))
ZERO_AREA = ((-0.5, -0.5), (0.0, 0.0), (0.5, 0.5))
SQUARE = ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5))


def color(i: int) -> Color:
    """A distinct color per vertex index, exact in float32 (multiples of 1/64)."""
    return ((i + 1) / 64, (7 * i % 64) / 64, 1 - (5 * i % 32) / 64, 1 - i / 64)


def texcoord(i: int) -> tuple[float, float, float, float]:
    return (i / 8, 1 - i / 16, (3 * i % 8) / 8, 1 + i / 4)


def vertex(gl: GLModule, position: Position) -> None:
    (gl.glVertex2f, gl.glVertex3f, gl.glVertex4f)[len(position) - 2](*position)


def immediate(mode: str, positions: Sequence[Position], *, colors: bool = True,
              normals: Sequence[Position] | None = None, texcoords: bool = False,
              edge_flags: Sequence[bool] | None = None) -> Draw:
    """glBegin(mode), then per vertex: glColor4f(color(i)), the normal, texcoord, edge flag, glVertex."""

    def draw(gl: GLModule) -> None:
        gl.glBegin(getattr(gl, mode))
        for i, position in enumerate(positions):
            if colors:
                gl.glColor4f(*color(i))
            if normals is not None:
                gl.glNormal3f(*normals[i])
            if texcoords:
                gl.glTexCoord4f(*texcoord(i))
            if edge_flags is not None:
                gl.glEdgeFlag(edge_flags[i])
            vertex(gl, position)
        gl.glEnd()

    return draw


def sequence(*draws: Draw) -> Draw:
    def draw(gl: GLModule) -> None:
        for d in draws:
            d(gl)

    return draw


def register(name: str, function: SceneFunction, **options: Any) -> None:
    if name in MESA_DIVERGENCES:
        options.setdefault("mesa_divergence", MESA_DIVERGENCES[name])
    add_scene(name, function, width=WIDTH, height=HEIGHT, compare=compare_captures, **options)


def captures(build: Callable[[GLModule], dict[str, JSON]]) -> SceneFunction:
    """A scene of several captures plus the GL errors left at the end."""

    def run(gl: GLModule) -> JSON:
        result = build(gl)
        result["errors"] = errors(gl)
        return result

    return run


def enable_two_sided_lighting(gl: GLModule, two_side: bool = True) -> None:
    """One directional light; front and back materials that light to different colors."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.2, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.25, 0.5, 0.0, 0.75))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.5, 0.0, 0.125, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.0, 0.25, 0.5, 0.5))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.0, 0.375, 0.25, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    gl.glNormal3f(0.6, 0.0, 0.8)


# --- primitives --------------------------------------------------------------------------------

def _primitive_counts(mode: str, shade: str, polygon_mode: str | None, type: str,
                      counts: Sequence[int]) -> SceneFunction:
    def build(gl: GLModule) -> dict[str, JSON]:
        gl.glShadeModel(getattr(gl, shade))
        if polygon_mode is not None:
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
        return {f"n{n}": feedback(gl, immediate(mode, SCATTER[:n]), type) for n in counts}

    return captures(build)


ALL_COUNTS = tuple(range(10))
for _mode in PRIMITIVES:
    _short = _mode[3:].lower()
    # Every vertex count 0..9, so incomplete primitives (too few or leftover vertices) are in.
    register(f"fb_{_short}", _primitive_counts(_mode, "GL_SMOOTH", None, "GL_3D_COLOR", ALL_COUNTS))
    # Flat shading with both polygon modes GL_FILL: Mesa keeps every vertex's own color (points:
    # no difference, so fb_points_flat is an ordinary scene).
    register(f"fb_{_short}_flat", _primitive_counts(_mode, "GL_FLAT", None, "GL_3D_COLOR", ALL_COUNTS))
    # While a polygon mode is not GL_FILL, flat shading reaches feedback (also for points/lines).
    register(f"fb_{_short}_flat_unfilled",
             _primitive_counts(_mode, "GL_FLAT", "GL_LINE", "GL_3D_COLOR", ALL_COUNTS))
for _mode in POLYGONAL:
    _short = _mode[3:].lower()
    for _polygon_mode in ("GL_LINE", "GL_POINT"):
        register(f"fb_{_short}_mode_{_polygon_mode[3:].lower()}",
                 _primitive_counts(_mode, "GL_SMOOTH", _polygon_mode, "GL_3D_COLOR", ALL_COUNTS))


# --- feedback types ----------------------------------------------------------------------------

def _types_scene(type: str) -> SceneFunction:
    """Points, a line and triangles (one crossing the near plane) under a perspective projection,
    with texture coordinates of 2, 3 and 4 components and a vertex with w = 2."""

    def draw(gl: GLModule) -> None:
        gl.glBegin(gl.GL_POINTS)
        gl.glColor4f(*color(0))
        gl.glTexCoord2f(0.25, 0.75)
        gl.glVertex3f(0.2, -0.1, -2.0)
        gl.glColor4f(*color(1))
        gl.glTexCoord3f(0.5, 0.125, -2.0)
        gl.glVertex4f(0.4, 0.2, -4.0, 2.0)
        gl.glEnd()
        immediate("GL_LINES", ((-0.5, 0.5, -1.5), (0.25, -0.5, -6.0)), texcoords=True)(gl)
        immediate("GL_TRIANGLES", ((-0.5, -0.5, -2.0), (0.5, -0.25, -3.0), (0.0, 0.6, -2.5),
                                   (0.1, 0.1, -3.0), (0.3, -0.1, -0.25), (-0.2, 0.2, -0.5)),
                  texcoords=True)(gl)

    def build(gl: GLModule) -> dict[str, JSON]:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        return {"capture": feedback(gl, draw, type)}

    return captures(build)


for _type in FEEDBACK_TYPES:
    register(f"fb_type_{_type[3:].lower()}", _types_scene(_type))


def _texture_matrix_without_texturing(gl: GLModule) -> dict[str, JSON]:
    """Mesa applies the texture matrix only for an enabled, complete texture unit (feedback shows
    the vertices' own texcoords); the spec always applies it. Neither divides by q."""
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glScalef(2.0, 2.0, 2.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    return {"capture": feedback(gl, immediate("GL_TRIANGLES", SCATTER[:3], texcoords=True),
                                "GL_4D_COLOR_TEXTURE")}


register("fb_texture_matrix_without_texturing", captures(_texture_matrix_without_texturing))


# --- clipping ----------------------------------------------------------------------------------

CLIP_TRIANGLES: dict[str, tuple[tuple[float, float, float, float], ...]] = {
    "inside": ((-0.5, -0.5, 0.0, 1.0), (0.5, -0.5, 0.2, 1.0), (0.0, 0.5, -0.2, 1.0)),
    "v1_out_right": ((-0.5, -0.5, 0.0, 1.0), (1.5, -0.5, 0.0, 1.0), (0.0, 0.5, 0.0, 1.0)),
    "v0_out_right": ((1.5, -0.5, 0.0, 1.0), (0.0, 0.5, 0.0, 1.0), (-0.5, -0.5, 0.0, 1.0)),
    "v2_out_left": ((0.0, 0.5, 0.1, 1.0), (-0.5, -0.5, 0.0, 1.0), (-1.75, 0.25, -0.3, 1.0)),
    "two_out_top": ((0.0, 0.0, 0.0, 1.0), (0.5, 1.5, 0.0, 1.0), (-0.5, 1.25, 0.5, 1.0)),
    "two_out_bottom_left": ((-1.5, -0.2, 0.0, 1.0), (-0.1, -1.4, 0.3, 1.0), (0.4, 0.3, -0.4, 1.0)),
    # A kept intersection lands exactly on the next plane: a zero-area piece is emitted.
    "corner_exact": ((0.0, 0.0, 0.0, 1.0), (2.0, 0.0, 0.0, 1.0), (0.0, 2.0, 0.0, 1.0)),
    "vertex_on_plane": ((1.0, 0.0, 0.0, 1.0), (0.0, 0.5, 0.0, 1.0), (-0.5, -0.5, 0.0, 1.0)),
    "edge_on_plane": ((1.0, -0.5, 0.0, 1.0), (1.0, 0.5, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0)),
    "all_out_one_side": ((1.5, 0.0, 0.0, 1.0), (2.5, 0.0, 0.0, 1.0), (2.0, 0.5, 0.0, 1.0)),
    "all_out_around": ((-5.0, -5.0, 0.0, 1.0), (5.0, -5.0, 0.0, 1.0), (0.0, 8.0, 0.0, 1.0)),
    "out_around_cw": ((-5.0, -5.0, 0.5, 1.0), (0.0, 8.0, -0.5, 1.0), (5.0, -5.0, 0.0, 1.0)),
    "far_plane": ((0.0, 0.0, 0.0, 1.0), (0.5, 0.0, 2.0, 1.0), (0.0, 0.5, 0.0, 1.0)),
    "near_plane": ((0.0, 0.0, -2.0, 1.0), (0.5, 0.0, 0.5, 1.0), (0.0, 0.5, 0.0, 1.0)),
    "both_z_planes": ((0.0, 0.0, -3.0, 1.0), (0.5, 0.0, 3.0, 1.0), (0.0, 0.5, 0.0, 1.0)),
    "w_negative_vertex": ((0.0, 0.0, 0.0, 1.0), (0.5, 0.0, 0.0, -1.0), (0.0, 0.5, 0.0, 1.0)),
    "all_w_negative": ((0.0, 0.0, 0.0, -1.0), (0.5, 0.0, 0.0, -1.0), (0.0, 0.5, 0.0, -1.0)),
    "w_two": ((0.0, 0.0, 0.0, 2.0), (3.0, 0.0, 1.0, 2.0), (0.0, 1.0, -1.0, 2.0)),
    "w_mixed": ((-0.4, -0.4, 0.0, 0.5), (2.0, -1.0, 0.5, 1.5), (0.5, 2.5, -0.5, 2.0)),
}


def _clip_triangles(gl: GLModule) -> dict[str, JSON]:
    """Each triangle alone, clip-space positions (identity matrices), every vertex attribute."""
    return {name: feedback(gl, immediate("GL_TRIANGLES", tri, texcoords=True), "GL_4D_COLOR_TEXTURE")
            for name, tri in CLIP_TRIANGLES.items()}


register("fb_clip_triangles", captures(_clip_triangles))


def _random_triangles(seed: int, count: int, spread: float, w_range: tuple[float, float]
                      ) -> list[tuple[tuple[float, float, float, float], ...]]:
    rng = random.Random(seed)
    return [tuple((round(rng.uniform(-spread, spread), 3), round(rng.uniform(-spread, spread), 3),
                   round(rng.uniform(-spread, spread), 3), round(rng.uniform(*w_range), 3))
                  for _ in range(3)) for _ in range(count)]


def _clip_random(seed: int, count: int, spread: float, w_range: tuple[float, float]) -> SceneFunction:
    def build(gl: GLModule) -> dict[str, JSON]:
        return {f"t{k}": feedback(gl, immediate("GL_TRIANGLES", tri, texcoords=True), "GL_4D_COLOR_TEXTURE")
                for k, tri in enumerate(_random_triangles(seed, count, spread, w_range))}

    return captures(build)


register("fb_clip_random", _clip_random(1, 40, 2.5, (1.0, 1.0)))
register("fb_clip_random_w", _clip_random(2, 40, 2.0, (0.25, 2.0)))


def _clip_random_strip(gl: GLModule) -> dict[str, JSON]:
    """One long fan/strip/polygon partly outside: clipped pieces in primitive order."""
    rng = random.Random(3)
    points = [(rng.uniform(-1.6, 1.6), rng.uniform(-1.6, 1.6), rng.uniform(-0.5, 0.5)) for _ in range(9)]
    return {mode: feedback(gl, immediate(mode, points)) for mode in POLYGONAL}


register("fb_clip_random_primitives", captures(_clip_random_strip))


def _perspective(gl: GLModule) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _clip_perspective(gl: GLModule) -> dict[str, JSON]:
    """glFrustum: near-plane clipping (colors and texcoords interpolate in clip space), a vertex
    behind the eye, the far plane; lines and points too."""
    _perspective(gl)
    shapes = {
        "crosses_near": ("GL_TRIANGLES", ((0.0, 0.0, -3.0), (0.2, 0.0, -0.5), (0.0, 0.2, -3.0))),
        "behind_eye": ("GL_TRIANGLES", ((0.0, 0.0, -3.0), (0.2, 0.0, 2.0), (0.0, 0.2, -3.0))),
        "crosses_far": ("GL_TRIANGLES", ((-1.0, -1.0, -5.0), (1.0, -0.5, -14.0), (0.5, 1.0, -6.0))),
        "near_and_far": ("GL_TRIANGLE_STRIP", ((-0.5, -0.5, -0.5), (0.5, -0.5, -12.0), (-0.5, 0.5, -3.0),
                                               (0.5, 0.5, -4.0))),
        "line_crosses_near": ("GL_LINES", ((0.0, 0.0, -3.0), (0.2, 0.1, 0.0))),
        "line_behind_eye": ("GL_LINES", ((0.1, 0.1, 1.0), (0.3, -0.1, 2.0))),
        "line_strip": ("GL_LINE_STRIP", ((0.0, 0.0, -3.0), (0.3, 0.1, -0.2), (-0.2, 0.3, -2.0),
                                         (0.0, 0.0, -20.0))),
        # Not exactly on the near (z = -1) or far (z = -10) plane: float32 decides those.
        "points": ("GL_POINTS", ((0.0, 0.0, -1.01), (0.0, 0.0, -0.99), (0.5, 0.5, -5.0), (0.0, 0.0, 1.0),
                                 (0.0, 0.0, -9.9), (0.0, 0.0, -10.1))),
        "quad_crossing": ("GL_QUADS", ((-1.0, -0.5, -0.5), (1.0, -0.5, -0.5), (1.0, 0.5, -4.0),
                                       (-1.0, 0.5, -4.0))),
    }
    return {name: feedback(gl, immediate(mode, positions, texcoords=True), "GL_4D_COLOR_TEXTURE")
            for name, (mode, positions) in shapes.items()}


register("fb_clip_perspective", captures(_clip_perspective))


def _clip_lines_points(gl: GLModule) -> dict[str, JSON]:
    shapes = {
        "crosses_both_sides": ("GL_LINES", ((-2.0, 0.5, 0.0), (2.0, 0.0, 0.5))),
        "one_end_out": ("GL_LINES", ((0.0, 0.0, 0.0), (2.0, 0.5, -0.5))),
        "reversed": ("GL_LINES", ((2.0, 0.5, -0.5), (0.0, 0.0, 0.0))),
        "out_not_crossing": ("GL_LINES", ((-2.0, 2.0, 0.0), (2.0, 1.5, 0.0))),
        "corner_cut": ("GL_LINES", ((0.5, 1.5, 0.0), (1.5, 0.5, 0.0))),
        "corner_miss": ("GL_LINES", ((0.9, 1.5, 0.0), (1.5, 0.9, 0.0))),
        "on_plane": ("GL_LINES", ((1.0, -0.5, 0.0), (1.0, 0.5, 0.0))),
        "z_out": ("GL_LINES", ((0.0, 0.0, -2.0), (0.5, 0.5, 2.0))),
        "w_negative_end": ("GL_LINES", ((0.0, 0.0, 0.0, 1.0), (0.5, 0.5, 0.0, -1.0))),
        "strip": ("GL_LINE_STRIP", ((0.0, 0.0, 0.0), (2.0, 0.0, 0.0), (2.0, 0.5, 0.0), (0.0, 0.5, 0.0),
                                    (-0.5, -3.0, 0.0))),
        "loop": ("GL_LINE_LOOP", ((0.5, 0.0, 0.0), (1.5, 0.5, 0.0), (0.0, 0.5, 0.0), (-1.5, -1.5, 0.0))),
        "points": ("GL_POINTS", ((0.0, 0.0, 0.0), (1.01, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, -1.0, 0.0),
                                 (0.0, 0.0, 1.5), (0.0, 0.0, -1.0), (0.0, 0.0, -1.001), (0.2, 0.2, 0.0, -1.0),
                                 (2.0, 2.0, 0.0, 2.0), (0.3, 0.3, 0.3, 0.5))),
    }
    return {name: feedback(gl, immediate(mode, positions, texcoords=True), "GL_4D_COLOR_TEXTURE")
            for name, (mode, positions) in shapes.items()}


register("fb_clip_lines_points", captures(_clip_lines_points))


def _clip_user_planes(gl: GLModule) -> dict[str, JSON]:
    """User planes: eye-space equations (specified under a modelview), with the view volume."""
    gl.glPushMatrix()
    gl.glTranslatef(0.25, 0.0, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (-1.0, 0.0, 0.0, 0.0))  # eye x <= 0.25
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE3, (0.0, -1.0, 0.0, 0.3))  # a rotated y <= 0.3
    gl.glPopMatrix()
    gl.glClipPlane(gl.GL_CLIP_PLANE5, (0.2, 0.3, 1.0, 0.4))  # tilted, cuts in z
    tri = ((-0.5, -0.5, 0.0), (0.5, -0.5, 0.0), (0.0, 0.5, 0.0))
    big = ((-0.5, -0.5, 0.0), (1.5, -0.5, -0.5), (0.0, 0.9, 0.5))
    draws = {
        "triangle": immediate("GL_TRIANGLES", tri, texcoords=True),
        "big_triangle": immediate("GL_TRIANGLES", big, texcoords=True),
        "points": immediate("GL_POINTS", ((0.2, 0.0, 0.0), (0.25, 0.0, 0.0), (0.3, 0.0, 0.0),
                                          (-0.5, 0.6, 0.0), (0.0, 0.0, -0.9))),
        "lines": immediate("GL_LINE_STRIP", ((0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (-0.5, 0.8, 0.5),
                                             (-0.6, -0.6, -0.9))),
        "quads": immediate("GL_QUADS", ((-0.8, -0.8, -0.7), (0.8, -0.8, -0.2), (0.8, 0.8, 0.3),
                                        (-0.8, 0.8, 0.6))),
    }
    result: dict[str, JSON] = {}
    for planes in ((0,), (3,), (5,), (0, 3), (0, 3, 5)):
        for p in planes:
            gl.glEnable(gl.GL_CLIP_PLANE0 + p)
        for name, draw in draws.items():
            result[f"planes{''.join(map(str, planes))}_{name}"] = feedback(gl, draw, "GL_4D_COLOR_TEXTURE")
        for p in planes:
            gl.glDisable(gl.GL_CLIP_PLANE0 + p)
    # The modelview at drawing time does not move the planes.
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glTranslatef(0.5, 0.0, 0.0)
    result["moved_modelview"] = feedback(gl, draws["triangle"], "GL_4D_COLOR_TEXTURE")
    return result


register("fb_clip_user_planes", captures(_clip_user_planes))


def _clip_polygon_modes(gl: GLModule) -> dict[str, JSON]:
    """Clipped polygons in GL_LINE / GL_POINT: no edge along a view-volume plane, an edge along a
    user plane; each clipped polygon starts with a LINE_RESET_TOKEN."""
    shapes = {
        "triangle": ("GL_TRIANGLES", ((-0.5, -0.5, 0.0), (1.5, -0.5, 0.0), (0.0, 0.5, 0.0))),
        "triangle_v0_out": ("GL_TRIANGLES", ((1.5, -0.5, 0.0), (0.0, 0.5, 0.0), (-0.5, -0.5, 0.0))),
        "corner": ("GL_TRIANGLES", ((0.0, 0.0, 0.0), (2.0, 0.0, 0.0), (0.0, 2.0, 0.0))),
        "quad": ("GL_QUADS", ((-0.5, -0.5, 0.0), (1.5, -0.5, 0.0), (1.5, 0.5, 0.0), (-0.5, 0.5, 0.0))),
        "polygon": ("GL_POLYGON", ((-0.5, -0.6, 0.0), (0.5, -1.5, 0.0), (1.4, 0.0, 0.0), (0.3, 0.7, 0.0),
                                   (-0.6, 0.4, 0.0))),
        "strip": ("GL_TRIANGLE_STRIP", ((-1.5, -0.5, 0.0), (-0.5, 0.5, 0.0), (0.0, -0.5, 0.0),
                                        (0.5, 1.5, 0.0))),
    }
    result: dict[str, JSON] = {}
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (-1.0, 0.0, 0.0, 0.25))
    for planes in ("view", "user"):
        if planes == "user":
            gl.glEnable(gl.GL_CLIP_PLANE1)
        for polygon_mode in ("GL_LINE", "GL_POINT"):
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
            for name, (mode, positions) in shapes.items():
                key = f"{planes}_{polygon_mode[3:].lower()}_{name}"
                result[key] = feedback(gl, immediate(mode, positions))
    return result


register("fb_clip_polygon_modes", captures(_clip_polygon_modes))


def _clip_flat(type: str) -> SceneFunction:
    def build(gl: GLModule) -> dict[str, JSON]:
        gl.glShadeModel(gl.GL_FLAT)
        return {
            "triangle": feedback(gl, immediate("GL_TRIANGLES", CLIP_TRIANGLES["v1_out_right"]), type),
            "two_triangles": feedback(gl, immediate("GL_TRIANGLES", CLIP_TRIANGLES["v0_out_right"]
                                                    + CLIP_TRIANGLES["inside"]), type),
            "line": feedback(gl, immediate("GL_LINES", ((0.0, 0.0), (2.0, 0.0), (-2.0, 0.5), (0.5, 0.25))),
                             type),
        }

    return captures(build)


register("fb_clip_flat_positions", _clip_flat("GL_3D"))
register("fb_clip_flat_colors", _clip_flat("GL_3D_COLOR"))


# --- facing: culling and two-sided lighting ----------------------------------------------------

def _culling(gl: GLModule) -> dict[str, JSON]:
    result: dict[str, JSON] = {}
    draw = sequence(immediate("GL_TRIANGLES", CCW + CW + ZERO_AREA), immediate("GL_POINTS", CCW),
                    immediate("GL_LINES", CW[:2]), immediate("GL_QUADS", SQUARE + SQUARE[::-1]))
    gl.glEnable(gl.GL_CULL_FACE)
    for front in ("GL_CCW", "GL_CW"):
        gl.glFrontFace(getattr(gl, front))
        for face in ("GL_BACK", "GL_FRONT", "GL_FRONT_AND_BACK"):
            gl.glCullFace(getattr(gl, face))
            result[f"{front[3:].lower()}_cull_{face[3:].lower()}"] = feedback(gl, draw)
    gl.glFrontFace(gl.GL_CCW)
    gl.glCullFace(gl.GL_BACK)
    result["strip"] = feedback(gl, immediate("GL_TRIANGLE_STRIP", SCATTER[:8]))
    result["fan"] = feedback(gl, immediate("GL_TRIANGLE_FAN", SCATTER[:8]))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    result["line_mode"] = feedback(gl, draw)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    # A degenerate piece made by clipping (CLIP_TRIANGLES["corner_exact"]) counts as back-facing.
    result["clipped_corner"] = feedback(gl, immediate("GL_TRIANGLES", CLIP_TRIANGLES["corner_exact"]))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glScalef(-1.0, 1.0, 1.0)  # mirrored: object-space CCW becomes window-space CW
    gl.glMatrixMode(gl.GL_MODELVIEW)
    result["mirrored_projection"] = feedback(gl, draw)
    return result


register("fb_culling", captures(_culling))


def _two_sided(gl: GLModule) -> dict[str, JSON]:
    """Front or back color per triangle by its window-space winding and glFrontFace; points and
    lines take the front color; zero area takes the front color."""
    result: dict[str, JSON] = {}
    shapes = sequence(
        immediate("GL_TRIANGLES", CCW + CW + ZERO_AREA, colors=False),
        immediate("GL_TRIANGLE_STRIP", SCATTER[:6], colors=False),
        immediate("GL_QUADS", SQUARE + SQUARE[::-1], colors=False),
        immediate("GL_POLYGON", CW + ((-0.6, 0.0),), colors=False),
        immediate("GL_POINTS", CW, colors=False),
        immediate("GL_LINE_LOOP", CW, colors=False),
    )
    enable_two_sided_lighting(gl, two_side=False)
    result["one_sided"] = feedback(gl, shapes)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    result["two_sided"] = feedback(gl, shapes)
    gl.glFrontFace(gl.GL_CW)
    result["front_face_cw"] = feedback(gl, shapes)
    gl.glFrontFace(gl.GL_CCW)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    result["line_mode"] = feedback(gl, shapes)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_FILL)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    result["front_fill_back_point"] = feedback(gl, shapes)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    result["clipped"] = feedback(gl, immediate("GL_TRIANGLES", ((-0.5, -0.5), (0.0, 0.5), (1.5, -0.5),
                                                                 (-0.5, -0.5), (1.5, -0.5), (0.0, 0.5)),
                                               colors=False))
    result["clipped_corner_cw"] = feedback(gl, immediate("GL_TRIANGLES", ((0.0, 0.0), (0.0, 2.0), (2.0, 0.0)),
                                                         colors=False))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glScalef(1.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    result["mirrored_projection"] = feedback(gl, shapes)
    return result


register("fb_two_sided_lighting", captures(_two_sided))


def _two_sided_color_material(gl: GLModule) -> dict[str, JSON]:
    """Per-vertex colors feed both faces through glColorMaterial(GL_FRONT_AND_BACK) (ambient and
    diffuse): Mesa bug B (REFERENCE.md section 2) does not arise with the default face."""
    enable_two_sided_lighting(gl)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    return {"capture": feedback(gl, immediate("GL_TRIANGLES", CCW + CW))}


register("fb_two_sided_color_material", captures(_two_sided_color_material))


def _mesa_bug_b(gl: GLModule) -> dict[str, JSON]:
    """Per-vertex colors tracked on the back face only: back-facing triangles take the back
    material, so each vertex's back color follows its own color (the spec), where Mesa 22.3 keeps
    G, B, A of an earlier vertex (bug B)."""
    enable_two_sided_lighting(gl)
    gl.glColorMaterial(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    return {"capture": feedback(gl, immediate("GL_TRIANGLES", CW + CW))}


register("fb_mesa_bug_b_back_color_material", captures(_mesa_bug_b))


# --- polygon modes, edge flags, line tokens ----------------------------------------------------

def _polygon_modes(gl: GLModule) -> dict[str, JSON]:
    shapes = sequence(immediate("GL_TRIANGLES", CCW + CW), immediate("GL_QUADS", SQUARE + SQUARE[::-1]),
                      immediate("GL_TRIANGLE_STRIP", SCATTER[:6]))
    result: dict[str, JSON] = {}
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    result["front_line_back_point"] = feedback(gl, shapes)
    gl.glFrontFace(gl.GL_CW)
    result["front_face_cw"] = feedback(gl, shapes)
    gl.glFrontFace(gl.GL_CCW)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    result["front_point_back_fill"] = feedback(gl, shapes)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glShadeModel(gl.GL_FLAT)
    result["line_flat"] = feedback(gl, shapes)
    return result


register("fb_polygon_modes", captures(_polygon_modes))


def _current_edge_flag_false(gl: GLModule) -> dict[str, JSON]:
    """glEdgeFlag(GL_FALSE) outside glBegin/glEnd hides every edge (and every GL_POINT vertex);
    lines and points are not affected."""
    gl.glEdgeFlag(gl.GL_FALSE)
    shapes = sequence(immediate("GL_TRIANGLES", CCW), immediate("GL_LINES", CW[:2]),
                      immediate("GL_POINTS", CW))
    result: dict[str, JSON] = {}
    for polygon_mode in ("GL_FILL", "GL_LINE", "GL_POINT"):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
        result[polygon_mode[3:].lower()] = feedback(gl, shapes)
    return result


register("fb_edge_flag_current_false", captures(_current_edge_flag_false))


def _edge_flags_per_vertex(gl: GLModule) -> dict[str, JSON]:
    result: dict[str, JSON] = {}
    for polygon_mode in ("GL_FILL", "GL_LINE", "GL_POINT"):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
        mode = polygon_mode[3:].lower()
        flags = (True, False, True, False, True, True)
        result[f"{mode}_triangles"] = feedback(gl, immediate("GL_TRIANGLES", CCW + CW, edge_flags=flags))
        result[f"{mode}_polygon"] = feedback(gl, immediate("GL_POLYGON", SCATTER[:1] + SCATTER[4:8],
                                                           edge_flags=(True, True, False, True, False)))
        result[f"{mode}_all_true"] = feedback(gl, immediate("GL_QUADS", SQUARE, edge_flags=(True,) * 4))
    return result


register("fb_edge_flags_per_vertex", captures(_edge_flags_per_vertex))


def _line_reset_tokens(gl: GLModule) -> dict[str, JSON]:
    """glBegin lines never carry LINE_RESET_TOKEN in Mesa, stippled or not; GL_LINE polygon edges
    do, and a pending reset from a polygon that drew no edge lands on the next line record, even
    in a later feedback capture."""
    lines = sequence(immediate("GL_LINES", SCATTER[:4]), immediate("GL_LINE_STRIP", SCATTER[:4]),
                     immediate("GL_LINE_LOOP", SCATTER[:4]))
    result: dict[str, JSON] = {"plain": feedback(gl, lines)}
    gl.glEnable(gl.GL_LINE_STIPPLE)
    result["stippled"] = feedback(gl, lines)
    gl.glDisable(gl.GL_LINE_STIPPLE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)

    def hidden_then_lines(gl: GLModule) -> None:
        gl.glEdgeFlag(gl.GL_FALSE)
        immediate("GL_TRIANGLES", CCW)(gl)
        gl.glEdgeFlag(gl.GL_TRUE)
        lines(gl)

    # The current edge flag GL_FALSE with a polygon mode not GL_FILL culls the polygon in Mesa:
    # it sets no pending reset.
    result["edge_flag_false_then_lines"] = feedback(gl, hidden_then_lines)
    # A polygon whose every edge lies on the view volume (a triangle around it, clipped to the
    # square) draws no edge, and its reset lands on the next line record.
    around = immediate("GL_TRIANGLES", CLIP_TRIANGLES["all_out_around"])
    result["no_visible_edge_then_lines"] = feedback(gl, sequence(around, lines))
    result["pending_across_captures"] = [feedback(gl, around), feedback(gl, lines)]
    result["polygon_then_lines"] = feedback(gl, sequence(immediate("GL_POLYGON", SQUARE), lines))
    return result


register("fb_line_reset_tokens", captures(_line_reset_tokens))


# --- pass-through, glRect, viewport, overflow, render mode --------------------------------------

def _pass_through(gl: GLModule) -> dict[str, JSON]:
    found: dict[str, JSON] = {}

    def draw(gl: GLModule) -> None:
        gl.glPassThrough(1.5)
        gl.glBegin(gl.GL_TRIANGLES)
        vertex(gl, CCW[0])
        vertex(gl, CCW[1])
        gl.glPassThrough(2.0)  # GL_INVALID_OPERATION between glBegin and glEnd: not written
        vertex(gl, CCW[2])
        gl.glEnd()
        found["inside_begin_end"] = errors(gl)
        gl.glPassThrough(3.0)
        immediate("GL_POINTS", CW)(gl)
        gl.glPassThrough(-7.25)
        gl.glPassThrough(1e10)
        gl.glPassThrough(0.1)

    result: dict[str, JSON] = {"stream": feedback(gl, draw, "GL_2D")}
    gl.glPassThrough(4.0)  # render mode: ignored, no error
    result["render_mode_errors"] = errors(gl)
    result["inside_begin_end"] = found["inside_begin_end"]
    return result


register("fb_pass_through", captures(_pass_through))


def _rects(gl: GLModule) -> dict[str, JSON]:
    """glRect draws GL_QUADS (x1,y1) (x2,y1) (x2,y2) (x1,y2)."""

    def rects(gl: GLModule) -> None:
        gl.glColor4f(*color(3))
        gl.glRectf(-0.5, -0.5, 0.5, 0.25)
        gl.glRectf(0.5, 0.25, -0.5, -0.5)
        gl.glRectd(-0.25, 0.0, 0.75, 0.5)
        gl.glRecti(0, 0, 1, 1)  # partly clipped
        gl.glRectfv((-0.75, -0.75), (-0.25, 0.25))

    result: dict[str, JSON] = {"fill": feedback(gl, rects)}
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    result["line"] = feedback(gl, rects)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glEnable(gl.GL_CULL_FACE)
    result["culled_back"] = feedback(gl, rects)
    return result


register("fb_rect", captures(_rects))


def _viewport_depth_range(gl: GLModule) -> dict[str, JSON]:
    shapes = sequence(immediate("GL_POINTS", ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0), (0.0, 0.0, 0.0),
                                              (0.5, -0.25, 0.3))),
                      immediate("GL_TRIANGLES", SCATTER[:3]))
    result: dict[str, JSON] = {}
    for viewport in ((0, 0, 100, 100), (10, 20, 100, 50), (-30, -40, 300, 200), (5, 7, 13, 3)):
        gl.glViewport(*viewport)
        for near, far in ((0.0, 1.0), (0.25, 0.75), (1.0, 0.0), (-1.0, 2.0), (0.5, 0.5)):
            gl.glDepthRange(near, far)
            result[f"viewport{viewport}_depth{near, far}"] = feedback(gl, shapes, "GL_3D")
    return result


register("fb_viewport_depth_range", captures(_viewport_depth_range))


def _overflow(gl: GLModule) -> dict[str, JSON]:
    """Too small a buffer: glRenderMode returns -1 and the buffer holds the stream's first
    ``size`` values, cut mid-record; an exact fit is no overflow."""
    draw = sequence(immediate("GL_TRIANGLES", CCW), lambda gl: gl.glPassThrough(5.0),
                    immediate("GL_LINES", CW[:2]), immediate("GL_POINTS", CW[:1]))
    full = (2 + 3 * 7) + 2 + (1 + 2 * 7) + (1 + 7)
    return {f"size{size}": feedback(gl, draw, "GL_3D_COLOR", size)
            for size in (1, 2, 5, 9, 23, 24, 25, 26, full - 1, full, full + 1)}


register("fb_overflow", captures(_overflow))


def _size_zero(gl: GLModule) -> dict[str, JSON]:
    """A 0-float buffer is legal (the spec errs only before any glFeedbackBuffer): the first
    value overflows; with nothing drawn the count is 0."""
    return {"drawn": feedback(gl, immediate("GL_POINTS", CCW), "GL_2D", 0),
            "nothing": feedback(gl, lambda gl: None, "GL_2D", 0)}


register("fb_size_zero", captures(_size_zero))


def _render_mode_values(gl: GLModule) -> dict[str, JSON]:
    """glRenderMode's return values and the feedback-state errors (queries included)."""
    found: dict[str, JSON] = {}

    def draw(gl: GLModule) -> None:
        gl.glFeedbackBuffer(16, gl.GL_2D)  # in feedback mode: GL_INVALID_OPERATION
        found["buffer_in_feedback_mode"] = errors(gl)
        found["mode_in_feedback"] = gl.glGetIntegerv(gl.GL_RENDER_MODE)
        immediate("GL_POINTS", CCW)(gl)

    result: dict[str, JSON] = {"capture": feedback(gl, draw, "GL_3D", 64)}
    result.update(found)
    result["render_to_render"] = gl.glRenderMode(gl.GL_RENDER)
    result["bad_mode"] = gl.glRenderMode(0x1234)
    result["bad_mode_errors"] = errors(gl)
    gl.glFeedbackBuffer(8, 0x1234)
    result["bad_type_errors"] = errors(gl)
    result["queries"] = [gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_SIZE),
                         gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_TYPE), gl.glGetIntegerv(gl.GL_RENDER_MODE)]
    # The buffer can be reused: a second capture starts at its beginning again.
    result["again"] = feedback(gl, immediate("GL_POINTS", CW), "GL_3D", 64)
    return result


register("fb_render_mode_values", captures(_render_mode_values))


# --- materials, vertex arrays, display lists ---------------------------------------------------

def _materials_in_begin_end(gl: GLModule) -> dict[str, JSON]:
    """glMaterial between glBegin and glEnd changes the lit color of the following vertices."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 2.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))

    def draw(gl: GLModule) -> None:
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for i, position in enumerate(SCATTER[:6]):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, color(i))
            if i % 2:
                gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION, (0.1 * i, 0.0, 0.05, 1.0))
            gl.glNormal3f(0.2 * i - 0.5, 0.3, 1.0)
            vertex(gl, position)
        gl.glEnd()

    result: dict[str, JSON] = {"material": feedback(gl, draw)}
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    result["color_material"] = feedback(gl, immediate("GL_TRIANGLES", SCATTER[:6], normals=SCATTER[3:9]))
    gl.glEnable(gl.GL_NORMALIZE)
    result["color_material_normalized"] = feedback(gl, immediate("GL_LINE_STRIP", SCATTER[:6],
                                                                 normals=SCATTER[3:9]))
    return result


register("fb_materials_in_begin_end", captures(_materials_in_begin_end))


POSITIONS = np.array(SCATTER, dtype=np.float32)
COLORS = np.array([color(i) for i in range(len(SCATTER))], dtype=np.float32)
NORMALS = np.array([(0.2 * i - 0.9, 0.5, 1.0) for i in range(len(SCATTER))], dtype=np.float32)


def _vertex_arrays(gl: GLModule) -> dict[str, JSON]:
    keep: list[Any] = []  # the arrays must outlive the draws

    def pointers(gl: GLModule, *, lit: bool = False, size: int = 3, stride: int = 0) -> None:
        positions = np.ascontiguousarray(np.concatenate([POSITIONS, np.ones((len(POSITIONS), 1), np.float32)],
                                                        axis=1)[:, :size])
        if stride:
            padded = np.zeros((len(positions), stride // 4), np.float32)
            padded[:, :size] = positions
            positions = padded
        keep.extend((positions, COLORS, NORMALS))
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(size, gl.GL_FLOAT, stride, positions)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, COLORS)
        if lit:
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
            gl.glNormalPointer(gl.GL_FLOAT, 0, NORMALS)

    def elements(mode: str, indices: list[int], dtype: type, type_name: str) -> Draw:
        data = np.array(indices, dtype=dtype)
        keep.append(data)
        return lambda gl: gl.glDrawElements(getattr(gl, mode), len(indices), getattr(gl, type_name), data)

    def array_elements(gl: GLModule) -> None:
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        for i in (4, 0, 1, 2, 3):
            gl.glArrayElement(i)
        gl.glEnd()

    result: dict[str, JSON] = {}
    pointers(gl)
    result["draw_arrays"] = feedback(gl, sequence(
        lambda gl: gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6),
        lambda gl: gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 1, 5),
        lambda gl: gl.glDrawArrays(gl.GL_LINE_LOOP, 2, 4),
        lambda gl: gl.glDrawArrays(gl.GL_POINTS, 7, 3),
        lambda gl: gl.glDrawArrays(gl.GL_QUADS, 0, 7)))
    result["draw_elements"] = feedback(gl, sequence(
        elements("GL_TRIANGLES", [0, 2, 4, 4, 6, 8, 1], np.uint32, "GL_UNSIGNED_INT"),
        elements("GL_LINE_STRIP", [9, 3, 5, 1], np.uint16, "GL_UNSIGNED_SHORT"),
        elements("GL_POLYGON", [0, 1, 6, 2, 3], np.uint8, "GL_UNSIGNED_BYTE")))
    result["array_element"] = feedback(gl, array_elements)
    result["current_color_after_arrays"] = gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    result["no_color_array"] = feedback(gl, lambda gl: gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3))
    pointers(gl, size=2, stride=16)
    result["size2_stride16"] = feedback(gl, lambda gl: gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 5))
    pointers(gl, size=4)
    result["size4"] = feedback(gl, lambda gl: gl.glDrawArrays(gl.GL_TRIANGLES, 3, 6), "GL_4D_COLOR_TEXTURE")
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    pointers(gl, lit=True)
    result["lit_normal_array"] = feedback(gl, lambda gl: gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 8))
    result["errors"] = errors(gl)
    return result


register("fb_vertex_arrays", captures(_vertex_arrays))


def _interleaved(format: str, width: int, lit: bool) -> SceneFunction:
    """``width`` floats per vertex in ``format``."""

    def build(gl: GLModule) -> dict[str, JSON]:
        rng = random.Random(width)
        # Texture coordinates, colors and normals in [0, 1], positions in [-0.9, 0.9].
        data = np.array([[round(rng.uniform(0.0, 1.0) if k < width - 3 else rng.uniform(-0.9, 0.9), 3)
                          for k in range(width)] for _ in range(6)], dtype=np.float32)
        if lit:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glInterleavedArrays(getattr(gl, format), 0, data)
        # ``data`` stays referenced until the draw is done (GL keeps only a pointer).
        draw = lambda gl: gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)
        return {"capture": feedback(gl, draw, "GL_3D_COLOR_TEXTURE")}

    return captures(build)


for _format, _width, _lit in (("GL_V3F", 3, False), ("GL_C3F_V3F", 6, False), ("GL_N3F_V3F", 6, True),
                              ("GL_C4F_N3F_V3F", 10, True), ("GL_T2F_C3F_V3F", 8, False),
                              ("GL_T2F_C4F_N3F_V3F", 12, True)):
    register(f"fb_interleaved_{_format[3:].lower()}", _interleaved(_format, _width, _lit))


def _display_lists(gl: GLModule) -> dict[str, JSON]:
    """State and geometry compiled into lists replay into feedback like immediate calls."""
    base = gl.glGenLists(4)
    gl.glNewList(base, gl.GL_COMPILE)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glPassThrough(11.0)
    immediate("GL_QUADS", SQUARE)(gl)
    gl.glEndList()
    gl.glNewList(base + 1, gl.GL_COMPILE)
    gl.glPushMatrix()
    gl.glTranslatef(0.1, 0.2, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glColor4f(*color(9))
    gl.glRectf(-0.5, -0.5, 0.5, 0.5)
    immediate("GL_TRIANGLE_STRIP", SCATTER[:5])(gl)
    gl.glPopMatrix()
    gl.glEndList()
    gl.glNewList(base + 2, gl.GL_COMPILE)
    gl.glCallList(base + 1)
    gl.glRotatef(90.0, 0.0, 0.0, 1.0)
    gl.glCallList(base + 1)
    gl.glEndList()
    result: dict[str, JSON] = {}
    result["transform_list"] = feedback(gl, lambda gl: gl.glCallList(base + 1))
    result["nested"] = feedback(gl, lambda gl: gl.glCallList(base + 2))
    gl.glLoadIdentity()
    result["state_list"] = feedback(gl, lambda gl: gl.glCallList(base))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glShadeModel(gl.GL_SMOOTH)

    def compile_and_execute(gl: GLModule) -> None:
        gl.glNewList(base + 3, gl.GL_COMPILE_AND_EXECUTE)
        immediate("GL_TRIANGLES", SCATTER[:3])(gl)
        gl.glPassThrough(12.0)
        gl.glEndList()
        gl.glCallList(base + 3)

    result["compile_and_execute"] = feedback(gl, compile_and_execute)
    gl.glListBase(base)
    lists = np.array([3, 1], dtype=np.uint32)
    result["call_lists"] = feedback(gl, lambda gl: gl.glCallLists(lists))
    return result


register("fb_display_lists", captures(_display_lists))

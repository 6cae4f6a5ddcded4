"""Pixel scenes of the GLU tessellator: the Red Book's tess.c and tesswind.c shapes, tessellated by
PyOpenGL's GLU on Mesa's libGLU and by fixedgl.GLU, filled with flat colors and compared frame
against frame (registered in :data:`compat_tests.pixel_scenes.PIXEL_SCENES`, which imports this
module last).

The triangles differ (libGLU's sweep line against fixedgl's ear clipping) but cover the same
region, so the frames must agree pixel for pixel except where a rasterizer rounds an interior
edge differently: these scenes are held to :data:`MAX_DIFFERENT_PIXELS` rather than to the 1 %
of the other pixel scenes, which a missing sliver could hide in.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, add_scene
from compat_tests.pixel_scenes import PIXEL_SCENES, clear, decode, frame, glu_of, write_diff
from compat_tests.scenes.glu_tess import RECT_WITH_HOLE, RULES, STAR, WINDING_SHAPES, Contour

MAX_DIFFERENT_PIXELS = 8  # per frame, any channel more than 3/255 apart


def _compare(name: str) -> Any:
    def compare(mesa: Any, fixed: Any) -> list[str]:
        a, b = decode(mesa), decode(fixed)
        if a.shape != b.shape:
            return [f"frame sizes differ: Mesa {a.shape}, fixedgl {b.shape}"]
        different = int((np.abs(a.astype(np.int16) - b.astype(np.int16)) > 3).any(axis=-1).sum())
        if different <= MAX_DIFFERENT_PIXELS:
            return []
        return [f"{different} pixels differ (at most {MAX_DIFFERENT_PIXELS} may); "
                f"diff image: {write_diff(name, a, b)}"]

    return compare


def tess_scene(width: int, height: int) -> Any:
    """Register ``draw(gl)`` as a pixel scene held to :data:`MAX_DIFFERENT_PIXELS`."""

    def register(draw: Any) -> Any:
        name = f"px_{draw.__name__}"

        def scene(gl: GLModule) -> dict[str, Any]:
            draw(gl)
            gl.glFinish()
            return frame(gl, width, height)

        scene.__name__ = name
        PIXEL_SCENES.append(add_scene(name, scene, width=width, height=height, compare=_compare(name)))
        return draw

    return register


def _ortho(gl: GLModule, width: float, height: float) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _gl_tess(gl: GLModule, *, edge_flags: bool = False) -> Any:
    """A tessellator calling GL directly, the Red Book's way: glBegin, glVertex3dv, glEnd (and
    glEdgeFlag) as the callbacks; COMBINE returns the new point's coordinates."""
    glu = glu_of(gl)
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, gl.glBegin)
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, gl.glVertex3dv)
    glu.gluTessCallback(tess, glu.GLU_TESS_END, gl.glEnd)
    glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, lambda coords, data, weights: tuple(coords))
    if edge_flags:
        glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG, gl.glEdgeFlag)
    return tess


def _polygon(gl: GLModule, tess: Any, contours: list[Contour]) -> None:
    glu = glu_of(gl)
    glu.gluTessBeginPolygon(tess, None)
    for contour in contours:
        glu.gluTessBeginContour(tess)
        for vertex in contour:
            glu.gluTessVertex(tess, vertex, vertex)
        glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)


def _redbook_tess(gl: GLModule, *, edge_flags: bool = False, boundary: bool = False) -> None:
    """tess.c: the rectangle with a hole compiled into a display list, the star (GLU_TESS_WINDING_
    POSITIVE, with COMBINE) drawn immediately."""
    glu = glu_of(gl)
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    _ortho(gl, 450, 225)
    tess = _gl_tess(gl, edge_flags=edge_flags)
    if boundary:
        glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 1.0)
    rect = gl.glGenLists(1)
    gl.glNewList(rect, gl.GL_COMPILE)
    gl.glColor3f(1.0, 1.0, 1.0)
    _polygon(gl, tess, RECT_WITH_HOLE)
    gl.glEndList()
    gl.glCallList(rect)
    gl.glColor3f(1.0, 0.8, 0.2)
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_POSITIVE)
    _polygon(gl, tess, STAR)
    glu.gluDeleteTess(tess)
    gl.glDeleteLists(rect, 1)


@tess_scene(256, 128)
def tess_redbook_shapes(gl: GLModule) -> None:
    """tess.c filled: a white rectangle with a triangular hole, a yellow star without its
    pentagon."""
    _redbook_tess(gl)


@tess_scene(256, 128)
def tess_redbook_edge_flags(gl: GLModule) -> None:
    """tess.c with glEdgeFlag as the edge-flag callback, in GL_LINE polygon mode: only the
    region's outline is drawn."""
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _redbook_tess(gl, edge_flags=True)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)


@tess_scene(256, 128)
def tess_redbook_boundary_only(gl: GLModule) -> None:
    """tess.c with GLU_TESS_BOUNDARY_ONLY: the outlines as line loops."""
    _redbook_tess(gl, boundary=True)


@tess_scene(320, 256)
def tess_winding_rules(gl: GLModule) -> None:
    """tesswind.c's table: the four shapes (rows) under the five winding rules (columns)."""
    glu = glu_of(gl)
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    _ortho(gl, 320, 256)
    tess = _gl_tess(gl)
    colors = [(1.0, 1.0, 1.0), (0.3, 1.0, 0.4), (0.4, 0.6, 1.0), (1.0, 0.4, 0.3)]
    for row, contours in enumerate(WINDING_SHAPES.values()):
        gl.glColor3f(*colors[row])
        for column, rule in enumerate(RULES):
            glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, rule))
            gl.glLoadIdentity()
            gl.glTranslatef(64.0 * column, 64.0 * (3 - row), 0.0)
            gl.glScalef(64.0 / 450.0, 64.0 / 450.0, 1.0)
            _polygon(gl, tess, contours)
    glu.gluDeleteTess(tess)


@tess_scene(256, 128)
def tess_orientation_culled(gl: GLModule) -> None:
    """Back faces culled: a concave polygon and a convex one, each counter-clockwise and clockwise,
    with the normal computed (the triangles keep the contour's orientation) and given as +z (a
    clockwise contour then winds -1: drawn under GLU_TESS_WINDING_NEGATIVE, counter-clockwise)."""
    glu = glu_of(gl)
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    _ortho(gl, 256, 128)
    gl.glEnable(gl.GL_CULL_FACE)
    concave = [(0, 0, 0), (50, 0, 0), (50, 50, 0), (25, 20, 0), (0, 50, 0)]
    convex = [(0, 0, 0), (50, 0, 0), (60, 30, 0), (25, 55, 0), (-10, 30, 0)]
    tess = _gl_tess(gl)
    for row, normal in enumerate((None, (0.0, 0.0, 1.0))):
        if normal:
            glu.gluTessNormal(tess, *normal)
            glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_NEGATIVE)
        for column, contour in enumerate((concave, concave[::-1], convex, convex[::-1])):
            gl.glColor3f(0.2 + 0.2 * column, 1.0 - 0.4 * row, 0.5)
            gl.glLoadIdentity()
            gl.glTranslatef(12.0 + 62.0 * column, 8.0 + 64.0 * row, 0.0)
            _polygon(gl, tess, [contour])
    glu.gluDeleteTess(tess)
    gl.glDisable(gl.GL_CULL_FACE)

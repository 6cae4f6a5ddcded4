"""What the drawn fragment stages leave in the depth and stencil buffers, read back exactly:
polygon offset's depth values (fill, line and point modes, units, factor, the clamp to [0, 1]),
stencil indices after each operation with value and write masks, two-sided stencil, and occlusion
query counts behind the stencil test. Scene names start with ``fragment-ops-``."""

from __future__ import annotations

from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, scene

SIZE = 64


def _ortho(gl: GLModule) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, SIZE, 0, SIZE, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


# Window z is interpolated in float32 by llvmpipe and in float64 by fixedgl: stored depths may
# differ by one 24-bit step, so depths are compared as fractions within 1.5 steps (an offset of
# one unit is two).
DEPTH_STEP = 1.0 / (2**24 - 1)
DEPTH_TOLERANCE = {"rel_tol": 0.0, "abs_tol": 1.5 * DEPTH_STEP}


def _depths(gl: GLModule, points: tuple[tuple[int, int], ...]) -> list[float]:
    """The depth values at ``points`` (x, y), as stored (24-bit) over 2^24 - 1."""
    data = gl.glReadPixels(0, 0, SIZE, SIZE, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT)
    values = np.frombuffer(data, dtype=np.uint32) if isinstance(data, bytes) else np.asarray(data, np.uint32)
    values = values.reshape(SIZE, SIZE) >> 8
    return [int(values[y, x]) * DEPTH_STEP for x, y in points]


def _stencils(gl: GLModule, points: tuple[tuple[int, int], ...]) -> list[int]:
    data = gl.glReadPixels(0, 0, SIZE, SIZE, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    values = np.frombuffer(data, dtype=np.uint8) if isinstance(data, bytes) else np.asarray(data, np.uint8)
    values = values.reshape(SIZE, SIZE)
    return [int(values[y, x]) for x, y in points]


def _slanted_quad(gl: GLModule, z0: float, z1: float, along_y: bool = False) -> None:
    gl.glBegin(gl.GL_QUADS)
    corners = ((0, 0, z0), (SIZE, 0, z0), (SIZE, SIZE, z1), (0, SIZE, z1)) if along_y else \
        ((0, 0, z0), (SIZE, 0, z1), (SIZE, SIZE, z1), (0, SIZE, z0))
    for x, y, z in corners:
        gl.glVertex3f(x, y, z)
    gl.glEnd()


FILL_CASES = {  # label: (factor, units, z at x (or y) = 0, z at x (or y) = 64, along y)
    "units 1000": (0.0, 1000.0, 0.0, 0.0, False), "units 1": (0.0, 1.0, 0.0, 0.0, False),
    "units -3": (0.0, -3.0, 0.0, 0.0, False), "none": (0.0, 0.0, 0.0, 0.0, False),
    "factor 1 along x": (1.0, 0.0, -0.5, 0.5, False), "factor 1 along y": (1.0, 0.0, 0.3, -0.2, True),
    "factor 2 units 1": (2.0, 1.0, -0.5, 0.9, False), "factor -1.5 units -2": (-1.5, -2.0, 0.2, -0.7, False),
    "clamped to 1": (0.0, 1e7, 0.5, 0.5, False), "clamped to 0": (0.0, -1e7, -0.5, -0.5, False),
}
PROBES = ((5, 10), (40, 10), (20, 50), (63, 63))


@scene(name="fragment-ops-polygon-offset-fill", width=SIZE, height=SIZE, **DEPTH_TOLERANCE)
def polygon_offset_fill(gl: GLModule) -> dict[str, Any]:
    """Depth values of quads drawn with GL_POLYGON_OFFSET_FILL for several factors and units
    (and with the enable off: no offset)."""
    _ortho(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    out: dict[str, Any] = {}
    for enabled in (True, False):
        (gl.glEnable if enabled else gl.glDisable)(gl.GL_POLYGON_OFFSET_FILL)
        for label, (factor, units, z0, z1, along_y) in FILL_CASES.items():
            gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
            gl.glPolygonOffset(factor, units)
            _slanted_quad(gl, z0, z1, along_y)
            out[f"{label}, {'on' if enabled else 'off'}"] = _depths(gl, PROBES)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDepthRange(0.25, 0.75)  # the offset depth against a narrower depth range
    for label, units in (("up", 1e7), ("down", -1e7), ("a little", 1000.0)):
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glPolygonOffset(0.0, units)
        _slanted_quad(gl, 0.0, 0.0)
        out[f"depth range 0.25-0.75, {label}"] = _depths(gl, PROBES)
    out["error"] = gl.glGetError()
    return out


@scene(name="fragment-ops-polygon-offset-line-point", width=SIZE, height=SIZE, **DEPTH_TOLERANCE)
def polygon_offset_line_point(gl: GLModule) -> dict[str, Any]:
    """A slanted triangle in GL_LINE and GL_POINT mode: its edges and vertices offset only when
    GL_POLYGON_OFFSET_LINE / _POINT is on (GL_POLYGON_OFFSET_FILL does not apply to them);
    lines and points drawn as such are never offset."""
    _ortho(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glPolygonOffset(1.0, 50.0)
    triangle = ((8.5, 8.5, -0.5), (56.5, 8.5, 0.5), (8.5, 56.5, 0.1))
    probes = ((8, 8), (30, 8), (8, 30), (56, 8), (8, 56))
    out: dict[str, Any] = {}
    for mode in ("GL_LINE", "GL_POINT"):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        for enable in ("GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT"):
            gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
            gl.glEnable(getattr(gl, enable))
            gl.glBegin(gl.GL_TRIANGLES)
            for vertex in triangle:
                gl.glVertex3f(*vertex)
            gl.glEnd()
            gl.glDisable(getattr(gl, enable))
            out[f"{mode}, {enable}"] = _depths(gl, probes)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
    gl.glEnable(gl.GL_POLYGON_OFFSET_POINT)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(8.5, 8.5, -0.5)
    gl.glVertex3f(56.5, 8.5, 0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(8.5, 56.5, 0.1)
    gl.glEnd()
    out["line and point primitives"] = _depths(gl, probes)
    out["error"] = gl.glGetError()
    return out


STENCIL_OPS = ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP",
               "GL_DECR_WRAP")


@scene(name="fragment-ops-stencil-values", width=SIZE, height=SIZE)
def stencil_values(gl: GLModule) -> dict[str, Any]:
    """Stencil indices after each operation as the outcome of a failing stencil test, a failing
    depth test and a pass, from 0, 1 and 255, with write masks 0xFF and 0x5A and reference 0x13."""
    _ortho(gl)
    out: dict[str, Any] = {}
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClearDepth(0.5)
    for start in (0, 1, 255):
        for write_mask in (0xFF, 0x5A):
            for op in STENCIL_OPS:
                row = []
                for outcome in ("sfail", "zfail", "zpass"):
                    gl.glStencilMask(0xFF)
                    gl.glClearStencil(start)
                    gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
                    gl.glStencilMask(write_mask)
                    gl.glStencilFunc(gl.GL_NEVER if outcome == "sfail" else gl.GL_ALWAYS, 0x13, 0xFF)
                    gl.glDepthFunc(gl.GL_NEVER if outcome == "zfail" else gl.GL_ALWAYS)
                    ops = [gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP]
                    ops[("sfail", "zfail", "zpass").index(outcome)] = getattr(gl, op)
                    gl.glStencilOp(*ops)
                    gl.glRectf(0, 0, 16, 16)
                    row.append(_stencils(gl, ((4, 4),))[0])
                out[f"{op} from {start} mask {write_mask:#x}"] = row
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glStencilMask(0xFF)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    for _ in range(300):  # GL_INCR saturates at 255
        gl.glRectf(0, 0, 8, 8)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR_WRAP)
    for _ in range(3):
        gl.glRectf(4, 4, 12, 12)
    out["overlaps"] = _stencils(gl, ((2, 2), (6, 6), (10, 10), (20, 20)))
    gl.glStencilFunc(gl.GL_ALWAYS, 300, 0xFF)  # the reference is clamped to 255
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glRectf(30, 30, 40, 40)
    gl.glStencilFunc(gl.GL_ALWAYS, -5, 0xFF)  # and to 0
    gl.glRectf(40, 40, 50, 50)
    out["clamped references"] = _stencils(gl, ((35, 35), (45, 45)))
    out["error"] = gl.glGetError()
    return out


@scene(name="fragment-ops-stencil-two-sided", width=SIZE, height=SIZE)
def stencil_two_sided(gl: GLModule) -> dict[str, Any]:
    """Front faces (counter-clockwise, then glFrontFace(GL_CW) clockwise) take the front stencil
    state, back faces the back state; points, lines and bitmaps are front facing."""
    _ortho(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glClearStencil(10)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_ALWAYS, 3, 0xFF)
    gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_ALWAYS, 7, 0xFF)
    gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glStencilMaskSeparate(gl.GL_BACK, 0x0F)
    gl.glRectf(0, 0, 8, 8)  # counter-clockwise
    gl.glRectf(16, 0, 8, 8)  # clockwise
    gl.glFrontFace(gl.GL_CW)
    gl.glRectf(16, 0, 24, 8)
    gl.glRectf(32, 0, 24, 8)
    gl.glFrontFace(gl.GL_CCW)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(0, 20.5)
    gl.glVertex2f(30, 20.5)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(40.5, 20.5)
    gl.glEnd()
    gl.glRasterPos2i(50, 20)
    gl.glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, bytes([0xFF]))
    out = {"stencil": _stencils(gl, ((4, 4), (12, 4), (20, 4), (28, 4), (10, 20), (40, 20), (52, 20)))}
    gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_EQUAL, 11, 0xFF)
    gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_EQUAL, 7, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_ZERO)
    gl.glStencilMaskSeparate(gl.GL_BACK, 0xFF)
    gl.glRectf(64, 0, 0, 8)  # clockwise: back; only where the index is 7
    out["after back test"] = _stencils(gl, ((4, 4), (12, 4), (20, 4), (28, 4), (40, 4)))
    out["error"] = gl.glGetError()
    return out


@scene(name="fragment-ops-occlusion-behind-stencil", width=SIZE, height=SIZE)
def occlusion_behind_stencil(gl: GLModule) -> dict[str, Any]:
    """GL_SAMPLES_PASSED counts the samples that pass the stencil and depth tests (and not the
    ones the stencil test rejects), with and without writing color."""
    _ortho(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glRectf(0, 0, 32, 64)  # the left half
    query = gl.glGenQueries(1)
    query = int(np.asarray(query).reshape(-1)[0])
    counts = []
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    for func, color in (("GL_EQUAL", True), ("GL_NOTEQUAL", True), ("GL_EQUAL", False), ("GL_NEVER", True)):
        gl.glStencilFunc(getattr(gl, func), 1, 0xFF)
        gl.glColorMask(color, color, color, color)
        gl.glBeginQuery(gl.GL_SAMPLES_PASSED, query)
        gl.glRectf(16, 16, 48, 48)
        gl.glEndQuery(gl.GL_SAMPLES_PASSED)
        counts.append(int(gl.glGetQueryObjectuiv(query, gl.GL_QUERY_RESULT)))
    return {"counts": counts, "error": gl.glGetError()}


@scene(name="fragment-ops-polygon-offset-feedback", width=SIZE, height=SIZE)
def polygon_offset_feedback(gl: GLModule) -> dict[str, Any]:
    """Feedback vertices of a slanted triangle under polygon offset, filled and in line and point
    mode: Mesa moves them by the factor term only (its feedback has no depth buffer, so units move
    nothing), and only for the modes whose enable is on."""
    _ortho(gl)
    out: dict[str, Any] = {}
    cases = (("GL_FILL", "GL_POLYGON_OFFSET_FILL", 0.0, 100000.0),
             ("GL_FILL", "GL_POLYGON_OFFSET_FILL", 2.0, 5.0),
             ("GL_FILL", "GL_POLYGON_OFFSET_LINE", 2.0, 5.0),
             ("GL_LINE", "GL_POLYGON_OFFSET_LINE", -1.0, 5.0),
             ("GL_POINT", "GL_POLYGON_OFFSET_POINT", 1.0, 0.0),
             ("GL_POINT", "GL_POLYGON_OFFSET_FILL", 1.0, 0.0))
    for mode, enable, factor, units in cases:
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glEnable(getattr(gl, enable))
        gl.glPolygonOffset(factor, units)
        gl.glFeedbackBuffer(100, gl.GL_3D)
        gl.glRenderMode(gl.GL_FEEDBACK)
        gl.glBegin(gl.GL_TRIANGLES)
        for vertex in ((1.0, 1.0, 0.0), (30.0, 1.0, 0.5), (1.0, 30.0, 0.0)):
            gl.glVertex3f(*vertex)
        gl.glEnd()
        records = gl.glRenderMode(gl.GL_RENDER)
        gl.glDisable(getattr(gl, enable))
        out[f"{mode} {enable} {factor} {units}"] = [[float(c) for c in vertex.vertex]
                                                    for record in records for vertex in record[1:]]
    out["error"] = gl.glGetError()
    return out

"""``python -m compat_tests.glu.mesa_feedback OUTPUT < request.json``: libGLU quadrics on Mesa.

Draws each case with PyOpenGL's ``OpenGL.GLU`` (the real libGLU, whose GL calls go to OSMesa)
in GL_FEEDBACK mode with GL_4D_COLOR_TEXTURE, once per lighting run of
:func:`compat_tests.glu.cases.setup` ("A" and "B": together the colors give each vertex's normal,
the window coordinates its position). It also draws *calibration* primitives, ``count`` vertices
of a ``mode`` whose texture s is the vertex number, which show how Mesa's feedback decomposes
that primitive (which vertices each token carries, in which order).

Request ``{"cases": [{"case": Case.to_json(), "size": floats}], "calibrations": [[mode, count]]}``.
Output ``{"info": {...}, "cases": [{"A": stream, "B": stream} | {"error": text}],
"calibrations": [stream]}``, each stream the raw feedback values (parsed by
:func:`compat_tests.glu.cases.parse_feedback`).

Pitfalls handled as in ``fixedgl/conformance/worker.py``: the raw glFeedbackBuffer and
glRenderMode entry points are used (PyOpenGL's glRenderMode wrapper fails leaving feedback mode
on Python 3.11); the OSMesa context is always destroyed, or llvmpipe can spin instead of exiting.
"""

from __future__ import annotations

import ctypes
import json
import os
import sys
import traceback
from collections.abc import Callable
from typing import Any

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import OpenGL  # noqa: E402

OpenGL.ERROR_CHECKING = False  # before OpenGL.GL is imported; errors are read with glGetError

from OpenGL import GL, GLU, arrays, osmesa  # noqa: E402
from OpenGL.raw.GL.VERSION import GL_1_0 as raw  # noqa: E402

from compat_tests.glu.cases import RUNS, calibration_setup, calibration_vertex, draw, setup  # noqa: E402


def feedback(size: int, body: Callable[[], None]) -> list[float]:
    """Run ``body`` in feedback mode (GL_4D_COLOR_TEXTURE, ``size`` floats): the values written."""
    buffer = (ctypes.c_float * size)()
    raw.glFeedbackBuffer(size, GL.GL_4D_COLOR_TEXTURE, buffer)
    raw.glRenderMode(GL.GL_FEEDBACK)
    try:
        body()
    finally:
        written = raw.glRenderMode(GL.GL_RENDER)
    error = GL.glGetError()
    if error:
        raise RuntimeError(f"glGetError {error:#x}")
    if written < 0:
        raise RuntimeError(f"the feedback buffer ({size} floats) overflowed")
    return [float(v) for v in buffer[:written]]


def draw_case(entry: dict[str, Any]) -> dict[str, Any]:
    quadric = GLU.gluNewQuadric()
    try:
        result: dict[str, Any] = {}
        for run in RUNS:
            setup(GL, run)
            result[run] = feedback(entry["size"], lambda: draw(GLU, quadric, entry["case"]))
        return result
    finally:
        GLU.gluDeleteQuadric(quadric)


def calibrate(mode: int, count: int) -> list[float]:
    calibration_setup(GL)

    def body() -> None:
        GL.glBegin(mode)
        for k in range(count):
            GL.glTexCoord2f(float(k), 0.0)
            GL.glVertex3f(*calibration_vertex(k, count))
        GL.glEnd()

    return feedback(64 * count + 64, body)


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python -m compat_tests.glu.mesa_feedback OUTPUT < request.json", file=sys.stderr)
        return 2
    request = json.load(sys.stdin)
    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    if not context:
        print("OSMesaCreateContextExt failed", file=sys.stderr)
        return 1
    try:
        framebuffer = arrays.GLubyteArray.zeros((4, 4, 4))
        if not osmesa.OSMesaMakeCurrent(context, framebuffer, GL.GL_UNSIGNED_BYTE, 4, 4):
            print("OSMesaMakeCurrent failed", file=sys.stderr)
            return 1
        cases = []
        for entry in request["cases"]:
            try:
                cases.append(draw_case(entry))
            except Exception:  # one failing case must not lose the others
                cases.append({"error": traceback.format_exc()})
        calibrations = [calibrate(mode, count) for mode, count in request["calibrations"]]
        info = {key: GL.glGetString(getattr(GL, f"GL_{key.upper()}")).decode()
                for key in ("vendor", "renderer", "version")}
    finally:
        osmesa.OSMesaDestroyContext(context)
    with open(argv[0], "w") as output:
        json.dump({"info": info, "cases": cases, "calibrations": calibrations}, output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

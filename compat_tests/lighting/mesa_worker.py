"""Light states with real Mesa: run as a script, JSON states on stdin, JSON colors on stdout.

    PYOPENGL_PLATFORM=osmesa python mesa_worker.py < states.json > results.json

Input ``{"states": [state, ...]}`` (see ``lit_states``). For each state the worker applies it to
an OSMesa context, then in GL_FEEDBACK mode with GL_3D_COLOR draws one GL_POINTS primitive with
glColor4f / glNormal3f / glVertex3f per vertex. Each point comes back as GL_POINT_TOKEN followed
by window x, y, z and the clamped primary color r, g, b, a. Output
``{"renderer", "version", "results": [{"primary": (N, 4) or None, "window": (N, 3), "error"}]}``.

Pitfalls handled (REFERENCE section 2): PyOpenGL's glRenderMode wrapper fails leaving feedback
mode on Python 3.11, so the raw entry points are used and the float buffer is parsed here; the
OSMesa context is always destroyed, even on an exception, or llvmpipe can spin instead of exiting.
"""

from __future__ import annotations

import ctypes
import json
import os
import sys
import traceback

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import OpenGL  # noqa: E402

OpenGL.ERROR_CHECKING = False  # before OpenGL.GL is imported; errors are read with glGetError

from lit_states import apply_state  # noqa: E402  (this script's directory is on sys.path)
from OpenGL import GL, arrays, osmesa  # noqa: E402
from OpenGL.raw.GL.VERSION import GL_1_0 as raw  # noqa: E402

VALUES_PER_POINT = 8  # GL_POINT_TOKEN, x, y, z, r, g, b, a


def draw_feedback(state: dict) -> dict:
    """Apply ``state`` and read back the lit primary color of every vertex."""
    vertices, normals, colors = state["vertices"], state["normals"], state["colors"]
    count = len(vertices)
    size = VALUES_PER_POINT * count + 16
    buffer = (ctypes.c_float * size)()
    apply_state(GL, state)
    error = GL.glGetError()
    if error:
        return {"primary": None, "window": None, "error": f"glGetError {error:#x} after setting the state"}
    raw.glFeedbackBuffer(size, GL.GL_3D_COLOR, buffer)
    raw.glRenderMode(GL.GL_FEEDBACK)
    GL.glBegin(GL.GL_POINTS)
    for v, n, c in zip(vertices, normals, colors, strict=True):
        GL.glColor4f(*c)
        GL.glNormal3f(*n)
        GL.glVertex3f(*v)
    GL.glEnd()
    written = raw.glRenderMode(GL.GL_RENDER)
    error = GL.glGetError()
    if error:
        return {"primary": None, "window": None, "error": f"glGetError {error:#x} after drawing"}
    values = list(buffer[:max(written, 0)])
    if written != VALUES_PER_POINT * count:
        return {"primary": None, "window": None,
                "error": f"feedback returned {written} values for {count} points (clipped or overflow)"}
    points = [values[i:i + VALUES_PER_POINT] for i in range(0, written, VALUES_PER_POINT)]
    if any(int(p[0]) != int(GL.GL_POINT_TOKEN) for p in points):
        return {"primary": None, "window": None,
                "error": "feedback buffer holds a token other than GL_POINT_TOKEN"}
    return {"primary": [p[4:8] for p in points], "window": [p[1:4] for p in points], "error": None}


def main() -> int:
    states = json.load(sys.stdin)["states"]
    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    if not context:
        json.dump({"error": "OSMesaCreateContextExt failed"}, sys.stdout)
        return 2
    try:
        framebuffer = arrays.GLubyteArray.zeros((4, 4, 4))
        if not osmesa.OSMesaMakeCurrent(context, framebuffer, GL.GL_UNSIGNED_BYTE, 4, 4):
            json.dump({"error": "OSMesaMakeCurrent failed"}, sys.stdout)
            return 2
        GL.glViewport(0, 0, 4, 4)
        results = []
        for state in states:
            try:
                results.append(draw_feedback(state))
            except Exception:  # one bad state must not lose the others
                raw.glRenderMode(GL.GL_RENDER)
                results.append({"primary": None, "window": None, "error": traceback.format_exc()})
        output = {
            "renderer": GL.glGetString(GL.GL_RENDERER).decode(),
            "version": GL.glGetString(GL.GL_VERSION).decode(),
            "results": results,
        }
    finally:
        osmesa.OSMesaDestroyContext(context)
    json.dump(output, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Light states with real Mesa: JSON states on stdin, JSON colors on stdout.

    python -m fixedgl.conformance.worker --route osmesa|egl < states.json > results.json

Input ``{"states": [state, ...]}`` (see :mod:`fixedgl.conformance.states`). For each state the
worker applies it to a Mesa context, then in GL_FEEDBACK mode with GL_3D_COLOR draws one GL_POINTS
primitive with glColor4f / glNormal3f / glVertex3f per vertex. Each point comes back as
GL_POINT_TOKEN followed by window x, y, z and the clamped primary color r, g, b, a. A GL_TRIANGLES
state draws ``state["triangles"]`` instead; each comes back as GL_POLYGON_TOKEN, 3, and three
such vertices (the back color when two-sided and facing away), and each vertex is reported from
the first triangle that holds it. Output
``{"route", "renderer", "version", "results": [{"primary": (N, 4) or None, "window": (N, 3),
"error"}]}``, or ``{"error": ...}`` (exit status 2) when no context can be made.

Two routes to the same llvmpipe fixed-function pipeline:

* ``osmesa``: ``PYOPENGL_PLATFORM=osmesa``, an OSMesa context on a 4x4 RGBA8 client buffer.
* ``egl``: ``PYOPENGL_PLATFORM=egl``, a desktop-GL (compatibility profile) context on Mesa's
  surfaceless platform (``eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)``, or
  ``eglGetDisplay`` with ``EGL_PLATFORM=surfaceless`` when the extension is missing), current on
  a 4x4 pbuffer, or on no surface with a 4x4 framebuffer object when pbuffers are not offered.
  Feedback reads no pixels; the framebuffer only has to be complete. For systems whose Mesa has
  no OSMesa (removed in Mesa 25.1). ``FIXEDGL_EGL_SURFACE=none`` skips the pbuffer (the FBO path).

Pitfalls handled (REFERENCE section 2): PyOpenGL's glRenderMode wrapper fails leaving feedback
mode on Python 3.11, so the raw entry points are used and the float buffer is parsed here; the
context is always destroyed, even on an exception, or llvmpipe can spin instead of exiting.
PyOpenGL 3.1.10's EGL bindings cannot be imported with ``OpenGL.ERROR_CHECKING = False`` (their
error checker is missing then), so EGL is imported first and GL's checking is turned off after.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import sys
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

ROUTES = ("osmesa", "egl")
SIZE = 4  # framebuffer and viewport width and height
VALUES_PER_POINT = 8  # GL_POINT_TOKEN, x, y, z, r, g, b, a
EGL_PLATFORM_SURFACELESS_MESA = 0x31DD  # EGL_MESA_platform_surfaceless (not in PyOpenGL 3.1.10)


class NoContext(RuntimeError):
    """The route cannot make a context current."""


def _import_gl(route: str) -> tuple[Any, Any]:
    """(OpenGL.GL, the raw GL 1.0 entry points), for ``route``'s platform, error checking off."""
    if "OpenGL.platform" in sys.modules and os.environ.get("PYOPENGL_PLATFORM") != route:
        # ``import fixedgl`` (run by ``python -m``) already made PyOpenGL choose its platform.
        raise NoContext(f"start the worker with PYOPENGL_PLATFORM={route} in its environment")
    os.environ["PYOPENGL_PLATFORM"] = route
    import OpenGL

    if route == "egl":
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        from OpenGL import EGL  # noqa: F401  (before ERROR_CHECKING is turned off, see above)
    OpenGL.ERROR_CHECKING = False  # errors are read with glGetError
    from OpenGL import GL
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw

    return GL, raw


@contextmanager
def osmesa_context(GL: Any) -> Iterator[None]:
    from OpenGL import arrays, osmesa

    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    if not context:
        raise NoContext("OSMesaCreateContextExt failed")
    try:
        framebuffer = arrays.GLubyteArray.zeros((SIZE, SIZE, 4))
        if not osmesa.OSMesaMakeCurrent(context, framebuffer, GL.GL_UNSIGNED_BYTE, SIZE, SIZE):
            raise NoContext("OSMesaMakeCurrent failed")
        yield
    finally:
        osmesa.OSMesaDestroyContext(context)


def _egl_display(EGL: Any) -> Any:
    extensions = EGL.eglQueryString(EGL.EGL_NO_DISPLAY, EGL.EGL_EXTENSIONS) or b""
    if b"EGL_MESA_platform_surfaceless" in extensions and b"EGL_EXT_platform_base" in extensions:
        from OpenGL.EGL.EXT.platform_base import eglGetPlatformDisplayEXT

        display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL.EGL_DEFAULT_DISPLAY, None)
        if display:
            return display
    return EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)  # EGL_PLATFORM=surfaceless picks the platform


@contextmanager
def egl_context(GL: Any) -> Iterator[None]:
    from OpenGL import EGL

    display = _egl_display(EGL)
    if not display:
        raise NoContext("no EGL display (eglGetPlatformDisplayEXT / eglGetDisplay)")
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor)):
        raise NoContext("eglInitialize failed")
    context = surface = framebuffer = None
    try:
        if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
            raise NoContext("eglBindAPI(EGL_OPENGL_API) failed")
        config, count = EGL.EGLConfig(), EGL.EGLint()
        pbuffer = os.environ.get("FIXEDGL_EGL_SURFACE", "pbuffer") != "none"  # "none": test the FBO path
        for surface_bit in (EGL.EGL_PBUFFER_BIT, 0) if pbuffer else (0,):
            wanted = [EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_RED_SIZE, 8,
                      EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8,
                      EGL.EGL_SURFACE_TYPE, surface_bit]  # 0: any (the default asks for windows)
            attributes = (EGL.EGLint * (len(wanted) + 1))(*wanted, EGL.EGL_NONE)
            if EGL.eglChooseConfig(display, attributes, ctypes.pointer(config), 1, ctypes.pointer(count)) \
                    and count.value:
                break
        else:
            raise NoContext("eglChooseConfig found no desktop-GL config")
        context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, None)  # compatibility
        if not context:
            raise NoContext("eglCreateContext failed")
        if surface_bit:
            size = (EGL.EGLint * 5)(EGL.EGL_WIDTH, SIZE, EGL.EGL_HEIGHT, SIZE, EGL.EGL_NONE)
            surface = EGL.eglCreatePbufferSurface(display, config, size) or None
        draw = surface or EGL.EGL_NO_SURFACE
        if not EGL.eglMakeCurrent(display, draw, draw, context):
            raise NoContext("eglMakeCurrent failed")
        if surface is None:  # surfaceless: no default framebuffer, draw into an FBO
            framebuffer = GL.glGenFramebuffers(1)
            renderbuffer = GL.glGenRenderbuffers(1)
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, renderbuffer)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, SIZE, SIZE)
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
            GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER,
                                         renderbuffer)
        yield
    finally:
        if context is not None:
            EGL.eglMakeCurrent(display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
            if surface is not None:
                EGL.eglDestroySurface(display, surface)
            EGL.eglDestroyContext(display, context)
        EGL.eglTerminate(display)


def draw_feedback(GL: Any, raw: Any, state: dict) -> dict:
    """Apply ``state`` and read back the lit primary color and window coordinates of every vertex.

    GL_POINTS states: one point per vertex. GL_TRIANGLES states: the triangles of
    ``state["triangles"]``, each vertex read from the first triangle that holds it (feedback gives
    a two-sided triangle's back colors when it faces away in window space)."""
    from fixedgl.conformance.states import apply_state

    apply_state(GL, state)
    error = GL.glGetError()
    if error:
        return {"primary": None, "window": None, "error": f"glGetError {error:#x} after setting the state"}
    triangles = state.get("triangles") if state.get("primitive") == "GL_TRIANGLES" else None
    return feedback(GL, raw, state["vertices"], state["normals"], state["colors"], triangles)


def feedback(GL: Any, raw: Any, vertices: Any, normals: Any, colors: Any = None, triangles: Any = None
             ) -> dict:
    """Draw ``vertices`` with ``normals`` (and ``colors``; None: the current color) under the
    current state in GL_FEEDBACK / GL_3D_COLOR mode, as points, or as ``triangles`` (index
    triples) when given; ``{"primary": (N, 4), "window": (N, 3), "error": None}`` or, when the
    stream is not one record per point (or triangle), an error with None values. Also used by
    the speed benchmark (``fixedgl.bench.mesa``) to read Mesa's colors of its scenes."""
    count = len(vertices)
    order = [i for triangle in triangles for i in triangle] if triangles else list(range(count))
    # A point: token, x, y, z, r, g, b, a; a triangle: token, 3, and x, y, z, r, g, b, a per vertex.
    expected = len(triangles) * (2 + 3 * (VALUES_PER_POINT - 1)) if triangles else VALUES_PER_POINT * count
    size = expected + 16
    buffer = (ctypes.c_float * size)()
    raw.glFeedbackBuffer(size, GL.GL_3D_COLOR, buffer)
    raw.glRenderMode(GL.GL_FEEDBACK)
    GL.glBegin(GL.GL_TRIANGLES if triangles else GL.GL_POINTS)
    for i in order:
        if colors is not None:
            GL.glColor4f(*colors[i])
        GL.glNormal3f(*normals[i])
        GL.glVertex3f(*vertices[i])
    GL.glEnd()
    written = raw.glRenderMode(GL.GL_RENDER)
    error = GL.glGetError()
    if error:
        return {"primary": None, "window": None, "error": f"glGetError {error:#x} after drawing"}
    values = list(buffer[:max(written, 0)])
    what = f"{len(triangles)} triangles" if triangles else f"{count} points"
    if written != expected:
        return {"primary": None, "window": None,
                "error": f"feedback returned {written} values for {what} (clipped, culled or overflow)"}
    if triangles:
        stride = 2 + 3 * (VALUES_PER_POINT - 1)
        records = [values[i:i + stride] for i in range(0, written, stride)]
        if any(int(r[0]) != int(GL.GL_POLYGON_TOKEN) or int(r[1]) != 3 for r in records):
            return {"primary": None, "window": None,
                    "error": "feedback buffer holds something other than 3-vertex GL_POLYGON_TOKENs"}
        per_vertex: dict[int, list[float]] = {}
        for triangle, record in zip(triangles, records, strict=True):
            for k, i in enumerate(triangle):
                per_vertex.setdefault(i, record[2 + 7 * k:2 + 7 * (k + 1)])
        points = [[0.0, *per_vertex[i]] for i in range(count)]
    else:
        points = [values[i:i + VALUES_PER_POINT] for i in range(0, written, VALUES_PER_POINT)]
        if any(int(p[0]) != int(GL.GL_POINT_TOKEN) for p in points):
            return {"primary": None, "window": None,
                    "error": "feedback buffer holds a token other than GL_POINT_TOKEN"}
    return {"primary": [p[4:8] for p in points], "window": [p[1:4] for p in points], "error": None}


def light_states(route: str, states: list[dict]) -> dict:
    """Light ``states`` on a fresh context of ``route``: the worker's output (see above)."""
    GL, raw = _import_gl(route)
    context = osmesa_context if route == "osmesa" else egl_context
    with context(GL):
        GL.glViewport(0, 0, SIZE, SIZE)
        results = []
        for state in states:
            try:
                results.append(draw_feedback(GL, raw, state))
            except Exception:  # one bad state must not lose the others
                raw.glRenderMode(GL.GL_RENDER)
                results.append({"primary": None, "window": None, "error": traceback.format_exc()})
        return {"route": route, "renderer": GL.glGetString(GL.GL_RENDERER).decode(),
                "version": GL.glGetString(GL.GL_VERSION).decode(), "results": results}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m fixedgl.conformance.worker")
    default = os.environ.get("PYOPENGL_PLATFORM")
    parser.add_argument("--route", choices=ROUTES, default=default if default in ROUTES else "osmesa")
    args = parser.parse_args(argv)
    states = json.load(sys.stdin)["states"]
    try:
        output = light_states(args.route, states)
    except Exception as exc:  # no context (or no library): say why, in the output
        json.dump({"error": f"{args.route}: {type(exc).__name__}: {exc}"}, sys.stdout)
        return 2
    json.dump(output, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())

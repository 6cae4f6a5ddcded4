"""GL_RASTERIZER_DISCARD (GL 3.0's enable, which Mesa's compatibility contexts accept) against Mesa.

Its query through glIsEnabled and every glGet, glEnable between glBegin and glEnd, glPushAttrib
(no group saves it in Mesa 22.3), display lists, and its effect: a frame drawn with it on (points,
lines, triangles, glRect, glClear of every buffer, glAccum, glDrawPixels, glCopyPixels,
glBitmap, whose raster position stays) is left as it was, the errors of those calls are still
reported, and feedback and selection still see the primitives (but not the pixel rectangles).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, add_scene
from compat_tests.scenes.capture import compare_captures, feedback, selection
from compat_tests.scenes.common import GETTERS, errors, get

Call = Callable[[GLModule], Any]
SIZE = 8
BAD_ENUM = 0x1234


def register(name: str, function: Call, **options: Any) -> None:
    add_scene(f"discard-{name}", function, width=SIZE, height=SIZE, **options)


def discard_state(gl: GLModule) -> dict[str, Any]:
    """The enable through glIsEnabled and every glGet."""
    return {"is_enabled": gl.glIsEnabled(gl.GL_RASTERIZER_DISCARD),
            **{getter: get(gl, "GL_RASTERIZER_DISCARD", getter) for getter in GETTERS}}


def _toggles(gl: GLModule) -> Any:
    """Default, enabled, disabled, each with the error flag."""
    states = [discard_state(gl)]
    for call in (gl.glEnable, gl.glDisable):
        call(gl.GL_RASTERIZER_DISCARD)
        states.append({"errors": errors(gl), **discard_state(gl)})
    return states


def _inside_begin(gl: GLModule) -> Any:
    gl.glBegin(gl.GL_POINTS)
    gl.glEnable(gl.GL_RASTERIZER_DISCARD)
    gl.glEnd()
    return {"errors": errors(gl), **discard_state(gl)}


def _attrib(mask: str) -> Call:
    def run(gl: GLModule) -> Any:
        found = []
        for on in (True, False):
            (gl.glEnable if on else gl.glDisable)(gl.GL_RASTERIZER_DISCARD)
            gl.glPushAttrib(getattr(gl, mask))
            (gl.glDisable if on else gl.glEnable)(gl.GL_RASTERIZER_DISCARD)
            gl.glPopAttrib()
            found.append({"errors": errors(gl), **discard_state(gl)})
        return found
    return run


def _list(mode: str) -> Call:
    def run(gl: GLModule) -> Any:
        name = gl.glGenLists(1)
        gl.glNewList(name, getattr(gl, mode))
        gl.glEnable(gl.GL_RASTERIZER_DISCARD)
        gl.glEndList()
        compiled = discard_state(gl)
        gl.glDisable(gl.GL_RASTERIZER_DISCARD)
        gl.glCallList(name)
        return {"errors": errors(gl), "after_compile": compiled, "after_call": discard_state(gl)}
    return run


def _window_projection(gl: GLModule) -> None:
    """Window coordinates: vertex (x, y) lands at pixel corner (x, y)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, SIZE, 0, SIZE, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _read(gl: GLModule, format: str, type: str) -> list[Any]:
    data = gl.glReadPixels(0, 0, SIZE, SIZE, getattr(gl, format), getattr(gl, type))
    dtype = np.uint8 if type == "GL_UNSIGNED_BYTE" else np.float32
    if isinstance(data, bytes):
        return np.frombuffer(data, dtype=dtype).tolist()
    return np.asarray(data, dtype=dtype).ravel().tolist()


def frame(gl: GLModule) -> dict[str, Any]:
    """Every buffer read back, and the raster position."""
    return {"color": _read(gl, "GL_RGBA", "GL_UNSIGNED_BYTE"),
            "depth": _read(gl, "GL_DEPTH_COMPONENT", "GL_FLOAT"),
            "stencil": _read(gl, "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE"),
            "raster_position": get(gl, "GL_CURRENT_RASTER_POSITION")}


def _clear_to(gl: GLModule, color: tuple[float, ...], depth: float, stencil: int, accum: tuple[float, ...]
              ) -> None:
    gl.glClearColor(*color)
    gl.glClearDepth(depth)
    gl.glClearStencil(stencil)
    gl.glClearAccum(*accum)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT
               | gl.GL_ACCUM_BUFFER_BIT)


def _primitives(gl: GLModule) -> None:
    """Points, lines, a triangle and a rectangle covering the window, depth and stencil written."""
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_POINTS)
    for x in range(SIZE):
        gl.glVertex3f(x + 0.5, 0.5, 0.25)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(0.0, 2.5, 0.25)
    gl.glVertex3f(SIZE, 2.5, 0.25)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(0.0, 3.0, 0.5)
    gl.glVertex3f(SIZE, 3.0, 0.5)
    gl.glVertex3f(0.0, SIZE, 0.5)
    gl.glEnd()
    gl.glRectf(4.0, 4.0, SIZE, SIZE)


def _pixel_rectangles(gl: GLModule) -> None:
    """glDrawPixels, glCopyPixels, glAccum and glBitmap (which moves the raster position)."""
    gl.glRasterPos2f(1.0, 1.0)
    gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes([0, 255, 255, 255] * 4))
    gl.glRasterPos2f(5.0, 1.0)
    gl.glCopyPixels(0, 6, 2, 2, gl.GL_COLOR)
    gl.glAccum(gl.GL_LOAD, 1.0)
    gl.glAccum(gl.GL_RETURN, 0.5)
    # After glAccum: Mesa caches bitmaps and glAccum does not draw the cache first.
    gl.glRasterPos2f(3.0, 5.0)
    gl.glBitmap(8, 2, 0.0, 0.0, 2.0, 1.0, bytes([0xFF] * 8))  # rows 4-aligned


def _setup_frame(gl: GLModule) -> None:
    _window_projection(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
    # A partly different frame to copy and accumulate: the top-left corner green.
    _clear_to(gl, (1.0, 0.0, 0.0, 1.0), 1.0, 0, (0.0, 0.5, 0.0, 1.0))
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glRectf(0.0, 6.0, 2.0, SIZE)


def _discarded_frame(gl: GLModule) -> Any:
    """The same frame drawn with the enable on and off: with it on nothing changes."""
    _setup_frame(gl)
    gl.glEnable(gl.GL_RASTERIZER_DISCARD)
    before = frame(gl)
    _clear_to(gl, (0.0, 1.0, 0.0, 1.0), 0.25, 3, (1.0, 1.0, 1.0, 1.0))
    after_clear = frame(gl)
    _primitives(gl)
    _pixel_rectangles(gl)
    discarded = {"errors": errors(gl), "before": before, "after_clear": after_clear, "after_draw": frame(gl)}
    gl.glDisable(gl.GL_RASTERIZER_DISCARD)
    _primitives(gl)
    _pixel_rectangles(gl)
    return {**discarded, "drawn_after_disable": frame(gl), "errors_after": errors(gl)}


def _errors_under_discard(gl: GLModule) -> Any:
    """Bad calls whose drawing is discarded still set their errors."""
    gl.glEnable(gl.GL_RASTERIZER_DISCARD)
    gl.glRasterPos2f(0.0, 0.0)
    calls: dict[str, Call] = {
        "clear_bad_mask": lambda gl: gl.glClear(0xFFFF),
        "accum_bad_op": lambda gl: gl.glAccum(BAD_ENUM, 1.0),
        "draw_pixels_negative": lambda gl: gl.glDrawPixels(-1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4)),
        "draw_pixels_bad_format": lambda gl: gl.glDrawPixels(1, 1, BAD_ENUM, gl.GL_UNSIGNED_BYTE, bytes(4)),
        "copy_pixels_bad_type": lambda gl: gl.glCopyPixels(0, 0, 1, 1, BAD_ENUM),
        "copy_pixels_negative": lambda gl: gl.glCopyPixels(0, 0, -1, 1, gl.GL_COLOR),
        "bitmap_negative": lambda gl: gl.glBitmap(-1, 1, 0.0, 0.0, 1.0, 1.0, bytes(4)),
        "draw_arrays_bad_mode": lambda gl: gl.glDrawArrays(BAD_ENUM, 0, 1),
    }
    found = {}
    for name, call in calls.items():
        call(gl)
        found[name] = errors(gl)
    return {**found, "raster_position": get(gl, "GL_CURRENT_RASTER_POSITION")}


def _feedback_draw(gl: GLModule) -> None:
    _primitives(gl)
    gl.glPassThrough(7.0)
    _pixel_rectangles(gl)
    gl.glPassThrough(8.0)


def _captured(capture: Callable[[GLModule, Call], Any]) -> Call:
    def run(gl: GLModule) -> Any:
        _window_projection(gl)
        gl.glEnable(gl.GL_RASTERIZER_DISCARD)
        captured = capture(gl, _feedback_draw)
        return {"capture": captured, "errors": errors(gl),
                "raster_position": get(gl, "GL_CURRENT_RASTER_POSITION")}
    return run


def _selection(gl: GLModule, draw: Call) -> Any:
    def named(gl: GLModule) -> None:
        gl.glInitNames()
        gl.glPushName(1)
        draw(gl)
    return selection(gl, named)


register("toggle-and-query", _toggles)
register("inside-begin-end", _inside_begin)
for _mask in ("GL_ENABLE_BIT", "GL_TRANSFORM_BIT", "GL_ALL_ATTRIB_BITS"):
    register(f"attrib-{_mask}", _attrib(_mask))
for _mode in ("GL_COMPILE", "GL_COMPILE_AND_EXECUTE"):
    register(f"list-{_mode}", _list(_mode))
register("frame", _discarded_frame)
register("errors-still-reported", _errors_under_discard)
register("feedback", _captured(feedback), compare=compare_captures)
register("selection", _captured(_selection), compare=compare_captures)

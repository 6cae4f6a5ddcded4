"""The raster position and pixel rectangles' state: glRasterPos*, glWindowPos*, glPixelTransfer*,
glPixelMap*, glGetPixelMap*, glPixelZoom, glBitmap, and the errors of glDrawPixels, glReadPixels
and glCopyPixels, against Mesa.

Each scene reads the state back through every getter (or the error flag after a bad call), so
defaults, setters, conversions, errors, glPushAttrib groups, display lists and feedback are
compared. Calls with a format or type PyOpenGL's wrappers cannot size go through the raw C entry
points on Mesa (:func:`raw`); valid index formats with GL_BITMAP are only checked with empty
images (Mesa 22.3 loops forever drawing GL_STENCIL_INDEX bitmaps). glReadPixels' values for every
format and type are compared too: a small frame read back in each.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, add_scene
from compat_tests.scenes.capture import compare_captures, feedback, on_mesa, selection
from compat_tests.scenes.common import GETTERS, errors, get

Call = Callable[[GLModule], Any]
BAD_ENUM = 0x1234
POSITION_TOLERANCE = {"rel_tol": 1e-5, "abs_tol": 1e-5}  # Mesa transforms in float32

RASTER_PNAMES = ("GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_DISTANCE", "GL_CURRENT_RASTER_COLOR",
                 "GL_CURRENT_RASTER_INDEX", "GL_CURRENT_RASTER_TEXTURE_COORDS",
                 "GL_CURRENT_RASTER_POSITION_VALID")
TRANSFER_PNAMES = ("GL_MAP_COLOR", "GL_MAP_STENCIL", "GL_INDEX_SHIFT", "GL_INDEX_OFFSET", "GL_RED_SCALE",
                   "GL_GREEN_SCALE", "GL_BLUE_SCALE", "GL_ALPHA_SCALE", "GL_RED_BIAS", "GL_GREEN_BIAS",
                   "GL_BLUE_BIAS", "GL_ALPHA_BIAS", "GL_DEPTH_SCALE", "GL_DEPTH_BIAS")
MAPS = ("GL_PIXEL_MAP_I_TO_I", "GL_PIXEL_MAP_S_TO_S", "GL_PIXEL_MAP_I_TO_R", "GL_PIXEL_MAP_I_TO_G",
        "GL_PIXEL_MAP_I_TO_B", "GL_PIXEL_MAP_I_TO_A", "GL_PIXEL_MAP_R_TO_R", "GL_PIXEL_MAP_G_TO_G",
        "GL_PIXEL_MAP_B_TO_B", "GL_PIXEL_MAP_A_TO_A")
PIXEL_PNAMES = (*TRANSFER_PNAMES, "GL_ZOOM_X", "GL_ZOOM_Y", "GL_MAX_PIXEL_MAP_TABLE",
                *(f"{m}_SIZE" for m in MAPS))
FORMATS = ("GL_COLOR_INDEX", "GL_STENCIL_INDEX", "GL_DEPTH_COMPONENT", "GL_RED", "GL_GREEN", "GL_BLUE",
           "GL_ALPHA", "GL_RGB", "GL_BGR", "GL_RGBA", "GL_BGRA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA")
BASE_TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT", "GL_INT",
              "GL_FLOAT")
PACKED_TYPES = ("GL_UNSIGNED_BYTE_3_3_2", "GL_UNSIGNED_BYTE_2_3_3_REV", "GL_UNSIGNED_SHORT_5_6_5",
                "GL_UNSIGNED_SHORT_5_6_5_REV", "GL_UNSIGNED_SHORT_4_4_4_4", "GL_UNSIGNED_SHORT_4_4_4_4_REV",
                "GL_UNSIGNED_SHORT_5_5_5_1", "GL_UNSIGNED_SHORT_1_5_5_5_REV", "GL_UNSIGNED_INT_8_8_8_8",
                "GL_UNSIGNED_INT_8_8_8_8_REV", "GL_UNSIGNED_INT_10_10_10_2", "GL_UNSIGNED_INT_2_10_10_10_REV")
TYPES = (*BASE_TYPES, *PACKED_TYPES, "GL_BITMAP")
# PyOpenGL's glReadPixels sizes a packed type's result for this many components at most (its
# TIGHT_PACK_FORMATS), and raises ValueError for formats with more.
PACKED_COMPONENTS = {t: 3 if "3_3" in t or "5_6_5" in t else 4 for t in PACKED_TYPES}
FORMAT_COMPONENTS = {"GL_RGB": 3, "GL_BGR": 3, "GL_RGBA": 4, "GL_BGRA": 4, "GL_LUMINANCE_ALPHA": 2}


def register(name: str, function: Callable[[GLModule], Any], **options: Any) -> None:
    add_scene(f"pixels-{name}", function, **options)


def raster_state(gl: GLModule) -> dict[str, Any]:
    return {p: get(gl, p) for p in RASTER_PNAMES}


def pixel_state(gl: GLModule, getters: tuple[str, ...] = ("glGetFloatv", "glGetIntegerv")) -> dict[str, Any]:
    return {getter: {p: get(gl, p, getter) for p in PIXEL_PNAMES} for getter in getters}


def maps_state(gl: GLModule) -> dict[str, Any]:
    return {m: [getattr(gl, f)(getattr(gl, m)) for f in ("glGetPixelMapfv", "glGetPixelMapuiv",
                                                          "glGetPixelMapusv")] for m in MAPS}


def raw(gl: GLModule, name: str) -> Callable[..., Any]:
    """``name`` taking a bytes image (glDrawPixels, glBitmap) or writing into a scratch buffer
    (glReadPixels), for any format and type: the C entry point on Mesa, fixedgl's own else."""
    if not on_mesa(gl):
        function = getattr(gl, name)
        if name == "glReadPixels":
            return lambda x, y, w, h, f, t: function(x, y, w, h, f, t)
        return function
    import ctypes

    from OpenGL.raw.GL.VERSION import GL_1_0

    function = getattr(GL_1_0, name)
    scratch = ctypes.create_string_buffer(1 << 16)
    if name == "glReadPixels":
        return lambda x, y, w, h, f, t: function(x, y, w, h, f, t, scratch)
    return lambda *args: function(*args[:-1], ctypes.c_char_p(args[-1]) if args[-1] is not None else None)


# --- defaults ------------------------------------------------------------------------------------

def _defaults(gl: GLModule) -> Any:
    return {"raster": {getter: {p: get(gl, p, getter) for p in RASTER_PNAMES} for getter in GETTERS},
            "pixel": pixel_state(gl, GETTERS), "maps": maps_state(gl), "errors": errors(gl)}


register("defaults", _defaults)


# --- glRasterPos -----------------------------------------------------------------------------------

def _transform(gl: GLModule) -> None:
    """A projection and modelview that keep the test points inside the view volume."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-2.0, 2.0, -2.0, 2.0, -4.0, 4.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.25, -0.5, -1.0)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)


def _raster_pos_family(prefix: str, sizes: tuple[int, ...]) -> Callable[[GLModule], Any]:
    def run(gl: GLModule) -> Any:
        _transform(gl)
        gl.glDepthRange(0.25, 0.75)
        gl.glColor4f(0.25, 0.5, 0.75, 1.0)
        gl.glTexCoord4f(0.5, 0.25, 0.125, 2.0)
        found = {}
        for size in sizes:
            for kind in ("s", "i", "f", "d"):
                values = [1, -1, 2, 3][:size] if kind in "si" else [0.75, -0.5, 1.5, 1.25][:size]
                for vector in (False, True):
                    name = f"{prefix}{size}{kind}{'v' * vector}"
                    function = getattr(gl, name)
                    function(values) if vector else function(*values)
                    found[name] = {"state": raster_state(gl), "errors": errors(gl)}
        return found

    return run


register("raster_pos-all", _raster_pos_family("glRasterPos", (2, 3, 4)), **POSITION_TOLERANCE)
register("window_pos-all", _raster_pos_family("glWindowPos", (2, 3)), **POSITION_TOLERANCE)

# Points outside the view volume (after glOrtho(-2, 2, -2, 2, -4, 4) and _transform's modelview)
# or a user clip plane: the position becomes invalid and keeps its other values.
CLIPPED: dict[str, Call] = {
    "right": lambda gl: gl.glRasterPos3f(5.0, 0.0, 0.0),
    "below": lambda gl: gl.glRasterPos3f(0.0, -5.0, 0.0),
    "near": lambda gl: gl.glRasterPos3f(0.0, 0.0, 9.0),
    "far": lambda gl: gl.glRasterPos3f(0.0, 0.0, -9.0),
    "negative_w": lambda gl: gl.glRasterPos4f(0.1, 0.1, 0.0, -1.0),
    "clip_plane": lambda gl: (gl.glClipPlane(gl.GL_CLIP_PLANE2, (1.0, 0.0, 0.0, 0.0)),
                              gl.glEnable(gl.GL_CLIP_PLANE2), gl.glRasterPos2f(-0.75, 0.0)),
    "clip_plane_inside": lambda gl: (gl.glClipPlane(gl.GL_CLIP_PLANE2, (1.0, 0.0, 0.0, 0.0)),
                                     gl.glEnable(gl.GL_CLIP_PLANE2), gl.glRasterPos2f(0.75, 0.0)),
    "clip_plane_disabled": lambda gl: (gl.glClipPlane(gl.GL_CLIP_PLANE2, (1.0, 0.0, 0.0, 0.0)),
                                       gl.glRasterPos2f(-0.75, 0.0)),
}


def _clipped(call: Call) -> Callable[[GLModule], Any]:
    def run(gl: GLModule) -> Any:
        _transform(gl)
        gl.glColor3f(0.5, 0.25, 1.0)
        gl.glRasterPos3f(0.5, 0.25, 0.5)
        before = raster_state(gl)
        gl.glColor3f(1.0, 0.0, 0.0)
        call(gl)
        after = raster_state(gl)
        gl.glBitmap(0, 0, 0.0, 0.0, 3.0, 4.0, None)  # an invalid position does not move
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 4)  # nor draw: no error
        return {"before": before, "after": after, "after_bitmap": raster_state(gl), "errors": errors(gl)}

    return run


for _name, _call in CLIPPED.items():
    register(f"raster_pos-clipped-{_name}", _clipped(_call), **POSITION_TOLERANCE)


def _lit(gl: GLModule) -> Any:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.5, 0.25, 0.75, 0.5))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.25, 0.25, 0.25, 1.0))
    gl.glNormal3f(0.0, 0.6, 0.8)
    gl.glColor4f(0.0, 1.0, 0.0, 1.0)
    gl.glRasterPos2f(0.25, 0.25)
    lit = raster_state(gl)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glRasterPos2f(0.25, 0.25)
    tracked = raster_state(gl)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor4f(2.0, -0.5, 0.5, 0.25)  # unlit: the current color as it is
    gl.glRasterPos2f(0.25, 0.25)
    return {"lit": lit, "color_material": tracked, "unlit": raster_state(gl),
            "window_pos_clamps": (gl.glWindowPos2f(1.0, 1.0), raster_state(gl))[1], "errors": errors(gl)}


register("raster_pos-lighting", _lit, **POSITION_TOLERANCE)


def _texture_matrix(gl: GLModule) -> Any:
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.25, 0.0)
    gl.glScalef(2.0, 4.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTexCoord4f(0.25, 0.5, 0.75, 1.0)
    gl.glRasterPos2f(0.0, 0.0)
    through_matrix = raster_state(gl)
    gl.glWindowPos2f(0.0, 0.0)  # glWindowPos: the current coordinates, untransformed
    return {"raster_pos": through_matrix, "window_pos": raster_state(gl), "errors": errors(gl)}


register("raster_pos-texture_matrix", _texture_matrix, **POSITION_TOLERANCE)


def _perspective_distance(gl: GLModule) -> Any:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glViewport(0, 0, 4, 4)
    gl.glRasterPos3f(0.5, -0.25, -3.0)
    return {"state": raster_state(gl), "errors": errors(gl)}


register("raster_pos-perspective", _perspective_distance, **POSITION_TOLERANCE)


def _inside_begin(gl: GLModule) -> Any:
    found = {}
    calls: dict[str, Call] = {
        "glRasterPos2f": lambda gl: gl.glRasterPos2f(1.0, 1.0),
        "glWindowPos2f": lambda gl: gl.glWindowPos2f(1.0, 1.0),
        "glBitmap": lambda gl: gl.glBitmap(0, 0, 0.0, 0.0, 1.0, 1.0, None),
        "glPixelTransferf": lambda gl: gl.glPixelTransferf(gl.GL_RED_SCALE, 2.0),
        "glPixelMapfv": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, (0.5, 0.25)),
        "glPixelZoom": lambda gl: gl.glPixelZoom(2.0, 2.0),
        "glCopyPixels": lambda gl: gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR),
        "glDrawPixels": lambda gl: gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\0" * 4),
    }
    for name, call in calls.items():
        gl.glBegin(gl.GL_POINTS)
        call(gl)
        gl.glEnd()
        found[name] = errors(gl)
    return {"errors": found, "raster": raster_state(gl), "pixel": pixel_state(gl), "maps": maps_state(gl)}


register("inside_begin", _inside_begin)


# --- glPixelTransfer, glPixelZoom ----------------------------------------------------------------

TRANSFER_VALUES = {"GL_MAP_COLOR": 0.25, "GL_MAP_STENCIL": 1.0, "GL_INDEX_SHIFT": 2.75,
                   "GL_INDEX_OFFSET": -3.5, "GL_RED_SCALE": 2.5, "GL_GREEN_SCALE": -0.5,
                   "GL_BLUE_SCALE": 0.125, "GL_ALPHA_SCALE": 3.0, "GL_RED_BIAS": 0.5,
                   "GL_GREEN_BIAS": -1.5, "GL_BLUE_BIAS": 0.25, "GL_ALPHA_BIAS": 1.0,
                   "GL_DEPTH_SCALE": -1.0, "GL_DEPTH_BIAS": 0.75}


def _transfer(setter: str) -> Callable[[GLModule], Any]:
    def run(gl: GLModule) -> Any:
        found = {}
        for pname, value in TRANSFER_VALUES.items():
            getattr(gl, setter)(getattr(gl, pname), value if setter.endswith("f") else int(value))
            found[pname] = [get(gl, pname, getter) for getter in GETTERS]
        getattr(gl, setter)(BAD_ENUM, 1)
        bad = errors(gl)
        gl.glPixelZoom(-2.5, 0.0)
        return {"values": found, "bad_pname": bad, "all": pixel_state(gl), "errors": errors(gl)}

    return run


register("transfer-f", _transfer("glPixelTransferf"))
register("transfer-i", _transfer("glPixelTransferi"))


# --- pixel maps ------------------------------------------------------------------------------------

MAP_VALUES = {"glPixelMapfv": (0.5, 0.25, 2.0, -0.75, 1.4, -2.6, 0.0, 1.0),
              "glPixelMapuiv": (7, 4000000000, 0, 4294967295, 1, 2147483648, 65535, 3),
              "glPixelMapusv": (7, 40000, 0, 65535, 1, 32768, 255, 3)}


def _maps(setter: str) -> Callable[[GLModule], Any]:
    def run(gl: GLModule) -> Any:
        for k, m in enumerate(MAPS):
            size = 8 if k % 2 else 4
            values = MAP_VALUES[setter][k % 4:][:size] * 2
            getattr(gl, setter)(getattr(gl, m), size, values[:size])
        return {"maps": maps_state(gl), "sizes": pixel_state(gl, ("glGetIntegerv",)), "errors": errors(gl)}

    return run


for _setter in MAP_VALUES:
    register(f"maps-{_setter}", _maps(_setter))

MAP_ERRORS: dict[str, Call] = {
    "size_0": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 0, (0.5,)),
    "size_257": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 257, (0.5,) * 257),
    "size_256": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 256, (0.5,) * 256),
    "bad_map": lambda gl: gl.glPixelMapfv(BAD_ENUM, 2, (0.5, 0.5)),
    "bad_map_size_0": lambda gl: gl.glPixelMapuiv(BAD_ENUM, 0, (1,)),
    "npot_i_to_i": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_I, 3, (1.0, 2.0, 3.0)),
    "npot_s_to_s": lambda gl: gl.glPixelMapusv(gl.GL_PIXEL_MAP_S_TO_S, 3, (1, 2, 3)),
    "npot_i_to_r": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 3, (0.5, 0.5, 0.5)),
    "npot_i_to_a": lambda gl: gl.glPixelMapuiv(gl.GL_PIXEL_MAP_I_TO_A, 6, (1,) * 6),
    "npot_r_to_r": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 3, (0.5, 0.25, 1.0)),
}


def _map_error(call: Call) -> Callable[[GLModule], Any]:
    def run(gl: GLModule) -> Any:
        call(gl)
        return {"errors": errors(gl), "sizes": pixel_state(gl, ("glGetIntegerv",))}

    return run


for _name, _call in MAP_ERRORS.items():
    register(f"maps-error-{_name}", _map_error(_call))


# --- glBitmap --------------------------------------------------------------------------------------

def _bitmap(gl: GLModule) -> Any:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRasterPos2f(1.0, 1.0)
    found = {}
    for name, args in {"move": (8, 2, 0.0, 0.0, 2.5, -1.25), "negative_width": (-1, 2, 0.0, 0.0, 1.0, 1.0),
                       "negative_height": (8, -2, 0.0, 0.0, 1.0, 1.0), "empty": (0, 0, 1.0, 1.0, -0.5, 0.75),
                       "off_window": (8, 2, 0.0, 0.0, 100.0, 100.0)}.items():
        gl.glBitmap(*args, b"\xff\x0f\x00\x00" * 2 if args[0] >= 0 and args[1] >= 0 else None)
        found[name] = {"errors": errors(gl), "raster": raster_state(gl)}
    gl.glFinish()  # Mesa 22.3 crashes destroying a context with bitmaps still in its bitmap cache
    return found


register("bitmap", _bitmap, **POSITION_TOLERANCE)


# --- formats and types -----------------------------------------------------------------------------

def _format_type_errors(command: str, width: int) -> Callable[[GLModule], Any]:
    """The error of every format with every type (and unknown ones), with an empty image (or a
    negative width, whose error comes first)."""

    def run(gl: GLModule) -> Any:
        call = raw(gl, command)
        found = {}
        for format in (*FORMATS, "BAD"):
            for type in (*TYPES, "BAD"):
                f = BAD_ENUM if format == "BAD" else getattr(gl, format)
                t = BAD_ENUM if type == "BAD" else getattr(gl, type)
                if command == "glReadPixels":
                    call(0, 0, width, 0, f, t)
                else:
                    call(width, 0, f, t, b"\0" * 64)
                found[f"{format}/{type}"] = errors(gl)
        return found

    return run


for _command in ("glReadPixels", "glDrawPixels"):
    register(f"format_type-{_command}", _format_type_errors(_command, 0))
    register(f"format_type-{_command}-negative", _format_type_errors(_command, -1))


def _copy_errors(gl: GLModule) -> Any:
    found = {}
    for type in ("GL_COLOR", "GL_DEPTH", "GL_STENCIL", "BAD"):
        t = BAD_ENUM if type == "BAD" else getattr(gl, type)
        for size in ((1, 1), (0, 0), (-1, 1), (1, -1)):
            gl.glCopyPixels(0, 0, *size, t)
            found[f"{type}/{size}"] = errors(gl)
    return found


register("copy_pixels-errors", _copy_errors)


def _frame(gl: GLModule) -> None:
    """A 4x4 frame with distinct colors, depths and stencil values in every pixel."""
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClearStencil(5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.0, 0.25, 1.0)
    gl.glVertex3f(0.0, 0.0, 0.5)
    gl.glColor4f(0.0, 1.0, 0.5, 0.5)
    gl.glVertex3f(4.0, 0.0, -0.25)
    gl.glColor4f(0.0, 0.0, 1.0, 0.0)
    gl.glVertex3f(0.0, 4.0, 0.0)
    gl.glEnd()
    gl.glDisable(gl.GL_DEPTH_TEST)


def _read_all(format: str, types: tuple[str, ...]) -> Callable[[GLModule], Any]:
    def run(gl: GLModule) -> Any:
        _frame(gl)
        found = {}
        for type in types:
            if FORMAT_COMPONENTS.get(format, 1) > PACKED_COMPONENTS.get(type, 4):
                continue
            data = gl.glReadPixels(0, 0, 4, 4, getattr(gl, format), getattr(gl, type))
            code = errors(gl)
            found[type] = {"errors": code, "data": None if code else (
                list(data) if isinstance(data, bytes) else data)}
        return found

    return run


for _format in FORMATS[1:]:  # not GL_COLOR_INDEX: an error in an RGBA context (format_type-*)
    register(f"read-{_format}", _read_all(_format, (*BASE_TYPES, *PACKED_TYPES)), rel_tol=1e-6, abs_tol=1e-7)


def _read_transfer(gl: GLModule) -> Any:
    _frame(gl)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.25)
    gl.glPixelTransferf(gl.GL_ALPHA_SCALE, -1.0)
    gl.glPixelTransferf(gl.GL_ALPHA_BIAS, 1.0)
    scaled = list(gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, (1.0, 0.0))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_B_TO_B, 4, (0.25, 0.5, 0.75, 1.0))
    mapped = list(gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.25)
    depth = gl.glReadPixels(0, 0, 4, 4, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 2)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 1)
    stencil = list(gl.glReadPixels(0, 0, 4, 4, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE))
    gl.glPixelTransferi(gl.GL_MAP_STENCIL, 1)
    gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 32, list(range(100, 132)))
    mapped_stencil = gl.glReadPixels(0, 0, 4, 4, gl.GL_STENCIL_INDEX, gl.GL_INT)
    return {"scaled": scaled, "mapped": mapped, "depth": depth, "stencil": stencil,
            "mapped_stencil": mapped_stencil, "errors": errors(gl)}


register("read-transfer", _read_transfer)


# --- glPushAttrib, display lists, feedback ----------------------------------------------------

def _change_pixel_state(gl: GLModule) -> None:
    gl.glPixelTransferf(gl.GL_RED_SCALE, 2.0)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 3)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 2, (0.25, 0.75))
    gl.glPixelMapuiv(gl.GL_PIXEL_MAP_I_TO_I, 4, (1, 2, 3, 4))
    gl.glPixelZoom(2.0, -1.0)
    gl.glWindowPos2f(3.0, 2.0)


def _attrib(bit: str) -> Callable[[GLModule], Any]:
    def run(gl: GLModule) -> Any:
        gl.glRasterPos2f(0.5, 0.25)
        gl.glPushAttrib(getattr(gl, bit))
        _change_pixel_state(gl)
        inside = {"raster": raster_state(gl), "pixel": pixel_state(gl), "maps": maps_state(gl)}
        gl.glPopAttrib()
        return {"inside": inside, "raster": raster_state(gl), "pixel": pixel_state(gl),
                "maps": maps_state(gl), "errors": errors(gl)}

    return run


for _bit in ("GL_PIXEL_MODE_BIT", "GL_CURRENT_BIT", "GL_ALL_ATTRIB_BITS", "GL_ENABLE_BIT"):
    register(f"attrib-{_bit}", _attrib(_bit))


def _display_list(mode: str) -> Callable[[GLModule], Any]:
    def run(gl: GLModule) -> Any:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        name = gl.glGenLists(1)
        gl.glNewList(name, getattr(gl, mode))
        _change_pixel_state(gl)
        gl.glRasterPos2f(1.0, 1.0)
        gl.glBitmap(0, 0, 0.0, 0.0, 0.5, 0.25, b"\0" * 4)  # Mesa: GL_OUT_OF_MEMORY for None in a list
        gl.glPixelTransferf(gl.GL_RED_SCALE, gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)[0])
        maps_during = maps_state(gl)
        gl.glEndList()
        compiled = {"raster": raster_state(gl), "pixel": pixel_state(gl), "maps": maps_during}
        gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
        gl.glPixelZoom(1.0, 1.0)
        gl.glRasterPos2f(0.0, 0.0)
        gl.glCallList(name)
        return {"compiled": compiled, "called": {"raster": raster_state(gl), "pixel": pixel_state(gl),
                                                 "maps": maps_state(gl)}, "errors": errors(gl)}

    return run


register("list-GL_COMPILE", _display_list("GL_COMPILE"))
register("list-GL_COMPILE_AND_EXECUTE", _display_list("GL_COMPILE_AND_EXECUTE"))


def _feedback(type: str) -> Callable[[GLModule], Any]:
    def draw(gl: GLModule) -> None:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glColor4f(0.25, 0.5, 0.75, 1.0)
        gl.glTexCoord2f(0.5, 0.25)
        gl.glRasterPos3f(1.0, 2.0, 0.5)
        gl.glBitmap(8, 1, 0.0, 0.0, 1.5, -0.5, b"\xff")
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 4)
        gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)
        gl.glWindowPos3f(2.0, 1.0, 0.25)
        gl.glBitmap(0, 0, 0.0, 0.0, 1.0, 1.0, None)
        gl.glRasterPos3f(9.0, 0.0, 0.0)  # invalid: nothing is fed back
        gl.glBitmap(0, 0, 0.0, 0.0, 1.0, 1.0, None)
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 4)

    def run(gl: GLModule) -> Any:
        return {"capture": feedback(gl, draw, type), "raster": raster_state(gl), "errors": errors(gl)}

    return run


for _type in ("GL_2D", "GL_3D_COLOR", "GL_4D_COLOR_TEXTURE"):
    register(f"feedback-{_type}", _feedback(_type), compare=compare_captures)


def _selection_draw(gl: GLModule) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glInitNames()
    gl.glPushName(1)
    gl.glRasterPos3f(1.0, 1.0, 0.5)  # a valid position is a hit at its depth
    gl.glLoadName(2)
    gl.glRasterPos3f(9.0, 1.0, 0.5)  # an invalid one is none
    gl.glLoadName(3)
    gl.glWindowPos3f(1.0, 1.0, 0.75)
    gl.glLoadName(4)
    gl.glBitmap(8, 1, 0.0, 0.0, 1.0, 0.0, b"\xff")  # bitmaps and images draw nothing, hit nothing
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 4)


register("selection", lambda gl: {"capture": selection(gl, _selection_draw), "errors": errors(gl)},
         compare=compare_captures)


def _stencil_and_depth_images(transfer: bool) -> Callable[[GLModule], Any]:
    """glDrawPixels and glCopyPixels of stencil indices and depths, read back; with ``transfer``,
    the copies shift and offset the indices and scale the depths."""

    def run(gl: GLModule) -> Any:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        found = {}
        gl.glRasterPos2i(0, 0)
        gl.glStencilMask(0x3F)
        gl.glDrawPixels(2, 2, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, bytes([1, 2, 200, 77]))
        found["stencil_drawn"] = list(gl.glReadPixels(0, 0, 4, 4, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE))
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 1 if transfer else 0)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 3 if transfer else 0)
        gl.glRasterPos2i(2, 2)
        gl.glCopyPixels(0, 0, 2, 2, gl.GL_STENCIL)
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 0)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 0)
        found["stencil_copied"] = list(gl.glReadPixels(0, 0, 4, 4, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE))
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glColor3f(0.5, 0.25, 1.0)
        gl.glRasterPos2i(1, 0)
        gl.glDrawPixels(2, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, (0.25, 0.5, 0.75, 1.0))
        found["depth_drawn"] = gl.glReadPixels(0, 0, 4, 4, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT)
        found["color_of_depth_image"] = list(gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5 if transfer else 1.0)
        gl.glRasterPos2i(2, 2)
        gl.glCopyPixels(1, 0, 2, 2, gl.GL_DEPTH)
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
        found["depth_copied"] = gl.glReadPixels(0, 0, 4, 4, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT)
        found["errors"] = errors(gl)
        return found

    return run


register("stencil_depth_images", _stencil_and_depth_images(False))
register("stencil_depth_images-transfer", _stencil_and_depth_images(True), mesa_divergence=(
    "Mesa 22.3 (llvmpipe) copies stencil indices and depths with glCopyPixels without the index "
    "shift and offset or the depth scale; GL 2.1 section 4.3.3 applies them as glDrawPixels does"))


def _fog_coordinate_distance(gl: GLModule) -> Any:
    """GL_CURRENT_RASTER_DISTANCE: the eye distance, or the fog coordinate when it is the fog
    source (glWindowPos: 0 or the fog coordinate); the index is left alone by both."""
    gl.glTranslatef(0.0, 0.0, -0.5)
    gl.glFogCoordf(3.5)
    gl.glIndexf(7.0)
    gl.glRasterPos3f(0.25, 0.5, 0.0)
    eye = raster_state(gl)
    gl.glWindowPos2f(1.0, 1.0)
    window = raster_state(gl)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glRasterPos3f(0.25, 0.5, 0.0)
    fog = raster_state(gl)
    gl.glWindowPos2f(1.0, 1.0)
    return {"eye": eye, "window": window, "fog": fog, "window_fog": raster_state(gl), "errors": errors(gl)}


register("raster_pos-distance", _fog_coordinate_distance, **POSITION_TOLERANCE)


def _lit_transformed(gl: GLModule) -> Any:
    """A lit raster position under a modelview that moves it, with a positional spot light, local
    viewer, specular and separate specular: eye-space lighting of the transformed point."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0.5, 1.0, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.75, 0.5, 0.25, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.25)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (0.0, -0.5, -1.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 60.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 8.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.25, -0.25, -3.0)
    gl.glRotatef(40.0, 1.0, 1.0, 0.0)
    gl.glNormal3f(0.0, 0.0, 1.0)
    found = {}
    for model in ("GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR"):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, getattr(gl, model))
        gl.glRasterPos3f(0.25, 0.5, 0.25)
        found[model] = raster_state(gl)
    found["errors"] = errors(gl)
    return found


register("raster_pos-lighting-transformed", _lit_transformed, **POSITION_TOLERANCE, mesa_divergence=(
    "Mesa 22.3 lights the raster position at its object coordinates taken as eye coordinates "
    "(shade_rastpos is given vObj): its colors are exactly fixedgl's evaluator at that point; GL 2.1 "
    "section 2.13 lights the transformed point, as fixedgl does"))


def _read_into_arrays(gl: GLModule) -> Any:
    """glReadPixels into an array given: written through the pack row length, skips, alignment."""
    _frame(gl)
    found = {}
    for name, modes, format, type, dtype in (
            ("rgb_bytes", (8, 5, 1, 1), "GL_RGB", "GL_UNSIGNED_BYTE", np.uint8),
            ("rgba_floats", (4, 6, 2, 0), "GL_RGBA", "GL_FLOAT", np.float32),
            ("depth_shorts", (2, 3, 0, 1), "GL_DEPTH_COMPONENT", "GL_UNSIGNED_SHORT", np.uint16),
            ("packed_565", (8, 0, 1, 2), "GL_RGB", "GL_UNSIGNED_SHORT_5_6_5", np.uint16)):
        alignment, row_length, skip_pixels, skip_rows = modes
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, alignment)
        gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, row_length)
        gl.glPixelStorei(gl.GL_PACK_SKIP_PIXELS, skip_pixels)
        gl.glPixelStorei(gl.GL_PACK_SKIP_ROWS, skip_rows)
        array = np.zeros(256, dtype=dtype)
        gl.glReadPixels(0, 0, 3, 2, getattr(gl, format), getattr(gl, type), array)
        found[name] = array.tolist()
    found["errors"] = errors(gl)
    return found


register("read-into_array", _read_into_arrays)


def _texgen(modes: tuple[str, ...]) -> Callable[[GLModule], Any]:
    """Texture coordinates generated for the raster position in each of ``modes``, then through
    the texture matrix."""

    def run(gl: GLModule) -> Any:
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.1, -0.2, -0.5)
        gl.glRotatef(30.0, 0.0, 1.0, 0.0)
        gl.glNormal3f(0.0, 0.6, 0.8)
        gl.glTexCoord4f(0.5, 0.25, 0.125, 1.0)
        found = {}
        for mode in modes:
            coords = ("GL_S", "GL_T") if mode == "GL_SPHERE_MAP" else ("GL_S", "GL_T", "GL_R")
            for k, coord in enumerate(coords):
                gl.glTexGeni(getattr(gl, coord), gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
                gl.glTexGenfv(getattr(gl, coord), gl.GL_OBJECT_PLANE, (1.0, 0.5 * k, 0.25, 0.125))
                gl.glTexGenfv(getattr(gl, coord), gl.GL_EYE_PLANE, (0.5, -1.0, 0.25 * k, 1.0))
                gl.glEnable(getattr(gl, f"GL_TEXTURE_GEN_{coord[-1]}"))
            gl.glRasterPos3f(0.25, 0.5, 0.25)
            found[mode] = raster_state(gl)["GL_CURRENT_RASTER_TEXTURE_COORDS"]
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glScalef(2.0, 0.5, 1.0)
            gl.glRasterPos3f(0.25, 0.5, 0.25)
            found[f"{mode}-texture_matrix"] = raster_state(gl)["GL_CURRENT_RASTER_TEXTURE_COORDS"]
            gl.glLoadIdentity()
            gl.glMatrixMode(gl.GL_MODELVIEW)
            for coord in ("S", "T", "R"):
                gl.glDisable(getattr(gl, f"GL_TEXTURE_GEN_{coord}"))
        found["errors"] = errors(gl)
        return found

    return run


register("raster_pos-texgen-linear", _texgen(("GL_OBJECT_LINEAR", "GL_EYE_LINEAR")), **POSITION_TOLERANCE)
register("raster_pos-texgen-normals", _texgen(("GL_SPHERE_MAP", "GL_REFLECTION_MAP", "GL_NORMAL_MAP")),
         **POSITION_TOLERANCE, mesa_divergence=(
             "Mesa 22.3 generates the raster position's sphere, reflection and normal map coordinates "
             "from the object-space normal (its values are exactly those of the untransformed normal); "
             "GL 2.1 section 2.11.4 uses the eye-space normal, as fixedgl and Mesa's vertices do"))

"""Vertex arrays, buffer objects, occlusion queries, the client attribute stack and the current
secondary color, fog coordinate and color index, against Mesa.

State scenes read every array's enable, size, type, stride, buffer binding and pointer (an
offset when the array is in a buffer object; only "set or not" for client memory, whose
address differs between the two runs), after each setter and each bad call. Pixel scenes draw
from buffer objects and count samples with occlusion queries on a small framebuffer, and read
the pixels back exactly (flat colors, axis-aligned quads over whole pixels).
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable
from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, SceneFunction, add_scene
from compat_tests.scenes.common import GETTERS, errors, get

Call = Callable[[GLModule], Any]
BAD_ENUM = 0x1234

# Array label (as in GL_<label>_ARRAY) -> whether it has a size and a type.
ARRAYS = {"VERTEX": (True, True), "NORMAL": (False, True), "COLOR": (True, True),
          "SECONDARY_COLOR": (True, True), "FOG_COORD": (False, True), "INDEX": (False, True),
          "TEXTURE_COORD": (True, True), "EDGE_FLAG": (False, False)}


def array_state(gl: GLModule) -> dict[str, Any]:
    """Every array's state, plus the buffer bindings and the client attribute stack depth."""
    state: dict[str, Any] = {}
    for label, (sized, typed) in ARRAYS.items():
        binding = int(get(gl, f"GL_{label}_ARRAY_BUFFER_BINDING", "glGetIntegerv"))
        pointer = int(gl.glGetPointerv(getattr(gl, f"GL_{label}_ARRAY_POINTER")))
        entry = {
            "enabled": [gl.glIsEnabled(getattr(gl, f"GL_{label}_ARRAY")),
                        get(gl, f"GL_{label}_ARRAY", "glGetBooleanv")],
            "stride": get(gl, f"GL_{label}_ARRAY_STRIDE", "glGetIntegerv"),
            "binding": binding,
            "pointer": pointer if binding else pointer != 0,
        }
        if sized:
            entry["size"] = get(gl, f"GL_{label}_ARRAY_SIZE", "glGetIntegerv")
        if typed:
            entry["type"] = get(gl, f"GL_{label}_ARRAY_TYPE", "glGetIntegerv")
        state[label] = entry
    for pname in ("GL_ARRAY_BUFFER_BINDING", "GL_ELEMENT_ARRAY_BUFFER_BINDING",
                  "GL_CLIENT_ATTRIB_STACK_DEPTH", "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH"):
        state[pname] = get(gl, pname, "glGetIntegerv")
    return state


CURRENT_PNAMES = ("GL_CURRENT_SECONDARY_COLOR", "GL_CURRENT_FOG_COORD", "GL_CURRENT_INDEX",
                  "GL_CURRENT_COLOR")


def current_attributes(gl: GLModule) -> dict[str, Any]:
    return {pname: [get(gl, pname, getter) for getter in GETTERS] for pname in CURRENT_PNAMES}


def after(call: Call, read: Call = array_state) -> SceneFunction:
    """A scene: ``call``, then the errors it recorded and ``read``'s view of the state (what the call
    returns is not compared: PyOpenGL's gl*Pointer wrappers return the array they were given)."""

    def run(gl: GLModule) -> Any:
        call(gl)
        return {"errors": errors(gl), "state": read(gl)}

    return run


def inside_begin_end(call: Call, read: Call = array_state) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glBegin(gl.GL_POINTS)
        call(gl)
        gl.glEnd()
        return {"errors": errors(gl), "state": read(gl)}

    return run


def _floats(count: int) -> np.ndarray:
    return np.arange(count, dtype=np.float32)


# --- defaults and setters ------------------------------------------------------------------------

add_scene("arrays-defaults", after(lambda gl: None, lambda gl: {**array_state(gl), **current_attributes(gl)}))

# (scene suffix, call) for each pointer setter with a valid, non-default layout.
SETTERS: dict[str, Call] = {
    "vertex": lambda gl: gl.glVertexPointer(2, gl.GL_SHORT, 8, np.zeros(16, np.int16)),
    "normal": lambda gl: gl.glNormalPointer(gl.GL_BYTE, 4, np.zeros(16, np.int8)),
    "color": lambda gl: gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, np.zeros(12, np.uint8)),
    "secondary_color": lambda gl: gl.glSecondaryColorPointer(3, gl.GL_SHORT, 12, np.zeros(12, np.int16)),
    "fog_coord": lambda gl: gl.glFogCoordPointer(gl.GL_DOUBLE, 16, np.zeros(4, np.float64)),
    "index": lambda gl: gl.glIndexPointer(gl.GL_SHORT, 6, np.zeros(6, np.int16)),
    "texcoord": lambda gl: gl.glTexCoordPointer(1, gl.GL_INT, 0, np.zeros(4, np.int32)),
    "edge_flag": lambda gl: gl.glEdgeFlagPointer(2, np.zeros(8, np.uint8)),
}
for _suffix, _call in SETTERS.items():
    add_scene(f"arrays-set-{_suffix}", after(_call))

CLIENT_STATES = tuple(f"GL_{label}_ARRAY" for label in ARRAYS)


def _enable_all(gl: GLModule) -> None:
    for cap in CLIENT_STATES:
        gl.glEnableClientState(getattr(gl, cap))


def _enable_then_disable_some(gl: GLModule) -> None:
    _enable_all(gl)
    for cap in ("GL_NORMAL_ARRAY", "GL_FOG_COORD_ARRAY", "GL_EDGE_FLAG_ARRAY"):
        gl.glDisableClientState(getattr(gl, cap))


add_scene("arrays-enable-all", after(_enable_all))
add_scene("arrays-enable-disable", after(_enable_then_disable_some))

# --- errors --------------------------------------------------------------------------------------

DATA = np.zeros(64, np.float32)
POINTER_ERRORS: dict[str, Call] = {
    "vertex-bad-type": lambda gl: gl.glVertexPointer(3, gl.GL_UNSIGNED_BYTE, 0, DATA),
    "vertex-bad-size": lambda gl: gl.glVertexPointer(1, gl.GL_FLOAT, 0, DATA),
    "vertex-negative-stride": lambda gl: gl.glVertexPointer(3, gl.GL_FLOAT, -4, DATA),
    "vertex-bad-type-and-size": lambda gl: gl.glVertexPointer(5, BAD_ENUM, 0, 0),
    "vertex-bad-type-and-stride": lambda gl: gl.glVertexPointer(3, BAD_ENUM, -1, 0),
    "vertex-bad-size-and-stride": lambda gl: gl.glVertexPointer(7, gl.GL_FLOAT, -1, DATA),
    "normal-bad-type": lambda gl: gl.glNormalPointer(gl.GL_UNSIGNED_BYTE, 0, DATA),
    "normal-negative-stride": lambda gl: gl.glNormalPointer(gl.GL_FLOAT, -1, DATA),
    "color-bad-size": lambda gl: gl.glColorPointer(2, gl.GL_FLOAT, 0, DATA),
    "color-bad-type": lambda gl: gl.glColorPointer(4, BAD_ENUM, 0, 0),
    "secondary-color-bad-size": lambda gl: gl.glSecondaryColorPointer(2, gl.GL_FLOAT, 0, DATA),
    "secondary-color-size-4": lambda gl: gl.glSecondaryColorPointer(4, gl.GL_FLOAT, 0, DATA),
    "secondary-color-bad-type": lambda gl: gl.glSecondaryColorPointer(3, BAD_ENUM, 0, 0),
    "secondary-color-negative-stride": lambda gl: gl.glSecondaryColorPointer(3, gl.GL_FLOAT, -2, DATA),
    "fog-coord-bad-type": lambda gl: gl.glFogCoordPointer(gl.GL_INT, 0, DATA),
    "fog-coord-negative-stride": lambda gl: gl.glFogCoordPointer(gl.GL_FLOAT, -4, DATA),
    "index-bad-type": lambda gl: gl.glIndexPointer(gl.GL_BYTE, 0, DATA),
    "index-negative-stride": lambda gl: gl.glIndexPointer(gl.GL_FLOAT, -4, DATA),
    "texcoord-bad-size": lambda gl: gl.glTexCoordPointer(5, gl.GL_FLOAT, 0, DATA),
    "texcoord-bad-type": lambda gl: gl.glTexCoordPointer(2, gl.GL_BYTE, 0, DATA),
    "edge-flag-negative-stride": lambda gl: gl.glEdgeFlagPointer(-1, DATA),
    "enable-client-bad-enum": lambda gl: gl.glEnableClientState(gl.GL_LIGHTING),
    "disable-client-bad-enum": lambda gl: gl.glDisableClientState(BAD_ENUM),
    "get-pointer-bad-enum": lambda gl: gl.glGetPointerv(gl.GL_VERTEX_ARRAY) and None,
    "draw-arrays-bad-mode": lambda gl: gl.glDrawArrays(BAD_ENUM, 0, 3),
    "draw-arrays-negative-count": lambda gl: gl.glDrawArrays(gl.GL_TRIANGLES, 0, -1),
    "draw-elements-bad-type": lambda gl: gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_FLOAT, DATA),
    "draw-elements-negative-count": lambda gl: gl.glDrawElements(gl.GL_TRIANGLES, -1, gl.GL_UNSIGNED_INT,
                                                                 np.zeros(3, np.uint32)),
    "multi-draw-arrays-bad-mode": lambda gl: gl.glMultiDrawArrays(BAD_ENUM, [0], [3], 1),
    "multi-draw-arrays-negative-count": lambda gl: gl.glMultiDrawArrays(gl.GL_POINTS, [0, 0], [3, -1], 2),
    "multi-draw-arrays-negative-primcount": lambda gl: gl.glMultiDrawArrays(gl.GL_POINTS, [0], [3], -1),
}
NEGATIVE_STRIDE_BUG = ("Mesa 22.3 bug: validate_array records GL_INVALID_VALUE for a negative stride but "
                       "does not stop the call, so the pointer is set anyway; fixedgl changes nothing")
for _suffix, _call in POINTER_ERRORS.items():
    add_scene(f"arrays-error-{_suffix}", after(_call),
              mesa_divergence=NEGATIVE_STRIDE_BUG if _suffix.endswith("negative-stride") else None)

# Inside glBegin/glEnd: which client-array calls Mesa refuses there.
INSIDE: dict[str, Call] = {
    "vertex-pointer": lambda gl: gl.glVertexPointer(2, gl.GL_FLOAT, 0, DATA),
    "secondary-color-pointer": lambda gl: gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, DATA),
    "enable-client-state": lambda gl: gl.glEnableClientState(gl.GL_COLOR_ARRAY),
    "push-client-attrib": lambda gl: gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS),
    "pop-client-attrib": lambda gl: gl.glPopClientAttrib(),
    "draw-arrays": lambda gl: gl.glDrawArrays(gl.GL_POINTS, 0, 1),
    "bind-buffer": lambda gl: gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 1),
    "gen-buffers": lambda gl: gl.glGenBuffers(1) and None,
    "begin-query": lambda gl: gl.glBeginQuery(gl.GL_SAMPLES_PASSED, 1),
}
for _suffix, _call in INSIDE.items():
    add_scene(f"arrays-inside-begin-{_suffix}", inside_begin_end(_call))


# --- buffer objects ------------------------------------------------------------------------------

def buffer_parameters(gl: GLModule, target: str = "GL_ARRAY_BUFFER") -> dict[str, Any]:
    return {pname: gl.glGetBufferParameteriv(getattr(gl, target), getattr(gl, pname))
            for pname in ("GL_BUFFER_SIZE", "GL_BUFFER_USAGE", "GL_BUFFER_ACCESS", "GL_BUFFER_MAPPED")}


def _buffer_lifecycle(gl: GLModule) -> Any:
    names = [int(n) for n in np.atleast_1d(gl.glGenBuffers(3))]
    seen: dict[str, Any] = {"names": names, "is_before_bind": [gl.glIsBuffer(n) for n in names]}
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, names[0])
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, names[1])
    seen["is_after_bind"] = [gl.glIsBuffer(n) for n in names]
    seen["fresh"] = buffer_parameters(gl)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 24, _floats(6), gl.GL_DYNAMIC_DRAW)
    seen["filled"] = buffer_parameters(gl)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, 8, np.array([10.0, 11.0], np.float32))
    seen["bytes"] = gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 24).tolist()
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, 6, np.array([0, 1, 2], np.uint16), gl.GL_STREAM_READ)
    seen["elements"] = buffer_parameters(gl, "GL_ELEMENT_ARRAY_BUFFER")
    gl.glVertexPointer(2, gl.GL_FLOAT, 8, 4)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, ctypes.c_void_p(12))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glNormalPointer(gl.GL_FLOAT, 0, np.zeros(9, np.float32))
    seen["arrays"] = array_state(gl)
    gl.glDeleteBuffers(2, names[:2])
    seen["is_after_delete"] = [gl.glIsBuffer(n) for n in names]
    seen["arrays_after_delete"] = array_state(gl)
    seen["errors"] = errors(gl)
    return seen


add_scene("buffers-lifecycle", _buffer_lifecycle)


def _buffer_map(gl: GLModule) -> Any:
    name = int(np.atleast_1d(gl.glGenBuffers(1))[0])
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, name)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, _floats(4), gl.GL_STATIC_DRAW)
    address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY)
    seen: dict[str, Any] = {"mapped": buffer_parameters(gl), "errors_map": errors(gl)}
    values = (ctypes.c_float * 4).from_address(address)
    values[1], values[3] = 5.5, -2.0
    # While mapped: reading, writing and mapping again are errors.
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, 4, np.zeros(1, np.float32))
    seen["subdata_while_mapped"] = errors(gl)
    gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 4)
    seen["get_subdata_while_mapped"] = errors(gl)
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)
    seen["map_twice"] = errors(gl)
    seen["unmap"] = gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    seen["unmapped"] = buffer_parameters(gl)
    seen["unmap_again"] = [gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER), errors(gl)]
    seen["bytes"] = gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 16).view(np.float32).tolist()
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 8, None, gl.GL_STATIC_DRAW)  # a new store is not mapped
    seen["after_new_store"] = buffer_parameters(gl)
    seen["errors"] = errors(gl)
    return seen


add_scene("buffers-map", _buffer_map)


def _with_buffer(call: Call) -> Call:
    """``call`` with a 16-byte buffer bound to GL_ARRAY_BUFFER."""

    def run(gl: GLModule) -> Any:
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 7)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, _floats(4), gl.GL_STATIC_DRAW)
        call(gl)

    return run


def _buffer_errors_state(gl: GLModule) -> Any:
    bound = int(get(gl, "GL_ARRAY_BUFFER_BINDING", "glGetIntegerv"))
    return {"binding": bound, "parameters": buffer_parameters(gl) if bound else None}


BUFFER_ERRORS: dict[str, Call] = {
    "gen-negative": lambda gl: gl.glGenBuffers(-1, np.zeros(1, np.uint32)) and None,
    "bind-bad-target": lambda gl: gl.glBindBuffer(gl.GL_TEXTURE_2D, 1),
    "data-no-buffer": lambda gl: gl.glBufferData(gl.GL_ARRAY_BUFFER, 4, None, gl.GL_STATIC_DRAW),
    "data-bad-target": lambda gl: gl.glBufferData(BAD_ENUM, 4, None, gl.GL_STATIC_DRAW),
    "data-bad-usage": _with_buffer(lambda gl: gl.glBufferData(gl.GL_ARRAY_BUFFER, 4, None, BAD_ENUM)),
    "data-negative-size": _with_buffer(lambda gl: gl.glBufferData(gl.GL_ARRAY_BUFFER, -4, None,
                                                                  gl.GL_STATIC_DRAW)),
    "data-negative-size-bad-usage": _with_buffer(lambda gl: gl.glBufferData(gl.GL_ARRAY_BUFFER, -4, None,
                                                                            BAD_ENUM)),
    "data-bad-target-negative-size": lambda gl: gl.glBufferData(BAD_ENUM, -4, None, gl.GL_STATIC_DRAW),
    "subdata-no-buffer": lambda gl: gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, 4, _floats(1)),
    "subdata-out-of-range": _with_buffer(lambda gl: gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 12, 8,
                                                                       _floats(2))),
    "subdata-negative-offset": _with_buffer(lambda gl: gl.glBufferSubData(gl.GL_ARRAY_BUFFER, -4, 4,
                                                                          _floats(1))),
    "get-subdata-out-of-range": _with_buffer(lambda gl: gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 8, 12)
                                             is None),
    "map-bad-access": _with_buffer(lambda gl: gl.glMapBuffer(gl.GL_ARRAY_BUFFER, BAD_ENUM) and None),
    "map-no-buffer": lambda gl: gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY) and None,
    "map-bad-target": lambda gl: gl.glMapBuffer(BAD_ENUM, gl.GL_READ_ONLY) and None,
    "unmap-not-mapped": _with_buffer(lambda gl: gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER) and None),
    "parameter-bad-pname": _with_buffer(lambda gl: gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, BAD_ENUM,
                                                                                 np.zeros(1, np.int32))),
    "parameter-no-buffer": lambda gl: gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE)
                                      and None,
    "delete-negative": lambda gl: gl.glDeleteBuffers(-1, [1]),
    "map-empty": lambda gl: (gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 2),
                             gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)) and None,
    "map-zero-size-store": lambda gl: (gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 2),
                                       gl.glBufferData(gl.GL_ARRAY_BUFFER, 0, None, gl.GL_STATIC_DRAW),
                                       gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)) and None,
    "subdata-empty-at-end": _with_buffer(lambda gl: gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 16, 0,
                                                                       np.zeros(0, np.uint8))),
}
for _suffix, _call in BUFFER_ERRORS.items():
    add_scene(f"buffers-error-{_suffix}", after(_call, _buffer_errors_state))


# --- current secondary color, fog coordinate, color index ---------------------------------------

CURRENT_SETTERS: dict[str, Call] = {
    "secondary-3f": lambda gl: gl.glSecondaryColor3f(0.25, 0.5, 0.75),
    "secondary-3d": lambda gl: gl.glSecondaryColor3d(1.5, -0.5, 0.125),
    "secondary-3b": lambda gl: gl.glSecondaryColor3b(-128, 0, 127),
    "secondary-3s": lambda gl: gl.glSecondaryColor3s(-32768, 100, 32767),
    "secondary-3i": lambda gl: gl.glSecondaryColor3i(-2147483648, 0, 2147483647),
    "secondary-3ub": lambda gl: gl.glSecondaryColor3ub(0, 128, 255),
    "secondary-3us": lambda gl: gl.glSecondaryColor3us(0, 32768, 65535),
    "secondary-3ui": lambda gl: gl.glSecondaryColor3ui(0, 2147483648, 4294967295),
    "secondary-3fv": lambda gl: gl.glSecondaryColor3fv((0.5, 0.25, 1.0)),
    "secondary-3ubv": lambda gl: gl.glSecondaryColor3ubv((10, 20, 30)),
    "fog-f": lambda gl: gl.glFogCoordf(2.5),
    "fog-d": lambda gl: gl.glFogCoordd(-7.25),
    "fog-fv": lambda gl: gl.glFogCoordfv((3.75,)),
    "fog-dv": lambda gl: gl.glFogCoorddv((0.5,)),
    "index-f": lambda gl: gl.glIndexf(3.7),
    "index-d": lambda gl: gl.glIndexd(-2.5),
    "index-i": lambda gl: gl.glIndexi(12),
    "index-s": lambda gl: gl.glIndexs(-3),
    "index-ub": lambda gl: gl.glIndexub(200),
    "index-fv": lambda gl: gl.glIndexfv((5.5,)),
    "index-iv": lambda gl: gl.glIndexiv((7,)),
}
for _suffix, _call in CURRENT_SETTERS.items():
    add_scene(f"current-{_suffix}", after(_call, current_attributes))
    add_scene(f"current-inside-begin-{_suffix}", inside_begin_end(_call, current_attributes))


def _current_push_pop(gl: GLModule) -> Any:
    gl.glSecondaryColor3f(0.5, 0.25, 0.125)
    gl.glFogCoordf(4.0)
    gl.glIndexf(9.0)
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    gl.glSecondaryColor3f(1.0, 1.0, 1.0)
    gl.glFogCoordf(-1.0)
    gl.glIndexf(2.0)
    inside = current_attributes(gl)
    gl.glPopAttrib()
    return {"inside": inside, "after": current_attributes(gl), "errors": errors(gl)}


def _current_other_bits(gl: GLModule) -> Any:
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS & ~gl.GL_CURRENT_BIT)
    gl.glSecondaryColor3f(1.0, 0.5, 0.0)
    gl.glFogCoordf(6.0)
    gl.glIndexf(3.0)
    gl.glPopAttrib()
    return {"after": current_attributes(gl), "errors": errors(gl)}


def _current_in_list(gl: GLModule) -> Any:
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glSecondaryColor3f(0.25, 0.75, 0.5)
    gl.glFogCoordf(8.0)
    gl.glIndexi(5)
    gl.glEndList()
    compiled = current_attributes(gl)
    gl.glCallList(1)
    return {"compiled": compiled, "called": current_attributes(gl), "errors": errors(gl)}


add_scene("current-push-pop", _current_push_pop)
add_scene("current-other-bits", _current_other_bits)
add_scene("current-in-display-list", _current_in_list)


# --- the client attribute stack ------------------------------------------------------------------

def _change_client_state(gl: GLModule) -> None:
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 3)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 64, None, gl.GL_STATIC_DRAW)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, 8)
    gl.glSecondaryColorPointer(3, gl.GL_UNSIGNED_BYTE, 4, 16)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 3)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, DATA)
    _enable_then_disable_some(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 5)
    gl.glClientActiveTexture(gl.GL_TEXTURE1)


def client_state(gl: GLModule) -> dict[str, Any]:
    return {**array_state(gl), **{pname: get(gl, pname, "glGetIntegerv") for pname in (
        "GL_UNPACK_ALIGNMENT", "GL_PACK_ROW_LENGTH", "GL_PIXEL_PACK_BUFFER_BINDING",
        "GL_PIXEL_UNPACK_BUFFER_BINDING", "GL_CLIENT_ACTIVE_TEXTURE")}}


def _push_client(bits: str) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glFogCoordPointer(gl.GL_FLOAT, 4, DATA)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glPushClientAttrib(getattr(gl, bits))
        _change_client_state(gl)
        inside = client_state(gl)
        gl.glPopClientAttrib()
        return {"inside": inside, "after": client_state(gl), "errors": errors(gl)}

    return run


for _bits in ("GL_CLIENT_VERTEX_ARRAY_BIT", "GL_CLIENT_PIXEL_STORE_BIT", "GL_CLIENT_ALL_ATTRIB_BITS"):
    add_scene(f"client-attrib-{_bits[3:].lower().replace('_', '-')}", _push_client(_bits))


def _client_overflow(gl: GLModule) -> Any:
    depths = []
    for _ in range(17):
        gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)
        depths.append(get(gl, "GL_CLIENT_ATTRIB_STACK_DEPTH", "glGetIntegerv"))
    overflow = errors(gl)
    for _ in range(17):
        gl.glPopClientAttrib()
    return {"depths": depths, "overflow": overflow, "underflow": errors(gl),
            "depth": get(gl, "GL_CLIENT_ATTRIB_STACK_DEPTH", "glGetIntegerv")}


def _client_attrib_in_list(gl: GLModule) -> Any:
    """glPushClientAttrib and the array calls execute at once inside glNewList; nothing is recorded."""
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glIndexPointer(gl.GL_INT, 8, DATA)
    compiling = array_state(gl)
    gl.glPopClientAttrib()
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glEndList()
    compiled = array_state(gl)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glCallList(1)
    return {"compiling": compiling, "compiled": compiled, "called": array_state(gl), "errors": errors(gl)}


def _pushed_buffer_deleted(gl: GLModule) -> Any:
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 5)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 32, None, gl.GL_STATIC_DRAW)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, 8)
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glDeleteBuffers(1, [5])
    deleted = array_state(gl)
    gl.glPopClientAttrib()
    return {"deleted": deleted, "after": array_state(gl), "is_buffer": gl.glIsBuffer(5), "errors": errors(gl)}


add_scene("client-attrib-overflow-underflow", _client_overflow)
add_scene("client-attrib-in-display-list", _client_attrib_in_list)
add_scene("client-attrib-buffer-deleted", _pushed_buffer_deleted)


# --- occlusion queries (state and errors) --------------------------------------------------------

def query_state(gl: GLModule) -> dict[str, Any]:
    return {pname: gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, getattr(gl, pname))
            for pname in ("GL_QUERY_COUNTER_BITS", "GL_CURRENT_QUERY")}


def _query_lifecycle(gl: GLModule) -> Any:
    names = [int(n) for n in gl.glGenQueries(2)]
    seen: dict[str, Any] = {"names": names, "is_before": [gl.glIsQuery(n) for n in names],
                            "state": query_state(gl)}
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, names[0])
    seen["active"] = query_state(gl)
    seen["is_active"] = [gl.glIsQuery(n) for n in names]
    gl.glGetQueryObjectuiv(names[0], gl.GL_QUERY_RESULT)
    seen["result_while_active"] = errors(gl)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, names[1])
    seen["begin_twice"] = errors(gl)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    seen["ended"] = query_state(gl)
    seen["results"] = [gl.glGetQueryObjectuiv(names[0], gl.GL_QUERY_RESULT),
                       gl.glGetQueryObjectiv(names[0], gl.GL_QUERY_RESULT),
                       gl.glGetQueryObjectiv(names[0], gl.GL_QUERY_RESULT_AVAILABLE)]
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    seen["end_twice"] = errors(gl)
    gl.glDeleteQueries(2, names)
    seen["is_deleted"] = [gl.glIsQuery(n) for n in names]
    seen["errors"] = errors(gl)
    return seen


add_scene("queries-lifecycle", _query_lifecycle)

QUERY_ERRORS: dict[str, Call] = {
    "gen-negative": lambda gl: gl.glGenQueries(-1, np.zeros(1, np.uint32)) and None,
    "begin-bad-target": lambda gl: gl.glBeginQuery(BAD_ENUM, 1),
    "begin-zero": lambda gl: gl.glBeginQuery(gl.GL_SAMPLES_PASSED, 0),
    "end-bad-target": lambda gl: gl.glEndQuery(BAD_ENUM),
    "end-not-active": lambda gl: gl.glEndQuery(gl.GL_SAMPLES_PASSED),
    "getiv-bad-target": lambda gl: gl.glGetQueryiv(BAD_ENUM, gl.GL_CURRENT_QUERY) and None,
    "getiv-bad-pname": lambda gl: gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, BAD_ENUM, np.zeros(1, np.int32)),
    "object-unknown": lambda gl: gl.glGetQueryObjectiv(77, gl.GL_QUERY_RESULT) and None,
    "delete-negative": lambda gl: gl.glDeleteQueries(-1, [1]),
}
for _suffix, _call in QUERY_ERRORS.items():
    add_scene(f"queries-error-{_suffix}", after(_call, query_state))


def _object_bad_pname(gl: GLModule) -> Any:
    name = int(gl.glGenQueries(1)[0])
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, name)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glGetQueryObjectuiv(name, BAD_ENUM, np.zeros(1, np.uint32))
    return {"errors": errors(gl), "state": query_state(gl)}


add_scene("queries-error-object-bad-pname", _object_bad_pname)


# --- drawing: buffer objects, MultiDraw, occlusion queries (pixels) ------------------------------

SIZE = 8


def _pixels(gl: GLModule) -> list[int]:
    data = gl.glReadPixels(0, 0, SIZE, SIZE, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    if not isinstance(data, bytes):
        data = np.asarray(data, dtype=np.uint8).tobytes()
    return list(data)


def _window_projection(gl: GLModule) -> None:
    """Window coordinates: vertex (x, y) lands at pixel corner (x, y)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, SIZE, 0, SIZE, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _quad(x0: float, y0: float, x1: float, y1: float, z: float = 0.0) -> list[list[float]]:
    return [[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]]


QUADS = np.array(_quad(0, 0, 4, 4) + _quad(4, 0, 8, 3) + _quad(1, 5, 7, 8), dtype=np.float32)
QUAD_COLORS = np.array([[255, 0, 0, 255]] * 4 + [[0, 255, 0, 255]] * 4 + [[0, 0, 255, 255]] * 4, np.uint8)


def _vbo_scene(draw: Call) -> SceneFunction:
    """The three quads in one buffer (positions, then colors), drawn by ``draw``."""

    def run(gl: GLModule) -> Any:
        _window_projection(gl)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 1)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, QUADS.nbytes + QUAD_COLORS.nbytes, None, gl.GL_STATIC_DRAW)
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, QUADS.nbytes, QUADS)
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, QUADS.nbytes, QUAD_COLORS.nbytes, QUAD_COLORS)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, ctypes.c_void_p(QUADS.nbytes))
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)  # the arrays keep their buffer
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        draw(gl)
        return {"pixels": _pixels(gl), "errors": errors(gl)}

    return run


def _draw_elements_from_buffer(gl: GLModule) -> None:
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 2)
    indices = np.array([99, 8, 9, 10, 11, 0, 1, 2, 3], np.uint16)  # the first is skipped by the offset
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, indices.nbytes, indices, gl.GL_STATIC_DRAW)
    gl.glDrawElements(gl.GL_QUADS, 8, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(2))


def _draw_from_mapped(gl: GLModule) -> None:
    """Colors rewritten through glMapBuffer: the second quad turns white."""
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 1)
    address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE)
    colors = (ctypes.c_ubyte * QUAD_COLORS.nbytes).from_address(address + QUADS.nbytes)
    for k in range(16, 32):
        colors[k] = 255
    gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    gl.glDrawArrays(gl.GL_QUADS, 0, 12)


def _draw_in_list(gl: GLModule) -> None:
    """A list compiled from buffer arrays keeps the vertices it read: later buffer writes do not show."""
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_QUADS, 4, 8)
    gl.glEndList()
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 1)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, QUADS.nbytes, 16, np.full(16, 255, np.uint8))
    gl.glCallList(1)


def _multi_draw_elements(gl: GLModule) -> None:
    """Two fans from an element buffer: the index lists start at byte offsets 0 and 4."""
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 2)
    indices = np.array([4, 5, 6, 7, 8, 9, 10, 11], np.uint8)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, indices.nbytes, indices, gl.GL_STATIC_DRAW)
    gl.glMultiDrawElements(gl.GL_TRIANGLE_FAN, np.array([4, 4], np.int32), gl.GL_UNSIGNED_BYTE,
                           (ctypes.c_void_p * 2)(0, 4), 2)


DRAWS: dict[str, Call] = {
    "draw-arrays": lambda gl: gl.glDrawArrays(gl.GL_QUADS, 0, 12),
    "draw-elements-buffer": _draw_elements_from_buffer,
    "draw-elements-client": lambda gl: gl.glDrawElements(gl.GL_QUADS, 8, gl.GL_UNSIGNED_INT,
                                                         np.array([4, 5, 6, 7, 8, 9, 10, 11], np.uint32)),
    "multi-draw-arrays": lambda gl: gl.glMultiDrawArrays(gl.GL_QUADS, np.array([0, 8], np.int32),
                                                         np.array([4, 4], np.int32), 2),
    "multi-draw-elements": _multi_draw_elements,
    "mapped": _draw_from_mapped,
    "display-list": _draw_in_list,
}
for _suffix, _draw in DRAWS.items():
    add_scene(f"arrays-pixels-{_suffix}", _vbo_scene(_draw), width=SIZE, height=SIZE)


def _occlusion(gl: GLModule) -> Any:
    """Samples passed: a quad, one half hidden behind it, one drawn with the depth test off,
    and nothing at all."""
    _window_projection(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    names = [int(n) for n in gl.glGenQueries(4)]
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, names[0])
    gl.glRectf(0, 0, 6, 4)  # 24 pixels at z = 0 (window z 0.5)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, names[1])
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((3, 2), (8, 2), (8, 8), (3, 8)):  # behind the first where they overlap
        gl.glVertex3f(x, y, -0.5)
    gl.glEnd()
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, names[2])
    gl.glRectf(0, 0, 2, 8)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, names[3])
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    return {"samples": [gl.glGetQueryObjectuiv(n, gl.GL_QUERY_RESULT) for n in names],
            "available": [gl.glGetQueryObjectiv(n, gl.GL_QUERY_RESULT_AVAILABLE) for n in names],
            "errors": errors(gl)}


add_scene("queries-samples-passed", _occlusion, width=SIZE, height=SIZE)


def _color_sum(gl: GLModule) -> Any:
    """The current secondary color added by GL_COLOR_SUM with lighting off (one value per draw)."""
    _window_projection(gl)
    gl.glColor3f(0.25, 0.0, 0.0)
    gl.glSecondaryColor3f(0.0, 0.5, 0.0)
    gl.glRectf(0, 0, 4, 8)
    gl.glEnable(gl.GL_COLOR_SUM)
    gl.glRectf(4, 0, 8, 8)
    return {"pixels": _pixels(gl), "errors": errors(gl)}


add_scene("arrays-pixels-color-sum", _color_sum, width=SIZE, height=SIZE)


def _edge_flags(gl: GLModule) -> Any:
    """glEdgeFlagPointer: outlined quads whose second and fourth edges are hidden."""
    _window_projection(gl)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    positions = np.array([[1.5, 1.5], [6.5, 1.5], [6.5, 6.5], [1.5, 6.5]], np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions)
    gl.glEdgeFlagPointer(0, np.array([1, 0, 1, 0], np.uint8))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    return {"pixels": _pixels(gl), "edge_flag": get(gl, "GL_EDGE_FLAG", "glGetBooleanv"),
            "errors": errors(gl)}


def _interleaved_from_buffer(gl: GLModule) -> Any:
    """glInterleavedArrays(GL_C4UB_V3F) with the pointer an offset into a buffer."""
    _window_projection(gl)
    gl.glShadeModel(gl.GL_FLAT)
    records = np.zeros(12, dtype=[("color", np.uint8, 4), ("position", np.float32, 3)])
    records["color"], records["position"] = QUAD_COLORS, QUADS
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 4)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 16 + records.nbytes, None, gl.GL_STATIC_DRAW)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 16, records.nbytes, records)
    gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, 0)
    gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glEnableClientState(gl.GL_INDEX_ARRAY)
    gl.glInterleavedArrays(gl.GL_C4UB_V3F, 0, ctypes.c_void_p(16))
    gl.glDrawArrays(gl.GL_QUADS, 0, 12)
    return {"pixels": _pixels(gl), "state": array_state(gl), "errors": errors(gl)}


ELEMENT_ARRAYS: dict[str, Call] = {
    "GL_COLOR_ARRAY": lambda gl: gl.glColorPointer(4, gl.GL_FLOAT, 0, np.array([[0.5, 0.25, 1.0, 0.75]] * 2,
                                                                               np.float32)),
    "GL_SECONDARY_COLOR_ARRAY": lambda gl: gl.glSecondaryColorPointer(
        3, gl.GL_UNSIGNED_BYTE, 0, np.array([[0, 0, 0], [255, 51, 102]], np.uint8)),
    "GL_FOG_COORD_ARRAY": lambda gl: gl.glFogCoordPointer(gl.GL_FLOAT, 0, np.array([1.0, 3.5], np.float32)),
    "GL_INDEX_ARRAY": lambda gl: gl.glIndexPointer(gl.GL_FLOAT, 0, np.array([0.0, 6.0], np.float32)),
}


def _array_element_current(caps: tuple[str, ...]) -> SceneFunction:
    """glArrayElement leaves the current attributes at the element's values."""

    def run(gl: GLModule) -> Any:
        for cap in caps:
            ELEMENT_ARRAYS[cap](gl)
            gl.glEnableClientState(getattr(gl, cap))
        gl.glBegin(gl.GL_POINTS)
        gl.glArrayElement(1)
        gl.glEnd()
        return {"current": current_attributes(gl), "errors": errors(gl)}

    return run


def _elements_in_list(gl: GLModule) -> None:
    """glDrawElements from an element buffer compiled into a list: the indices are read then."""
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 2)
    indices = np.array([0, 1, 2, 3, 8, 9, 10, 11], np.uint32)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, indices.nbytes, indices, gl.GL_STATIC_DRAW)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawElements(gl.GL_QUADS, 8, gl.GL_UNSIGNED_INT, None)
    gl.glEndList()
    gl.glBufferSubData(gl.GL_ELEMENT_ARRAY_BUFFER, 0, 16, np.array([4, 5, 6, 7], np.uint32))
    gl.glCallList(1)


add_scene("arrays-pixels-edge-flags", _edge_flags, width=SIZE, height=SIZE)
add_scene("arrays-pixels-interleaved-buffer", _interleaved_from_buffer, width=SIZE, height=SIZE)
add_scene("arrays-array-element-current", _array_element_current(
    ("GL_COLOR_ARRAY", "GL_SECONDARY_COLOR_ARRAY", "GL_FOG_COORD_ARRAY")))
add_scene("arrays-array-element-index", _array_element_current(("GL_INDEX_ARRAY",)))
add_scene("arrays-array-element-fog-and-index",
          _array_element_current(("GL_FOG_COORD_ARRAY", "GL_INDEX_ARRAY")),
          mesa_divergence="Mesa 22.3 bug: with the fog coordinate and color index arrays both enabled, "
                          "glArrayElement leaves the index value in GL_CURRENT_FOG_COORD too")
add_scene("arrays-pixels-elements-in-list", _vbo_scene(_elements_in_list), width=SIZE, height=SIZE)
add_scene("arrays-get-pointer-feedback-select", after(
    lambda gl: (gl.glFeedbackBuffer(8, gl.GL_2D), gl.glSelectBuffer(8)),
    lambda gl: [int(gl.glGetPointerv(getattr(gl, p))) != 0
                for p in ("GL_FEEDBACK_BUFFER_POINTER", "GL_SELECTION_BUFFER_POINTER")]))


def _query_in_list(gl: GLModule) -> Any:
    """glBeginQuery / glEndQuery in a display list (compiled, or executed at once?)."""
    name = int(gl.glGenQueries(1)[0])
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, name)
    compiling = query_state(gl)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glEndList()
    compiled = {"state": query_state(gl), "is_query": gl.glIsQuery(name), "errors": errors(gl)}
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, name)
    gl.glEndList()
    gl.glCallList(2)
    called = {"state": query_state(gl), "is_query": gl.glIsQuery(name), "errors": errors(gl)}
    return {"compiling": compiling, "compiled": compiled, "called": called}


def _buffers_in_list(gl: GLModule) -> Any:
    """Buffer commands inside glNewList execute at once."""
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 6)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 8, _floats(2), gl.GL_STATIC_DRAW)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, 0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEndList()
    compiled = {"arrays": array_state(gl), "size": buffer_parameters(gl)["GL_BUFFER_SIZE"]}
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glCallList(1)
    return {"compiled": compiled, "called": array_state(gl), "errors": errors(gl)}


def _array_element_in_list(gl: GLModule) -> Any:
    """glArrayElement in a display list reads the arrays when the list is compiled."""
    _window_projection(gl)
    gl.glShadeModel(gl.GL_FLAT)
    positions = QUADS.copy()
    colors = QUAD_COLORS.copy()
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, colors)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    for i in range(4, 8):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glEndList()
    compiled = current_attributes(gl)
    colors[:] = 255
    positions[:, 0] = positions[:, 0] - 4
    gl.glCallList(1)
    return {"pixels": _pixels(gl), "compiled": compiled, "called": current_attributes(gl),
            "errors": errors(gl)}


add_scene("queries-in-display-list", _query_in_list)
add_scene("buffers-in-display-list", _buffers_in_list)
add_scene("arrays-pixels-array-element-in-list", _array_element_in_list, width=SIZE, height=SIZE)


SECONDARY = np.array([[0, 0, 0], [128, 0, 0], [0, 128, 255], [64, 64, 64]], np.uint8)


def _secondary_per_vertex(source: str, shade: str) -> SceneFunction:
    """GL_COLOR_SUM with lighting off adds each vertex's secondary color, interpolated (or the
    provoking vertex's), given between glBegin/glEnd or by the secondary color array."""

    def run(gl: GLModule) -> Any:
        _window_projection(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glEnable(gl.GL_COLOR_SUM)
        gl.glColor3f(0.0, 0.25, 0.0)
        corners = np.array([[0, 0], [8, 0], [8, 8], [0, 8]], np.float32)
        if source == "immediate":
            gl.glBegin(gl.GL_QUADS)
            for corner, secondary in zip(corners, SECONDARY):
                gl.glSecondaryColor3ubv(secondary)
                gl.glVertex2fv(corner)
            gl.glEnd()
        else:
            gl.glVertexPointer(2, gl.GL_FLOAT, 0, corners)
            gl.glSecondaryColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, SECONDARY)
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
            gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        return {"pixels": _pixels(gl), "current": current_attributes(gl), "errors": errors(gl)}

    return run


for _source in ("immediate", "array"):
    for _shade in ("GL_SMOOTH", "GL_FLAT"):
        add_scene(f"arrays-pixels-secondary-{_source}-{_shade[3:].lower()}",
                  _secondary_per_vertex(_source, _shade), width=SIZE, height=SIZE)

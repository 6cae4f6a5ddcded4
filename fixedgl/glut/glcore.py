"""The few OpenGL 3.3 core calls the window driver needs, bound with ctypes through glfw.

The window driver draws each software frame as a texture on a full-screen quad in a real
(hardware or Mesa) OpenGL context. It must not use PyOpenGL for that: while ``python -m fixedgl
run`` runs a program, ``import OpenGL.GL`` gives fixedgl. So the entry points are looked up with
``glfw.get_proc_address`` (valid for the context current when they are called) and wrapped with
ctypes here, independent of both PyOpenGL and fixedgl.
"""

from __future__ import annotations

import ctypes
from ctypes import POINTER, c_char, c_char_p, c_float, c_int, c_uint, c_void_p
from typing import Any

GL_TRIANGLE_STRIP = 0x0005
GL_COLOR_BUFFER_BIT = 0x4000
GL_TEXTURE_2D = 0x0DE1
GL_UNSIGNED_BYTE = 0x1401
GL_FLOAT = 0x1406
GL_RGBA = 0x1908
GL_RGBA8 = 0x8058
GL_NEAREST = 0x2600
GL_TEXTURE_MAG_FILTER = 0x2800
GL_TEXTURE_MIN_FILTER = 0x2801
GL_TEXTURE_WRAP_S = 0x2802
GL_TEXTURE_WRAP_T = 0x2803
GL_CLAMP_TO_EDGE = 0x812F
GL_UNPACK_ALIGNMENT = 0x0CF5
GL_PACK_ALIGNMENT = 0x0D05
GL_TEXTURE0 = 0x84C0
GL_ARRAY_BUFFER = 0x8892
GL_STATIC_DRAW = 0x88E4
GL_FRAGMENT_SHADER = 0x8B30
GL_VERTEX_SHADER = 0x8B31
GL_COMPILE_STATUS = 0x8B81
GL_LINK_STATUS = 0x8B82
GL_INFO_LOG_LENGTH = 0x8B84
GL_VERSION = 0x1F02
GL_BACK = 0x0405
GL_NO_ERROR = 0

# name: (result type, argument types)
SIGNATURES: dict[str, tuple[Any, tuple[Any, ...]]] = {
    "glGetError": (c_uint, ()),
    "glGetString": (c_char_p, (c_uint,)),
    "glViewport": (None, (c_int, c_int, c_int, c_int)),
    "glClearColor": (None, (c_float, c_float, c_float, c_float)),
    "glClear": (None, (c_uint,)),
    "glPixelStorei": (None, (c_uint, c_int)),
    "glGenTextures": (None, (c_int, POINTER(c_uint))),
    "glDeleteTextures": (None, (c_int, POINTER(c_uint))),
    "glBindTexture": (None, (c_uint, c_uint)),
    "glActiveTexture": (None, (c_uint,)),
    "glTexParameteri": (None, (c_uint, c_uint, c_int)),
    "glTexImage2D": (None, (c_uint, c_int, c_int, c_int, c_int, c_int, c_uint, c_uint, c_void_p)),
    "glTexSubImage2D": (None, (c_uint, c_int, c_int, c_int, c_int, c_int, c_uint, c_uint, c_void_p)),
    "glGenVertexArrays": (None, (c_int, POINTER(c_uint))),
    "glDeleteVertexArrays": (None, (c_int, POINTER(c_uint))),
    "glBindVertexArray": (None, (c_uint,)),
    "glGenBuffers": (None, (c_int, POINTER(c_uint))),
    "glDeleteBuffers": (None, (c_int, POINTER(c_uint))),
    "glBindBuffer": (None, (c_uint, c_uint)),
    "glBufferData": (None, (c_uint, ctypes.c_ssize_t, c_void_p, c_uint)),
    "glEnableVertexAttribArray": (None, (c_uint,)),
    "glVertexAttribPointer": (None, (c_uint, c_int, c_uint, ctypes.c_ubyte, c_int, c_void_p)),
    "glCreateShader": (c_uint, (c_uint,)),
    "glShaderSource": (None, (c_uint, c_int, POINTER(c_char_p), POINTER(c_int))),
    "glCompileShader": (None, (c_uint,)),
    "glGetShaderiv": (None, (c_uint, c_uint, POINTER(c_int))),
    "glGetShaderInfoLog": (None, (c_uint, c_int, POINTER(c_int), POINTER(c_char))),
    "glDeleteShader": (None, (c_uint,)),
    "glCreateProgram": (c_uint, ()),
    "glAttachShader": (None, (c_uint, c_uint)),
    "glLinkProgram": (None, (c_uint,)),
    "glGetProgramiv": (None, (c_uint, c_uint, POINTER(c_int))),
    "glGetProgramInfoLog": (None, (c_uint, c_int, POINTER(c_int), POINTER(c_char))),
    "glDeleteProgram": (None, (c_uint,)),
    "glUseProgram": (None, (c_uint,)),
    "glGetUniformLocation": (c_int, (c_uint, c_char_p)),
    "glUniform1i": (None, (c_int, c_int)),
    "glDrawArrays": (None, (c_uint, c_int, c_int)),
    "glReadBuffer": (None, (c_uint,)),
    "glReadPixels": (None, (c_int, c_int, c_int, c_int, c_uint, c_uint, c_void_p)),
    "glFinish": (None, ()),
}


class CoreGL:
    """The entry points of :data:`SIGNATURES` as attributes, for the current glfw context."""

    def __init__(self, get_proc_address: Any) -> None:
        for name, (restype, argtypes) in SIGNATURES.items():
            address = get_proc_address(name)
            if not address:
                raise RuntimeError(f"the OpenGL context has no {name}")
            prototype = ctypes.CFUNCTYPE(restype, *argtypes)
            setattr(self, name, prototype(address))

    def check(self, what: str) -> None:
        error = self.glGetError()  # type: ignore[attr-defined]
        if error != GL_NO_ERROR:
            raise RuntimeError(f"OpenGL error {error:#06x} after {what}")


def compile_program(core: Any, vertex_source: str, fragment_source: str) -> int:
    """A linked program from two GLSL sources (RuntimeError with the info log on failure)."""
    shaders = []
    for kind, source in ((GL_VERTEX_SHADER, vertex_source), (GL_FRAGMENT_SHADER, fragment_source)):
        shader = core.glCreateShader(kind)
        text = c_char_p(source.encode())
        core.glShaderSource(shader, 1, ctypes.byref(text), None)
        core.glCompileShader(shader)
        status = c_int()
        core.glGetShaderiv(shader, GL_COMPILE_STATUS, ctypes.byref(status))
        if not status.value:
            raise RuntimeError(f"shader compilation failed: {_log(core, shader, shader=True)}")
        shaders.append(shader)
    program = core.glCreateProgram()
    for shader in shaders:
        core.glAttachShader(program, shader)
    core.glLinkProgram(program)
    status = c_int()
    core.glGetProgramiv(program, GL_LINK_STATUS, ctypes.byref(status))
    for shader in shaders:
        core.glDeleteShader(shader)
    if not status.value:
        raise RuntimeError(f"program link failed: {_log(core, program, shader=False)}")
    return int(program)


def _log(core: Any, handle: int, shader: bool) -> str:
    length = c_int()
    (core.glGetShaderiv if shader else core.glGetProgramiv)(handle, GL_INFO_LOG_LENGTH, ctypes.byref(length))
    buffer = ctypes.create_string_buffer(max(length.value, 1))
    (core.glGetShaderInfoLog if shader else core.glGetProgramInfoLog)(handle, len(buffer), None, buffer)
    return buffer.value.decode(errors="replace")

"""``python -m compat_tests.glut.freeglut_runner OUTPUT_DIR < request.json``: the real freeglut.

Needs an X display (the test starts Xvfb): freeglut's glutInit opens one and its shapes need a
window. The runner creates a freeglut window (GLX, Mesa llvmpipe: the same Mesa 22.3 as the
OSMesa compat tests) and, for every case of the request (``{"cases": [ShapeCase.to_json()],
"trace": [...]}``):

1. **feedback**: the case's shape drawn by libglut in GL_FEEDBACK mode (GL_3D_COLOR) in the lit
   scene of :func:`compat_tests.glut.cases.setup`, with PyOpenGL's GL (raw glRenderMode);
2. **trace**: then, with the window's GLX context released, libglut's GL calls are routed to
   Python: a dispatch table of ctypes callbacks is made current in libglvnd (the technique of
   ``compat_tests/glu/libglu_trace.py``), so every glEnableClientState, gl*Pointer, glDrawArrays,
   glDrawElements (with the indices and the array data GL would read), glGetFloatv and glColor4f
   freeglut makes is recorded with its exact arguments, as :class:`fixedgl.glut.recording.
   ArrayRecorder` records fixedgl's.

Writes ``OUTPUT_DIR/feedback.npz`` (one float32 stream per case) and ``OUTPUT_DIR/results.json``
(``{"info", "feedback": {name: {"entered", "returned"}}, "trace": {name: calls}}``). The freeglut
window is destroyed in a ``finally`` (glutExit), so no GL context outlives the process.
"""

from __future__ import annotations

import ctypes
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from compat_tests.glut.cases import FEEDBACK_SIZE, HEIGHT, WIDTH, ShapeCase, draw, setup

c_float, c_double, c_int, c_uint, c_void_p = (ctypes.c_float, ctypes.c_double, ctypes.c_int,
                                              ctypes.c_uint, ctypes.c_void_p)
GLUT_RGBA, GLUT_DOUBLE, GLUT_DEPTH = 0x0000, 0x0002, 0x0010
GLUT_GEOMETRY_VISUALIZE_NORMALS = 0x0205
GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY = 0x8074, 0x8075, 0x8078
GL_FLOAT, GL_UNSIGNED_SHORT, GL_CURRENT_COLOR = 0x1406, 0x1403, 0x0B00
ARRAYS = {GL_VERTEX_ARRAY: "vertex", GL_NORMAL_ARRAY: "normal", GL_TEXTURE_COORD_ARRAY: "texcoord"}
TRACE_COLOR = (0.25, 0.5, 0.75, 1.0)   # what glGetFloatv(GL_CURRENT_COLOR) answers while tracing


class LibGLUT:
    """libglut.so.3 through ctypes, with the GLUT names :func:`cases.draw` calls."""

    SIGNATURES: dict[str, list[Any]] = {
        "glutSolidSphere": [c_double, c_int, c_int], "glutWireSphere": [c_double, c_int, c_int],
        "glutSolidCone": [c_double, c_double, c_int, c_int],
        "glutWireCone": [c_double, c_double, c_int, c_int],
        "glutSolidCylinder": [c_double, c_double, c_int, c_int],
        "glutWireCylinder": [c_double, c_double, c_int, c_int],
        "glutSolidTorus": [c_double, c_double, c_int, c_int],
        "glutWireTorus": [c_double, c_double, c_int, c_int],
        "glutSolidCube": [c_double], "glutWireCube": [c_double],
        "glutSolidTeapot": [c_double], "glutWireTeapot": [c_double],
        "glutSolidTeacup": [c_double], "glutWireTeacup": [c_double],
        "glutSolidTeaspoon": [c_double], "glutWireTeaspoon": [c_double],
        "glutSolidSierpinskiSponge": [c_int, ctypes.POINTER(c_double), c_double],
        "glutWireSierpinskiSponge": [c_int, ctypes.POINTER(c_double), c_double],
        **{f"glut{style}{shape}": [] for style in ("Solid", "Wire") for shape in (
            "Tetrahedron", "Octahedron", "Dodecahedron", "Icosahedron", "RhombicDodecahedron")},
    }

    def __init__(self) -> None:
        self.lib = ctypes.CDLL("libglut.so.3.12")
        for name, argtypes in self.SIGNATURES.items():
            function = getattr(self.lib, name)
            function.restype, function.argtypes = None, argtypes
        for name, restype, argtypes in (
                ("glutInit", None, [ctypes.POINTER(c_int), ctypes.POINTER(ctypes.c_char_p)]),
                ("glutInitDisplayMode", None, [c_uint]), ("glutInitWindowSize", None, [c_int, c_int]),
                ("glutCreateWindow", c_int, [ctypes.c_char_p]), ("glutSetOption", None, [c_uint, c_int]),
                ("glutExit", None, [])):
            function = getattr(self.lib, name)
            function.restype, function.argtypes = restype, argtypes

    def __getattr__(self, name: str) -> Any:
        function = getattr(self.lib, name)
        if name.endswith("SierpinskiSponge"):
            return lambda levels, offset, scale: function(levels, (c_double * 3)(*offset), scale)
        return function


class Tracer:
    """GL entry points as ctypes callbacks, made libglvnd's current dispatch table."""

    def __init__(self) -> None:
        self.calls: list[list[Any]] = []
        self.enabled: set[str] = set()
        self.pointers: dict[str, tuple[int, int]] = {}   # name -> (address, components)
        record = self.calls.append

        def enable(cap: int) -> None:
            record(["glEnableClientState", int(cap)])
            self.enabled.add(ARRAYS[int(cap)])

        def disable(cap: int) -> None:
            record(["glDisableClientState", int(cap)])
            self.enabled.discard(ARRAYS[int(cap)])

        def pointer(name: str, size: int, type_: int, stride: int, address: int | None) -> None:
            if type_ != GL_FLOAT or stride != 0:
                raise RuntimeError(f"unexpected {name} layout: type {type_:#x}, stride {stride}")
            self.pointers[name] = (address or 0, size)

        def vertex_pointer(size: int, type_: int, stride: int, address: int | None) -> None:
            record(["glVertexPointer", size, type_, stride])
            pointer("vertex", size, type_, stride, address)

        def normal_pointer(type_: int, stride: int, address: int | None) -> None:
            record(["glNormalPointer", type_, stride])
            pointer("normal", 3, type_, stride, address)

        def texcoord_pointer(size: int, type_: int, stride: int, address: int | None) -> None:
            record(["glTexCoordPointer", size, type_, stride])
            pointer("texcoord", size, type_, stride, address)

        def draw_arrays(mode: int, first: int, count: int) -> None:
            record(["glDrawArrays", mode, first, count, self.gather(list(range(first, first + count)))])

        def draw_elements(mode: int, count: int, type_: int, address: int | None) -> None:
            if type_ != GL_UNSIGNED_SHORT:
                raise RuntimeError(f"unexpected index type {type_:#x}")
            indices = list(ctypes.cast(address, ctypes.POINTER(ctypes.c_ushort))[:count]) if count else []
            record(["glDrawElements", mode, count, type_, indices, self.gather(indices)])

        def get_floatv(pname: int, address: int | None) -> None:
            record(["glGetFloatv", int(pname)])
            if pname == GL_CURRENT_COLOR:
                values = ctypes.cast(address, ctypes.POINTER(c_float))
                for i, value in enumerate(TRACE_COLOR):
                    values[i] = value

        def color4f(r: float, g: float, b: float, a: float) -> None:
            record(["glColor4f", r, g, b, a])

        self.functions = {
            "glEnableClientState": ctypes.CFUNCTYPE(None, c_uint)(enable),
            "glDisableClientState": ctypes.CFUNCTYPE(None, c_uint)(disable),
            "glVertexPointer": ctypes.CFUNCTYPE(None, c_int, c_uint, c_int, c_void_p)(vertex_pointer),
            "glNormalPointer": ctypes.CFUNCTYPE(None, c_uint, c_int, c_void_p)(normal_pointer),
            "glTexCoordPointer": ctypes.CFUNCTYPE(None, c_int, c_uint, c_int, c_void_p)(texcoord_pointer),
            "glDrawArrays": ctypes.CFUNCTYPE(None, c_uint, c_int, c_int)(draw_arrays),
            "glDrawElements": ctypes.CFUNCTYPE(None, c_uint, c_int, c_uint, c_void_p)(draw_elements),
            "glGetFloatv": ctypes.CFUNCTYPE(None, c_uint, c_void_p)(get_floatv),
            "glColor4f": ctypes.CFUNCTYPE(None, c_float, c_float, c_float, c_float)(color4f),
        }
        self._addresses = {name.encode(): ctypes.cast(f, c_void_p).value
                           for name, f in self.functions.items()}

    def gather(self, indices: list[int]) -> dict[str, list[float]]:
        """For each enabled array, its values at ``indices`` (what GL would read), flattened."""
        gathered = {}
        for name in sorted(self.enabled):
            address, size = self.pointers[name]
            if not indices:
                gathered[name] = []
                continue
            count = (max(indices) + 1) * size
            values = np.ctypeslib.as_array(ctypes.cast(address, ctypes.POINTER(c_float)), shape=(count,))
            gathered[name] = values.reshape(-1, size)[indices].astype(np.float64).reshape(-1).tolist()
        return gathered

    def install(self) -> Any:
        """Make the table current on this thread (no GL context may be current); returns the
        dispatch library, whose ``__glDispatchLoseCurrent`` undoes it."""
        dispatch = ctypes.CDLL("libGLdispatch.so.0", mode=ctypes.RTLD_GLOBAL)
        init, create, new_vendor, make_current = (getattr(dispatch, f"__glDispatch{name}") for name in (
            "Init", "CreateTable", "NewVendorID", "MakeCurrent"))
        lookup_type = ctypes.CFUNCTYPE(c_void_p, ctypes.c_char_p, c_void_p)
        self._lookup = lookup_type(lambda name, _param: self._addresses.get(name))
        init()
        create.restype, create.argtypes = c_void_p, [lookup_type, c_void_p]
        table = create(self._lookup, None)
        if not table:
            raise RuntimeError("__glDispatchCreateTable failed")

        class ThreadState(ctypes.Structure):  # __GLdispatchThreadState (GLdispatch ABI 1)
            _fields_ = [("tag", c_int), ("threadDestroyedCallback", c_void_p), ("priv", c_void_p)]

        self._state = ThreadState(tag=0x47, threadDestroyedCallback=None, priv=None)
        make_current.argtypes = [ctypes.POINTER(ThreadState), c_void_p, c_int, c_void_p]
        make_current.restype = ctypes.c_ubyte
        if not make_current(ctypes.byref(self._state), table, new_vendor(), None):
            raise RuntimeError("__glDispatchMakeCurrent failed")
        return dispatch


def _release_glx_context() -> None:
    """glXMakeCurrent(display, None, None): no GL context current, so the tracer can be."""
    libgl = ctypes.CDLL("libGL.so.1")
    libgl.glXGetCurrentDisplay.restype = c_void_p
    libgl.glXMakeCurrent.argtypes = [c_void_p, ctypes.c_ulong, c_void_p]
    display = libgl.glXGetCurrentDisplay()
    if display and not libgl.glXMakeCurrent(display, 0, None):
        raise RuntimeError("glXMakeCurrent(None) failed")


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python -m compat_tests.glut.freeglut_runner OUTPUT_DIR < request.json", file=sys.stderr)
        return 2
    request = json.load(sys.stdin)
    out = Path(argv[0])
    import OpenGL

    OpenGL.ERROR_CHECKING = False
    from OpenGL import GL

    from compat_tests.scenes.capture import feedback

    glut = LibGLUT()
    argc = c_int(1)
    words = (ctypes.c_char_p * 1)(b"freeglut_runner")
    glut.lib.glutInit(ctypes.byref(argc), words)
    glut.lib.glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glut.lib.glutInitWindowSize(WIDTH, HEIGHT)
    glut.lib.glutCreateWindow(b"fixedgl compat: freeglut shapes")
    try:
        info = {key: GL.glGetString(getattr(GL, f"GL_{key.upper()}")).decode()
                for key in ("vendor", "renderer", "version")}
        streams: dict[str, np.ndarray] = {}
        counts: dict[str, dict[str, int]] = {}
        for entry in request["cases"]:
            case = ShapeCase.from_json(entry)
            setup(GL)
            captured = feedback(GL, lambda _gl, case=case: draw(glut, case), size=FEEDBACK_SIZE)
            streams[case.name] = np.asarray(captured["stream"], dtype=np.float32)
            counts[case.name] = {"entered": captured["entered"], "returned": captured["returned"]}
        np.savez(out / "feedback.npz", **streams)
        _release_glx_context()
        tracer = Tracer()
        dispatch = tracer.install()
        traces: dict[str, list[list[Any]]] = {}
        try:
            for entry in request["trace"]:
                case = ShapeCase.from_json(entry)
                glut.lib.glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS, int(case.normals_visualized))
                tracer.calls.clear()
                draw(glut, case)
                traces[case.name] = list(tracer.calls)
        finally:
            dispatch.__glDispatchLoseCurrent()
    finally:
        glut.lib.glutExit()
    (out / "results.json").write_text(json.dumps({"info": info, "feedback": counts, "trace": traces}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

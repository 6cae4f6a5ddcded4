"""``python -m compat_tests.glu.libglu_trace OUTPUT < request.json``: trace the real libGLU.

libGLU.so.1 calls GL through libOpenGL.so.0, whose entry points jump through libglvnd's current
dispatch table (libGLdispatch). This script makes a dispatch table of its own current, built from
Python ctypes callbacks, so that every glBegin, glNormal3f, glMultMatrixd, ... libGLU makes is
recorded with its exact arguments; no GL context or driver is involved. (GL functions without a
callback go to glvnd's no-op stubs.) The projections and strings are plain libGLU calls.

Request ``{"ops": [op, ...]}``, each op one of

* ``{"kind": "quadric", "case": Case.to_json()}``: a new quadric with a GLU_ERROR callback, its
  state set, the quadric drawn (compat_tests.glu.cases.draw), the quadric deleted;
* ``{"kind": "calls", "function": "gluPerspective", "args": [...]}``: a matrix helper
  (gluPerspective, gluLookAt, gluOrtho2D, gluPickMatrix);
* ``{"kind": "project", "function": "gluProject", "args": [...]}``: gluProject, gluUnProject
  (x, y, z, model[16], proj[16], viewport[4]) or gluUnProject4 (x, y, z, w, model, proj, viewport,
  near, far); the result is the output values, or None when libGLU returns GL_FALSE;
* ``{"kind": "string", "function": "gluErrorString" | "gluGetString", "args": [code]}``.

Output (written to OUTPUT as JSON): ``{"results": [result, ...]}`` with, per op, ``{"calls":
[[name, *args], ...]}`` (quadric errors appear as ``["error", code]``), or ``{"value": ...}``.
"""

from __future__ import annotations

import ctypes
import json
import sys
from typing import Any

from compat_tests.glu.cases import GLU_ENUMS, draw

c_float, c_double, c_uint, c_int = ctypes.c_float, ctypes.c_double, ctypes.c_uint, ctypes.c_int
F3 = ctypes.CFUNCTYPE(None, c_float, c_float, c_float)
D3 = ctypes.CFUNCTYPE(None, c_double, c_double, c_double)


class Tracer:
    """Python callbacks for the GL functions libGLU uses, installed as glvnd's dispatch table."""

    def __init__(self) -> None:
        self.calls: list[list[Any]] = []
        record = self.calls.append

        def floats(name: str, count: int) -> Any:
            return lambda pointer: record([name, *(float(pointer[k]) for k in range(count))])

        self.functions = {
            "glBegin": ctypes.CFUNCTYPE(None, c_uint)(lambda mode: record(["glBegin", int(mode)])),
            "glEnd": ctypes.CFUNCTYPE(None)(lambda: record(["glEnd"])),
            "glNormal3f": F3(lambda x, y, z: record(["glNormal3f", x, y, z])),
            "glTexCoord2f": ctypes.CFUNCTYPE(None, c_float, c_float)(
                lambda s, t: record(["glTexCoord2f", s, t])),
            "glVertex3f": F3(lambda x, y, z: record(["glVertex3f", x, y, z])),
            "glMultMatrixd": ctypes.CFUNCTYPE(None, ctypes.POINTER(c_double))(
                floats("glMultMatrixd", 16)),
            "glMultMatrixf": ctypes.CFUNCTYPE(None, ctypes.POINTER(c_float))(
                floats("glMultMatrixf", 16)),
            "glTranslated": D3(lambda x, y, z: record(["glTranslated", x, y, z])),
            "glTranslatef": F3(lambda x, y, z: record(["glTranslatef", x, y, z])),
            "glScaled": D3(lambda x, y, z: record(["glScaled", x, y, z])),
            "glScalef": F3(lambda x, y, z: record(["glScalef", x, y, z])),
            "glOrtho": ctypes.CFUNCTYPE(None, *[c_double] * 6)(
                lambda *a: record(["glOrtho", *a])),
        }
        self._addresses = {name.encode(): ctypes.cast(f, ctypes.c_void_p).value
                           for name, f in self.functions.items()}

    def install(self) -> Any:
        """Make the dispatch table current on this thread; returns the dispatch library."""
        dispatch = ctypes.CDLL("libGLdispatch.so.0", mode=ctypes.RTLD_GLOBAL)
        # getattr: a literal dispatch.__glDispatch... would be name-mangled inside the class.
        init, create, new_vendor, make_current = (getattr(dispatch, f"__glDispatch{name}") for name in (
            "Init", "CreateTable", "NewVendorID", "MakeCurrent"))
        lookup_type = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_char_p, ctypes.c_void_p)
        self._lookup = lookup_type(lambda name, _param: self._addresses.get(name))
        init()
        create.restype, create.argtypes = ctypes.c_void_p, [lookup_type, ctypes.c_void_p]
        table = create(self._lookup, None)
        if not table:
            raise RuntimeError("__glDispatchCreateTable failed")

        class ThreadState(ctypes.Structure):  # __GLdispatchThreadState (GLdispatch ABI 1)
            _fields_ = [("tag", c_int), ("threadDestroyedCallback", ctypes.c_void_p),
                        ("priv", ctypes.c_void_p)]

        self._state = ThreadState(tag=0x47, threadDestroyedCallback=None, priv=None)
        make_current.argtypes = [ctypes.POINTER(ThreadState), ctypes.c_void_p, c_int, ctypes.c_void_p]
        make_current.restype = ctypes.c_ubyte
        if not make_current(ctypes.byref(self._state), table, new_vendor(), None):
            raise RuntimeError("__glDispatchMakeCurrent failed")
        return dispatch


class LibGLU:
    """libGLU.so.1 through ctypes, with the Python names :func:`cases.draw` calls."""

    def __init__(self) -> None:
        lib = self.lib = ctypes.CDLL("libGLU.so.1")
        p = ctypes.c_void_p
        signatures = {
            "gluNewQuadric": (p, []), "gluDeleteQuadric": (None, [p]),
            "gluQuadricNormals": (None, [p, c_uint]), "gluQuadricOrientation": (None, [p, c_uint]),
            "gluQuadricDrawStyle": (None, [p, c_uint]), "gluQuadricTexture": (None, [p, ctypes.c_ubyte]),
            "gluQuadricCallback": (None, [p, c_uint, p]),
            "gluSphere": (None, [p, c_double, c_int, c_int]),
            "gluCylinder": (None, [p, c_double, c_double, c_double, c_int, c_int]),
            "gluDisk": (None, [p, c_double, c_double, c_int, c_int]),
            "gluPartialDisk": (None, [p, c_double, c_double, c_int, c_int, c_double, c_double]),
            "gluPerspective": (None, [c_double] * 4),
            "gluLookAt": (None, [c_double] * 9),
            "gluOrtho2D": (None, [c_double] * 4),
            "gluPickMatrix": (None, [c_double] * 4 + [ctypes.POINTER(c_int)]),
            "gluErrorString": (ctypes.c_char_p, [c_uint]),
            "gluGetString": (ctypes.c_char_p, [c_uint]),
        }
        for name, (restype, argtypes) in signatures.items():
            function = getattr(lib, name)
            function.restype, function.argtypes = restype, argtypes
            setattr(self, name, function)

    def pick(self, x: float, y: float, dx: float, dy: float, viewport: list[int]) -> None:
        self.lib.gluPickMatrix(x, y, dx, dy, (c_int * 4)(*viewport))

    def project(self, name: str, args: list[Any]) -> list[float] | None:
        doubles16 = c_double * 16
        outputs = [c_double() for _ in range(4 if name == "gluUnProject4" else 3)]
        if name == "gluUnProject4":
            x, y, z, w, model, proj, view, near, far = args
            inputs = [c_double(x), c_double(y), c_double(z), c_double(w), doubles16(*model),
                      doubles16(*proj), (c_int * 4)(*view), c_double(near), c_double(far)]
        else:
            x, y, z, model, proj, view = args
            inputs = [c_double(x), c_double(y), c_double(z), doubles16(*model), doubles16(*proj),
                      (c_int * 4)(*view)]
        function = getattr(self.lib, name)
        function.restype = c_int
        ok = function(*inputs, *(ctypes.byref(o) for o in outputs))
        return [o.value for o in outputs] if ok else None


def run(op: dict[str, Any], glu: LibGLU, tracer: Tracer) -> dict[str, Any]:
    tracer.calls.clear()
    kind, name, args = op["kind"], op.get("function"), op.get("args", [])
    if kind == "quadric":
        quadric = glu.gluNewQuadric()
        callback = ctypes.CFUNCTYPE(None, c_uint)(lambda code: tracer.calls.append(["error", int(code)]))
        glu.gluQuadricCallback(quadric, GLU_ENUMS["GLU_ERROR"], ctypes.cast(callback, ctypes.c_void_p))
        try:
            draw(glu, quadric, op["case"])
        finally:
            glu.gluDeleteQuadric(quadric)
        return {"calls": list(tracer.calls)}
    if kind == "calls":
        if name == "gluPickMatrix":
            glu.pick(*args)
        else:
            getattr(glu, name)(*args)
        return {"calls": list(tracer.calls)}
    if kind == "project":
        return {"value": glu.project(name, args)}
    if kind == "string":
        value = getattr(glu, name)(*args)
        return {"value": None if value is None else value.decode("latin-1")}
    raise ValueError(f"unknown op {kind!r}")


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python -m compat_tests.glu.libglu_trace OUTPUT < request.json", file=sys.stderr)
        return 2
    request = json.load(sys.stdin)
    tracer = Tracer()
    dispatch = tracer.install()
    try:
        glu = LibGLU()
        results = [run(op, glu, tracer) for op in request["ops"]]
    finally:
        dispatch.__glDispatchLoseCurrent()
    with open(argv[0], "w") as output:
        json.dump({"results": results}, output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

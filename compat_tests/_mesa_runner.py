"""``python -m compat_tests._mesa_runner OUTPUT``: run scenes on Mesa through OSMesa.

Reads a request from stdin, ``{"scenes": [{"name", "module", "width", "height"}, ...]}``, runs
each scene on its own fresh OSMesa context (RGBA, 24-bit depth, 8-bit stencil, a 16-bit
accumulation buffer, an unsigned-byte color buffer: the buffers a fixedgl context has, and what a
GLUT window asking for GLUT_DEPTH | GLUT_STENCIL | GLUT_ACCUM gets)
and writes ``{"info": {...}, "outcomes": {name: {"value", "error"}}}`` to OUTPUT (a file, so
that anything Mesa or PyOpenGL prints cannot corrupt it).

Every context is destroyed in a ``finally``: a process that exits while an llvmpipe context is
alive can spin at 100 % CPU instead of exiting. PyOpenGL's error checking is turned off before
``OpenGL.GL`` is imported, so GL errors are only recorded and scenes read them with glGetError.
"""

from __future__ import annotations

import ctypes
import importlib
import json
import os
import sys
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from compat_tests.mesa import SCENES, MesaUnavailable, Outcome, run_scene

DEPTH_BITS, STENCIL_BITS, ACCUM_BITS = 24, 8, 16


def _load_gl() -> tuple[Any, Any]:
    """Import ``OpenGL.GL`` and ``OpenGL.osmesa`` with the OSMesa platform and checking off."""
    if os.environ.get("PYOPENGL_PLATFORM") != "osmesa":
        raise MesaUnavailable("PYOPENGL_PLATFORM must be 'osmesa' for the Mesa runner")
    import OpenGL

    OpenGL.ERROR_CHECKING = False
    from OpenGL import GL, osmesa

    return GL, osmesa


@contextmanager
def osmesa_context(GL: Any, osmesa: Any, width: int, height: int) -> Iterator[None]:
    """A fresh OSMesa context, current for the duration of the block, then destroyed."""
    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, DEPTH_BITS, STENCIL_BITS, ACCUM_BITS, None)
    if not context:
        raise MesaUnavailable("OSMesaCreateContextExt failed")
    try:
        buffer = (ctypes.c_ubyte * (width * height * 4))()
        if not osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, width, height):
            raise MesaUnavailable("OSMesaMakeCurrent failed")
        yield
    finally:
        osmesa.OSMesaDestroyContext(context)


def _info(GL: Any, osmesa: Any) -> dict[str, str]:
    with osmesa_context(GL, osmesa, 1, 1):
        return {key: GL.glGetString(getattr(GL, f"GL_{key.upper()}")).decode()
                for key in ("vendor", "renderer", "version")}


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python -m compat_tests._mesa_runner OUTPUT < request.json", file=sys.stderr)
        return 2
    request = json.load(sys.stdin)
    try:
        GL, osmesa = _load_gl()
        info = _info(GL, osmesa)
        outcomes: dict[str, Any] = {}
        for entry in request["scenes"]:
            importlib.import_module(entry["module"])
            registered = SCENES.get(entry["name"])
            if registered is None:
                outcome = Outcome(error=f"no scene {entry['name']!r} in {entry['module']}")
            else:
                with osmesa_context(GL, osmesa, entry["width"], entry["height"]):
                    outcome = run_scene(registered, GL)
            outcomes[entry["name"]] = outcome.to_json()
    except Exception as exc:  # noqa: BLE001 - no OSMesa, or it failed: the parent reports it
        print(f"Mesa runner: {type(exc).__name__}: {exc}", file=sys.stderr)
        traceback.print_exc()
        return 1
    with open(argv[0], "w") as output:
        json.dump({"info": info, "outcomes": outcomes}, output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

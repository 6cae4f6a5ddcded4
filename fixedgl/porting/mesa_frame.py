"""Run a legacy PyOpenGL/GLUT program on real Mesa + freeglut and save one of its frames.

Run as a script, by path, with DISPLAY set (Xvfb), by real PyOpenGL (fixedgl is not imported)::

    python mesa_frame.py [--frames N] [--report REPORT.json] [--calls] [--timeout S] [--stop-file F]
                         PROGRAM.py OUT.png [ARGS...]

The program runs unmodified, with ``ARGS`` as its arguments. ``glutSwapBuffers``, ``glFlush`` and
``glFinish`` are wrapped: the N-th finished frame (fixedgl's rule: a swap always finishes one, a
flush or finish only in a single-buffered window) is read with glReadPixels (the back buffer
before a swap, the front one after a flush), written to OUT.png, and the process leaves at once
(freeglut's loop would keep going). With ``--calls`` every function of ``OpenGL.GL``, ``OpenGL.GLU``,
``OpenGL.GLUT`` and of PyOpenGL's extension and version modules (``OpenGL.GL.ARB.multitexture``,
``OpenGL.GL.VERSION.GL_1_5``, loaded now or by the program) is wrapped to count the program's
calls by module and name, up to that frame.

Without the frame after S seconds (default 120), or once the file F exists, the run stops with a
report (a watcher thread: freeglut's loop may be waiting for events in C, where no signal
handler would run). REPORT.json says how it went: ``status`` ("frame", "no frame", "raised", "exited",
"environment"), ``reason`` (for a failure), ``frames`` (finished), ``size`` and ``calls``
({"OpenGL.GL": {name: count}, "OpenGL.GL.ARB.multitexture": ..., ...}). Exit status 0 with a
frame, 1 otherwise.
"""

from __future__ import annotations

import argparse
import importlib.abc
import importlib.machinery
import json
import os
import re
import runpy
import sys
import threading
import time
import traceback
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import Any, NoReturn

# Library -> the prefix of its function names (GL's "gl" names exclude GLU's and GLUT's).
PREFIXES = {"GL": "gl", "GLU": "glu", "GLUT": "glut"}
# The PyOpenGL modules whose calls --calls counts: the libraries and GL's extension/version modules.
COUNTED_MODULES = re.compile(r"OpenGL\.(GLUT|GLU|GL)(\.[A-Z][A-Z0-9_]*\.\w+)?")


def library_of(name: str) -> str | None:
    """"GL", "GLU" or "GLUT" for a function name of that library (glFoo, gluFoo, glutFoo), else None."""
    for library, prefix in sorted(PREFIXES.items(), key=lambda item: -len(item[1])):
        rest = name[len(prefix):]
        if name.startswith(prefix) and rest[:1].isupper():
            return library
    return None


class _Run:
    def __init__(self, report: Path | None, wanted: int) -> None:
        self.report_path = report
        self.wanted = wanted
        self.finished = 0
        self.size: list[int] = []
        self.calls: dict[str, Counter[str]] = {}
        self.ending = threading.Lock()  # held by whichever of the program and the watcher ends the run

    def report(self, status: str, reason: str = "") -> None:
        if self.report_path is None:
            return
        data = {"status": status, "reason": reason, "frames": self.finished, "size": self.size,
                "calls": {module: dict(counts) for module, counts in list(self.calls.items()) if counts}}
        self.report_path.write_text(json.dumps(data, indent=1))

    def watch(self, timeout: float, stop_file: Path | None) -> None:
        """Stop the run with a report after ``timeout`` seconds or once ``stop_file`` exists."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not (stop_file is not None and stop_file.exists()):
            time.sleep(0.1)
        why = "stopped" if time.monotonic() < deadline else f"no frame after {timeout:g} s"
        self.end("no frame", f"{why}: {self.finished} of {self.wanted} frames finished")

    def end(self, status: str, reason: str = "", before: Callable[[], None] | None = None) -> NoReturn:
        """Report and leave the process at once (freeglut's loop would keep it going), after
        ``before``; only the first caller of the program and the watcher gets here."""
        with self.ending:
            if before is not None:
                before()
            self.report(status, reason)
            sys.stdout.flush()
            os._exit(0 if status == "frame" else 1)


def _environment(run: _Run) -> tuple[Any, Any] | None:
    """PyOpenGL's GL and GLUT modules on this display, or None (reported) when they cannot work."""
    try:
        import OpenGL

        OpenGL.ERROR_CHECKING = False  # as a program would see it; errors do not matter here
        from OpenGL import GL, GLU, GLUT  # noqa: F401 - GLU imported so that --calls can wrap it
    except Exception as error:  # noqa: BLE001 - any import failure means no Mesa to compare with
        run.report("environment", f"real PyOpenGL/Mesa cannot be loaded: {type(error).__name__}: {error}")
        return None
    if not bool(GLUT.glutInit):
        run.report("environment", "freeglut is missing (apt-get install -y freeglut3-dev)")
        return None
    return GL, GLUT


def _capture_frames(run: _Run, out: Path, GL: Any, GLUT: Any) -> None:
    import numpy as np
    from PIL import Image

    real_swap, real_flush, real_finish = GLUT.glutSwapBuffers, GL.glFlush, GL.glFinish
    # Taken now, before --calls wraps the modules' functions: reading the frame is not the program's call.
    glut_get, glut_get_window, get_integer = GLUT.glutGet, GLUT.glutGetWindow, GL.glGetIntegerv
    read_buffer_of, pixel_store, read_pixels = GL.glReadBuffer, GL.glPixelStorei, GL.glReadPixels

    def single_buffered() -> bool:
        return glut_get_window() == 0 or not glut_get(GLUT.GLUT_WINDOW_DOUBLEBUFFER)

    def capture(read_buffer: int) -> None:
        run.finished += 1
        if run.finished < run.wanted:
            return
        viewport = get_integer(GL.GL_VIEWPORT)
        width = glut_get(GLUT.GLUT_WINDOW_WIDTH) or int(viewport[2])
        height = glut_get(GLUT.GLUT_WINDOW_HEIGHT) or int(viewport[3])
        read_buffer_of(read_buffer)
        pixel_store(GL.GL_PACK_ALIGNMENT, 1)
        data = read_pixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        pixels = np.frombuffer(data, dtype=np.uint8).reshape(height, width, 4)[::-1]
        run.size = [width, height]
        run.end("frame", before=lambda: Image.fromarray(pixels).save(out))

    def swap() -> None:
        capture(GL.GL_BACK)
        real_swap()

    def flush() -> None:
        real_flush()
        if single_buffered():
            capture(GL.GL_FRONT)

    def finish() -> None:
        real_finish()
        if single_buffered():
            capture(GL.GL_FRONT)

    GLUT.glutSwapBuffers, GL.glFlush, GL.glFinish = swap, flush, finish


def _count_calls(run: _Run) -> None:
    """Wrap every function of the counted PyOpenGL modules loaded now, and of those loaded later."""
    for name, module in list(sys.modules.items()):
        if module is not None and COUNTED_MODULES.fullmatch(name):
            _count_module_calls(module, run)
    sys.meta_path.insert(0, _CountingFinder(run))


def _count_module_calls(module: Any, run: _Run) -> None:
    library = COUNTED_MODULES.fullmatch(module.__name__).group(1)
    counts = run.calls.setdefault(module.__name__, Counter())
    for name in dir(module):
        function = getattr(module, name, None)
        if library_of(name) == library and callable(function) and not isinstance(function, type):
            setattr(module, name, _Counted(function, name, counts))


class _CountingFinder(importlib.abc.MetaPathFinder):
    """Finds a counted module as the other finders would, and counts its calls once it is loaded."""

    def __init__(self, run: _Run) -> None:
        self.run = run

    def find_spec(self, fullname: str, path: Any,
                  target: Any = None) -> importlib.machinery.ModuleSpec | None:
        if not COUNTED_MODULES.fullmatch(fullname):
            return None
        spec = importlib.machinery.PathFinder.find_spec(fullname, path, target)
        if spec is None or spec.loader is None:
            return spec
        loader, run = spec.loader, self.run

        class CountingLoader(importlib.abc.Loader):
            def create_module(self, spec: importlib.machinery.ModuleSpec) -> Any:
                return loader.create_module(spec)

            def exec_module(self, module: Any) -> None:
                loader.exec_module(module)
                _count_module_calls(module, run)

        spec.loader = CountingLoader()
        return spec


class _Counted:
    """A PyOpenGL function that counts its calls; as true or false as the function (an extension's
    function is false until a context has it, and programs test that)."""

    def __init__(self, function: Callable[..., Any], name: str, counts: Counter[str]) -> None:
        self.__wrapped__, self.__name__, self.__doc__ = function, name, getattr(function, "__doc__", None)
        self._counts = counts

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        self._counts[self.__name__] += 1
        return self.__wrapped__(*args, **kwargs)

    def __bool__(self) -> bool:
        return bool(self.__wrapped__)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.__wrapped__, name)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="mesa_frame.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=1)
    parser.add_argument("--report", type=Path)
    parser.add_argument("--calls", action="store_true")
    parser.add_argument("--timeout", type=float, default=120.0)
    parser.add_argument("--stop-file", type=Path)
    parser.add_argument("program", type=Path)
    parser.add_argument("out", type=Path)
    parser.add_argument("arguments", nargs=argparse.REMAINDER)
    args = parser.parse_args(argv)
    run = _Run(args.report, max(args.frames, 1))
    modules = _environment(run)
    if modules is None:
        return 1
    _capture_frames(run, args.out, *modules)
    if args.calls:
        _count_calls(run)
    threading.Thread(target=run.watch, args=(args.timeout, args.stop_file), daemon=True).start()
    sys.argv = [str(args.program), *args.arguments]
    sys.path[0] = str(args.program.resolve().parent)  # as when the program is run itself
    try:
        runpy.run_path(str(args.program), run_name="__main__")
    except SystemExit as exit_request:
        if exit_request.code not in (None, 0):
            run.end("exited", f"{args.program.name} exited with status {exit_request.code} "
                              f"after {run.finished} of {run.wanted} frames")
    except BaseException as error:  # noqa: BLE001 - the program's failure is the report
        text = "".join(traceback.format_exception(type(error), error, error.__traceback__))
        run.end("raised", f"{text}\n{args.program.name} raised {type(error).__name__}: {error}")
    run.end("no frame", f"{args.program.name} ended after {run.finished} of {run.wanted} frames")


if __name__ == "__main__":
    sys.exit(main())

"""Mesa's side of the benchmark: one OSMesa context in a subprocess, answering requests.

:class:`MesaProcess` starts ``python -m fixedgl.bench.mesa`` with ``PYOPENGL_PLATFORM=osmesa``
and ``GALLIUM_DRIVER`` set to the driver (llvmpipe or softpipe; Gallium reads it when the GL
library loads, so it has to be in the environment of a new process). The process prints one JSON
line, ``{"renderer", "version"}`` (or ``{"error"}``), then answers each JSON request line with one
JSON line:

* ``{"op": "time", "scene", "total", "count", "repeats"}``: the scene's state (a name of
  :data:`~fixedgl.bench.scenes.SCENES` or ``spots:K``), the first ``count`` vertices of
  ``geometry(total)`` drawn through client arrays with ``glDrawArrays(GL_POINTS)`` and
  GL_RASTERIZER_DISCARD on, so only vertex processing runs (the fixed-function vertex program:
  transform, lighting, clip test); glFinish waits for it. A short untimed draw after setting the
  state validates it (the first one compiles the vertex program: ``"first"`` is its seconds),
  then ``{"seconds"}`` is the best of ``repeats`` draws.
* ``{"op": "feedback", "scene", "total", "count"}``: the lit primary colors of the first
  ``count`` vertices, read in GL_FEEDBACK mode with the conformance worker's code
  (:func:`fixedgl.conformance.worker.feedback`): ``{"primary": (count, 4)}``.
* ``{"op": "quit"}``.

The projection is an orthographic box that holds the scenes' geometry (x, y in [-1, 1], z in
[-4, -2]) so that no point is clipped (feedback drops clipped points); lighting happens in eye
space, which the projection does not change, so fixedgl.light sees the same eye coordinates.

Softpipe runs vertex shaders in its TGSI interpreter (its draw module is made without LLVM),
but GL feedback goes through the state tracker's own draw module, which uses LLVM unless
``DRAW_USE_LLVM=0``: the softpipe process sets that, so its feedback colors come from the same
interpreter its draws use.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from typing import Any

DRIVERS = ("llvmpipe", "softpipe")
PROJECTION = (-1.5, 1.5, -1.5, 1.5, 1.0, 5.0)  # glOrtho: eye z in [-5, -1]
WARM_VERTICES = 4096  # the untimed draw after each state change


class MesaProcess:
    """A running ``fixedgl.bench.mesa`` on ``driver``; :attr:`error` says why not, if it failed."""

    def __init__(self, driver: str, timeout: float = 600.0) -> None:
        from fixedgl.conformance.mesa import PACKAGE_PARENT, _environment

        self.driver, self.timeout = driver, timeout
        env = _environment("osmesa")  # PYOPENGL_PLATFORM=osmesa, as the conformance worker runs
        env["GALLIUM_DRIVER"] = driver
        if driver == "softpipe":
            env["DRAW_USE_LLVM"] = "0"  # feedback on softpipe's interpreter too (see above)
        self.stderr = tempfile.TemporaryFile("w+")  # not a pipe: nobody reads it until the end
        self.process = subprocess.Popen([sys.executable, "-m", "fixedgl.bench.mesa"], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, stderr=self.stderr, text=True, env=env,
                                        cwd=PACKAGE_PARENT)
        hello = self._read()
        self.renderer: str = hello.get("renderer") or ""
        self.version: str = hello.get("version") or ""
        self.error: str | None = hello.get("error")
        if self.error is None and driver not in self.renderer:
            self.error = f"GALLIUM_DRIVER={driver} gave the renderer {self.renderer!r}"
        if self.error is not None:
            self.close()

    def _read(self) -> dict[str, Any]:
        line = self.process.stdout.readline() if self.process.stdout else ""
        if not line:
            self.process.wait(timeout=self.timeout)
            self.stderr.seek(0)
            stderr = self.stderr.read()
            last = (stderr.strip().splitlines() or ["no output"])[-1]
            return {"error": f"Mesa ({self.driver}) exited with status {self.process.returncode}: {last}"}
        return json.loads(line)

    def request(self, **request: Any) -> dict[str, Any]:
        if self.error is not None:
            raise RuntimeError(self.error)
        assert self.process.stdin is not None
        self.process.stdin.write(json.dumps(request) + "\n")
        self.process.stdin.flush()
        answer = self._read()
        if "error" in answer:
            raise RuntimeError(answer["error"])
        return answer

    def time(self, scene: str, total: int, count: int, repeats: int) -> tuple[float, float]:
        """(best seconds of ``repeats`` draws, seconds of the state's first draw)."""
        answer = self.request(op="time", scene=scene, total=total, count=count, repeats=repeats)
        return answer["seconds"], answer["first"]

    def feedback(self, scene: str, total: int, count: int) -> Any:
        import numpy as np

        return np.asarray(self.request(op="feedback", scene=scene, total=total, count=count)["primary"],
                          dtype=np.float64)

    def close(self) -> None:
        if self.process.poll() is None:
            try:
                if self.process.stdin:
                    self.process.stdin.write(json.dumps({"op": "quit"}) + "\n")
                    self.process.stdin.close()
                self.process.wait(timeout=30)
            except (OSError, subprocess.TimeoutExpired):
                self.process.kill()
                self.process.wait()
        self.stderr.close()

    def __enter__(self) -> MesaProcess:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class _Server:
    """The subprocess's side: the context, the geometry of the last ``total``, the scenes seen."""

    def __init__(self, GL: Any, raw: Any) -> None:
        self.GL, self.raw = GL, raw
        self.total, self.vertices, self.normals = -1, None, None

    def geometry(self, total: int) -> tuple[Any, Any]:
        from fixedgl.bench.scenes import geometry

        if total != self.total:
            self.vertices = self.normals = None  # the old arrays go first: 1e7 vertices are 240 MB
            self.vertices, self.normals = geometry(total)
            self.total = total
        return self.vertices, self.normals

    def time(self, scene: str, total: int, count: int, repeats: int) -> dict[str, Any]:
        from fixedgl.bench.scenes import scene_setup

        GL = self.GL
        vertices, normals = self.geometry(total)
        GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS)
        GL.glPushClientAttrib(GL.GL_CLIENT_ALL_ATTRIB_BITS)
        try:
            scene_setup(scene)(GL)
            GL.glEnable(GL.GL_RASTERIZER_DISCARD)
            GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
            GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, vertices)
            GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
            start = time.perf_counter()
            GL.glDrawArrays(GL.GL_POINTS, 0, min(count, WARM_VERTICES))  # validates (compiles) the state
            GL.glFinish()
            first = time.perf_counter() - start
            best = float("inf")
            for _ in range(repeats):
                start = time.perf_counter()
                GL.glDrawArrays(GL.GL_POINTS, 0, count)
                GL.glFinish()
                best = min(best, time.perf_counter() - start)
        finally:
            GL.glPopClientAttrib()
            GL.glPopAttrib()
        error = GL.glGetError()
        if error:
            return {"error": f"glGetError {error:#x} timing {scene!r}"}
        return {"seconds": best, "first": first}

    def feedback(self, scene: str, total: int, count: int) -> dict[str, Any]:
        from fixedgl.bench.scenes import scene_setup
        from fixedgl.conformance.worker import feedback

        GL = self.GL
        vertices, normals = self.geometry(total)
        GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS)
        try:
            scene_setup(scene)(GL)
            result = feedback(GL, self.raw, vertices[:count].tolist(), normals[:count].tolist())
        finally:
            GL.glPopAttrib()
        if result["error"]:
            return {"error": f"feedback of {scene!r}: {result['error']}"}
        return {"primary": result["primary"]}


def main() -> int:
    from fixedgl.conformance.worker import SIZE, _import_gl, osmesa_context

    def say(message: dict[str, Any]) -> None:
        sys.stdout.write(json.dumps(message) + "\n")
        sys.stdout.flush()

    try:
        GL, raw = _import_gl("osmesa")
        context = osmesa_context(GL)
        context.__enter__()
    except Exception as exc:  # no OSMesa, no context: say why
        say({"error": f"{type(exc).__name__}: {exc}"})
        return 2
    try:
        GL.glViewport(0, 0, SIZE, SIZE)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(*PROJECTION)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        say({"renderer": GL.glGetString(GL.GL_RENDERER).decode(),
             "version": GL.glGetString(GL.GL_VERSION).decode(),
             "driver": os.environ.get("GALLIUM_DRIVER")})
        server = _Server(GL, raw)
        for line in sys.stdin:
            request = json.loads(line)
            op = request.pop("op")
            if op == "quit":
                break
            try:
                say(getattr(server, op)(**request) if op in ("time", "feedback") else
                    {"error": f"unknown request {op!r}"})
            except Exception as exc:  # one bad request must not lose the process
                raw.glRenderMode(GL.GL_RENDER)
                say({"error": f"{op}: {type(exc).__name__}: {exc}"})
    finally:
        context.__exit__(None, None, None)  # always: a live llvmpipe context can spin at exit
    return 0


if __name__ == "__main__":
    sys.exit(main())

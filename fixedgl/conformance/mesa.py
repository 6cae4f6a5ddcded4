"""Run :mod:`fixedgl.conformance.worker` in subprocesses (with a timeout) and collect its results.

llvmpipe compiles one LLVM vertex program per fixed-function state key (≈ 75 ms each), and random
states rarely share a key, so the states are split over up to one worker per core. Set
``FIXEDGL_MESA_DRAW_LLVM=0`` to run Mesa's draw module on its interpreter instead (≈ 10x faster,
not the code path llvmpipe renders with; colors agree to about 1e-6).

The route to Mesa (see the worker): ``route=`` or ``FIXEDGL_MESA_ROUTE`` = ``osmesa``, ``egl`` or
``auto`` (the default: OSMesa when its library is installed, else EGL; and EGL when OSMesa fails
to make a context).
"""

from __future__ import annotations

import ctypes.util
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from fixedgl.conformance.worker import ROUTES

WORKER_MODULE = "fixedgl.conformance.worker"
PACKAGE_PARENT = Path(__file__).resolve().parents[2]  # the directory that holds ``fixedgl/``
MAX_WORKERS = 4


class MesaUnavailable(RuntimeError):
    """No route to Mesa (OSMesa or EGL, with PyOpenGL's platform for it) works on this machine."""


def osmesa_installed() -> bool:
    return ctypes.util.find_library("OSMesa") is not None or any(
        Path(d, f"libOSMesa.so.{v}").exists()
        for d in ("/usr/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib64", "/usr/lib")
        for v in (8, 6))


def resolve_route(route: str | None = None) -> list[str]:
    """The routes to try, in order, for ``route`` (None: ``FIXEDGL_MESA_ROUTE``, default auto)."""
    route = route or os.environ.get("FIXEDGL_MESA_ROUTE") or "auto"
    if route == "auto":
        return ["osmesa", "egl"] if osmesa_installed() else ["egl"]
    if route not in ROUTES:
        raise ValueError(f"unknown Mesa route {route!r}: one of {', '.join(ROUTES)} or auto")
    return [route]


def _environment(route: str) -> dict[str, str]:
    env = dict(os.environ, PYOPENGL_PLATFORM=route)
    env.pop("PYOPENGL_ERROR_CHECKING", None)  # EGL's bindings need it on at import (see the worker)
    if route == "egl":
        env.setdefault("EGL_PLATFORM", "surfaceless")
        env.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")  # llvmpipe, even where a GPU driver exists
    if os.environ.get("FIXEDGL_MESA_DRAW_LLVM", "1") == "0":
        env["DRAW_USE_LLVM"] = "0"
    return env


def chunks(items: list[Any], count: int) -> list[list[Any]]:
    """``items`` in at most ``count`` consecutive chunks of nearly equal size."""
    size = -(-len(items) // max(count, 1))
    return [items[i:i + size] for i in range(0, len(items), size)]


def run_mesa(states: list[dict[str, Any]], timeout: float | None = None, workers: int | None = None,
             route: str | None = None) -> dict[str, Any]:
    """Light ``states`` with Mesa: ``{"route", "renderer", "version", "results": [...]}`` (see the
    worker), one result per state, in order. Raises :class:`MesaUnavailable` if no route can start
    a context, RuntimeError if a worker fails otherwise or exceeds ``timeout`` seconds (default:
    60 s plus 0.5 s per state and worker, several times the time it needs)."""
    failures = []
    for candidate in resolve_route(route):
        try:
            return _run_route(candidate, states, timeout, workers)
        except MesaUnavailable as exc:
            failures.append(str(exc))
    raise MesaUnavailable("\n".join(failures))


def _run_route(route: str, states: list[dict[str, Any]], timeout: float | None, workers: int | None
               ) -> dict[str, Any]:
    if not states:
        return {"route": route, "renderer": None, "version": None, "results": []}
    workers = workers or max(1, min(os.cpu_count() or 1, MAX_WORKERS))
    workers = min(workers, len(states))
    if timeout is None:
        timeout = 60.0 + 0.5 * len(states) / workers
    env = _environment(route)
    deadline = time.monotonic() + timeout
    command = [sys.executable, "-m", WORKER_MODULE, "--route", route]
    with tempfile.TemporaryDirectory(prefix="fixedgl-mesa-") as tmp:
        jobs = []
        try:
            for k, chunk in enumerate(chunks(states, workers)):
                source, sink = Path(tmp, f"in{k}.json"), Path(tmp, f"out{k}.json")
                source.write_text(json.dumps({"states": chunk}))
                with source.open() as stdin, sink.open("w") as stdout:
                    process = subprocess.Popen(command, stdin=stdin, stdout=stdout, stderr=subprocess.PIPE,
                                               text=True, env=env, cwd=PACKAGE_PARENT)
                jobs.append((process, sink, len(chunk)))
            outputs = [_collect(route, process, sink, count, deadline, timeout)
                       for process, sink, count in jobs]
        finally:
            for process, _, _ in jobs:  # only on failure are any still running
                if process.poll() is None:
                    process.kill()
                    process.wait()
    return {"route": route, "renderer": outputs[0]["renderer"], "version": outputs[0]["version"],
            "results": [result for output in outputs for result in output["results"]]}


def _collect(route: str, process: subprocess.Popen, sink: Path, count: int, deadline: float,
             timeout: float) -> dict[str, Any]:
    try:
        _, stderr = process.communicate(timeout=max(deadline - time.monotonic(), 0.1))
    except subprocess.TimeoutExpired as exc:
        raise RuntimeError(f"the Mesa worker ({route}) did not finish within {timeout} s") from exc
    try:
        output = json.loads(sink.read_text())
    except json.JSONDecodeError:
        output = None
    if not isinstance(output, dict) or "results" not in output:
        detail = output.get("error") if isinstance(output, dict) else None
        last_line = (stderr.strip().splitlines() or ["no output"])[-1]
        raise MesaUnavailable(f"Mesa worker ({route}) failed (exit {process.returncode}): "
                              f"{detail or last_line}\n{stderr[-2000:]}")
    if len(output["results"]) != count:
        raise RuntimeError(f"Mesa worker returned {len(output['results'])} results for {count} states")
    return output

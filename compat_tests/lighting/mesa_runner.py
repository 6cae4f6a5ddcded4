"""Run ``mesa_worker.py`` in subprocesses (OSMesa, with a timeout) and collect its results.

llvmpipe compiles one LLVM vertex program per fixed-function state key (≈ 75 ms each), and random
states rarely share a key, so the states are split over up to one worker per core. Set
``FIXEDGL_MESA_DRAW_LLVM=0`` to run Mesa's draw module on its interpreter instead (≈ 10x faster,
not the code path llvmpipe renders with; colors agree to about 1e-6).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

WORKER = Path(__file__).with_name("mesa_worker.py")
MAX_WORKERS = 4


class MesaUnavailable(RuntimeError):
    """OSMesa (or PyOpenGL's osmesa platform) cannot be used on this machine."""


def _environment() -> dict[str, str]:
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    if os.environ.get("FIXEDGL_MESA_DRAW_LLVM", "1") == "0":
        env["DRAW_USE_LLVM"] = "0"
    return env


def _chunks(states: list[dict[str, Any]], workers: int) -> list[list[dict[str, Any]]]:
    size = -(-len(states) // workers)
    return [states[i:i + size] for i in range(0, len(states), size)]


def run_mesa(states: list[dict[str, Any]], timeout: float | None = None, workers: int | None = None
             ) -> dict[str, Any]:
    """Light ``states`` with Mesa: ``{"renderer", "version", "results": [...]}`` (see the worker),
    one result per state, in order. Raises :class:`MesaUnavailable` if the worker cannot start
    an OSMesa context, RuntimeError if it fails otherwise or exceeds ``timeout`` seconds
    (default: 60 s plus 0.5 s per state and worker, several times the time it needs)."""
    if not states:
        return {"renderer": None, "version": None, "results": []}
    workers = workers or max(1, min(os.cpu_count() or 1, MAX_WORKERS, len(states)))
    if timeout is None:
        timeout = 60.0 + 0.5 * len(states) / workers
    env = _environment()
    deadline = time.monotonic() + timeout
    with tempfile.TemporaryDirectory(prefix="fixedgl-mesa-") as tmp:
        jobs = []
        try:
            for k, chunk in enumerate(_chunks(states, workers)):
                source, sink = Path(tmp, f"in{k}.json"), Path(tmp, f"out{k}.json")
                source.write_text(json.dumps({"states": chunk}))
                with source.open() as stdin, sink.open("w") as stdout:
                    process = subprocess.Popen([sys.executable, str(WORKER)], stdin=stdin, stdout=stdout,
                                               stderr=subprocess.PIPE, text=True, env=env, cwd=WORKER.parent)
                jobs.append((process, sink, len(chunk)))
            outputs = [_collect(process, sink, count, deadline, timeout) for process, sink, count in jobs]
        finally:
            for process, _, _ in jobs:  # only on failure are any still running
                if process.poll() is None:
                    process.kill()
                    process.wait()
    return {"renderer": outputs[0]["renderer"], "version": outputs[0]["version"],
            "results": [result for output in outputs for result in output["results"]]}


def _collect(process: subprocess.Popen, sink: Path, count: int, deadline: float,
             timeout: float) -> dict[str, Any]:
    try:
        _, stderr = process.communicate(timeout=max(deadline - time.monotonic(), 0.1))
    except subprocess.TimeoutExpired as exc:
        raise RuntimeError(f"the Mesa worker did not finish within {timeout} s") from exc
    try:
        output = json.loads(sink.read_text())
    except json.JSONDecodeError:
        output = None
    if not isinstance(output, dict) or "results" not in output:
        detail = output.get("error") if isinstance(output, dict) else None
        last_line = (stderr.strip().splitlines() or ["no output"])[-1]
        raise MesaUnavailable(f"Mesa worker failed (exit {process.returncode}): {detail or last_line}\n"
                              f"{stderr[-2000:]}")
    if len(output["results"]) != count:
        raise RuntimeError(f"Mesa worker returned {len(output['results'])} results for {count} states")
    return output

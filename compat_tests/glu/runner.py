"""Run the libGLU scripts of this package in a subprocess, with a timeout, and read their output."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

PROJECT_ROOT = Path(__file__).resolve().parent.parent.parent
TIMEOUT = 300.0


class LibGLUUnavailable(RuntimeError):
    """The script could not run (no libGLU/libglvnd/OSMesa, a crash or a timeout)."""


def run_script(module: str, request: dict[str, Any], *, timeout: float = TIMEOUT) -> dict[str, Any]:
    """``python -m compat_tests.glu.<module> OUTPUT`` with ``request`` on stdin; its JSON output."""
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(PROJECT_ROOT), env.get("PYTHONPATH")]))
    with tempfile.TemporaryDirectory(prefix="fixedgl-glu-") as tmp:
        output = Path(tmp) / "output.json"
        try:
            process = subprocess.run(
                [sys.executable, "-m", f"compat_tests.glu.{module}", str(output)],
                input=json.dumps(request), capture_output=True, text=True, timeout=timeout, env=env,
                cwd=PROJECT_ROOT, check=False)
        except subprocess.TimeoutExpired as exc:
            raise LibGLUUnavailable(
                f"{module} took longer than {timeout:g} s; stderr:\n{exc.stderr}") from None
        if process.returncode != 0 or not output.exists():
            raise LibGLUUnavailable(
                f"{module} failed (exit status {process.returncode}); are libglu1-mesa and libosmesa6 "
                f"installed? stderr:\n{process.stderr}")
        return json.loads(output.read_text())

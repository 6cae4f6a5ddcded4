"""``python -m fixedgl bench``: fixedgl.light's precisions and Mesa llvmpipe, side by side."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import numpy as np

import fixedgl
import fixedgl.GL as gl
from fixedgl.bench.scenes import SCENES, geometry


def time_fixedgl(setup, vertices: np.ndarray, normals: np.ndarray, precision: str,
                 repeats: int) -> tuple[float, np.ndarray]:
    fixedgl.make_current(fixedgl.Context())
    setup(gl)
    fixedgl.light(vertices[:1000], normals[:1000], precision=precision)  # plan built, caches warm
    best, lit = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        lit = fixedgl.light(vertices, normals, precision=precision)
        best = min(best, time.perf_counter() - start)
    fixedgl.make_current(None)
    return best, lit.primary  # type: ignore[union-attr]


def time_mesa(count: int, repeats: int) -> dict[str, float] | str:
    # The platform must be chosen before PyOpenGL is imported (fixedgl imports it for GLError).
    environment = {**os.environ, "PYOPENGL_PLATFORM": "osmesa"}
    done = subprocess.run([sys.executable, "-m", "fixedgl.bench.mesa", str(count), str(repeats)],
                          capture_output=True, text=True, timeout=600, env=environment)
    if done.returncode != 0:
        return f"Mesa not measured: {done.stderr.strip().splitlines()[-1:]}"
    return json.loads(done.stdout)


def main(count: int = 1_000_000, repeats: int = 3) -> int:
    vertices, normals = geometry(count)
    mesa = time_mesa(count, repeats)
    renderer = mesa.get("renderer", "") if isinstance(mesa, dict) else mesa
    print(f"{count} vertices, best of {repeats}; Mesa: {renderer}")
    print(f"{'scene':<55}{'implementation':<18}{'ms':>9}{'Mvertex/s':>11}{'vs llvmpipe':>12}"
          f"{'worst err':>11}")
    for name, setup in SCENES.items():
        reference_time, reference = time_fixedgl(setup, vertices, normals, "float64", 1)
        fast_time, fast = time_fixedgl(setup, vertices, normals, "float32", repeats)
        mesa_time = mesa.get(name) if isinstance(mesa, dict) else None
        rows = [("fixedgl float32", fast_time, float(np.abs(fast - reference).max())),
                ("fixedgl float64", reference_time, 0.0)]
        if mesa_time is not None:
            rows.append(("Mesa llvmpipe", mesa_time, float("nan")))
        for label, seconds, error in rows:
            ratio = f"{mesa_time / seconds:.2f}x" if mesa_time else "-"
            err = "-" if error != error else f"{error:.1e}"
            print(f"{name:<55}{label:<18}{seconds * 1e3:>9.1f}{count / seconds / 1e6:>11.2f}"
                  f"{ratio:>12}{err:>11}")
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000))

"""The speed benchmark runs end to end (fixedgl and Mesa side by side); it asserts no timing.

Small sizes: 8192 vertices (above the fused kernels' 4096-vertex threshold, so the fused rows run
the fused kernels), 2 rounds, a vertex sweep up to 2e4; with ``--plot`` and ``--markdown``. The
like-for-like table (glDrawArrays with GL_RASTERIZER_DISCARD on both sides) has every scene.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

from fixedgl.bench.run import DRAW_MODES, IMPLEMENTATIONS, plot_paths
from fixedgl.bench.scenes import SCENES

FIXEDGL_FLOAT32 = ("fixedgl float32 fused", "fixedgl float32 fused, 1 thread", "fixedgl float32 numpy plan")


def test_bench_command_measures_every_implementation_on_every_scene(tmp_path: Path) -> None:
    plot, markdown = tmp_path / "bench.png", tmp_path / "results.md"
    done = subprocess.run([sys.executable, "-m", "fixedgl", "bench", "--vertices", "8192", "--repeats", "2",
                           "--softpipe-vertices", "4096", "--feedback-vertices", "2000",
                           "--sweep-max", "20000",
                           "--plot", str(plot), "--markdown", str(markdown)],
                          capture_output=True, text=True, timeout=300, check=True)
    lines = done.stdout.splitlines()
    assert any(line.startswith("Mesa llvmpipe: llvmpipe") for line in lines), done.stdout
    assert any(line.startswith("Mesa softpipe: softpipe") for line in lines), done.stdout
    assert any(line.startswith("Fused kernels in the warm-up:") for line in lines), done.stdout
    for scene in SCENES:
        rows = {impl: line for line in lines if line.startswith(scene)
                for impl in IMPLEMENTATIONS.values() if f"  {impl}  " in line}
        assert set(rows) == set(IMPLEMENTATIONS.values()), (scene, done.stdout)
        for impl, row in rows.items():
            worst, mean = (float(v) for v in re.split(r"\s{2,}", row.strip())[-3:-1])
            assert math.isfinite(worst) and math.isfinite(mean) and 0 <= mean <= worst, row
            if impl in FIXEDGL_FLOAT32:
                assert worst < 2e-5, row
            if impl == "fixedgl float64 reference":
                assert worst == 0, row
    # The like-for-like table: per scene llvmpipe's draw, then each fixedgl draw and its ratio.
    table = lines[next(i for i, line in enumerate(lines) if line.startswith("Like for like")) + 1:]
    assert all(name in table[0] for name in DRAW_MODES.values()), done.stdout
    for scene in SCENES:
        row = next(line for line in table if line.startswith(scene))
        llvmpipe, *draws = re.split(r"\s{2,}", row[len(scene):].strip())
        assert len(draws) == 2 * len(DRAW_MODES), row
        assert float(llvmpipe) > 0, row
        for ms, ratio in zip(draws[::2], draws[1::2]):  # rounded to 0.01: the ratio within 10 %
            expected = float(llvmpipe) / float(ms)
            assert math.isclose(float(ratio.rstrip("x")), expected, rel_tol=0.1, abs_tol=0.01), row
    for path in plot_paths(plot):
        assert path.stat().st_size > 1000, path
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path
    text = markdown.read_text()
    assert all(impl in text for impl in IMPLEMENTATIONS.values()) and "Light sweep" in text, text
    assert "Like for like" in text and all(name in text for name in DRAW_MODES.values()), text

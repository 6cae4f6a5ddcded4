"""The speed benchmark runs end to end (fixedgl and Mesa side by side); it asserts no timing."""

from __future__ import annotations

import subprocess
import sys


def test_bench_command_measures_every_scene_on_both_sides() -> None:
    done = subprocess.run([sys.executable, "-m", "fixedgl", "bench", "--vertices", "2000", "--repeats", "1"],
                          capture_output=True, text=True, timeout=300, check=True)
    lines = done.stdout.splitlines()
    assert "llvmpipe" in lines[0], done.stdout
    for scene in ("a: directional diffuse", "b: lecture", "c: 8 attenuated spots"):
        rows = [line for line in lines if line.startswith(scene)]
        assert any("fixedgl float32" in r for r in rows) and any("Mesa llvmpipe" in r for r in rows), rows

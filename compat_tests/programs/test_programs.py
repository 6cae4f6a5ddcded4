"""Legacy programs: the frame real Mesa + freeglut draws (under Xvfb) against the frame
``python -m fixedgl run`` writes, pixel for pixel.

The metric is edge tolerant, as rasterizers may differ on a few edge pixels: at least 99 % of
pixels must be within 3/255 on every channel (the issue's bound). The mean absolute difference is
reported too, and a diff image is written when a program fails.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
# Programs that use fixedgl's own extensions (``from fixedgl...``) have no Mesa frame to match.
_CANDIDATES = sorted((ROOT / "demos").glob("*.py")) + sorted((Path(__file__).parent / "legacy").glob("*.py"))
PROGRAMS = [p for p in _CANDIDATES
            if "from fixedgl" not in p.read_text()]
WITHIN = 3  # of 255, per channel
SHARE = 0.99
TIMEOUT = 120


def mesa_frame(program: Path, out: Path) -> None:
    """The program's first frame on real Mesa + freeglut, through Xvfb (an error, never a skip)."""
    assert shutil.which("xvfb-run"), "xvfb-run is missing: apt-get install -y xvfb"
    subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", sys.executable,
                    str(Path(__file__).parent / "mesa_frame.py"), str(program), str(out)],
                   check=True, timeout=TIMEOUT, capture_output=True)


def fixedgl_frame(program: Path, out: Path) -> None:
    subprocess.run([sys.executable, "-m", "fixedgl", "run", str(program), "--out", str(out)],
                   check=True, timeout=TIMEOUT, capture_output=True, cwd=ROOT)


def compare(mesa: np.ndarray, ours: np.ndarray) -> tuple[float, float]:
    """(share of pixels within WITHIN on every channel, mean absolute difference)."""
    difference = np.abs(mesa.astype(int) - ours.astype(int))
    return float(np.mean(np.all(difference <= WITHIN, axis=-1))), float(difference.mean())


@pytest.mark.parametrize("program", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_program_frame_matches_mesa(program: Path, tmp_path: Path) -> None:
    mesa_png, ours_png = tmp_path / "mesa.png", tmp_path / "fixedgl.png"
    mesa_frame(program, mesa_png)
    fixedgl_frame(program, ours_png)
    mesa = np.asarray(Image.open(mesa_png).convert("RGB"))
    ours = np.asarray(Image.open(ours_png).convert("RGB"))
    assert mesa.shape == ours.shape, f"frame sizes differ: Mesa {mesa.shape}, fixedgl {ours.shape}"
    share, mean = compare(mesa, ours)
    print(f"\n[programs] {program.stem}: {share:.2%} of pixels within {WITHIN}/255, "
          f"mean difference {mean:.3f}")
    if share < SHARE:
        diff = tmp_path / "diff.png"
        scaled = np.clip(np.abs(mesa.astype(int) - ours.astype(int)) * 8, 0, 255).astype(np.uint8)
        Image.fromarray(np.concatenate([mesa, ours, scaled], axis=1)).save(diff)
        pytest.fail(f"{program.stem}: only {share:.2%} of pixels within {WITHIN}/255 "
                    f"(mean {mean:.3f}); Mesa | fixedgl | 8x difference: {diff}")

"""Legacy programs: the frame real Mesa + freeglut draws (under Xvfb) against the frame
``python -m fixedgl run`` writes, pixel for pixel, with the statistics of ``python -m fixedgl compare``.

The metric is edge tolerant, as rasterizers may differ on a few edge pixels: at least 99 % of the
pixels either side drew must be within 3/255 on every channel (:mod:`fixedgl.porting.frame_diff`).
Mesa | fixedgl | difference is written next to the frames when a program fails.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fixedgl.porting.compare import mesa_frame, write_comparison

ROOT = Path(__file__).resolve().parents[2]
# Programs that use fixedgl's own extensions (``from fixedgl...``) have no Mesa frame to match.
_CANDIDATES = sorted((ROOT / "demos").glob("*.py")) + sorted((Path(__file__).parent / "legacy").glob("*.py"))
PROGRAMS = [p for p in _CANDIDATES
            if "from fixedgl" not in p.read_text()]
TIMEOUT = 120


def fixedgl_frame(program: Path, out: Path) -> None:
    subprocess.run([sys.executable, "-m", "fixedgl", "run", str(program), "--out", str(out)],
                   check=True, timeout=TIMEOUT, capture_output=True, cwd=ROOT)


@pytest.mark.parametrize("program", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_program_frame_matches_mesa(program: Path, tmp_path: Path) -> None:
    mesa_png, ours_png = tmp_path / "mesa.png", tmp_path / "fixedgl.png"
    mesa_run = mesa_frame(program, mesa_png, timeout=TIMEOUT)  # no Xvfb: an error, never a skip
    assert mesa_run.ok, f"Mesa side: {mesa_run.status}: {mesa_run.reason}"
    fixedgl_frame(program, ours_png)
    mesa = np.asarray(Image.open(mesa_png).convert("RGB"))
    ours = np.asarray(Image.open(ours_png).convert("RGB"))
    assert mesa.shape == ours.shape, f"frame sizes differ: Mesa {mesa.shape}, fixedgl {ours.shape}"
    comparison = write_comparison(mesa, ours, tmp_path)
    mean = sum(comparison.mean) / 3
    print(f"\n[programs] {program.stem}: {comparison.within_share:.2%} of drawn pixels within 3/255, "
          f"mean difference {mean:.3f}")
    assert comparison.match, "\n".join([f"{program.stem}:", *comparison.summary(),
                                        f"Mesa | fixedgl | 8x difference: {tmp_path / 'side_by_side.png'}"])

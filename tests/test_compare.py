"""``python -m fixedgl compare``: the frame statistics on made-up frames, the option parsing, the
failures it reports without Mesa, and one end-to-end run against real Mesa under Xvfb."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fixedgl.porting import compare, frame_diff, namespaces
from fixedgl.porting.mesa_frame import library_of

ROOT = Path(__file__).resolve().parents[1]
HELLO = ROOT / "compat_tests" / "programs" / "legacy" / "hello.py"


def _frame(width: int = 100, height: int = 80, background: int = 0) -> np.ndarray:
    return np.full((height, width, 3), background, dtype=np.uint8)


def _square(frame: np.ndarray, x: int, y: int, size: int = 20, color=(255, 255, 255)) -> np.ndarray:
    frame = frame.copy()
    frame[y:y + size, x:x + size] = color
    return frame


def test_a_shifted_square_counts_over_the_drawn_pixels_only() -> None:
    mesa, ours = _square(_frame(), 10, 10), _square(_frame(), 11, 10)
    result = frame_diff.compare_frames(mesa, ours)
    # Drawn: the union of both squares, 21 x 20; differing: the column each side has alone, 2 x 20.
    assert result.drawn == 21 * 20
    assert result.differing == 2 * 20
    assert result.within_share == pytest.approx(1 - 40 / 420)
    assert not result.match
    assert result.mean == pytest.approx((255 * 40 / 420,) * 3)
    assert result.maximum == (255, 255, 255)
    assert result.bounding_box == (10, 10, 30, 29)
    assert result.background == (0, 0, 0)


def test_differences_up_to_three_levels_match_and_four_do_not() -> None:
    mesa = _square(_frame(), 10, 10, color=(100, 150, 200))
    assert frame_diff.compare_frames(mesa, _square(_frame(), 10, 10, color=(103, 147, 200))).match
    off = frame_diff.compare_frames(mesa, _square(_frame(), 10, 10, color=(100, 150, 204)))
    assert not off.match and off.within_share == 0.0
    assert off.maximum == (0, 0, 4) and off.mean == pytest.approx((0.0, 0.0, 4.0))


def test_a_few_edge_pixels_still_match() -> None:
    mesa = _square(_frame(), 10, 10, size=50)
    ours = mesa.copy()
    ours[10, 10:30] = 0  # 20 of 2500 drawn pixels: 0.8 %
    result = frame_diff.compare_frames(mesa, ours)
    assert result.within_share == pytest.approx(1 - 20 / 2500) and result.match


def test_another_clear_color_makes_every_pixel_drawn() -> None:
    mesa, ours = _square(_frame(), 10, 10), _square(_frame(background=10), 10, 10)
    result = frame_diff.compare_frames(mesa, ours)
    assert result.drawn == 100 * 80
    assert result.within_share == pytest.approx(400 / 8000)
    assert not result.match


def test_two_empty_frames_match() -> None:
    result = frame_diff.compare_frames(_frame(background=30), _frame(background=30))
    assert (result.drawn, result.within_share, result.match, result.bounding_box) == (0, 1.0, True, None)
    assert "none" in result.summary()[-1]


def test_the_grid_points_at_the_differing_cell() -> None:
    mesa = _frame(80, 80)
    ours = _square(mesa, 20, 10, size=10, color=(50, 0, 0))  # exactly the cell of column 2, row 1
    result = frame_diff.compare_frames(mesa, ours)
    assert result.cell_size == (10, 10)
    assert result.grid[1][2] == 1.0
    assert sum(map(sum, result.grid)) == 1.0
    assert result.worst_cells() == [(2, 1, 1.0)]
    summary = "\n".join(result.summary())
    assert "MISMATCH" in summary and "x 20-29, y 10-19 (100%)" in summary
    assert ". . X . ." in summary


def test_frames_of_different_sizes_are_refused() -> None:
    with pytest.raises(ValueError, match="sizes differ"):
        frame_diff.compare_frames(_frame(100, 80), _frame(80, 100))


def test_diff_and_side_by_side_images() -> None:
    mesa, ours = _square(_frame(), 10, 10, color=(10, 20, 30)), _frame()
    diff = frame_diff.diff_image(mesa, ours)
    assert diff[15, 15].tolist() == [80, 160, 240] and diff[0, 0].tolist() == [0, 0, 0]
    both = frame_diff.side_by_side(mesa, ours)
    assert both.shape == (80, 3 * 100 + 2 * 4, 3)
    assert both[15, 15].tolist() == [10, 20, 30] and both[15, 104 + 15].tolist() == [0, 0, 0]


def test_library_of_names() -> None:
    assert [library_of(n) for n in ("glVertex3f", "gluSphere", "glutInit", "glu", "global_x", "GL_FLOAT")] \
        == ["GL", "GLU", "GLUT", None, None, None]


def test_names_are_looked_up_in_fixedgl_and_the_import_hook() -> None:
    found = namespaces.provided({"OpenGL.GL": ["glBegin", "glVertex3f", "glNoSuchFunction"],
                                 "OpenGL.GLUT": ["glutInit"], "OpenGL.GL.NOSUCH.module": ["glFoo"]})
    assert found == {"OpenGL.GL": {"glBegin", "glVertex3f"}, "OpenGL.GLUT": {"glutInit"},
                     "OpenGL.GL.NOSUCH.module": set()}
    assert namespaces.missing({"OpenGL.GLU": ["gluSphere", "gluNoSuch"]}) == {"OpenGL.GLU": {"gluNoSuch"}}
    # Constants whose value is 0 are provided too.
    assert namespaces.missing({"OpenGL.GL": ["GL_POINTS", "GL_FALSE", "GL_NONE"]}) == {"OpenGL.GL": set()}


def test_options_among_the_program_arguments() -> None:
    words = ["--frames", "2", "-v", "--calls", "--out=dir", "--timeout", "5", "size"]
    assert compare.split_options(words) == (["-v", "size"], "dir", 2, True, 5.0)
    with pytest.raises(ValueError, match="headless"):
        compare.split_options(["--window"])


def test_a_missing_program_cannot_run(capsys: pytest.CaptureFixture[str]) -> None:
    assert compare.compare_program("no/such/program.py", []) == compare.CANNOT_RUN
    assert "no such program" in capsys.readouterr().err


def test_without_xvfb_it_says_so(monkeypatch: pytest.MonkeyPatch, tmp_path: Path,
                                 capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(compare.shutil, "which", lambda name: None)
    assert compare.compare_program(str(HELLO), [], out=str(tmp_path)) == compare.CANNOT_RUN
    assert "xvfb-run not found" in capsys.readouterr().err


def test_hello_matches_mesa_end_to_end(tmp_path: Path) -> None:
    result = subprocess.run([sys.executable, "-m", "fixedgl", "compare", str(HELLO), "--out", str(tmp_path),
                             "--calls"], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    for name in ("mesa.png", "fixedgl.png", "diff.png", "side_by_side.png", "stats.json"):
        assert (tmp_path / name).is_file(), name
    stats = json.loads((tmp_path / "stats.json").read_text())
    assert stats["match"] and stats["within_share"] >= frame_diff.SHARE
    assert stats["drawn"] == 125 * 125  # the white quad of hello.c: a quarter of the 250 x 250 window
    assert "frames match" in result.stdout
    assert "calls on Mesa up to the frame" in result.stdout
    calls = json.loads((tmp_path / "calls.json").read_text())
    # hello.py's own calls (frame read-back is not counted): four vertices, one quad, one flush.
    assert calls["OpenGL.GL"]["glVertex3f"] == [4, True]
    assert calls["OpenGL.GL"]["glBegin"] == calls["OpenGL.GL"]["glFlush"] == [1, True]
    assert calls["OpenGL.GLUT"]["glutCreateWindow"] == [1, True]
    assert "glReadPixels" not in calls["OpenGL.GL"] and "OpenGL.GLU" not in calls
    from PIL import Image

    assert Image.open(tmp_path / "mesa.png").size == (250, 250)


def test_without_mesa_it_says_so(tmp_path: Path) -> None:
    """A PyOpenGL that cannot load (as without libGL) stops the Mesa side with a clear message."""
    fake = tmp_path / "site" / "OpenGL"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text("raise ImportError('libGL.so.1: cannot open shared object file')\n")
    env = {**os.environ, "PYTHONPATH": str(tmp_path / "site")}
    command = [sys.executable, "-m", "fixedgl", "compare", str(HELLO), "--out", str(tmp_path / "out")]
    result = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, timeout=300, env=env)
    assert result.returncode == compare.CANNOT_RUN, result.stdout + result.stderr
    assert "real PyOpenGL/Mesa cannot be loaded: ImportError: libGL.so.1" in result.stderr

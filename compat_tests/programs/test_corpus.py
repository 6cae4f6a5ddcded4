"""The corpus of legacy programs (Red Book ports in redbook/, NeHe-style lessons in tutorials/):
each runs unmodified on fixedgl and on real Mesa + freeglut (Xvfb), and their first frames must
match with test_programs' metric (99 % of the pixels either side drew within 3/255).

A program whose frame cannot match yet because fixedgl does not draw one of its features is a
strict xfail in ``NOT_DRAWN_YET`` below, naming the feature; the xfail covers only a frame that
differs (FrameMismatch): a program that fails to run on fixedgl, or draws nothing, fails.
Mesa | fixedgl | difference is written next to the frames when a frame differs.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from compat_tests.programs.test_programs import TIMEOUT, fixedgl_frame
from fixedgl.porting.compare import MesaProcess, write_comparison

HERE = Path(__file__).parent
CORPUS = (HERE / "redbook", HERE / "tutorials")

# program stem -> the feature fixedgl does not draw yet, which its frame shows.
NOT_DRAWN_YET = {
    "aapoly": "polygon antialiasing (GL_POLYGON_SMOOTH coverage) is not drawn yet",
    "aargb": "line antialiasing (GL_LINE_SMOOTH coverage) is not drawn yet",
    "anti": "line antialiasing (GL_LINE_SMOOTH coverage) is not drawn yet",
    "lines": "line stipple (GL_LINE_STIPPLE) is not drawn yet",
    "model": "line stipple (GL_LINE_STIPPLE) is not drawn yet",
    "polys": "polygon stipple (GL_POLYGON_STIPPLE) is not drawn yet",
    "polyoff": "polygon offset (GL_POLYGON_OFFSET_FILL) is not drawn yet",
    "stencil": "the stencil test is not drawn yet",
    "lesson26": "the stencil test is not drawn yet",
    "fog": "fog is not drawn yet",
    "lesson16": "fog is not drawn yet",
    "texgen": "1D textures (GL_TEXTURE_1D) are not drawn yet",
    "lesson22": "texture unit 1 (multitexture) is not drawn yet",
    "colormat": "glEnable(GL_COLOR_MATERIAL) copies the current color (Mesa waits for a color change)",
    # Each jittered pass alone matches Mesa, and fixedgl's GL_RETURN is their average; Mesa's is not
    # (up to 54/255 off it where the passes differ, at edges and highlights).
    "accanti": "Mesa's accumulation of differing jittered passes is not their average",
    "accpersp": "Mesa's accumulation of differing jittered passes is not their average",
    "dof": "Mesa's accumulation of differing jittered passes is not their average",
}
# Programs whose window only shows the clear color: an empty frame is theirs.
BLANK_BY_DESIGN = {"texprox", "unproject"}


class FrameMismatch(AssertionError):
    """The program ran on both sides but its frames differ."""


def _programs() -> list[Path]:
    """Every program of the corpus (helper modules such as redbook/jitter.py open no window)."""
    return [path for directory in CORPUS for path in sorted(directory.glob("*.py"))
            if "glutCreateWindow" in path.read_text()]


def _param(program: Path) -> pytest.param:
    reason = NOT_DRAWN_YET.get(program.stem)
    marks = [pytest.mark.xfail(strict=True, raises=FrameMismatch, reason=reason)] if reason else []
    return pytest.param(program, id=f"{program.parent.name}/{program.stem}", marks=marks)


PROGRAMS = _programs()


def test_every_xfail_names_a_corpus_program() -> None:
    stems = {program.stem for program in PROGRAMS}
    assert set(NOT_DRAWN_YET) | BLANK_BY_DESIGN <= stems


@pytest.mark.parametrize("program", [_param(program) for program in PROGRAMS])
def test_corpus_frame_matches_mesa(program: Path, tmp_path: Path) -> None:
    mesa_png, ours_png = tmp_path / "mesa.png", tmp_path / "fixedgl.png"
    mesa_side = MesaProcess(program, mesa_png, timeout=TIMEOUT)  # runs while fixedgl does
    try:
        fixedgl_frame(program, ours_png)
    except subprocess.CalledProcessError as error:
        mesa_side.finish(wait=0)
        tail = "\n".join((error.stdout.decode() + error.stderr.decode()).strip().splitlines()[-12:])
        pytest.fail(f"{program.name} does not run on fixedgl (exit status {error.returncode}):\n{tail}")
    except BaseException:
        mesa_side.finish(wait=0)
        raise
    mesa_run = mesa_side.finish()
    assert mesa_run.ok, f"Mesa side: {mesa_run.status}: {mesa_run.reason}"
    assert ours_png.is_file(), f"{program.name} drew no frame on fixedgl"
    mesa = np.asarray(Image.open(mesa_png).convert("RGB"))
    ours = np.asarray(Image.open(ours_png).convert("RGB"))
    assert mesa.shape == ours.shape, f"frame sizes differ: Mesa {mesa.shape}, fixedgl {ours.shape}"
    comparison = write_comparison(mesa, ours, tmp_path)
    print(f"\n[corpus] {program.parent.name}/{program.stem}: {comparison.within_share:.2%} of drawn pixels "
          f"within 3/255, mean difference {sum(comparison.mean) / 3:.3f}")
    if program.stem not in BLANK_BY_DESIGN:
        assert comparison.drawn > 0, f"{program.name}: both frames are blank (only {comparison.background})"
    if not comparison.match:
        raise FrameMismatch("\n".join([f"{program.stem}:", *comparison.summary(),
                                       f"Mesa | fixedgl | 8x difference: {tmp_path / 'side_by_side.png'}"]))

"""The corpus of legacy programs (Red Book ports in redbook/, NeHe-style lessons in tutorials/):
each runs unmodified on fixedgl and on real Mesa + freeglut (Xvfb), and their first frames must
match with test_programs' metric (99 % of the pixels either side drew within 3/255).

A program whose frame cannot match yet is a strict xfail in ``FRAME_XFAILS`` below, naming the
cause: a feature fixedgl does not draw yet, or a difference from Mesa traced to its cause (each
checked by drawing the program without that feature). The xfail covers only a frame that differs
(FrameMismatch): a program that fails to run on fixedgl, or draws nothing, fails.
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

# program stem -> why its frame cannot match Mesa's yet.
FRAME_XFAILS = {
    # llvmpipe ignores GL_POLYGON_SMOOTH; the front face's corner colors are not affine, so the shading
    # shows the diagonal: Mesa splits a quad v0..v3 into (v0, v1, v3) and (v1, v2, v3).
    "aapoly": "GL_QUADS are split along the v0-v2 diagonal, Mesa's along v1-v3",
    "aargb": "line antialiasing (GL_LINE_SMOOTH coverage) is not drawn yet",
    "anti": "line antialiasing (GL_LINE_SMOOTH coverage) is not drawn yet",
    "lesson22": "texture unit 1 (multitexture) is not drawn yet",
    "multitex": "texture unit 1 (multitexture) is not drawn yet",
    "texture3d": "3D textures (GL_TEXTURE_3D) are not drawn yet",
    "cubemap": "cube map textures (GL_TEXTURE_CUBE_MAP) are not drawn yet",
    "tess": "the smooth star's triangles differ from libGLU's tessellation (shading off by up to 11/255)",
    "pointp": "point size attenuation (GL_POINT_DISTANCE_ATTENUATION) and GL_POINT_SMOOTH are not drawn yet",
    "colormat": "glEnable(GL_COLOR_MATERIAL) copies the current color (Mesa waits for a color change)",
    # Each jittered pass alone matches Mesa. Mesa's GLX window buffer is sRGB, and glAccum converts it:
    # it accumulates in linear light (passes of 51 and 0 return 35, not 25), fixedgl as stored.
    "accanti": "Mesa accumulates the window's sRGB colors in linear light",
    "accpersp": "Mesa accumulates the window's sRGB colors in linear light",
    "dof": "Mesa accumulates the window's sRGB colors in linear light",
}
# program stem -> the missing API it stops at: the program cannot run until that lands (strict: it
# fails with ProgramCannotRun naming the call until then, and the test says so once it runs).
RUN_XFAILS = {
    "surface": "GLU NURBS (gluNewNurbsRenderer, gluNurbsSurface) is not provided yet",
}
# Programs whose window only shows the clear color: an empty frame is theirs.
BLANK_BY_DESIGN = {"texprox", "unproject"}


class FrameMismatch(AssertionError):
    """The program ran on both sides but its frames differ."""


class ProgramCannotRun(AssertionError):
    """The program stops on fixedgl at a call fixedgl does not provide (exit status 3)."""


def _programs() -> list[Path]:
    """Every program of the corpus (helper modules such as redbook/jitter.py open no window)."""
    return [path for directory in CORPUS for path in sorted(directory.glob("*.py"))
            if "glutCreateWindow" in path.read_text()]


def _param(program: Path) -> pytest.param:
    marks = []
    if program.stem in FRAME_XFAILS:
        marks.append(pytest.mark.xfail(strict=True, raises=FrameMismatch, reason=FRAME_XFAILS[program.stem]))
    if program.stem in RUN_XFAILS:
        marks.append(pytest.mark.xfail(strict=True, raises=ProgramCannotRun, reason=RUN_XFAILS[program.stem]))
    return pytest.param(program, id=f"{program.parent.name}/{program.stem}", marks=marks)


PROGRAMS = _programs()


def test_every_xfail_names_a_corpus_program() -> None:
    stems = {program.stem for program in PROGRAMS}
    assert set(FRAME_XFAILS) | set(RUN_XFAILS) | BLANK_BY_DESIGN <= stems


@pytest.mark.parametrize("program", [_param(program) for program in PROGRAMS])
def test_corpus_frame_matches_mesa(program: Path, tmp_path: Path) -> None:
    mesa_png, ours_png = tmp_path / "mesa.png", tmp_path / "fixedgl.png"
    mesa_side = MesaProcess(program, mesa_png, timeout=TIMEOUT)  # runs while fixedgl does
    try:
        fixedgl_frame(program, ours_png)
    except subprocess.CalledProcessError as error:
        mesa_side.finish(wait=0)
        tail = "\n".join((error.stdout.decode() + error.stderr.decode()).strip().splitlines()[-12:])
        if error.returncode == 3:  # the runner's "calls X, which fixedgl does not provide yet"
            raise ProgramCannotRun(f"{program.name} stops at a call fixedgl lacks:\n{tail}") from None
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

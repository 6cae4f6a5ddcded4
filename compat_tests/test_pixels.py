"""Frames drawn by fixedgl's software rasterizer against real Mesa 22.3 (OSMesa, llvmpipe).

Every scene of ``compat_tests.pixel_scenes`` (lit spheres, depth tests, textures, shading,
points, lines, blending, scissor, two-sided lighting with separate specular, perspective) runs
on Mesa in one OSMesa subprocess and on a fresh fixedgl context; both frames are read back with
glReadPixels. A scene passes when at least 99 % of the pixels agree within 3/255 in every channel
(edges may fall a pixel apart, colors differ by rounding); on a failure the message names a diff
image (Mesa | fixedgl | difference). Run with ``-s`` to see each scene's figures. Without a
working OSMesa these tests error: they never skip.
"""

from __future__ import annotations

import pytest

from compat_tests import pixel_scenes
from compat_tests.mesa import MesaRun, Outcome, Scene, report, run_on_fixedgl, run_on_mesa

SCENES = pixel_scenes.PIXEL_SCENES
FIGURES: dict[str, tuple[float, float, int]] = {}

# Disagreements where fixedgl is wrong and not yet fixed: strict xfail, so a fix is noticed.
FIXEDGL_OPEN_BUGS: dict[str, str] = {}


def _param(scene: Scene) -> object:
    reason = FIXEDGL_OPEN_BUGS.get(scene.name)
    marks = [pytest.mark.xfail(strict=True, raises=AssertionError, reason=reason)] if reason else []
    return pytest.param(scene, id=scene.name, marks=marks)


@pytest.fixture(scope="module")
def mesa() -> MesaRun:
    """All pixel scenes, run once on Mesa (raises MesaUnavailable without OSMesa)."""
    return run_on_mesa(SCENES)


def test_there_are_enough_scenes() -> None:
    assert len(SCENES) >= 12


@pytest.mark.parametrize("scene", [_param(s) for s in SCENES])
def test_frame_agrees_with_mesa(scene: Scene, mesa: MesaRun) -> None:
    mesa_outcome: Outcome = mesa.outcomes[scene.name]
    fixed = run_on_fixedgl(scene)
    if mesa_outcome.error is None and fixed.error is None:
        figures = pixel_scenes.agreement(pixel_scenes.decode(mesa_outcome.value),
                                         pixel_scenes.decode(fixed.value))
        FIGURES[scene.name] = figures
        share, mean, worst = figures
        print(f"\n{scene.name}: {share:.3%} of pixels within {pixel_scenes.CHANNEL_TOLERANCE}/255, "
              f"mean absolute difference {mean:.4f}, worst {worst}")
    problems = report(scene, mesa_outcome, fixed)
    assert not problems, f"fixedgl's frame differs from Mesa's in {scene.name}:\n  " + "\n  ".join(problems)


def test_frames_are_not_trivial(mesa: MesaRun) -> None:
    """Each scene draws something: Mesa's frame is not one flat color."""
    for scene in SCENES:
        frame = pixel_scenes.decode(mesa.outcomes[scene.name].value).reshape(-1, 4)
        assert (frame != frame[0]).any(axis=1).mean() > 0.02, f"{scene.name} draws (almost) nothing on Mesa"

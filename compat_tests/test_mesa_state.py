"""fixedgl's defaults, GL errors and glGet* results, scene by scene, against real Mesa 22.3.

Every scene registered by ``compat_tests.scenes`` is one test. All of them run on Mesa in a
single OSMesa subprocess (the session fixture ``mesa``), then each runs on a fresh fixedgl
context and the two results are compared (``compat_tests.mesa.differences``). Without a working
OSMesa the fixture raises and every test errors: these tests never skip.
"""

from __future__ import annotations

import pytest

from compat_tests.mesa import MESA_REFERENCE_VERSION, MesaRun, Scene, report, run_on_fixedgl, run_on_mesa
from compat_tests.scenes import load_all

SCENES = load_all()

# Disagreements where fixedgl is wrong and not yet fixed: strict xfail, so a fix is noticed.
FIXEDGL_OPEN_BUGS: dict[str, str] = {
    "texture_state-error-glActiveTexture-unit8": (
        "Mesa accepts GL_TEXTURE8..GL_TEXTURE191 (GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, units with "
        "bindings only); fixedgl has the 8 fixed-function units and gives GL_INVALID_ENUM"),
    "texture_state-images_int32": (
        "glGetTexImage as GL_INT/GL_UNSIGNED_INT of textures other than RGBA8 (or as luminance): Mesa "
        "converts through float32 with conversions fixedgl only approximates (last-bits differences)"),
    "texture_state-combine-add_signed_scaled": (
        "GL_ADD_SIGNED x2 lands exactly on 0.5/255 for some pixels: llvmpipe's combiner rounds that "
        "tie up to 1, fixedgl's float combiner and conversion give 0"),
    "texture_state-drawn-texture_3d_over_1d": (
        "3D (and cube map) textures are state only: fixedgl draws nothing for an enabled 3D texture, "
        "Mesa samples it"),
    "texture_state-depth_copies_rounding": (
        "glCopyTexImage2D of a depth buffer holding 13631487 (cleared to 0.8125) into a 24-bit depth "
        "texture: Mesa stores 13631488 (through float), fixedgl copies the integer"),
}


def _param(scene: Scene) -> object:
    """A test parameter; scenes of known Mesa bugs must keep failing (strict xfail)."""
    marks = []
    reason = scene.mesa_divergence or FIXEDGL_OPEN_BUGS.get(scene.name)
    if reason:
        marks.append(pytest.mark.xfail(strict=True, raises=AssertionError, reason=reason))
    return pytest.param(scene, id=scene.name, marks=marks)


@pytest.fixture(scope="session")
def mesa() -> MesaRun:
    """All scenes run once on Mesa; raises MesaUnavailable (an error, not a skip) without OSMesa."""
    return run_on_mesa(SCENES)


def test_mesa_is_the_reference_version(mesa: MesaRun) -> None:
    assert MESA_REFERENCE_VERSION in mesa.info.get("version", ""), (
        f"expected {MESA_REFERENCE_VERSION}, the release these tests were checked against; got {mesa.info}")


def test_every_scene_ran_on_mesa(mesa: MesaRun) -> None:
    assert sorted(mesa.outcomes) == sorted(s.name for s in SCENES)


@pytest.mark.parametrize("scene", [_param(s) for s in SCENES])
def test_agrees_with_mesa(scene: Scene, mesa: MesaRun) -> None:
    problems = report(scene, mesa.outcomes[scene.name], run_on_fixedgl(scene))
    assert not problems, f"fixedgl disagrees with Mesa in scene {scene.name}:\n  " + "\n  ".join(problems)

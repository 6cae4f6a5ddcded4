"""The fragment stages (fixedgl.raster.stages): their order is GL 2.1's, the per-draw state is
frozen, coloring runs only on the fragments the stencil and depth tests pass unless an earlier
stage discards by color, and what the spec says where Mesa cannot be compared (no stencil buffer)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from fixedgl.raster import stages
from fixedgl.raster.stages import fog

W = H = 16


@pytest.fixture(autouse=True)
def small_context():
    context = fixedgl.Context(W, H)
    fixedgl.make_current(context)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    yield context
    fixedgl.make_current(None)


def _rect(z: float, rgba: tuple[float, ...]) -> None:
    gl.glColor4f(*rgba)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (W, 0), (W, H), (0, H)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _pixel(x: int, y: int) -> tuple[int, ...]:
    return tuple(np.frombuffer(gl.glReadPixels(x, y, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8))


def test_the_order_is_gl_21s():
    """GL 2.1 sections 3.8-3.10 then 4.1.3-4.1.10: texturing, color sum, fog, alpha test, stencil
    and depth tests, then blending / logic op / masks."""
    assert [stage.name for stage in stages.ORDER] == [
        "texturing", "color sum", "fog", "alpha test", "stencil and depth tests", "occlusion query",
        "blending, logic op, masks"]


def test_the_per_draw_state_is_frozen(small_context):
    state = stages.snapshot(small_context)
    with pytest.raises(dataclasses.FrozenInstanceError):
        state.fog = None  # type: ignore[misc]
    gl.glEnable(gl.GL_FOG)
    assert state.fog is None and stages.snapshot(small_context).fog is not None


def _counting_coloring(monkeypatch) -> list[int]:
    """Make the color sum stage record how many fragments it colors."""
    counts: list[int] = []
    rows = []
    for stage in stages.ORDER:
        if stage.name == "color sum":
            inner = stage.run

            def counted(part, fragments, primitives, colors, inner=inner):
                counts.append(len(fragments))
                return inner(part, fragments, primitives, colors)

            stage = dataclasses.replace(stage, run=counted)
        rows.append(stage)
    monkeypatch.setattr(stages, "ORDER", tuple(rows))
    return counts


def test_coloring_runs_after_the_depth_test_without_an_alpha_test(monkeypatch):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_QUADS)  # the near half of the window, at z = -0.5 (window z 0.25)
    for x, y in ((0, 0), (W // 2, 0), (W // 2, H), (0, H)):
        gl.glVertex3f(x, y, 0.5)
    gl.glEnd()
    gl.glFinish()
    counts = _counting_coloring(monkeypatch)
    _rect(0.0, (1.0, 0.0, 0.0, 1.0))
    gl.glFinish()
    assert counts == [W * H // 2]  # only the far half passes


def test_coloring_runs_before_the_alpha_test(monkeypatch):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    counts = _counting_coloring(monkeypatch)
    _rect(0.0, (1.0, 0.0, 0.0, 0.25))  # every fragment fails the alpha test
    gl.glFinish()
    assert counts == [W * H]
    assert gl.glReadPixels(0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)[0][0] == 1.0  # nothing written


def test_only_the_last_fragment_per_pixel_is_colored_without_blending(monkeypatch):
    counts = _counting_coloring(monkeypatch)
    gl.glBegin(gl.GL_QUADS)
    for z in (0.0, 0.5):
        for x, y in ((0, 0), (W, 0), (W, H), (0, H)):
            gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glFinish()
    assert counts == [W * H]


def test_without_a_stencil_buffer_the_stencil_test_passes():
    """GL 2.1 section 4.1.5: with no stencil buffer, it is as if the stencil test always passes."""
    context = fixedgl.Context(W, H, stencil=False)
    fixedgl.make_current(context)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_NEVER, 0, 0xFF)
    _rect(0.0, (0.0, 1.0, 0.0, 1.0))
    assert _pixel(3, 3) == (0, 255, 0, 255)


@pytest.mark.parametrize(("mode", "c", "expected"), [
    (gl.GL_LINEAR, 4.0, (10.0 - 4.0) / (10.0 - 2.0)),
    (gl.GL_LINEAR, 1.0, 1.0),  # clamped
    (gl.GL_LINEAR, 12.0, 0.0),
    (gl.GL_EXP, 3.0, math.exp(-0.3 * 3.0)),
    (gl.GL_EXP2, 3.0, math.exp(-((0.3 * 3.0) ** 2))),
])
def test_fog_factors_follow_the_spec(mode, c, expected):
    """GL 2.1 equations 3.24-3.26 with start 2, end 10, density 0.3."""
    state = fog.Fog(mode, 0.3, 2.0, 10.0, (0.0, 0.0, 0.0, 0.0))
    assert fog.factors(state, np.array([c])) == pytest.approx([expected], abs=1e-6)

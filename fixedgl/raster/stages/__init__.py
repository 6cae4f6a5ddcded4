"""The fragment stages of GL 2.1 chapter 4 (and the coloring of sections 3.8-3.10), each in a
module of its own, run in the order of one table, :data:`ORDER`.

Every stage reads a frozen :class:`FragmentState`, built once per draw from the context
(:func:`snapshot`): which stages are live and their parameters. Stages work on numpy arrays of
fragments; fragments of one batch on the same pixel are applied in primitive order
(:mod:`.ordering`).

Coloring stages (texturing, the color sum, fog) only change colors; they run lazily, at the
first stage that reads a color, on the fragments still alive. That is the one rule for early
depth: the stencil and depth tests read no color, so unless an earlier live stage discards by
color (the alpha test), they run before shading, and only the fragments that pass are shaded;
when the written color does not depend on the buffer's, only each pixel's last one is.
No fixed-function stage changes a fragment's depth. The scissor test is applied by the
rasterizers, which only produce fragments inside :func:`.scissor.region`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING, Any

import numpy as np

from fixedgl.pipeline.batch import WindowPrimitives
from fixedgl.raster.fragments import Fragments, interpolate
from fixedgl.raster.framebuffer import Framebuffer
from fixedgl.raster.stages import (
    alpha_test,
    color_sum,
    depth,
    fog,
    scissor,
    stencil,
    stencil_depth,
    texturing,
    write,
)
from fixedgl.raster.stages.ordering import last_per_pixel

if TYPE_CHECKING:
    from fixedgl.context import Context


@dataclass(frozen=True)
class FragmentState:
    """The fragment stages of one draw: each is None (or False) when it does nothing."""

    scissor: scissor.Scissor
    texturing: texturing.Texturing | None
    color_sum: color_sum.ColorSum
    fog: fog.Fog | None
    alpha_test: alpha_test.AlphaTest | None
    stencil: stencil.Stencil | None
    depth: depth.DepthTest | None
    color_write: write.ColorWrite | None


def snapshot(ctx: Context) -> FragmentState:
    """The context's fragment state, as the stages read it."""
    return FragmentState(scissor.snapshot(ctx), texturing.snapshot(ctx), color_sum.snapshot(ctx),
                         fog.snapshot(ctx), alpha_test.snapshot(ctx), stencil.snapshot(ctx),
                         depth.snapshot(ctx), write.snapshot(ctx))


class Kind(Enum):
    COLOR = "changes colors"
    TEST = "may discard fragments"
    COUNT = "counts the samples that passed every test (an active occlusion query)"
    OUTPUT = "writes colors"


class _Work:
    """The fragments still alive in one batch, their pixel indices and (once shaded) colors."""

    def __init__(self, fragments: Fragments, pixels: np.ndarray, primitives: WindowPrimitives | None,
                 colors: np.ndarray | None) -> None:
        self.fragments, self.pixels, self.primitives, self.colors = fragments, pixels, primitives, colors

    def keep(self, index: np.ndarray) -> None:
        self.fragments, self.pixels = self.fragments.take(index), self.pixels[index]
        if self.colors is not None:
            self.colors = self.colors[index]

    def front_facing(self) -> np.ndarray | None:
        facing = None if self.primitives is None else self.primitives.front_facing
        return None if facing is None else facing[self.fragments.prim]


def _alpha_test(part: alpha_test.AlphaTest, work: _Work, framebuffer: Framebuffer) -> np.ndarray:
    assert work.colors is not None
    return alpha_test.passing(part, work.colors)


def _stencil_depth(part: tuple[stencil.Stencil | None, depth.DepthTest | None], work: _Work,
                   framebuffer: Framebuffer) -> np.ndarray:
    stencil_part, depth_part = part
    front = work.front_facing() if stencil_part is not None and not stencil_part.same_faces else None
    return stencil_depth.passing(stencil_part, depth_part, framebuffer, work.fragments.z, work.pixels, front)


def _color_write(part: write.ColorWrite, work: _Work, framebuffer: Framebuffer) -> None:
    assert work.colors is not None
    write.store(part, framebuffer, work.pixels, work.colors)


@dataclass(frozen=True)
class Stage:
    """One row of :data:`ORDER`: what the stage does, its part of the :class:`FragmentState`
    (None or False: not live), whether it reads fragment colors, and what runs it."""

    name: str
    kind: Kind
    part: Callable[[FragmentState], Any]
    run: Callable[..., Any] | None = None
    reads_color: bool = False


def _both(state: FragmentState) -> tuple[stencil.Stencil | None, depth.DepthTest | None] | None:
    return None if state.stencil is None and state.depth is None else (state.stencil, state.depth)


# GL 2.1's order: coloring (3.8-3.10), then the per-fragment operations of section 4.1.
ORDER: tuple[Stage, ...] = (
    Stage("texturing", Kind.COLOR, lambda s: s.texturing, texturing.apply),
    Stage("color sum", Kind.COLOR, lambda s: s.color_sum, color_sum.apply),
    Stage("fog", Kind.COLOR, lambda s: s.fog, fog.apply),
    Stage("alpha test", Kind.TEST, lambda s: s.alpha_test, _alpha_test, reads_color=True),
    Stage("stencil and depth tests", Kind.TEST, _both, _stencil_depth),
    Stage("occlusion query", Kind.COUNT, lambda s: True),
    Stage("blending, logic op, masks", Kind.OUTPUT, lambda s: s.color_write, _color_write, reads_color=True),
)


def _shade(state: FragmentState, work: _Work, coloring: list[Stage]) -> np.ndarray:
    """The colors of the live fragments: the interpolated primary color through the coloring stages."""
    assert work.primitives is not None
    colors = interpolate(work.fragments, work.primitives.primary).astype(np.float32)
    for stage in coloring:
        assert stage.run is not None
        colors = stage.run(stage.part(state), work.fragments, work.primitives, colors)
    return colors


def run(state: FragmentState, framebuffer: Framebuffer, fragments: Fragments,
        primitives: WindowPrimitives | None, count_samples: Callable[[int], None],
        colors: np.ndarray | None = None) -> None:
    """Color ``fragments`` of ``primitives`` and apply the per-fragment operations, in :data:`ORDER`
    and in primitive order. ``colors``: the fragments are already colored (pixel rectangles and
    bitmaps), so the coloring stages are skipped."""
    if len(fragments) == 0:
        return
    work = _Work(fragments, fragments.y * framebuffer.width + fragments.x, primitives, colors)
    coloring: list[Stage] = []
    for stage in ORDER:
        part = stage.part(state)
        if part is None or part is False:
            continue
        if stage.kind is Kind.COLOR:
            if colors is None:
                coloring.append(stage)
            continue
        if stage.kind is Kind.COUNT:
            count_samples(len(work.fragments))
            continue
        if len(work.fragments) == 0:
            return
        if stage.reads_color and work.colors is None:
            if stage.kind is Kind.OUTPUT and not part.reads_destination:
                work.keep(last_per_pixel(work.pixels))  # the others' colors are overwritten
            work.colors = _shade(state, work, coloring)
        assert stage.run is not None
        kept = stage.run(part, work, framebuffer)
        if stage.kind is Kind.TEST:
            work.keep(kept)


def write_colored(ctx: Context, framebuffer: Framebuffer, fragments: Fragments, colors: np.ndarray) -> None:
    """The per-fragment operations for already colored ``fragments`` (pixel rectangles, bitmaps),
    with the context's state, in primitive order."""
    run(snapshot(ctx), framebuffer, fragments, None, ctx.queries.count_samples, colors)

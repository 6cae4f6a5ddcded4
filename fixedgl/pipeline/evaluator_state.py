"""Evaluator state (GL 2.1 section 5.1, Table 6.38): the maps' control points and the grids.

Control points are held as GL holds them (Mesa: float32, packed without the caller's strides);
the grids are the values glMapGrid gave, as float32. Records are immutable: glMap replaces one
map, glMapGrid replaces the grid, so glPushAttrib(GL_EVAL_BIT) saves a reference. The enables
(GL_MAP1_*, GL_MAP2_*, GL_AUTO_NORMAL) live in the context's enable table.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import NamedTuple

import numpy as np

from fixedgl import constants as gl

MAX_EVAL_ORDER = 30  # Mesa 22.3's value


class MapTarget(NamedTuple):
    """What a glMap target evaluates: its parameter count (1 or 2), its components, the vertex
    attribute it generates ("position", "color", "normal", "texture_coords", or "index", which is
    kept but not drawn in RGBA mode) and the control point a fresh context holds (order 1)."""

    dimensions: int
    components: int
    attribute: str
    initial: tuple[float, ...]


_VERTEX = (0.0, 0.0, 0.0, 1.0)
_TEXCOORD = (0.0, 0.0, 0.0, 1.0)


def _targets(prefix: str, dimensions: int) -> dict[int, MapTarget]:
    def target(suffix: str, components: int, attribute: str,
               initial: tuple[float, ...]) -> tuple[int, MapTarget]:
        return getattr(gl, f"GL_{prefix}_{suffix}"), MapTarget(dimensions, components, attribute, initial)

    return dict([
        target("VERTEX_3", 3, "position", _VERTEX[:3]),
        target("VERTEX_4", 4, "position", _VERTEX),
        target("INDEX", 1, "index", (1.0,)),
        target("COLOR_4", 4, "color", (1.0, 1.0, 1.0, 1.0)),
        target("NORMAL", 3, "normal", (0.0, 0.0, 1.0)),
        *(target(f"TEXTURE_COORD_{n}", n, "texture_coords", _TEXCOORD[:n]) for n in (1, 2, 3, 4)),
    ])


MAP1_TARGETS: dict[int, MapTarget] = _targets("MAP1", 1)
MAP2_TARGETS: dict[int, MapTarget] = _targets("MAP2", 2)
MAP_TARGETS: dict[int, MapTarget] = {**MAP1_TARGETS, **MAP2_TARGETS}
# The capabilities of GL_EVAL_BIT: every map's enable and GL_AUTO_NORMAL.
EVAL_CAPABILITIES = frozenset({*MAP_TARGETS, gl.GL_AUTO_NORMAL})

# Among the enabled maps of one attribute, the one GL evaluates (GL 2.1 section 5.1: VERTEX_4
# over VERTEX_3, the texture map of most components first), as Mesa's vbo_exec_eval_update.
PRIORITY: dict[str, tuple[str, ...]] = {
    "position": ("VERTEX_4", "VERTEX_3"),
    "color": ("COLOR_4",),
    "normal": ("NORMAL",),
    "texture_coords": ("TEXTURE_COORD_4", "TEXTURE_COORD_3", "TEXTURE_COORD_2", "TEXTURE_COORD_1"),
}


def priority(dimensions: int) -> dict[str, tuple[int, ...]]:
    """:data:`PRIORITY` as the targets of GL_MAP1_* (``dimensions`` 1) or GL_MAP2_* (2)."""
    return {attribute: tuple(getattr(gl, f"GL_MAP{dimensions}_{suffix}") for suffix in suffixes)
            for attribute, suffixes in PRIORITY.items()}


def _frozen_points(values: np.ndarray) -> np.ndarray:
    values = np.array(values, dtype=np.float32)
    values.flags.writeable = False
    return values


@dataclass(frozen=True)
class Map:
    """One map: ``points`` is (uorder, k) for a 1D map, (uorder, vorder, k) for a 2D map;
    ``domain`` is (u1, u2) or (u1, u2, v1, v2), float32 values as glMap received them."""

    points: np.ndarray
    domain: tuple[float, ...]

    @property
    def order(self) -> tuple[int, ...]:
        return tuple(self.points.shape[:-1])

    @staticmethod
    def make(points: np.ndarray, domain: tuple[float, ...]) -> Map:
        return Map(_frozen_points(points), domain)


def initial_map(target: MapTarget) -> Map:
    shape = (1,) * target.dimensions + (target.components,)
    return Map.make(np.reshape(target.initial, shape), (0.0, 1.0) * target.dimensions)


@dataclass(frozen=True)
class EvaluatorMaps:
    """The map of every target (not part of any attribute group: Table 6.38 lists none)."""

    maps: MappingProxyType = field(default_factory=lambda: MappingProxyType(
        {target: initial_map(spec) for target, spec in MAP_TARGETS.items()}))

    def __getitem__(self, target: int) -> Map:
        return self.maps[target]

    def with_map(self, target: int, new: Map) -> EvaluatorMaps:
        return EvaluatorMaps(MappingProxyType({**self.maps, target: new}))


@dataclass(frozen=True)
class EvalGrid:
    """glMapGrid1 / glMapGrid2 (GL_EVAL_BIT): segments and domain of each grid, as float32."""

    segments1: int = 1
    domain1: tuple[float, float] = (0.0, 1.0)
    segments2: tuple[int, int] = (1, 1)
    domain2: tuple[float, float, float, float] = (0.0, 1.0, 0.0, 1.0)

    def with_grid1(self, segments: int, u1: float, u2: float) -> EvalGrid:
        return replace(self, segments1=segments, domain1=(u1, u2))

    def with_grid2(self, segments: tuple[int, int], domain: tuple[float, float, float, float]) -> EvalGrid:
        return replace(self, segments2=segments, domain2=domain)

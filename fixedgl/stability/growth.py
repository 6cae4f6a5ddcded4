"""Error growth: how far lit colors drift from the float64 equations as the world offset, the
exponent and the normal's length grow (``python -m fixedgl stability``,
``benchmarks/error_growth.py``).

Each sweep is a list of (x, :class:`Scene`) per series; the error of one scene is the largest
RGB difference over its vertices between an implementation's (clamped) colors and the clamped
float64 equations, over the vertices where the equations are defined.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from fixedgl.stability.catalogue import CAMERAS, far_world
from fixedgl.stability.equations import clamped, equations
from fixedgl.stability.measure import PRECISIONS, light_with_fixedgl
from fixedgl.stability.scene import Light, Material, Scene

OFFSETS = tuple(10.0**k for k in range(8))
EXPONENTS = (0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 96.0, 128.0)
NORMAL_LENGTHS = tuple(10.0**k for k in (-38, -30, -20, -19, -18, -10, -1, 0, 1, 10, 18, 19, 20, 30, 38))


def _exponent_scene(exponent: float, kind: str) -> Scene:
    """64 vertices whose N.H (shininess) or spot base (spot exponent) runs over [0.9, 1]: the
    range where the power is neither 0 nor 1 for every exponent of the sweep."""
    bases = np.linspace(0.9, 1.0, 64)
    angles = np.arccos(bases)
    if kind == "shininess":  # a directional light straight above, infinite viewer: H = (0, 0, 1)
        normals = [(math.sin(a), 0.0, math.cos(a)) for a in angles]
        return Scene(name=f"shininess {exponent:g}", vertices=((0.0, 0.0, -2.0),) * len(bases),
                     normals=tuple(normals), lights=(Light(position=(0.0, 0.0, 1.0, 0.0)),),
                     material=Material(ambient=(0.2, 0.2, 0.2, 1.0), diffuse=(0.3, 0.3, 0.3, 1.0),
                                       specular=(0.6, 0.6, 0.6, 1.0), shininess=exponent),
                     model_ambient=(0.1, 0.1, 0.1, 1.0), normalize=True)
    # a spot light at the origin pointing down -z; each vertex at angle a from the axis, lit head on
    vertices = [(math.sin(a) * 2, 0.0, -math.cos(a) * 2) for a in angles]
    normals = [(-math.sin(a), 0.0, math.cos(a)) for a in angles]
    light = Light(position=(0.0, 0.0, 0.0, 1.0), spot_direction=(0.0, 0.0, -1.0), spot_cutoff=90.0,
                  spot_exponent=exponent, specular=(0.0, 0.0, 0.0, 1.0), diffuse=(0.8, 0.8, 0.8, 1.0))
    return Scene(name=f"spot exponent {exponent:g}", vertices=tuple(vertices), normals=tuple(normals),
                 lights=(light,), material=Material(diffuse=(0.9, 0.9, 0.9, 1.0)),
                 model_ambient=(0.1, 0.1, 0.1, 1.0), normalize=True)


def _normal_length_scene(length: float, mode: str) -> Scene:
    """16 unit normals scaled to ``length``: with GL_NORMALIZE the lit color must not depend on
    it; with GL_RESCALE_NORMAL the length comes from glScalef(1 / length) instead (uniform)."""
    rng = np.random.default_rng(3)
    directions = rng.normal([0.2, 0.3, 1.0], 0.3, (16, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    light = Light(ambient=(0.1, 0.1, 0.1, 1.0), diffuse=(0.7, 0.7, 0.7, 1.0), position=(0.3, 0.5, 1.0, 0.0))
    material = Material(diffuse=(0.7, 0.6, 0.5, 1.0), specular=(0.3, 0.3, 0.3, 1.0), shininess=20.0)
    if mode == "GL_NORMALIZE":
        return Scene(name=f"normal length {length:g}", vertices=((0.0, 0.0, -2.0),) * 16,
                     normals=tuple(tuple(d * length) for d in directions), lights=(light,),
                     material=material, normalize=True)
    return Scene(name=f"glScalef(1/{length:g}), GL_RESCALE_NORMAL", vertices=((0.0, 0.0, -2.0),) * 16,
                 normals=tuple(tuple(d) for d in directions), lights=(light,), material=material,
                 rescale_normal=True, draw_ops=(("scale", 1 / length, 1 / length, 1 / length),))


@dataclass(frozen=True)
class Sweep:
    """One error-growth figure: scenes per series, along ``axis``."""

    name: str
    axis: str
    log_x: bool
    series: dict[str, list[tuple[float, Scene]]]


def sweeps() -> list[Sweep]:
    return [
        Sweep("world offset", "world offset", True,
              {f"camera {camera}": [(o, far_world(o, camera)) for o in OFFSETS] for camera in CAMERAS}),
        Sweep("exponent", "exponent", False,
              {kind: [(e, _exponent_scene(e, kind)) for e in EXPONENTS]
               for kind in ("shininess", "spot exponent")}),
        Sweep("normal length", "normal length", True,
              {mode: [(n, _normal_length_scene(n, mode)) for n in NORMAL_LENGTHS]
               for mode in ("GL_NORMALIZE", "GL_RESCALE_NORMAL")}),
    ]


def scene_error(s: Scene, colors: np.ndarray) -> float:
    """The largest RGB error of ``colors`` (N, 4) against the clamped equations, over the
    vertices where the equations are defined; NaN if ``colors`` has a NaN there."""
    reference = clamped(equations(s))
    defined = ~np.isnan(reference[:, :3]).any(axis=1)
    difference = np.abs(np.asarray(colors)[defined, :3] - reference[defined, :3])
    return float(np.max(difference, initial=0.0)) if not np.isnan(difference).any() else math.nan


Errors = dict[str, dict[str, list[float]]]  # series -> implementation -> error per x


def fixedgl_errors(sweep: Sweep) -> Errors:
    """Per series, fixedgl's error at both precisions."""
    errors: Errors = {}
    for series, points in sweep.series.items():
        lit = [light_with_fixedgl(s) for _, s in points]
        errors[series] = {f"fixedgl {p}": [scene_error(s, colors[p]) for (_, s), colors in zip(points, lit)]
                          for p in PRECISIONS}
    return errors


def format_number(x: float) -> str:
    """An error as a table shows it: two digits, exponents without padding (1.1e-16)."""
    if math.isnan(x):
        return "NaN"
    return "0" if x == 0 else _compact(f"{x:.2g}")


def _compact(text: str) -> str:
    return text.replace("e+0", "e").replace("e+", "e").replace("e-0", "e-")


def markdown_table(sweep: Sweep, errors: Errors, implementations: Sequence[str]) -> str:
    """One row per x, one column per (series, implementation)."""
    columns = [(series, impl) for series in sweep.series for impl in implementations
               if impl in errors[series]]
    head = [sweep.axis] + [f"{series}: {impl}" for series, impl in columns]
    xs = [x for x, _ in next(iter(sweep.series.values()))]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for k, x in enumerate(xs):
        cells = [_compact(f"{x:g}")] + [format_number(errors[series][impl][k]) for series, impl in columns]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def report(extra: Callable[[Sweep], Errors] | None = None) -> str:
    """The markdown tables of every sweep for fixedgl (plus ``extra``'s implementations)."""
    parts = []
    for sweep in sweeps():
        errors = fixedgl_errors(sweep)
        if extra is not None:
            for series, more in extra(sweep).items():
                errors[series].update(more)
        implementations = sorted({impl for e in errors.values() for impl in e})
        parts.append(f"### Error against {sweep.name}\n\n{markdown_table(sweep, errors, implementations)}\n")
    return "\n".join(parts)

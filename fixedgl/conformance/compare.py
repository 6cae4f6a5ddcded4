"""Per-vertex lit colors of Mesa against fixedgl: the comparison and its statistics.

- Colors are compared per vertex as the largest RGBA difference, tolerance 2e-5 (Mesa's float32
  pow errs by up to ~1.6e-5 at large exponents).
- Vertices within 1e-4 (float64) of a discontinuity of the lit color are excluded and counted:
  N.L = 0 for any light (the specular gate), the spot cone's edge, and N.H = 0 when
  0 < shininess < 1 (an unbounded slope).
- Known Mesa bug A (shininess 0 with an attenuated or spot light: specular att*NL^NL), bug B
  (two-sided lighting with color material on the back face: the back color's G, B, A stale) and
  divergence C (two-sided, exactly one of the two shininesses 0: that face's specular 0 where
  N.H <= 0): those states are compared against fixedgl float64 instead of Mesa and counted.
- GL_TRIANGLES states: each vertex is compared with fixedgl's front or back color, chosen by the
  winding (float64) of its triangle in Mesa's window coordinates (counter-clockwise: front);
  vertices of triangles with near-zero area (sine of the angle at the first vertex below 1e-3)
  are excluded and counted ("triangle_area").

:func:`compare` builds a :class:`Comparison` from states and the Mesa worker's output;
:func:`feature_rows` breaks it down per feature of the state; :func:`format_table` prints that as
text or Markdown.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fixedgl.conformance.states import (
    COLOR_MATERIAL_MODES,
    apply_state,
    discontinuity_margins,
    mesa_bug_a_applies,
    mesa_bug_b_applies,
    mesa_bug_c_applies,
)

TOLERANCE = 2e-5
MARGIN = 1e-4
MIN_TRIANGLE_SINE = 1e-3
PRECISIONS = ("float32", "float64")


def light_with_fixedgl(state: dict[str, Any], front: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """The (N, 4) primary colors fixedgl gives ``state``, per precision, in a fresh context: under
    two-sided lighting the back color where ``front`` (N,) bool is False."""
    import fixedgl
    import fixedgl.GL as fgl

    previous = fixedgl.current_context()
    fixedgl.make_current(fixedgl.Context())
    try:
        apply_state(fgl, state)
        colors = {}
        for p in PRECISIONS:
            lit = fixedgl.light(state["vertices"], state["normals"], state["colors"], precision=p)
            primary = np.asarray(lit.primary, dtype=np.float64)
            if front is not None and state["light_model"]["two_side"]:
                if lit.back_primary is None:
                    raise AssertionError("two-sided lighting on, but fixedgl gave no back color")
                primary = np.where(np.asarray(front)[:, None], primary,
                                   np.asarray(lit.back_primary, dtype=np.float64))
            colors[p] = primary
        return colors
    finally:
        fixedgl.make_current(None if previous is fixedgl.default_context() else previous)


@dataclass
class Comparison:
    """Everything the statistics look at, one row per vertex of every state."""

    states: list[dict[str, Any]]
    mesa_output: dict[str, Any]
    mesa: np.ndarray  # (S, N, 4)
    fixed: dict[str, np.ndarray]  # precision -> (S, N, 4)
    excluded: np.ndarray  # (S, N) bool: near a discontinuity, or in a near-degenerate triangle
    bug_a: np.ndarray  # (S,) bool: the state is under known Mesa bug A
    bug_b: np.ndarray  # (S,) bool: the state is under known Mesa bug B
    bug_c: np.ndarray  # (S,) bool: the state is under known Mesa divergence C
    front: np.ndarray  # (S, N) bool: compared with fixedgl's front color (False: back)
    exclusion_kinds: Counter = field(default_factory=Counter)  # which discontinuity excluded them

    def error(self, precision: str, against: str = "mesa") -> np.ndarray:
        """(S, N) largest RGBA difference of fixedgl ``precision`` from Mesa or fixedgl float64."""
        reference = self.mesa if against == "mesa" else self.fixed["float64"]
        return np.max(np.abs(self.fixed[precision] - reference), axis=-1)

    @property
    def known_divergence(self) -> np.ndarray:
        """(S,) bool: the state is under known Mesa bug A, B or C."""
        return self.bug_a | self.bug_b | self.bug_c

    @property
    def versus_mesa(self) -> np.ndarray:
        """(S, N) bool: compared with Mesa (not excluded, not in a known-divergence state)."""
        return ~self.excluded & ~self.known_divergence[:, None]

    @property
    def versus_float64(self) -> np.ndarray:
        """(S, N) bool: known divergence A, B or C vertices, compared with fixedgl float64 instead."""
        return ~self.excluded & self.known_divergence[:, None]


def mesa_colors(output: dict[str, Any]) -> np.ndarray:
    """(S, N, 4) primary colors from the worker's output; RuntimeError if Mesa failed on a state."""
    errors = [(i, r["error"]) for i, r in enumerate(output["results"]) if r["error"]]
    if errors:
        raise RuntimeError(f"Mesa failed on {len(errors)} states, first: {errors[0]}")
    return np.array([r["primary"] for r in output["results"]], dtype=np.float64)


def facing(state: dict[str, Any], window: Any) -> tuple[np.ndarray, np.ndarray]:
    """Per vertex (N,) whether it is lit as a front face, and whether its triangle is too close to
    degenerate for its winding to be sure; from ``window`` (N, 3), Mesa's window coordinates, in
    float64. Points are front faces. A vertex counts in the first triangle that holds it (as the
    worker reads it)."""
    count = len(state["vertices"])
    front, degenerate = np.ones(count, dtype=bool), np.zeros(count, dtype=bool)
    if state.get("primitive") != "GL_TRIANGLES":
        return front, degenerate
    xy = np.asarray(window, dtype=np.float64)[:, :2]
    seen = np.zeros(count, dtype=bool)
    for a, b, c in state["triangles"]:
        e1, e2 = xy[b] - xy[a], xy[c] - xy[a]
        cross = e1[0] * e2[1] - e1[1] * e2[0]
        lengths = np.linalg.norm(e1) * np.linalg.norm(e2)
        for i in (a, b, c):
            if not seen[i]:
                seen[i] = True
                front[i] = cross > 0  # GL_CCW is the front face
                degenerate[i] = not lengths > 0 or abs(cross) < MIN_TRIANGLE_SINE * lengths
    return front, degenerate


def compare(states: list[dict[str, Any]], mesa_output: dict[str, Any]) -> Comparison:
    """Light ``states`` with fixedgl at both precisions and line them up with Mesa's colors."""
    mesa = mesa_colors(mesa_output)
    faces = [facing(s, r["window"]) for s, r in zip(states, mesa_output["results"], strict=True)]
    lit = [light_with_fixedgl(s, f[0]) for s, f in zip(states, faces, strict=True)]
    fixed = {p: np.array([x[p] for x in lit]).reshape(mesa.shape) for p in PRECISIONS}
    kinds: Counter = Counter()
    excluded = np.zeros(mesa.shape[:2], dtype=bool)
    front = np.array([f[0] for f in faces], dtype=bool).reshape(mesa.shape[:2])
    for i, state in enumerate(states):
        margins = discontinuity_margins(state)
        margins["triangle_area"] = np.where(faces[i][1], 0.0, np.inf)
        for kind, margin in margins.items():
            near = margin < MARGIN
            kinds[kind] += int(np.count_nonzero(near & ~excluded[i]))  # first kind that excludes
            excluded[i] |= near
    bug_a = np.array([mesa_bug_a_applies(s) for s in states], dtype=bool)
    bug_b = np.array([mesa_bug_b_applies(s) for s in states], dtype=bool)
    bug_c = np.array([mesa_bug_c_applies(s) for s in states], dtype=bool)
    return Comparison(states, mesa_output, mesa, fixed, excluded, bug_a, bug_b, bug_c, front, kinds)


def concatenate(parts: list[Comparison]) -> Comparison:
    """One comparison of the states of ``parts``, in order (for runs done in batches)."""
    kinds: Counter = Counter()
    for part in parts:
        kinds.update(part.exclusion_kinds)
    first = parts[0].mesa_output
    output = {key: first.get(key) for key in ("route", "renderer", "version")}
    output["results"] = [r for part in parts for r in part.mesa_output["results"]]
    return Comparison([s for part in parts for s in part.states], output,
                      np.concatenate([part.mesa for part in parts]),
                      {p: np.concatenate([part.fixed[p] for part in parts]) for p in PRECISIONS},
                      np.concatenate([part.excluded for part in parts]),
                      np.concatenate([part.bug_a for part in parts]),
                      np.concatenate([part.bug_b for part in parts]),
                      np.concatenate([part.bug_c for part in parts]),
                      np.concatenate([part.front for part in parts]), kinds)


# --- per feature ---------------------------------------------------------------------------------

def is_rigid(column_major: list[float]) -> bool:
    m = np.asarray(column_major).reshape(4, 4).T[:3, :3]
    return bool(np.allclose(m @ m.T, np.eye(3), atol=1e-5))


def is_uniform_scale(column_major: list[float]) -> bool:
    m = np.asarray(column_major).reshape(4, 4).T[:3, :3]
    gram = m @ m.T
    return bool(np.allclose(gram, np.eye(3) * gram[0, 0], rtol=1e-5, atol=1e-6))


def _lights(predicate: Callable[[dict[str, Any]], bool]) -> Callable[[dict[str, Any]], bool]:
    return lambda s: any(predicate(light) for light in s["lights"])


def _positional(light: dict[str, Any]) -> bool:
    return light["position"][3] != 0


def _color_material(mode: str) -> Callable[[dict[str, Any]], bool]:
    return lambda s: s["color_material"] is not None and s["color_material"]["mode"] == mode


# (row name, whether a state has the feature). A state counts in every row it matches; "has a
# ... light" rows look at the enabled lights. Rows no random state reaches are shown as "n/a".
FEATURES: list[tuple[str, Callable[[dict[str, Any]], bool]]] = [
    ("all states", lambda s: True),
    ("1 light", lambda s: len(s["lights"]) == 1),
    ("2-4 lights", lambda s: 2 <= len(s["lights"]) <= 4),
    ("5-8 lights", lambda s: len(s["lights"]) >= 5),
    ("directional light", _lights(lambda light: not _positional(light))),
    ("positional light", _lights(_positional)),
    ("positional, w != 1", _lights(lambda light: _positional(light) and light["position"][3] != 1)),
    ("spot light", _lights(lambda light: light["spot_cutoff"] != 180)),
    ("spot cutoff 90", _lights(lambda light: light["spot_cutoff"] == 90)),
    ("attenuated light", _lights(lambda light: _positional(light)
                                 and list(light["attenuation"]) != [1.0, 0.0, 0.0])),
    ("local viewer", lambda s: s["light_model"]["local_viewer"]),
    ("infinite viewer", lambda s: not s["light_model"]["local_viewer"]),
    ("two-sided", lambda s: s["light_model"]["two_side"]),
    ("two-sided, back material", lambda s: s["light_model"]["two_side"]
     and s.get("back_material") is not None),
    ("triangles", lambda s: s.get("primitive") == "GL_TRIANGLES"),
    ("separate specular", lambda s: s["light_model"]["color_control"] == "GL_SEPARATE_SPECULAR_COLOR"),
    ("shininess 0", lambda s: s["material"]["shininess"] == 0),
    ("0 < shininess < 1", lambda s: 0 < s["material"]["shininess"] < 1),
    ("shininess >= 1", lambda s: s["material"]["shininess"] >= 1),
    ("color material off", lambda s: s["color_material"] is None),
    *((f"color material {mode[3:].lower()}", _color_material(mode)) for mode in COLOR_MATERIAL_MODES),
    ("normalize on", lambda s: s["normalize"]),
    ("normalize off", lambda s: not s["normalize"]),
    ("rescale normal", lambda s: not s["normalize"] and bool(s.get("rescale_normal"))),
    ("rigid draw modelview", lambda s: is_rigid(s["draw_modelview"])),
    ("uniformly scaled draw modelview", lambda s: not is_rigid(s["draw_modelview"])
     and is_uniform_scale(s["draw_modelview"])),
    ("non-uniform scale", lambda s: not is_uniform_scale(s["draw_modelview"])
     or not is_uniform_scale(s["light_modelview"])),
]

COLUMNS = ("feature", "states", "vertices", "excluded", "f32 worst", "f32 median", "f32 within",
           "f64 worst", "f64 median", "f64 within", "bug A states", "bug B states",
           "bug C states")


def _statistics(error: np.ndarray) -> tuple[float, float, float]:
    if error.size == 0:
        return float("nan"), float("nan"), float("nan")
    return float(error.max()), float(np.median(error)), float(np.mean(error <= TOLERANCE))


def feature_rows(comparison: Comparison) -> list[dict[str, Any]]:
    """Per feature: states tried, vertices compared with Mesa, vertices excluded (near a
    discontinuity), per precision worst / median error and the share within 2e-5, and the states
    under known Mesa bugs A, B and C (compared with fixedgl float64 instead, not counted in
    "vertices"). A state under both counts in both columns."""
    rows = []
    versus_mesa = comparison.versus_mesa
    errors = {p: comparison.error(p) for p in PRECISIONS}
    for name, predicate in FEATURES:
        selected = np.array([predicate(s) for s in comparison.states], dtype=bool)
        mask = versus_mesa & selected[:, None]
        row: dict[str, Any] = {"feature": name, "states": int(selected.sum()), "vertices": int(mask.sum()),
                               "excluded": int((comparison.excluded & selected[:, None]).sum()),
                               "bug A states": int((comparison.bug_a & selected).sum()),
                               "bug B states": int((comparison.bug_b & selected).sum()),
                               "bug C states": int((comparison.bug_c & selected).sum())}
        for precision in PRECISIONS:
            worst, median, within = _statistics(errors[precision][mask])
            tag = precision[-2:]
            row[f"f{tag} worst"], row[f"f{tag} median"], row[f"f{tag} within"] = worst, median, within
        rows.append(row)
    return rows


def divergence_summary(comparison: Comparison, bug: str = "A") -> dict[str, Any]:
    """Known divergence ``bug`` ("A", "B" or "C"): the states and vertices under it, how far Mesa
    departs there, and how close fixedgl float32 is to float64 on them."""
    states = {"A": comparison.bug_a, "B": comparison.bug_b, "C": comparison.bug_c}[bug]
    mask = ~comparison.excluded & states[:, None]
    mesa_error = comparison.error("float64")[mask]
    error32 = comparison.error("float32", against="float64")[mask]
    return {"states": int(states.sum()), "vertices": int(mask.sum()),
            "mesa departs": int(np.sum(mesa_error > TOLERANCE)),
            "mesa worst": float(mesa_error.max()) if mesa_error.size else 0.0,
            "float32 vs float64 worst": float(error32.max()) if error32.size else 0.0}


def divergence_a_summary(comparison: Comparison) -> dict[str, Any]:
    return divergence_summary(comparison, "A")


def _cell(row: dict[str, Any], column: str) -> str:
    value = row[column]
    if column == "feature":
        return value
    if row["states"] == 0 and column != "states":
        return "n/a"
    if isinstance(value, int):
        return str(value)
    if value != value:  # NaN: no vertex compared
        return "-"
    if column.endswith("within"):
        return f"{value:.4%}"
    return f"{value:.2g}"


def format_table(rows: list[dict[str, Any]], markdown: bool = False) -> str:
    cells = [[_cell(row, c) for c in COLUMNS] for row in rows]
    if markdown:
        rule = "|" + "|".join(["---"] + ["---:"] * (len(COLUMNS) - 1)) + "|"
        lines = ["| " + " | ".join(COLUMNS) + " |", rule]
        lines += ["| " + " | ".join(r) + " |" for r in cells]
        return "\n".join(lines)
    widths = [max(len(c), *(len(r[i]) for r in cells)) for i, c in enumerate(COLUMNS)]
    def line(values: list[str]) -> str:
        return "  ".join(v.ljust(w) if i == 0 else v.rjust(w) for i, (v, w) in enumerate(zip(values, widths)))
    return "\n".join([line(list(COLUMNS)), line(["-" * w for w in widths]), *(line(r) for r in cells)])

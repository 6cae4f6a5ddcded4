"""Differential fuzzing with hypothesis: lighting states drawn by a strategy (the same JSON states as
:func:`fixedgl.conformance.states.random_state`, so failures shrink), each lit by Mesa and by
fixedgl and compared per vertex as in the conformance table (tolerance 2e-5; vertices near a
discontinuity or in a near-degenerate triangle excluded; states under known Mesa divergences A,
B, C compared with fixedgl float64 instead).

A handful of examples per run (``FIXEDGL_FUZZ_EXAMPLES``, default 25): each costs a Mesa
subprocess. A shrunk failure goes into ``REGRESSIONS`` below as an explicit example.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from fixedgl.conformance.compare import PRECISIONS, TOLERANCE, compare
from fixedgl.conformance.states import (
    COLOR_MATERIAL_FACES,
    COLOR_MATERIAL_MODES,
    MAX_LIGHTS,
    alternate_windings,
    eye_space,
    f32,
    triangle_list,
)

from .test_lit_colors import mesa_results

N_VERTICES = 6
EXAMPLES = int(os.environ.get("FIXEDGL_FUZZ_EXAMPLES", "25"))
MIN_LIGHT_DISTANCE = 0.25  # a light on a vertex is a documented edge case, not a conformance one

COLOR_CONTROLS = ("GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR")
unit = st.floats(0.0, 1.0, allow_nan=False)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _color(draw: st.DrawFn, scale: float = 1.0) -> list[float]:
    rgba = [draw(unit) for _ in range(4)]
    return f32([c * scale for c in rgba[:3]] + rgba[3:])


def _vector(draw: st.DrawFn, low: float = -1.0, high: float = 1.0, min_norm: float = 0.1) -> np.ndarray:
    v = np.array([draw(st.floats(low, high, allow_nan=False)) for _ in range(3)])
    assume(np.linalg.norm(v) >= min_norm)
    return v


def _rotation(draw: st.DrawFn) -> np.ndarray:
    q = np.array([draw(st.floats(-1.0, 1.0, allow_nan=False)) for _ in range(4)])
    assume(np.linalg.norm(q) >= 0.1)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def _modelview(draw: st.DrawFn, kinds: tuple[str, ...], scales: tuple[float, float]) -> list[float]:
    kind = draw(st.sampled_from(kinds))
    scale = st.floats(*scales, allow_nan=False)
    m = np.eye(4)
    m[:3, :3] = _rotation(draw)
    if kind == "uniform":
        m[:3, :3] *= draw(scale)
    elif kind == "non-uniform":
        m[:3, :3] = m[:3, :3] @ np.diag([draw(scale) for _ in range(3)]) @ _rotation(draw)
    m[:3, 3] = [draw(st.floats(-3.0, 3.0, allow_nan=False)) for _ in range(3)]
    return f32(m.T.reshape(-1))


def _light(draw: st.DrawFn, index: int, brightness: float) -> dict[str, Any]:
    if draw(st.booleans()):
        position = [*(_vector(draw) * draw(st.floats(0.3, 3.0))), 0.0]
    else:
        w = draw(st.one_of(st.just(1.0), st.floats(0.5, 2.0)))
        position = [*(_vector(draw, -5.0, 5.0, 0.0) * w), w]
    cutoff = draw(st.one_of(st.just(180.0), st.just(90.0), st.floats(0.0, 90.0)))
    attenuation = draw(st.one_of(st.just([1.0, 0.0, 0.0]),
                                 st.tuples(st.floats(0.05, 2.0), st.floats(0.0, 1.0), st.floats(0.0, 0.5))))
    return {
        "index": index,
        "ambient": _color(draw, brightness), "diffuse": _color(draw, brightness),
        "specular": _color(draw, brightness),
        "position": f32(position),
        "spot_direction": f32(_vector(draw) * draw(st.floats(0.2, 4.0))),
        "spot_exponent": f32(draw(st.floats(0.0, 128.0))),
        "spot_cutoff": f32(cutoff),
        "attenuation": f32(list(attenuation)),
    }


def _material(draw: st.DrawFn) -> dict[str, Any]:
    shininess = draw(st.one_of(st.just(0.0), st.floats(0.0, 2.0), st.floats(0.0, 128.0)))
    return {"ambient": _color(draw), "diffuse": _color(draw), "specular": _color(draw),
            "emission": _color(draw, 0.3), "shininess": f32(shininess)}


@st.composite
def lighting_states(draw: st.DrawFn, n_vertices: int = N_VERTICES) -> dict[str, Any]:
    """A lighting state in the JSON form of :mod:`fixedgl.conformance.states`, drawn so that it
    shrinks: fewer lights, zero parameters, rigid matrices, points instead of triangles."""
    indices = sorted(draw(st.lists(st.integers(0, MAX_LIGHTS - 1), min_size=1, max_size=MAX_LIGHTS,
                                   unique=True)))
    brightness = 1.0 / len(indices) if draw(st.booleans()) else 1.0
    normal_mode = draw(st.sampled_from(("normalize", "off", "rescale")))
    light_modelview = _modelview(draw, ("rigid", "uniform", "non-uniform"), (0.5, 2.0))
    if normal_mode == "normalize":
        draw_modelview = _modelview(draw, ("rigid", "uniform", "non-uniform"), (0.5, 2.0))
        normals = [_vector(draw) * draw(st.floats(0.2, 5.0)) for _ in range(n_vertices)]
    else:  # unit normals under a rigid or uniformly scaled draw modelview (see random_state)
        scales = (0.7, 2.0) if normal_mode == "off" else (0.5, 2.0)
        draw_modelview = _modelview(draw, ("rigid", "uniform"), scales)
        normals = [_unit(_vector(draw)) for _ in range(n_vertices)]
    two_side = draw(st.booleans())
    triangles = two_side or draw(st.booleans())
    tracking = draw(st.one_of(st.none(), st.fixed_dictionaries({
        "face": st.sampled_from(COLOR_MATERIAL_FACES), "mode": st.sampled_from(COLOR_MATERIAL_MODES)})))
    state = {
        "lights": [_light(draw, i, brightness) for i in indices],
        "light_model": {"ambient": _color(draw, 0.5), "local_viewer": draw(st.booleans()),
                        "two_side": two_side, "color_control": draw(st.sampled_from(COLOR_CONTROLS))},
        "material": _material(draw),
        "back_material": _material(draw) if two_side and draw(st.booleans()) else None,
        "color_material": tracking,
        "normalize": normal_mode == "normalize",
        "rescale_normal": normal_mode == "rescale",
        "light_modelview": light_modelview,
        "draw_modelview": draw_modelview,
        "vertices": f32([[draw(st.floats(-2.0, 2.0)) for _ in range(3)] for _ in range(n_vertices)]),
        "normals": f32(normals),
        "colors": f32([[draw(unit) for _ in range(4)] for _ in range(n_vertices)]),
        "primitive": "GL_TRIANGLES" if triangles else "GL_POINTS",
    }
    eye = eye_space(state)
    for light in eye["lights"]:
        if light["position"][3] != 0:
            offset = eye["vertices"] - light["position"][:3] / light["position"][3]
            assume(np.linalg.norm(offset, axis=1).min() >= MIN_LIGHT_DISTANCE)
    if triangles:  # alternate the windings, whatever hypothesis drew (as random_state does)
        state["triangles"] = alternate_windings(triangle_list(n_vertices), eye["vertices"])
    return state


# Shrunk failures found by this test, kept as explicit examples: fuzz_regressions.json, a list of
# {"found", "diagnosis", "state"}.
REGRESSIONS: list[dict[str, Any]] = [
    entry["state"] for entry in json.loads(Path(__file__).with_name("fuzz_regressions.json").read_text())]


def _check(state: dict[str, Any]) -> None:
    comparison = compare([state], mesa_results([state], route=None))
    for precision in PRECISIONS:
        if comparison.known_divergence[0]:
            error = comparison.error(precision, against="float64")[~comparison.excluded]
        else:
            error = comparison.error(precision)[comparison.versus_mesa]
        assert np.all(error <= TOLERANCE), (precision, error.tolist(), comparison.mesa[0].tolist(),
                                            comparison.fixed[precision][0].tolist())


def test_regressions_are_known_divergences() -> None:
    """Each shrunk failure so far is a named divergence now (compared with float64)."""
    from fixedgl.conformance.states import mesa_bug_c_applies

    assert all(mesa_bug_c_applies(state) for state in REGRESSIONS)


def _with_examples(test: Any) -> Any:
    for state in REGRESSIONS:
        test = example(state)(test)
    return test


@settings(max_examples=EXAMPLES, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                 HealthCheck.data_too_large])
@_with_examples
@given(lighting_states())
def test_fixedgl_matches_mesa_on_hypothesis_states(state: dict[str, Any]) -> None:
    _check(state)

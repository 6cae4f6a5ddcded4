"""Per-vertex lit colors, real Mesa 22.3 (GL feedback) against fixedgl, for random states.

The harness is :mod:`fixedgl.conformance`: Mesa lights the states in subprocesses
(``fixedgl.conformance.mesa.run_mesa``); fixedgl lights the same states, applied by the same
function (``fixedgl.conformance.states.apply_state``), with ``fixedgl.light`` at both precisions;
``fixedgl.conformance.compare`` lines them up:

- Colors are compared per vertex as the largest RGBA difference, tolerance 2e-5 (Mesa's float32
  pow errs by up to ~1.6e-5 at large exponents).
- Vertices within 1e-4 (float64) of a discontinuity of the lit color are excluded and counted:
  N.L = 0 for any light (the specular gate), the spot cone's edge, and N.H = 0 when
  0 < shininess < 1 (an unbounded slope).
- Known Mesa bug A (shininess 0 with an attenuated or spot light: specular att*NL^NL): those
  states are compared against fixedgl float64 instead of Mesa, counted as "known divergence A",
  and ``test_mesa_bug_a`` shows Mesa's value departs from the specification while fixedgl's does not.

Run with ``-s`` to see the figures. ``FIXEDGL_COMPAT_LIGHTING_STATES`` changes the number of states
(default 500, 16 vertices each); ``FIXEDGL_MESA_ROUTE`` the route to Mesa (osmesa, egl, auto).
"""

from __future__ import annotations

import json
import os
from collections import Counter
from typing import Any

import numpy as np
import pytest

from fixedgl.conformance.compare import (
    MARGIN,
    PRECISIONS,
    TOLERANCE,
    Comparison,
    compare,
    feature_rows,
    light_with_fixedgl,
)
from fixedgl.conformance.mesa import MesaUnavailable, run_mesa
from fixedgl.conformance.states import (
    ORTHO_EXTENT,
    eye_space,
    f32,
    mesa_bug_a_applies,
    random_states,
    tracked_front_terms,
    vertex_to_light,
)
from fixedgl.conformance.worker import SIZE as VIEWPORT

SEED = 2236
N_STATES = int(os.environ.get("FIXEDGL_COMPAT_LIGHTING_STATES", "500"))
N_VERTICES = 16
HARD_LIMIT = 1e-3
REQUIRED_SHARE = 0.999


def mesa_results(states: list[dict[str, Any]], route: str | None = None) -> dict[str, Any]:
    """Mesa's output; without a working route to Mesa this fails (CI installs it: compat tests
    never skip)."""
    try:
        return run_mesa(states, route=route)
    except MesaUnavailable as exc:
        pytest.fail(f"Mesa is not usable here (apt-get install -y libosmesa6, or Mesa's EGL): {exc}")


@pytest.fixture(scope="module")
def comparison() -> Comparison:
    states = random_states(SEED, N_STATES, N_VERTICES)
    return compare(states, mesa_results(states))


def _worst(comparison: Comparison, precision: str, mask: np.ndarray, against: str = "mesa") -> str:
    """A description of the worst vertex under ``mask``: enough to reproduce it."""
    error = np.where(mask, comparison.error(precision, against), -1.0)
    s, v = np.unravel_index(np.argmax(error), error.shape)
    state = comparison.states[s]
    one_vertex = dict(state, **{k: [state[k][v]] for k in ("vertices", "normals", "colors")})
    return (f"state {s} vertex {v}: error {error[s, v]:.3g}\n"
            f"  Mesa            {comparison.mesa[s, v].tolist()}\n"
            f"  fixedgl float64 {comparison.fixed['float64'][s, v].tolist()}\n"
            f"  fixedgl float32 {comparison.fixed['float32'][s, v].tolist()}\n"
            f"  state (this vertex only): {json.dumps(one_vertex)}")


# --- the harness itself ----------------------------------------------------------------------

def test_feedback_returns_every_point_in_order(comparison: Comparison) -> None:
    """Each state gives one feedback point per vertex, at the expected window position (so the
    colors line up with the vertices), and Mesa is the expected one."""
    assert "llvmpipe" in comparison.mesa_output["renderer"]
    assert "Mesa" in comparison.mesa_output["version"]
    for state, result in zip(comparison.states, comparison.mesa_output["results"], strict=True):
        eye = eye_space(state)["vertices"]
        ndc = eye * np.array([1.0, 1.0, -1.0]) / ORTHO_EXTENT
        expected = np.column_stack([(ndc[:, :2] + 1) * VIEWPORT / 2, (ndc[:, 2] + 1) / 2])
        np.testing.assert_allclose(np.array(result["window"]), expected, atol=1e-4)


def _inside_spot_cones(state: dict[str, Any]) -> tuple[int, int]:
    """(vertex-light pairs inside a spot light's cone, vertex-light pairs of spot lights)."""
    eye = eye_space(state)
    inside = pairs = 0
    for light, eye_light in zip(state["lights"], eye["lights"], strict=True):
        if light["spot_cutoff"] != 180.0:
            vp, _ = vertex_to_light(eye["vertices"], eye_light["position"])
            cosine = -vp @ eye_light["spot_direction"]
            inside += int(np.sum(cosine >= np.cos(np.radians(light["spot_cutoff"]))))
            pairs += len(vp)
    return inside, pairs


# Rows of the conformance table the random states do not generate (yet): named, not hidden.
NOT_GENERATED = {"two-sided", "normalize off", "non-uniform scale"}


def test_random_states_cover_the_features(comparison: Comparison) -> None:
    """The seeded states exercise every feature the comparison claims to cover: every row of the
    conformance table but the ones named in NOT_GENERATED, each light count, color material on
    with the front face untracked, and spot cones that cover a fair share of the vertices."""
    states = comparison.states
    rows = {row["feature"]: row["states"] for row in feature_rows(comparison)}
    features = Counter({name: count for name, count in rows.items()})
    for s in states:
        features[f"{len(s['lights'])} lights"] += 1
        features["color material on, front untracked"] += s["color_material"] is not None \
            and not tracked_front_terms(s)
        inside, pairs = _inside_spot_cones(s)
        features["vertex-spot pairs"] += pairs
        features["vertex-spot pairs inside the cone"] += inside
    print(f"\n[lit colors] coverage over {len(states)} states: {dict(sorted(features.items()))}")
    required = [name for name in rows if name not in NOT_GENERATED] + [
        "color material on, front untracked", *(f"{n} lights" for n in range(1, 9))]
    missing = [name for name in required if features[name] == 0]
    assert not missing, f"the random states never exercise: {missing}"
    assert all(rows[name] == 0 for name in NOT_GENERATED), "a feature in NOT_GENERATED is generated now"
    assert features["vertex-spot pairs inside the cone"] >= 0.2 * features["vertex-spot pairs"]


def test_few_vertices_are_excluded(comparison: Comparison) -> None:
    """The discontinuity margin must not hide a meaningful part of the comparison; and the
    comparison must not be mostly clamped channels."""
    total = comparison.excluded.size
    excluded = int(comparison.excluded.sum())
    compared = comparison.mesa[comparison.versus_mesa]
    inside = float(np.mean((compared > 0) & (compared < 1)))
    print(f"\n[lit colors] excluded {excluded} of {total} vertices within {MARGIN:g} of a discontinuity "
          f"({dict(comparison.exclusion_kinds)}); {inside:.1%} of compared channels strictly inside (0, 1)")
    assert excluded <= 0.05 * total
    assert inside >= 0.5


# --- fixedgl against Mesa ----------------------------------------------------------------------

@pytest.mark.parametrize("precision", PRECISIONS)
def test_fixedgl_matches_mesa(comparison: Comparison, precision: str) -> None:
    mask = comparison.versus_mesa
    error = comparison.error(precision)[mask]
    share = float(np.mean(error <= TOLERANCE))
    print(f"\n[lit colors] fixedgl {precision} vs Mesa: {error.size} vertices compared "
          f"({len(comparison.states)} states x {N_VERTICES}), {int(comparison.excluded.sum())} excluded, "
          f"{int(comparison.versus_float64.sum())} known divergence A; worst {error.max():.3g}, "
          f"median {np.median(error):.3g}, 99.9th percentile {np.quantile(error, 0.999):.3g}, "
          f"within {TOLERANCE:g}: {share:.4%}")
    assert error.size > 0.5 * comparison.excluded.size
    assert share >= REQUIRED_SHARE, _worst(comparison, precision, mask)
    assert error.max() <= HARD_LIMIT, _worst(comparison, precision, mask)


def test_known_divergence_a_states_match_fixedgl_float64(comparison: Comparison) -> None:
    """States under Mesa bug A are compared with fixedgl float64; Mesa's departure is counted."""
    mask = comparison.versus_float64
    states = int(comparison.bug_a.sum())
    error32 = comparison.error("float32", against="float64")[mask]
    mesa_off = comparison.error("float64")[mask] > TOLERANCE
    print(f"\n[lit colors] known divergence A: {states} states, {int(mask.sum())} vertices compared with "
          f"fixedgl float64; Mesa departs by > {TOLERANCE:g} on {int(mesa_off.sum())} of them "
          f"(worst {comparison.error('float64')[mask].max():.3g}); "
          f"fixedgl float32 vs float64 worst {error32.max() if error32.size else 0:.3g}")
    assert states > 0, "no random state hits Mesa bug A: the seed no longer exercises it"
    assert np.all(error32 <= TOLERANCE), _worst(comparison, "float32", mask, against="float64")


def test_fixedgl_float32_matches_float64(comparison: Comparison) -> None:
    error = comparison.error("float32", against="float64")
    compared = error[~comparison.excluded]
    print(f"\n[lit colors] fixedgl float32 vs float64: worst {compared.max():.3g} over {compared.size} "
          f"compared vertices (median {np.median(compared):.3g}); worst {error.max():.3g} over all "
          f"{error.size} vertices, excluded ones included")
    assert compared.max() <= TOLERANCE, _worst(comparison, "float32", ~comparison.excluded, against="float64")


# --- Mesa bug A, shown on purpose ------------------------------------------------------------

IDENTITY = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]
BUG_A_N_DOT_L = np.array([0.05, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95])


def _specular_only_state(position: list[float], attenuation: list[float], cutoff: float) -> dict[str, Any]:
    """One light, nothing but specular (light and material white), shininess 0, one vertex at the
    origin per N.L value; the light is straight above (+z), so -VP is the spot axis (0, 0, -1)."""
    count = len(BUG_A_N_DOT_L)
    normals = np.column_stack([np.sqrt(1 - BUG_A_N_DOT_L**2), np.zeros(count), BUG_A_N_DOT_L])
    black = [0.0, 0.0, 0.0, 1.0]
    return {
        "lights": [{"index": 0, "ambient": black, "diffuse": black, "specular": [1.0, 1.0, 1.0, 1.0],
                    "position": f32(position), "spot_direction": [0.0, 0.0, -1.0], "spot_exponent": 0.0,
                    "spot_cutoff": cutoff, "attenuation": f32(attenuation)}],
        "light_model": {"ambient": black, "local_viewer": False, "two_side": False,
                        "color_control": "GL_SINGLE_COLOR"},
        "material": {"ambient": black, "diffuse": black, "specular": [1.0, 1.0, 1.0, 1.0],
                     "emission": black, "shininess": 0.0},
        "color_material": None, "normalize": True,
        "light_modelview": IDENTITY, "draw_modelview": IDENTITY,
        "vertices": [[0.0, 0.0, 0.0]] * count, "normals": f32(normals),
        "colors": [[1.0, 1.0, 1.0, 1.0]] * count,
    }


BUG_A_CASES = {
    # name: (state, att * spot per the specification, whether bug A applies)
    "attenuated positional": (_specular_only_state([0, 0, 2, 1], [1, 0.5, 0], 180.0), 0.5, True),
    "directional spot": (_specular_only_state([0, 0, 1, 0], [1, 0, 0], 60.0), 1.0, True),
    "positional spot, attenuated": (_specular_only_state([0, 0, 2, 1], [1, 0.25, 0.125], 45.0), 0.5, True),
    "control: plain positional": (_specular_only_state([0, 0, 2, 1], [1, 0, 0], 180.0), 1.0, False),
    "control: directional, attenuation ignored": (_specular_only_state([0, 0, 1, 0], [1, 0.5, 0], 180.0), 1.0,
                                                  False),
}


def test_mesa_bug_a() -> None:
    """GL 2.1 2.14.1 with s_rm = 0: the specular term is att*spot*f_i*s_cm*s_cli (0^0 = 1), here
    att*spot for every vertex since N.L > 0. Mesa 22.3 gives att*spot*NL^NL when the light is
    attenuated or a spot light; fixedgl follows the specification."""
    states = [case[0] for case in BUG_A_CASES.values()]
    output = mesa_results(states)
    print()
    for (name, (state, weight, applies)), result in zip(BUG_A_CASES.items(), output["results"], strict=True):
        assert result["error"] is None, result["error"]
        assert mesa_bug_a_applies(state) == applies
        mesa = np.array(result["primary"])[:, 0]
        spec = np.full(len(BUG_A_N_DOT_L), weight)
        n_dot_l = np.asarray(state["normals"])[:, 2]
        fixed = light_with_fixedgl(state)
        print(f"[lit colors] bug A, {name}: spec {spec[0]:g}, Mesa {np.round(mesa, 5).tolist()}, "
              f"fixedgl float32 {np.round(fixed['float32'][:, 0], 5).tolist()}")
        for precision in PRECISIONS:
            np.testing.assert_allclose(fixed[precision][:, :3], spec[:, None] * np.ones(3), atol=TOLERANCE)
        if applies:
            assert np.all(np.abs(mesa - spec) > 0.02), "Mesa no longer shows bug A"
            np.testing.assert_allclose(mesa, weight * n_dot_l**n_dot_l, atol=1e-4)
        else:
            np.testing.assert_allclose(mesa, spec, atol=TOLERANCE)


# --- found by this harness outside the random states' scope (GL_NORMALIZE off) -----------------

def _overflow_state(scale: float, shininess: float, material_specular: list[float],
                    cutoff: float) -> dict[str, Any]:
    """GL_NORMALIZE off under glScalef(scale): the eye-space normal has length 1/scale, N.H = 1/scale
    and (N.H)^shininess exceeds the float range. One directional light straight above, white
    specular only; material emission 0.5. With cutoff 10 the spot axis points away from the
    vertex, so spot = 0 and the specular term is 0 * (huge) = 0 (GL 2.1 2.1.1: x * 0 = 0)."""
    state = _specular_only_state([0, 0, 1, 0], [1, 0, 0], cutoff)
    state["lights"][0]["spot_direction"] = [0.0, 0.0, 1.0] if cutoff != 180.0 else [0.0, 0.0, -1.0]
    state["material"].update(specular=material_specular, emission=[0.5, 0.5, 0.5, 1.0], shininess=shininess)
    state.update(normalize=False, vertices=[[0.0, 0.0, 0.0]], normals=[[0.0, 0.0, 1.0]],
                 colors=[[1.0, 1.0, 1.0, 1.0]])
    state["draw_modelview"] = f32([scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, 1.0])
    return state


OVERFLOW_CASES = {
    # name: (state, the specification's color); float32 overflows beyond 3.4e38, float64 beyond 1.8e308
    "spot excludes the vertex, 4^100": (_overflow_state(0.25, 100.0, [1.0, 1.0, 1.0, 1.0], 10.0),
                                        [0.5, 0.5, 0.5]),
    "material specular (1, 0, 0), 4^100": (_overflow_state(0.25, 100.0, [1.0, 0.0, 0.0, 1.0], 180.0),
                                           [1.0, 0.5, 0.5]),
    "spot excludes the vertex, 500^128": (_overflow_state(0.002, 128.0, [1.0, 1.0, 1.0, 1.0], 10.0),
                                          [0.5, 0.5, 0.5]),
}


@pytest.mark.parametrize("name", list(OVERFLOW_CASES))
def test_specular_overflow_times_zero(name: str) -> None:
    """A huge specular power multiplied by a zero spot factor or a zero color channel contributes 0.
    Mesa 22.3 gives NaN there, which llvmpipe clamps to 1 (white); fixedgl should give the
    specification's value (reachable in ordinary programs: glScalef without GL_NORMALIZE)."""
    state, expected = OVERFLOW_CASES[name]
    fixed = light_with_fixedgl(state)
    print(f"\n[lit colors] overflow, {name}: spec {expected}, float64 {fixed['float64'][0, :3].tolist()}, "
          f"float32 {fixed['float32'][0, :3].tolist()}")
    for precision in PRECISIONS:
        np.testing.assert_allclose(fixed[precision][0, :3], expected, atol=TOLERANCE, err_msg=precision)

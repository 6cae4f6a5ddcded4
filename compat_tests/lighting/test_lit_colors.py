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
- Known Mesa bug A (shininess 0 with an attenuated or spot light: specular att*NL^NL), bug B
  (two-sided, color material on the back face: back G, B, A stale) and divergence C (two-sided,
  exactly one face's shininess 0: that face's specular 0 where N.H <= 0): those states are
  compared against fixedgl float64 instead of Mesa and counted; ``test_mesa_bug_a``,
  ``test_mesa_bug_b`` and ``test_mesa_divergence_c`` show Mesa's values depart from the
  specification while fixedgl's do not.
- GL_TRIANGLES states (the two-sided ones and a few others): each vertex is compared with
  fixedgl's front or back color, chosen by its triangle's winding in Mesa's window coordinates.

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
    is_uniform_scale,
    light_with_fixedgl,
)
from fixedgl.conformance.mesa import MesaUnavailable, run_mesa
from fixedgl.conformance.states import (
    ORTHO_EXTENT,
    eye_space,
    f32,
    mesa_bug_a_applies,
    mesa_bug_c_applies,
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
NOT_GENERATED: set[str] = set()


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
        features["rescale normal"] += bool(s.get("rescale_normal"))
        features["non-uniform light modelview"] += not is_uniform_scale(s["light_modelview"])
        features["non-uniform draw modelview"] += not is_uniform_scale(s["draw_modelview"])
        features["two-sided, front shininess 0, back not"] += bool(
            s["light_model"]["two_side"] and s.get("back_material") and s["material"]["shininess"] == 0
            and s["back_material"]["shininess"] != 0)
        inside, pairs = _inside_spot_cones(s)
        features["vertex-spot pairs"] += pairs
        features["vertex-spot pairs inside the cone"] += inside
    print(f"\n[lit colors] coverage over {len(states)} states: {dict(sorted(features.items()))}")
    two_sided = np.array([s["light_model"]["two_side"] for s in states])[:, None] & comparison.versus_mesa
    triangles = np.array([s.get("primitive") == "GL_TRIANGLES" for s in states])[:, None]
    features["two-sided back-facing vertices compared"] = int(np.sum(two_sided & ~comparison.front))
    features["two-sided front-facing vertices compared"] = int(np.sum(two_sided & comparison.front))
    features["one-sided back-facing vertices compared"] = int(np.sum(
        triangles & ~two_sided & comparison.versus_mesa & ~comparison.front))
    for bug in "BC":
        features[f"bug {bug} states"] = int(getattr(comparison, f"bug_{bug.lower()}").sum())
    required = [name for name in rows if name not in NOT_GENERATED] + [
        "color material on, front untracked", *(f"{n} lights" for n in range(1, 9)),
        "rescale normal", "non-uniform light modelview", "non-uniform draw modelview",
        "two-sided, front shininess 0, back not", "two-sided back-facing vertices compared",
        "two-sided front-facing vertices compared", "one-sided back-facing vertices compared",
        "bug B states", "bug C states"]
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


def test_known_divergence_states_match_fixedgl_float64(comparison: Comparison) -> None:
    """States under Mesa bugs A, B and C are compared with fixedgl float64; Mesa's departure is
    counted."""
    mask = comparison.versus_float64
    states = int(comparison.known_divergence.sum())
    error32 = comparison.error("float32", against="float64")[mask]
    mesa_off = comparison.error("float64")[mask] > TOLERANCE
    print(f"\n[lit colors] known divergences A, B, C: {states} states, {int(mask.sum())} vertices "
          f"compared with fixedgl float64; Mesa departs by > {TOLERANCE:g} on {int(mesa_off.sum())} of them "
          f"(worst {comparison.error('float64')[mask].max():.3g}); "
          f"fixedgl float32 vs float64 worst {error32.max() if error32.size else 0:.3g}")
    for bug in "abc":
        assert getattr(comparison, f"bug_{bug}").any(), f"no random state hits Mesa bug {bug.upper()}"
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


# --- Mesa bug B, as the random states meet it --------------------------------------------------

def test_mesa_bug_b(comparison: Comparison) -> None:
    """Bug B (two-sided lighting, color material on the back face): in the random states under
    bug B alone, Mesa agrees with fixedgl on every front-facing vertex and on the red channel of the
    back-facing ones, and departs on the back G, B (stale): the divergence is exactly bug B."""
    only_b = comparison.bug_b & ~comparison.bug_a & ~comparison.bug_c
    compared = ~comparison.excluded & only_b[:, None]
    difference = np.abs(comparison.mesa - comparison.fixed["float64"])
    front, back = difference[compared & comparison.front], difference[compared & ~comparison.front]
    print(f"\n[lit colors] bug B alone: {int(only_b.sum())} states; worst front {front.max():.3g}, "
          f"worst back per channel {np.round(back.max(axis=0), 6).tolist()}, back vertices departing "
          f"{int(np.sum(back.max(axis=1) > TOLERANCE))} of {len(back)}")
    assert len(front) and len(back)
    assert front.max() <= TOLERANCE and back[:, 0].max() <= TOLERANCE
    assert np.any(back[:, 1:3] > 0.02), "Mesa no longer shows bug B"


# --- divergence C: back shininess 0 under a front shininess not 0 ------------------------------

def _two_sided_specular_state(front_shininess: float, back_shininess: float,
                              back_normal: list[float], facing: str = "back") -> dict[str, Any]:
    """One clockwise (back-facing) triangle, or counter-clockwise with ``facing="front"``, lit
    two-sided by a white specular-only directional light at (1, 0, 0.05); every vertex has the
    object normal -``back_normal``, so the back face is lit with ``back_normal`` (and the front
    face, in the "front" cases, with ``back_normal`` too: the object normal is then negated).
    Infinite viewer: H = normalize(L + (0, 0, 1))."""
    state = _specular_only_state([1, 0, 0.05, 0], [1, 0, 0], 180.0)
    normal = -np.asarray(back_normal, dtype=np.float64) / np.linalg.norm(back_normal)
    normal = normal if facing == "back" else -normal
    state["material"]["shininess"] = f32(front_shininess)
    state["back_material"] = dict(state["material"], shininess=f32(back_shininess))
    state["light_model"]["two_side"] = True
    state.update(vertices=[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]], normals=f32([normal] * 3),
                 colors=[[1.0, 1.0, 1.0, 1.0]] * 3, primitive="GL_TRIANGLES",
                 triangles=[[0, 1, 2] if facing == "back" else [0, 2, 1]])
    return state


N_DOT_H_NEGATIVE = [0.3, 0.0, -0.95]  # N.L = 0.25 > 0, N.H < 0
N_DOT_H_POSITIVE = [0.9, 0.0, 0.3]
_C = _two_sided_specular_state
BUG_C_CASES = {
    # name: (state, the specification's specular, whether divergence C applies)
    "front 10, back 0, N.H < 0": (_C(10.0, 0.0, N_DOT_H_NEGATIVE), 1.0, True),
    "control: front 0, back 0, N.H < 0": (_C(0.0, 0.0, N_DOT_H_NEGATIVE), 1.0, False),
    "control: front 10, back 0, N.H > 0": (_C(10.0, 0.0, N_DOT_H_POSITIVE), 1.0, True),
    "control: front 0, back 10, N.H > 0": (_C(0.0, 10.0, N_DOT_H_POSITIVE), None, True),
    # the front face (shrunk by test_differential_fuzz): front shininess 0, back 1
    "front face: front 0, back 1, N.H < 0": (_C(0.0, 1.0, N_DOT_H_NEGATIVE, "front"), 1.0, True),
    "control: front face, front 0, back 0, N.H < 0": (_C(0.0, 0.0, N_DOT_H_NEGATIVE, "front"), 1.0,
                                                      False),
}


def test_mesa_divergence_c() -> None:
    """GL 2.1 2.14.1: each face is lit with its material; with shininess 0 the specular term is
    f_i (N.H)^0 = 1 wherever N.L > 0. Under two-sided lighting Mesa 22.3 takes its shininess-0
    shortcut only when both materials have shininess 0; otherwise the face with shininess 0 runs
    llvmpipe's pow(max(N.H, 0), 0), which is 0 for N.H <= 0. fixedgl follows the specification."""
    states = [case[0] for case in BUG_C_CASES.values()]
    output = mesa_results(states)
    comparison = compare(states, output)
    print()
    for k, (name, (state, spec, applies)) in enumerate(BUG_C_CASES.items()):
        assert np.all(comparison.front[k] == ("front face" in name)), "the triangle faces the wrong way"
        assert mesa_bug_c_applies(state) == applies
        mesa, fixed = comparison.mesa[k, :, 0], comparison.fixed["float64"][k, :, 0]
        print(f"[lit colors] divergence C, {name}: spec {spec}, Mesa {np.round(mesa, 5).tolist()}, "
              f"fixedgl float64 {np.round(fixed, 5).tolist()}")
        if spec is not None:
            np.testing.assert_allclose(comparison.fixed["float32"][k, :, :3], spec, atol=TOLERANCE)
        if name.startswith("control"):
            np.testing.assert_allclose(mesa, fixed, atol=TOLERANCE)
        else:
            assert np.all(mesa == 0.0), "Mesa no longer shows divergence C"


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

"""The stability catalogue and the error-growth sweeps on real Mesa 22.3 (OSMesa feedback), with
fixedgl's values and the float64 equations' alongside (docs/stability.md has the tables).

Each case is applied to both implementations by the same calls (``fixedgl.stability.scene``)
and drawn as points in feedback mode. Per vertex, Mesa either agrees with fixedgl within 2e-5
or does what ``MESA_DIVERGENCES`` records for that vertex (asserted, so that a Mesa which
changes is noticed). The far-world and drift cases assert the size of Mesa's float32 error and
that fixedgl's stays below 1e-5; the slivers assert which facing Mesa picks. Run with ``-s`` to
see every value. Without a working OSMesa these tests fail; they never skip.
"""

from __future__ import annotations

import numpy as np
import pytest

from compat_tests.mesa import MESA_REFERENCE_VERSION, SCENES, MesaRun, MesaUnavailable, run_on_mesa
from compat_tests.stability_scenes import MESA_DIVERGENCES, SCENE_NAMES, SWEEP_SCENE_NAMES
from fixedgl.stability.catalogue import CASES, DRIFT_CALLS, FACING_HEIGHTS, FAR_OFFSETS, far_world
from fixedgl.stability.equations import clamped, equations, window_area
from fixedgl.stability.growth import scene_error, sweeps
from fixedgl.stability.measure import POLYGON, light_with_fixedgl, parse_feedback, point_colors
from fixedgl.stability.scene import Scene, compose

COLOR_TOL = 2e-5  # Mesa's float32 lighting against a float64 evaluation (REFERENCE.md section 3)
FAR_WORLD_BOUND = 1e-5  # fixedgl, both precisions, against the float64 equations
DEGENERATE = [name for name, s in CASES.items()
              if s.primitive == "points" and not name.startswith(("far world", "drift"))]
MESA_TIMEOUT = 600.0


@pytest.fixture(scope="module")
def mesa() -> MesaRun:
    names = [*SCENE_NAMES.values(), *SWEEP_SCENE_NAMES.values()]
    try:
        return run_on_mesa([SCENES[name] for name in names], timeout=MESA_TIMEOUT)
    except MesaUnavailable as exc:
        pytest.fail(f"OSMesa is not usable here (apt-get install -y libosmesa6): {exc}")


def _value(mesa: MesaRun, scene_name: str) -> dict:
    outcome = mesa.outcomes[scene_name]
    assert outcome.error is None, outcome.error
    return outcome.value


def mesa_colors(mesa: MesaRun, scene_name: str, s: Scene) -> np.ndarray:
    """(N, 4) colors Mesa gave the points of ``s`` (NaN rows if a point went missing)."""
    return point_colors(parse_feedback(_value(mesa, scene_name)["feedback"]["stream"]), len(s.vertices))


def _fmt(rgb: np.ndarray) -> str:
    return "(" + ", ".join(f"{v:.5g}" for v in rgb) + ")"


def test_every_stability_scene_ran_on_mesa(mesa: MesaRun) -> None:
    assert MESA_REFERENCE_VERSION in mesa.info["version"] and "llvmpipe" in mesa.info["renderer"]
    for name in [*SCENE_NAMES.values(), *SWEEP_SCENE_NAMES.values()]:
        value = _value(mesa, name)
        assert value["setup_errors"] == [] and value["draw_errors"] == [], name


def test_divergences_name_catalogue_vertices() -> None:
    for case, label in MESA_DIVERGENCES:
        assert label in CASES[case].labels, (case, label)


@pytest.mark.parametrize("case", DEGENERATE)
def test_degenerate_case_on_mesa(mesa: MesaRun, case: str) -> None:
    """Mesa agrees with fixedgl within 2e-5, or gives what MESA_DIVERGENCES records."""
    s = CASES[case]
    on_mesa = mesa_colors(mesa, SCENE_NAMES[case], s)[:, :3]
    fixed = light_with_fixedgl(s)
    reference = clamped(equations(s))
    print(f"\n[stability] {case}")
    for k, label in enumerate(s.labels):
        divergence = MESA_DIVERGENCES.get((case, label))
        print(f"  {label:24s} fixedgl {_fmt(fixed['float32'][k, :3])}  Mesa {_fmt(on_mesa[k])}  "
              f"equations {_fmt(reference[k, :3])}" + (f"  [Mesa: {divergence.why}]" if divergence else ""))
        if divergence is None:
            np.testing.assert_allclose(on_mesa[k], fixed["float32"][k, :3], atol=COLOR_TOL, err_msg=label)
        else:
            np.testing.assert_allclose(on_mesa[k], divergence.mesa(s, k), atol=COLOR_TOL, err_msg=label)
            assert np.abs(on_mesa[k] - fixed["float32"][k, :3]).max() > COLOR_TOL, f"{label}: Mesa agrees now"


@pytest.mark.parametrize("camera", ["near", "at the origin"])
def test_far_world_on_mesa(mesa: MesaRun, camera: str) -> None:
    """fixedgl stays within 1e-5 of the equations; Mesa's float32 transforms lose 1e-3 by 1e6."""
    print(f"\n[stability] far world, camera {camera}: largest error against the float64 equations")
    mesa_error = {}
    for offset in FAR_OFFSETS:
        s = far_world(offset, camera)
        fixed = light_with_fixedgl(s)
        errors = {p: scene_error(s, c) for p, c in fixed.items()}
        mesa_error[offset] = scene_error(s, mesa_colors(mesa, SCENE_NAMES[s.name], s))
        print(f"  offset {offset:8.0e}: fixedgl float32 {errors['float32']:.2g}, "
              f"float64 {errors['float64']:.2g}, Mesa {mesa_error[offset]:.2g}")
        assert max(errors.values()) <= FAR_WORLD_BOUND
    assert mesa_error[1e2] <= COLOR_TOL
    assert mesa_error[1e6] >= 1e-3 and mesa_error[1e7] >= mesa_error[1e6]


def test_drift_on_mesa(mesa: MesaRun) -> None:
    """After 1e5 glRotatef calls Mesa's float32 matrix is off orthonormal and its colors drift."""
    s = CASES["drift after 1e5 glRotatef"]
    value = _value(mesa, SCENE_NAMES[s.name])
    m = np.array(value["modelview"]).reshape(4, 4).T
    orthogonality = np.abs(m[:3, :3] @ m[:3, :3].T - np.eye(3)).max()
    from_exact = np.abs(m - compose(s.draw_ops)).max()
    mesa_error = scene_error(s, mesa_colors(mesa, SCENE_NAMES[s.name], s))
    fixed_error = scene_error(s, light_with_fixedgl(s)["float32"])
    print(f"\n[stability] {DRIFT_CALLS} glRotatef: Mesa's matrix {from_exact:.2g} from the exact rotation, "
          f"M M^T - I up to {orthogonality:.2g}; color error Mesa {mesa_error:.2g}, "
          f"fixedgl float32 {fixed_error:.2g}")
    assert orthogonality > 1e-5 and mesa_error > 1e-4
    assert fixed_error <= 1e-6


@pytest.mark.parametrize("rotated", [False, True])
def test_sliver_facing_on_mesa(mesa: MesaRun, rotated: bool) -> None:
    """Mesa's float32 window coordinates give slivers of |e| <= 3e-8 zero area, which takes the
    front color: the clockwise ones among them come out front-facing. fixedgl's follow the sign
    of the float64 area (tests/test_stability.py)."""
    s = next(c for c in CASES.values() if c.primitive == "triangles" and ("rotated" in c.name) == rotated)
    records = parse_feedback(_value(mesa, SCENE_NAMES[s.name])["feedback"]["stream"])
    assert [r.token for r in records] == [POLYGON] * len(FACING_HEIGHTS)
    mesa_front = [bool(r.color[0, 0] == 1.0) for r in records]
    exact_front = [bool(a >= 0) for a in window_area(s)]
    print(f"\n[stability] {s.name}: " + ", ".join(
        f"e={e:g} {'front' if f else 'back'}{'' if f == x else ' (wrong)'}"
        for e, f, x in zip(FACING_HEIGHTS, mesa_front, exact_front)))
    wrong = {e for e, f, x in zip(FACING_HEIGHTS, mesa_front, exact_front) if f != x}
    assert wrong == {-1e-8, -3e-8}


def test_error_growth_on_mesa(mesa: MesaRun) -> None:
    """The sweeps of docs/stability.md: fixedgl within 1e-5 everywhere; Mesa's float32 lighting
    is as good with exponents, and fails by > 0.1 where |n|^2 leaves float32's range."""
    for sweep in sweeps():
        print(f"\n[stability] error against {sweep.name}")
        for series, points in sweep.series.items():
            for k, (x, s) in enumerate(points):
                fixed = {p: scene_error(s, c) for p, c in light_with_fixedgl(s).items()}
                on_mesa = scene_error(s, mesa_colors(mesa, SWEEP_SCENE_NAMES[(sweep.name, series, k)], s))
                print(f"  {series:22s} {x:8.3g}: fixedgl float32 {fixed['float32']:.2g}, "
                      f"float64 {fixed['float64']:.2g}, Mesa {on_mesa:.2g}")
                assert max(fixed.values()) <= FAR_WORLD_BOUND, (sweep.name, series, x)
                if sweep.name == "exponent":
                    assert on_mesa <= COLOR_TOL
                if sweep.name == "normal length" and series == "GL_NORMALIZE" and x in (1e-20, 1e20):
                    assert on_mesa > 0.1
                if sweep.name == "world offset" and x == 1e6:
                    assert on_mesa >= 1e-3

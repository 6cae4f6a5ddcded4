"""A factor beyond any cap times one that vanishes: real Mesa 22.3 (GL feedback) against fixedgl.

Without GL_NORMALIZE a modelview that scales by ``c`` gives eye normals of length ``1/c``, and
``(n . h)^s`` grows past 1e18 (fixedgl's ``CONTRIBUTION_LIMIT``) while a steep spot factor falls
below 1e-18; a constant attenuation of 1e-24 gives ``att = 1e24``. Their products, the literal
equation's, are moderate or saturate, and Mesa computes them in float32 (every factor here is
within float32). fixedgl must agree at both precisions: no cap on a factor may change a finite
product. Each state's vertices tilt the normal so the product runs from about 3 (saturated) down
to 0.01; materials that differ per channel make every channel count.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from fixedgl.conformance.compare import PRECISIONS, TOLERANCE, light_with_fixedgl
from fixedgl.conformance.mesa import MesaUnavailable, run_mesa
from fixedgl.conformance.states import f32

PRODUCTS = (3.0, 1.5, 1.0, 0.9, 0.6, 0.3, 0.1, 0.03, 0.01)  # at the vertices, largest first
BLACK = [0.0, 0.0, 0.0, 1.0]
WHITE = [1.0, 1.0, 1.0, 1.0]


def _scale(c: float) -> list[float]:
    return [c, 0, 0, 0, 0, c, 0, 0, 0, 0, c, 0, 0, 0, 0, 1.0]


def _spot_direction(cosine: float) -> list[float]:
    """A spot direction at ``cosine`` to -VP for a light straight above the vertex (VP = +z)."""
    return f32([math.sqrt(1 - cosine**2), 0.0, -cosine])


def _state(light: dict[str, Any], scale: float, shininess: float, normal_tilts: np.ndarray) -> dict[str, Any]:
    normals = np.column_stack([np.sin(normal_tilts), np.zeros(len(normal_tilts)), np.cos(normal_tilts)])
    return {
        "lights": [dict({"index": 0, "ambient": BLACK, "diffuse": WHITE, "specular": WHITE,
                         "spot_direction": [0.0, 0.0, -1.0], "spot_exponent": 0.0, "spot_cutoff": 180.0,
                         "attenuation": [1.0, 0.0, 0.0]}, **light)],
        "light_model": {"ambient": BLACK, "local_viewer": False, "two_side": False,
                        "color_control": "GL_SINGLE_COLOR"},
        "material": {"ambient": [0.25, 0.25, 0.25, 1.0], "diffuse": [0.25, 0.125, 0.0, 1.0],
                     "specular": [1.0, 0.5, 0.25, 1.0], "emission": BLACK, "shininess": f32(shininess)},
        "color_material": None, "normalize": False,
        "light_modelview": _scale(1.0), "draw_modelview": f32(_scale(scale)),
        "vertices": [[0.0, 0.0, 0.0]] * len(normals), "normals": f32(normals),
        "colors": [WHITE] * len(normals),
    }


def specular_state(scale: float, shininess: float, exponent: float, cutoff: float) -> dict[str, Any]:
    """A directional spot light along +z (so h = VP = +z): the specular factor at a vertex whose
    normal is tilted by t is ``spot (cos t / scale)^shininess``, 3 at t = 0."""
    power = (1 / scale) ** shininess
    cosine = (PRODUCTS[0] / power) ** (1 / exponent)
    tilts = np.arccos((np.array(PRODUCTS) / PRODUCTS[0]) ** (1 / shininess))
    light = {"position": [0.0, 0.0, 1.0, 0.0], "spot_direction": _spot_direction(cosine),
             "spot_exponent": f32(exponent), "spot_cutoff": f32(cutoff)}
    return _state(light, scale, shininess, tilts)


def attenuated_state(scale: float, exponent: float) -> dict[str, Any]:
    """A positional spot light straight above the vertex, constant attenuation 1e-24 (att = 1e24),
    its spot factor about ``3e-24 scale``: the diffuse product ``att spot n . VP`` is 3 at an
    untilted normal (of length ``1/scale``), the normals tilting down from there; the ambient
    product is ``3 scale``. No specular term (its power would saturate every vertex)."""
    cosine = (PRODUCTS[0] * scale * 1e-24) ** (1 / exponent)
    tilts = np.arccos(np.array(PRODUCTS) / PRODUCTS[0])
    light = {"position": [0.0, 0.0, 1.0, 1.0], "spot_direction": _spot_direction(cosine),
             "spot_exponent": f32(exponent), "spot_cutoff": 89.0, "attenuation": [1e-24, 0.0, 0.0],
             "ambient": [0.01, 0.01, 0.01, 1.0]}
    state = _state(light, scale, 8.0, tilts)
    state["material"].update(specular=BLACK, diffuse=[1.0, 0.5, 0.25, 1.0])
    return state


CASES = {
    # the state an independent check found: (n . h)^96 ~ 1e33 times a spot factor ~1e-33
    "scale 0.45, shininess 96, spot exponent 44.6, cutoff 79.7": specular_state(0.45, 96, 44.6, 79.7),
    "scale 0.45, shininess 96, spot exponent 128": specular_state(0.45, 96, 128, 85),
    "scale 0.25, shininess 60, spot exponent 100": specular_state(0.25, 60, 100, 89),
    "scale 0.1, shininess 36, spot exponent 128": specular_state(0.1, 36, 128, 80),
    "scale 0.05, shininess 28, spot exponent 128": specular_state(0.05, 28, 128, 90),
    "attenuation 1e24, scale 1, spot exponent 128": attenuated_state(1.0, 128),
    "attenuation 1e24, scale 20, spot exponent 64": attenuated_state(20.0, 64),
    "attenuation 1e24, scale 0.05, spot exponent 100": attenuated_state(0.05, 100),
}


@pytest.fixture(scope="module")
def mesa() -> dict[str, np.ndarray]:
    try:
        output = run_mesa(list(CASES.values()))
    except MesaUnavailable as exc:
        pytest.fail(f"Mesa is not usable here (apt-get install -y libosmesa6, or Mesa's EGL): {exc}")
    colors = {}
    for name, result in zip(CASES, output["results"], strict=True):
        assert result["error"] is None, (name, result["error"])
        colors[name] = np.array(result["primary"], dtype=np.float64)
    return colors


@pytest.mark.parametrize("name", list(CASES))
def test_huge_times_tiny_matches_mesa(mesa: dict[str, np.ndarray], name: str) -> None:
    expected = mesa[name]
    # The states are informative: some channels saturate, others lie strictly inside (0, 1).
    assert np.any(expected[:, :3] == 1.0) and np.mean((expected[:, :3] > 0.01) & (expected[:, :3] < 1)) > 0.3
    fixed = light_with_fixedgl(CASES[name])
    for precision in PRECISIONS:
        error = np.abs(fixed[precision] - expected).max(axis=1)
        print(f"\n[factor products] {name}, {precision}: worst {error.max():.3g}")
        assert error.max() <= TOLERANCE, (precision, fixed[precision].tolist(), expected.tolist())

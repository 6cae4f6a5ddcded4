"""The two routes to Mesa, OSMesa and EGL (surfaceless llvmpipe), light the same states alike, and
both agree with fixedgl. Neither route may skip: CI has libosmesa6 and Mesa's EGL."""

from __future__ import annotations

import numpy as np
import pytest

from fixedgl.conformance import mesa
from fixedgl.conformance.compare import PRECISIONS, TOLERANCE, compare, mesa_colors
from fixedgl.conformance.states import random_states

from .test_lit_colors import mesa_results

SEED = 4242
N_STATES = 12  # a handful: each route compiles one llvmpipe vertex program per state


@pytest.fixture(scope="module")
def states() -> list[dict]:
    return random_states(SEED, N_STATES)


@pytest.fixture(scope="module")
def outputs(states: list[dict]) -> dict[str, dict]:
    return {route: mesa_results(states, route=route) for route in mesa.ROUTES}


def test_each_route_is_mesa_llvmpipe(outputs: dict[str, dict]) -> None:
    for route, output in outputs.items():
        assert output["route"] == route
        assert "llvmpipe" in output["renderer"], output["renderer"]
        assert "Mesa" in output["version"], output["version"]
    print(f"\n[routes] {[(o['route'], o['renderer'], o['version']) for o in outputs.values()]}")


def test_osmesa_and_egl_agree(outputs: dict[str, dict]) -> None:
    """The same llvmpipe fixed-function program behind both: the colors agree to float32 rounding
    (in practice bit for bit) and the window coordinates too."""
    osmesa, egl = mesa_colors(outputs["osmesa"]), mesa_colors(outputs["egl"])
    difference = float(np.abs(osmesa - egl).max())
    print(f"\n[routes] OSMesa vs EGL: {osmesa.shape[0]} states, {osmesa.shape[0] * osmesa.shape[1]} "
          f"vertices, largest color difference {difference:.3g}")
    assert difference <= 1e-6
    windows = [np.array([r["window"] for r in outputs[route]["results"]]) for route in ("osmesa", "egl")]
    np.testing.assert_allclose(windows[0], windows[1], atol=1e-5)


@pytest.mark.parametrize("route", mesa.ROUTES)
def test_each_route_agrees_with_fixedgl(states: list[dict], outputs: dict[str, dict], route: str) -> None:
    comparison = compare(states, outputs[route])
    mask = comparison.versus_mesa
    assert mask.sum() > 0.5 * mask.size
    for precision in PRECISIONS:
        error = comparison.error(precision)[mask]
        assert np.mean(error <= TOLERANCE) >= 0.99, (route, precision, float(error.max()))
        assert error.max() <= 1e-3, (route, precision, float(error.max()))


def test_egl_without_a_pbuffer_uses_a_framebuffer_object(states: list[dict], outputs: dict[str, dict],
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    """Surfaceless for real: no surface, an FBO as the framebuffer; the same colors."""
    monkeypatch.setenv("FIXEDGL_EGL_SURFACE", "none")
    output = mesa_results(states[:3], route="egl")
    np.testing.assert_array_equal(mesa_colors(output), mesa_colors(outputs["egl"])[:3])


def test_route_selection(monkeypatch: pytest.MonkeyPatch) -> None:
    """auto: OSMesa first when installed (EGL as the fallback), EGL alone when it is missing;
    FIXEDGL_MESA_ROUTE picks one."""
    monkeypatch.delenv("FIXEDGL_MESA_ROUTE", raising=False)
    assert mesa.resolve_route() == (["osmesa", "egl"] if mesa.osmesa_installed() else ["egl"])
    monkeypatch.setattr(mesa, "osmesa_installed", lambda: False)
    assert mesa.resolve_route() == ["egl"]
    monkeypatch.setenv("FIXEDGL_MESA_ROUTE", "osmesa")
    assert mesa.resolve_route() == ["osmesa"]
    assert mesa.resolve_route("egl") == ["egl"]
    with pytest.raises(ValueError):
        mesa.resolve_route("glx")

"""The fused numba kernels against the float64 reference, the numpy plan and themselves.

Tolerance: 2e-5 absolute per channel against the float64 evaluator, the accuracy budget the
float32 paths are held to everywhere (docs/divergences.md, REFERENCE.md section 3): float32
keeps ~6e-8 relative per operation, and the steepest factor, (n . h)^128, multiplies that by at
most ~50 where it matters (the kernels take n . h - 1 from |n - h|^2 / 2, so it stays near 1e-6).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from fixedgl.bench.scenes import SCENES, geometry
from fixedgl.conformance.states import apply_state, random_states
from fixedgl.lighting import fused
from fixedgl.lighting.kernels import FUSED_MIN_VERTICES, use_kernels

TOLERANCE = 2e-5
FIELDS = ("primary", "secondary", "back_primary", "back_secondary")


@pytest.fixture(autouse=True)
def fresh_context():
    fixedgl.make_current(fixedgl.Context())
    use_kernels("fused")
    yield
    use_kernels("fused")
    fixedgl.make_current(None)


def worst(a: fixedgl.Lit, b: fixedgl.Lit) -> float:
    errors = [np.abs(np.asarray(getattr(a, f), np.float64) - getattr(b, f)).max()
              for f in FIELDS if getattr(b, f) is not None]
    return float(max(errors))


def light_fused(*args, **kwargs) -> fixedgl.Lit:
    """``fixedgl.light``, failing unless the fused kernels ran."""
    calls = fused.KERNEL_STATS.calls
    lit = fixedgl.light(*args, **kwargs)
    assert fused.KERNEL_STATS.calls == calls + 1, "the fused kernels did not run"
    return lit


# --- the vectorizable power ------------------------------------------------------------------

def test_power_matches_float64_power() -> None:
    from numba import njit

    from fixedgl.lighting.simd_math import POWER_CONSTANTS, power, power_constants

    @njit
    def powers(bases, exponent, out, constants):
        k = power_constants(constants)
        for i in range(bases.shape[0]):
            out[i] = power(bases[i], exponent, k)

    rng = np.random.default_rng(3)
    bases = np.concatenate([rng.uniform(0, 1, 200_000), 1 - rng.uniform(0, 1e-3, 50_000),
                            rng.uniform(1, 4, 20_000), [0.0, 1.0, 1e-30]]).astype(np.float32)
    out = np.empty_like(bases)
    for exponent in (0.0, 0.01, 0.5, 1.0, 2.5, 8.0, 30.0, 50.0, 128.0):
        powers(bases, np.float32(exponent), out, POWER_CONSTANTS)
        exact = np.minimum(bases.astype(np.float64) ** exponent, 1e18)
        unit = bases <= 1
        # Bases in [0, 1] (unit vectors): absolute error, results flushed below 2^-50.
        assert np.abs(out[unit] - exact[unit]).max() < 2e-6, exponent
        large = ~unit & (exact > 1e-15)
        assert (np.abs(out[large] / exact[large] - 1) < 2e-5).all(), exponent
    powers(np.zeros(1, np.float32), np.float32(0.0), out[:1], POWER_CONSTANTS)
    assert out[0] == 1.0  # 0^0 = 1, as the lighting equation needs


# --- against the reference ---------------------------------------------------------------------

@pytest.mark.parametrize("scene", list(SCENES))
def test_benchmark_scenes_match_reference(scene: str) -> None:
    SCENES[scene](gl)
    vertices, normals = geometry(50_000, seed=5)
    error = worst(light_fused(vertices, normals), fixedgl.light(vertices, normals, precision="float64"))
    assert error < TOLERANCE


STATES = random_states(seed=77, count=30, n_vertices=FUSED_MIN_VERTICES + 904)


@pytest.mark.parametrize("index", range(len(STATES)))
def test_random_states_match_reference(index: int) -> None:
    """The conformance harness's random states (every light kind, two-sided, color material,
    normalize/rescale/off, scaled modelviews), lit on 5000 vertices."""
    state = STATES[index]
    apply_state(gl, state)
    args = (np.asarray(state["vertices"]), np.asarray(state["normals"]), np.asarray(state["colors"]))
    error = worst(light_fused(*args), fixedgl.light(*args, precision="float64"))
    assert error < TOLERANCE


def test_numpy_plan_agrees_and_is_a_real_fallback() -> None:
    SCENES["c: 8 attenuated spots, local viewer, two-sided"](gl)
    vertices, normals = geometry(20_000, seed=2)
    fast = light_fused(vertices, normals)
    use_kernels("numpy")
    calls = fused.KERNEL_STATS.calls
    plan = fixedgl.light(vertices, normals)
    assert fused.KERNEL_STATS.calls == calls
    assert worst(fast, plan) < TOLERANCE


def test_two_threads_give_the_same_colors_as_one() -> None:
    SCENES["b: lecture (local light, local viewer, shininess 50)"](gl)
    vertices, normals = geometry(200_000, seed=4)
    threaded = light_fused(vertices, normals).primary.copy()
    limit = fused.MIN_VERTICES_PER_THREAD
    fused.MIN_VERTICES_PER_THREAD = 10**9
    try:
        single = light_fused(vertices, normals).primary
    finally:
        fused.MIN_VERTICES_PER_THREAD = limit
    assert np.array_equal(threaded, single)


def test_object_space_lighting_under_a_rigid_modelview() -> None:
    """Directional lights and the infinite viewer under a rotation: lit in object space."""
    SCENES["a: directional diffuse"](gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 100.0)
    gl.glRotatef(37.0, 0.3, 1.0, 0.2)
    gl.glTranslatef(1.0, 2.0, -3.0)
    vertices, normals = geometry(20_000, seed=6)
    lit = light_fused(vertices, normals)
    key = next(k for k in fused._KERNELS if k.lighting == fixedgl.state_key(fixedgl.current_context()))
    assert key.object_space and not key.needs_position
    assert worst(lit, fixedgl.light(vertices, normals, precision="float64")) < TOLERANCE


def test_directional_spot_lights_are_lit_in_eye_space() -> None:
    """A spot's cone is measured from the unit eye-space VP: object space does not keep it (a
    directional spot under a rotation and a scale was lit by a wrong cone there)."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.5, 0, -0.8))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 3)
    gl.glRotatef(30, 0, 1, 0)
    gl.glScalef(0.5, 0.5, 0.5)
    vertices, normals = geometry(5000, seed=10)
    lit = light_fused(vertices, normals)
    key = next(k for k in fused._KERNELS if k.lighting == fixedgl.state_key(fixedgl.current_context()))
    assert not key.object_space
    assert worst(lit, fixedgl.light(vertices, normals, precision="float64")) < TOLERANCE


# --- a factor beyond the cap times one below its reciprocal -------------------------------------

def test_log2_power_and_scaled_exp2_match_float64() -> None:
    """The kernels' factor products without GL_NORMALIZE: ``scaled_exp2_wide(m, log2_power_wide(b,
    e) + t)`` is ``m b^e 2^t`` where the power alone overflows float32 (or the cap) and ``2^t``
    underflows; 0 below 2^-50, capped at CONTRIBUTION_LIMIT above it."""
    from numba import njit

    from fixedgl.lighting.simd_math import POWER_CONSTANTS, log2_power_wide, power_constants, scaled_exp2_wide

    @njit
    def products(bases, exponent, mantissas, shifts, out, constants):
        k = power_constants(constants)
        for i in range(bases.shape[0]):
            log2 = log2_power_wide(bases[i], bases[i] - np.float32(1), exponent, k)
            out[i] = scaled_exp2_wide(mantissas[i], log2 + shifts[i], k)

    rng = np.random.default_rng(11)
    count = 100_000
    bases = rng.uniform(0, 40, count).astype(np.float32)
    mantissas = rng.uniform(0.25, 1, count).astype(np.float32)
    shifts = np.floor(rng.uniform(-700, 0, count))
    out = np.empty(count, np.float32)
    for exponent in (0.0, 1.0, 37.5, 128.0):
        products(bases, np.float32(exponent), mantissas, shifts, out, POWER_CONSTANTS)
        log2_exact = exponent * np.log2(bases.astype(np.float64)) + shifts + np.log2(mantissas)
        exact = np.minimum(np.exp2(log2_exact), 1e18)
        middle = (log2_exact > -45) & (log2_exact < 59)
        assert middle.sum() > 1000 or exponent < 2
        # float32 keeps the log2's fraction: (1/2 ulp) * 128 * ln 2 ~ 3e-6 relative
        assert np.all(np.abs(out[middle] / exact[middle] - 1) < 1e-5), exponent
        assert np.all(out[log2_exact > 62] == np.float32(1e18))
        assert np.all(out[log2_exact < -52] == 0)
    products(np.zeros(2, np.float32), np.float32(0.0), np.ones(2, np.float32), np.array([0.0, -3.0]), out[:2],
             POWER_CONSTANTS)
    assert out[0] == 1.0 and out[1] == 0.125  # 0^0 = 1


def test_huge_powers_times_tiny_spots_stay_in_the_kernel() -> None:
    """Unnormalized normals of length 2.2 (shininess 96, (n . h)^96 up to 1e33) under a steep
    spot: the products are finite, the kernel computes them (no vertex flagged) and matches."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.8285, 0, -0.56))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 79.7)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 128)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 0.5, 0.25, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 96)
    gl.glScalef(0.45, 0.45, 0.45)
    rng = np.random.default_rng(12)
    tilt = rng.uniform(0, 0.4, 5000)
    normals = np.column_stack([np.sin(tilt), np.zeros_like(tilt), np.cos(tilt)])
    vertices = rng.uniform(-1, 1, (5000, 3))
    flagged = fused.KERNEL_STATS.flagged_vertices
    lit = light_fused(vertices, normals)
    assert fused.KERNEL_STATS.flagged_vertices == flagged
    reference = fixedgl.light(vertices, normals, precision="float64")
    inside = (reference.primary[:, 0] > 0.01) & (reference.primary[:, 0] < 1)
    assert inside.mean() > 0.2 and (reference.primary[:, 0] == 1).any()
    assert worst(lit, reference) < TOLERANCE


# --- degenerate inputs: flagged and relit by the reference ------------------------------------

def test_degenerate_vertices_are_relit_exactly() -> None:
    SCENES["c: 8 attenuated spots, local viewer, two-sided"](gl)
    vertices, normals = geometry(10_000, seed=8)
    vertices, normals = vertices.astype(np.float64), normals.astype(np.float64)
    bad = [0, 1, 2, 3, 4, 5, 6, 7]
    vertices[0] = np.nan
    vertices[1] = (np.inf, 0, 0)
    normals[2] = np.nan
    normals[3] = 0.0
    normals[4] = 1e300
    vertices[5] = 1e20
    vertices[6] = (0.0, 0.0, 0.0)  # at the eye (local viewer)
    vertices[7] = (3.0, 0.0, 2.0)  # on light 0
    flagged = fused.KERNEL_STATS.flagged_vertices
    lit = light_fused(vertices, normals)
    reference = fixedgl.light(vertices, normals, precision="float64")
    assert fused.KERNEL_STATS.flagged_vertices - flagged >= len(bad)
    for name in FIELDS:
        colors = getattr(lit, name)
        assert np.isfinite(colors).all() and colors.min() >= 0 and colors.max() <= 1
        assert np.array_equal(colors[bad], getattr(reference, name)[bad].astype(np.float32))
    assert worst(lit, reference) < TOLERANCE


def test_extreme_state_values_leave_the_fused_path() -> None:
    SCENES["a: directional diffuse"](gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1e30, 1.0, 1.0, 1.0))
    vertices, normals = geometry(10_000)
    calls = fused.KERNEL_STATS.calls
    lit = fixedgl.light(vertices, normals)
    assert fused.KERNEL_STATS.calls == calls  # the numpy plan lit it
    assert worst(lit, fixedgl.light(vertices, normals, precision="float64")) < TOLERANCE


# --- the pipeline and the disk cache -------------------------------------------------------------

def test_draw_arrays_feedback_is_the_same_with_either_evaluator() -> None:
    SCENES["b: lecture (local light, local viewer, shininess 50)"](gl)
    vertices, normals = geometry(6000, seed=9)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-8, 8, -8, 8, -8, 8)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)

    def feedback_colors() -> np.ndarray:
        gl.glFeedbackBuffer(8 * len(vertices), gl.GL_3D_COLOR)
        gl.glRenderMode(gl.GL_FEEDBACK)
        gl.glDrawArrays(gl.GL_POINTS, 0, len(vertices))
        records = gl.glRenderMode(gl.GL_RENDER)
        return np.array([v.color for record in records for v in record[1:]])

    calls = fused.KERNEL_STATS.calls
    fast = feedback_colors()
    assert fused.KERNEL_STATS.calls > calls
    use_kernels("numpy")
    plan = feedback_colors()
    assert fast.shape == plan.shape == (len(vertices), 4)
    assert np.abs(fast - plan).max() < TOLERANCE


WARM_SCRIPT = """
import json, fixedgl, fixedgl.GL as gl
from fixedgl.bench.scenes import SCENES, geometry
from fixedgl.lighting import fused
SCENES["b: lecture (local light, local viewer, shininess 50)"](gl)
fixedgl.light(*geometry(5000))
s = fused.KERNEL_STATS
print(json.dumps({"compiled": s.compiled, "loaded": s.loaded, "seconds": s.compile_seconds + s.load_seconds}))
"""


def test_kernels_are_cached_on_disk(tmp_path) -> None:
    environment = {**os.environ, "FIXEDGL_CACHE_DIR": str(tmp_path)}

    def run() -> dict:
        done = subprocess.run([sys.executable, "-c", WARM_SCRIPT], capture_output=True, text=True,
                              env=environment, timeout=300, check=True)
        return json.loads(done.stdout.splitlines()[-1])

    first, second = run(), run()
    assert first["compiled"] == 1 and first["loaded"] == 0
    assert second["compiled"] == 0 and second["loaded"] == 1
    assert list(tmp_path.glob("fixedgl_kernel_*.py"))


NO_NUMBA_SCRIPT = """
import sys
sys.modules["numba"] = None  # as if numba were not installed
import fixedgl, fixedgl.GL as gl
from fixedgl.bench.scenes import SCENES, geometry
from fixedgl.lighting.kernels import kernels_in_use
SCENES["c: 8 attenuated spots, local viewer, two-sided"](gl)
lit = fixedgl.light(*geometry(5000))
print(kernels_in_use(), float(lit.primary.max()))
"""


def test_without_numba_the_numpy_plans_light_everything() -> None:
    done = subprocess.run([sys.executable, "-c", NO_NUMBA_SCRIPT], capture_output=True, text=True,
                          timeout=300, check=True)
    kind, brightest = done.stdout.split()
    assert kind == "numpy" and 0 < float(brightest) <= 1


def test_results_dropped_are_recycled() -> None:
    SCENES["a: directional diffuse"](gl)
    vertices, normals = geometry(10_000)
    light_fused(vertices, normals)
    pool = {array.ctypes.data for array in fused._RECYCLABLE[((10_000, 4), "<f4")]}
    assert light_fused(vertices, normals).primary.ctypes.data in pool  # no new allocation


def test_results_still_held_are_never_recycled() -> None:
    SCENES["a: directional diffuse"](gl)
    vertices, normals = geometry(10_000)
    kept = [light_fused(vertices, normals) for _ in range(6)]  # more than the pool keeps
    del kept[2]
    again = light_fused(vertices * 0.5, -normals)
    identities = {id(lit.primary) for lit in kept}
    assert id(again.primary) not in identities
    first = light_fused(vertices, normals).primary
    assert all(np.array_equal(lit.primary, first) for lit in kept)


def test_small_batches_use_compiled_kernels_and_never_compile(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("FIXEDGL_CACHE_DIR", str(tmp_path))  # nothing on disk
    for table in ("_KERNELS", "_BY_SOURCE", "_SOURCES"):  # nor in this process
        monkeypatch.setattr(fused, table, {})
    SCENES["b: lecture (local light, local viewer, shininess 50)"](gl)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.25)  # a key no other test uses
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    vertices, normals = geometry(FUSED_MIN_VERTICES, seed=12)
    calls, compiled = fused.KERNEL_STATS.calls, fused.KERNEL_STATS.compiled
    small = fixedgl.light(vertices[:1000], normals[:1000])
    assert (fused.KERNEL_STATS.calls, fused.KERNEL_STATS.compiled) == (calls, compiled)  # numpy plan
    light_fused(vertices, normals)  # compiles
    again = light_fused(vertices[:1000], normals[:1000])  # now the kernel exists: used
    assert worst(again, small) < TOLERANCE


def _kernel_source_after(setup) -> str:
    """The generated source of the kernel a 5000-vertex batch uses after ``setup(gl)``."""
    gl.glLoadIdentity()
    for index in range(8):
        gl.glDisable(gl.GL_LIGHT0 + index)
    setup(gl)
    fused._KERNELS.clear()  # so the kernel is looked up by its source again
    fused._SOURCES.clear()
    light_fused(*geometry(5000, seed=3))
    ((_, source, _, _),) = fused._SOURCES.values()
    return source


def test_kernels_depend_on_light_kinds_not_indices() -> None:
    """One local light as GL_LIGHT0, as GL_LIGHT2, or two such lights: one source, one name."""
    def light(index: int):
        def setup(gl) -> None:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0 + index)
            gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
            gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
            gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
        return setup

    def two_lights(gl) -> None:
        light(0)(gl)
        light(5)(gl)

    sources = {_kernel_source_after(setup) for setup in (light(0), light(2), two_lights)}
    assert len(sources) == 1


def test_the_disk_is_read_once_per_kernel_name(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("FIXEDGL_CACHE_DIR", str(tmp_path))
    reads = []
    real_glob = type(tmp_path).glob

    def counting_glob(self, pattern):
        reads.append(pattern)
        return real_glob(self, pattern)

    monkeypatch.setattr(type(tmp_path), "glob", counting_glob)
    assert not fused._on_disk("fixedgl_kernel_absent")
    assert not fused._on_disk("fixedgl_kernel_absent")
    assert len(reads) == 1

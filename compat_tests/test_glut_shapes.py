"""fixedgl.GLUT's shapes against the real freeglut 3.4 (Debian's libglut.so.3.12) on Mesa 22.3.

freeglut needs an X display and a window, so the test starts Xvfb (on a display number Xvfb
picks) and runs ``compat_tests.glut.freeglut_runner`` there, in a subprocess with a timeout:
a freeglut window with a GLX context on Mesa's llvmpipe. Two comparisons, for every case of
``compat_tests/glut/cases.py`` (every shape, solid and wire, several sizes and subdivisions,
degenerate arguments included):

1. **Call traces.** libglut's GL calls are routed to Python through libglvnd's dispatch table and
   recorded with the data GL would read (indices, and for every vertex drawn its position,
   normal and texture coordinate); fixedgl.GLUT draws the same cases into an
   :class:`~fixedgl.glut.recording.ArrayRecorder`. The sequences must be identical: the same
   client-state and pointer calls, primitive types, draw calls, indices, and every float bit
   for bit (sign of zero and NaN included). The cases with freeglut's normal visualisation
   (GLUT_GEOMETRY_VISUALIZE_NORMALS) add glGetFloatv/glColor4f and the normal lines.
2. **Mesa feedback.** freeglut's shapes drawn on Mesa and fixedgl.GLUT's drawn on fixedgl, in
   the same lit scene (two lights, specular material, smooth shading), in GL_FEEDBACK mode with
   GL_3D_COLOR: the same tokens, window x and y within 1e-3, z within 1e-5, lit colors within
   2e-5 (compat_tests/scenes/capture.py's tolerances).

freeglut's teaspoon has patch corners where both tangents vanish, so its normals there are NaN
(0/0, in freeglut as in fixedgl, checked by the traces); Mesa lights those vertices with emission
plus ambient only, and so does fixedgl (the feedback comparison covers them).

Run with ``-s`` to see the largest differences per shape. These tests need xvfb, freeglut 3.4
and Mesa's GLX; without them they fail (they never skip).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as GL
import fixedgl.GLUT as GLUT
from compat_tests.glut.cases import CASES, FEEDBACK_SIZE, HEIGHT, TRACE_ONLY, WIDTH, ShapeCase, draw, setup
from compat_tests.mesa import PROJECT_ROOT
from compat_tests.scenes.capture import FIELD_TOLERANCE, feedback, feedback_layout
from fixedgl.glut import drawing_to, loop, teapot
from fixedgl.glut.recording import ArrayRecorder
from fixedgl.glut.xvfb import virtual_display

TRACE_CASES = CASES + TRACE_ONLY
RUNNER_TIMEOUT = 180.0
TRACE_COLOR = (0.25, 0.5, 0.75, 1.0)          # the runner's answer to glGetFloatv(GL_CURRENT_COLOR)


def test_case_names_are_unique() -> None:
    assert len({c.name for c in CASES}) == len(CASES) - 2  # SolidTeapot(1) and WireTeapot(1) twice
    assert len({c.name for c in TRACE_ONLY} & {c.name for c in CASES}) == 0


def _unique(cases: list[ShapeCase]) -> list[ShapeCase]:
    """Cases with a name seen before get a suffix (the teapot drawn again after another size)."""
    seen: dict[str, int] = defaultdict(int)
    out = []
    for case in cases:
        seen[case.name] += 1
        name = case.name if seen[case.name] == 1 else f"{case.name}#{seen[case.name]}"
        out.append(ShapeCase(name, case.function, case.args, case.normals_visualized))
    return out


FEEDBACK_CASES = _unique(CASES)
ALL_TRACE_CASES = _unique(TRACE_CASES)


# --- the two sides ---------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def freeglut() -> dict[str, Any]:
    """Run the freeglut runner under a fresh Xvfb: feedback streams and call traces by case."""
    request = json.dumps({"cases": [c.to_json() for c in FEEDBACK_CASES],
                          "trace": [c.to_json() for c in ALL_TRACE_CASES]})
    env = dict(os.environ)
    env.pop("PYOPENGL_PLATFORM", None)            # GLX, the platform of freeglut's window
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(PROJECT_ROOT), env.get("PYTHONPATH")]))
    with virtual_display() as display, tempfile.TemporaryDirectory(prefix="fixedgl-freeglut-") as tmp:
        env["DISPLAY"] = display
        try:
            done = subprocess.run([sys.executable, "-m", "compat_tests.glut.freeglut_runner", tmp],
                                  input=request, capture_output=True, text=True, env=env,
                                  cwd=PROJECT_ROOT, timeout=RUNNER_TIMEOUT, check=False)
        except subprocess.TimeoutExpired:
            pytest.fail(f"the freeglut runner took longer than {RUNNER_TIMEOUT:g} s")
        assert done.returncode == 0, f"the freeglut runner failed ({done.returncode}):\n{done.stderr}"
        results = json.loads((Path(tmp) / "results.json").read_text())
        with np.load(Path(tmp) / "feedback.npz") as streams:
            results["streams"] = {name: streams[name].astype(np.float64).tolist() for name in streams.files}
    return results


def _fixedgl_feedback(case: ShapeCase) -> dict[str, Any]:
    checking = fixedgl.ERROR_CHECKING
    fixedgl.ERROR_CHECKING = False
    fixedgl.make_current(fixedgl.Context(WIDTH, HEIGHT))
    try:
        setup(GL)
        return feedback(GL, lambda _gl: draw(GLUT, case), size=FEEDBACK_SIZE)
    finally:
        fixedgl.make_current(None)
        fixedgl.ERROR_CHECKING = checking


@pytest.fixture(scope="module")
def fixed() -> dict[str, Any]:
    """fixedgl.GLUT's side, in the runner's order from fresh teapot caches (freeglut computes the
    teaset normals at the first call of the process)."""
    loop.reset()
    teapot.reset_caches()
    captures = {case.name: _fixedgl_feedback(case) for case in FEEDBACK_CASES}
    GLUT.glutInit()
    GLUT.glutCreateWindow("trace")          # the normal visualisation flag is per window
    traces, recorders = {}, {}
    try:
        for case in ALL_TRACE_CASES:
            GLUT.glutSetOption(GLUT.GLUT_GEOMETRY_VISUALIZE_NORMALS, int(case.normals_visualized))
            with drawing_to(ArrayRecorder(current_color=TRACE_COLOR)) as recorder:
                draw(GLUT, case)
            recorders[case.name] = recorder
            traces[case.name] = json.loads(json.dumps(recorder.to_json()))
    finally:
        loop.reset()
    return {"captures": captures, "traces": traces, "recorders": recorders}


def test_freeglut_ran_on_mesa_22_3(freeglut: dict[str, Any]) -> None:
    assert "Mesa 22.3" in freeglut["info"]["version"], freeglut["info"]


# --- 1. call traces ----------------------------------------------------------------------------------

def _same(a: Any, b: Any) -> bool:
    """Equal as GL would see it: floats bit for bit (NaN equals NaN), the rest exactly."""
    if isinstance(a, float) and isinstance(b, float):
        return a.hex() == b.hex() or (math.isnan(a) and math.isnan(b))
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return type(a) is type(b) and a == b


def _describe(call: list[Any] | None) -> str:
    if call is None:
        return "(no call)"
    parts = [f"[{len(v)} values]" if isinstance(v, list) and len(v) > 8 else repr(v) for v in call[1:]
             if not isinstance(v, dict)]
    arrays = next((v for v in call[1:] if isinstance(v, dict)), None)
    if arrays is not None:
        parts.append("{" + ", ".join(f"{k}: {len(v)} floats" for k, v in arrays.items()) + "}")
    return f"{call[0]}({', '.join(parts)})"


@pytest.mark.parametrize("case", ALL_TRACE_CASES, ids=lambda c: c.name)
def test_calls_match_freeglut(case: ShapeCase, freeglut: dict[str, Any], fixed: dict[str, Any]) -> None:
    theirs, ours = freeglut["trace"][case.name], fixed["traces"][case.name]
    for k in range(max(len(theirs), len(ours))):
        a = theirs[k] if k < len(theirs) else None
        b = ours[k] if k < len(ours) else None
        if a is None or b is None or not _same(a, b):
            detail = ""
            if a is not None and b is not None and a[0] == b[0] and isinstance(a[-1], dict):
                for name in a[-1]:
                    x, y = np.array(a[-1][name]), np.array(b[-1].get(name, []))
                    if x.shape == y.shape:
                        bad = np.nonzero(~((x == y) | (np.isnan(x) & np.isnan(y))))[0]
                        detail += f"\n    {name}: {len(bad)} values differ, first at {bad[:5].tolist()}"
            pytest.fail(f"{case.name}: call {k} differs ({len(theirs)} calls in freeglut, {len(ours)} in "
                        f"fixedgl):\n  freeglut {_describe(a)}\n  fixedgl  {_describe(b)}{detail}")


def test_trace_summary(freeglut: dict[str, Any], fixed: dict[str, Any]) -> None:
    """What the traces compared (run with -s to see it)."""
    calls = vertices = 0
    for case in ALL_TRACE_CASES:
        for call in freeglut["trace"][case.name]:
            calls += 1
            if call[0].startswith("glDraw"):
                vertices += len(call[-1].get("vertex", [])) // 3
    print(f"\nfreeglut traces: {len(ALL_TRACE_CASES)} cases, {calls} GL calls, {vertices} vertices drawn, "
          "compared bit for bit")
    assert vertices > 50_000


# --- 2. Mesa feedback --------------------------------------------------------------------------------

def compare(mesa: list[float], ours: list[float]) -> tuple[list[str], dict[str, float]]:
    """Differences (tokens exactly, fields within tolerance) and the largest difference per
    field group (window xy, window z, color)."""
    mesa_records, labels = feedback_layout(mesa, "GL_3D_COLOR")
    our_records, _ = feedback_layout(ours, "GL_3D_COLOR")
    if mesa_records != our_records:
        first = next((k for k, (m, f) in enumerate(zip(mesa_records, our_records)) if m != f),
                     min(len(mesa_records), len(our_records)))
        return ([f"records differ from #{first}: Mesa {mesa_records[first:first + 3]}, fixedgl "
                 f"{our_records[first:first + 3]} ({len(mesa_records)} vs {len(our_records)} records)"],
                {})
    problems: list[str] = []
    largest = {"xy": 0.0, "z": 0.0, "color": 0.0}
    for i, (m, f, (field, record, vertex)) in enumerate(zip(mesa, ours, labels)):
        if field not in FIELD_TOLERANCE:
            continue
        difference = abs(m - f)
        group = "xy" if field in ("x", "y") else "z" if field == "z" else "color"
        largest[group] = max(largest[group], difference)
        if not difference <= FIELD_TOLERANCE[field]:
            problems.append(f"value {i} (record #{record} {mesa_records[record]} vertex {vertex} {field}): "
                            f"Mesa {m!r}, fixedgl {f!r}")
    return problems, largest


def _nan_normals_drawn(recorder: ArrayRecorder) -> bool:
    return any(np.isnan(call[-1]["normal"]).any() for call in recorder.draws() if "normal" in call[-1])


@pytest.mark.parametrize("case", FEEDBACK_CASES, ids=lambda c: c.name)
def test_feedback_matches_mesa(case: ShapeCase, freeglut: dict[str, Any], fixed: dict[str, Any]) -> None:
    capture = fixed["captures"][case.name]
    counts = freeglut["feedback"][case.name]
    assert capture["parsed"] is True, capture["parsed"]
    assert (capture["entered"], capture["returned"]) == (counts["entered"], counts["returned"])
    problems, _ = compare(freeglut["streams"][case.name], capture["stream"])
    assert not problems, f"{case.name}: {len(problems)} differences:\n  " + "\n  ".join(problems[:10])


def test_only_the_teaspoon_has_nan_normals(fixed: dict[str, Any]) -> None:
    """freeglut's data gives NaN normals at the teaspoon's degenerate patch corners only (the
    traces show freeglut's are NaN at the same vertices; the feedback tests show the lighting)."""
    with_nan = {c.name for c in ALL_TRACE_CASES if _nan_normals_drawn(fixed["recorders"][c.name])}
    assert with_nan == {c.name for c in ALL_TRACE_CASES if "Teaspoon" in c.name}


def test_feedback_summary(freeglut: dict[str, Any], fixed: dict[str, Any]) -> None:
    """The largest differences per shape (run with -s to see them)."""
    by_shape: dict[str, dict[str, float]] = defaultdict(lambda: {"xy": 0.0, "z": 0.0, "color": 0.0})
    vertices: dict[str, int] = defaultdict(int)
    for case in FEEDBACK_CASES:
        stream = freeglut["streams"][case.name]
        _, largest = compare(stream, fixed["captures"][case.name]["stream"])
        shape = case.function.removeprefix("glut")
        for key, value in largest.items():
            by_shape[shape][key] = max(by_shape[shape][key], value)
        vertices[shape] += sum(1 for label in feedback_layout(stream, "GL_3D_COLOR")[1] if label[0] == "x")
    print(f"\nMesa feedback, freeglut vs fixedgl.GLUT ({len(FEEDBACK_CASES)} cases): largest differences")
    for shape, largest in by_shape.items():
        print(f"  {shape:28s} {vertices[shape]:6d} vertices   window xy {largest['xy']:.2g}   "
              f"z {largest['z']:.2g}   color {largest['color']:.2g}")
    assert sum(vertices.values()) > 50_000

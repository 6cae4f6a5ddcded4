"""fixedgl.GLU against the real libGLU (Mesa's libGLU.so.1 9.0, SGI's code) and Mesa 22.3.

1. **Call traces** (``glu/libglu_trace.py``): libGLU runs with its GL calls routed to Python
   through libglvnd's dispatch table, so every glBegin/glNormal3f/glTexCoord2f/glVertex3f (and
   glMultMatrix*, glTranslate*, glScale*, glOrtho) is seen with its exact arguments. fixedgl.GLU
   draws the same quadrics into a :class:`~fixedgl.glu.recording.Recorder`. The call sequences
   must be identical, floats bit for bit (sign of zero included), for every quadric state on 18
   shapes and a few states on 17 larger, clamped or invalid calls (errors reach the GLU_ERROR
   callback in both). Exceptions: normals libGLU reads from memory it never wrote
   (``Case.libglu_garbage``; see ``fixedgl/glu/quadrics.py``) are not compared.
   The matrix helpers' GL calls, gluProject/gluUnProject/gluUnProject4 and gluErrorString are
   compared the same way; gluLookAt and gluPickMatrix within float32 rounding, since libGLU hands
   GL float32 values there and fixedgl float64.
2. **Mesa feedback** (``glu/mesa_feedback.py``): PyOpenGL's ``OpenGL.GLU`` draws the same quadrics
   on OSMesa in GL_FEEDBACK mode (GL_4D_COLOR_TEXTURE), lit so that the colors of two runs give
   each vertex's normal (``cases.setup``). Mesa's feedback splits strips, fans and quads into
   triangles (and lines into segments); *calibration* primitives measure that split for each
   (mode, vertex count), so fixedgl's recorded vertices can be put in the same order and compared
   token by token, vertex by vertex: position, normal (via the colors) and texture coordinates.
3. **fixedgl's own feedback** (once ``fixedgl.GL`` has glFeedbackBuffer): fixedgl.GL + fixedgl.GLU
   draw the same scenes in feedback mode and the whole token streams are compared with Mesa's.

Run with ``-s`` to see the measured agreement. These tests need libglu1-mesa, libglvnd and
libosmesa6; without them they fail (they never skip).
"""

from __future__ import annotations

import math
from collections import defaultdict
from typing import Any

import numpy as np
import pytest

import fixedgl.GLU as GLU
from compat_tests.glu.cases import (
    GLU_ENUMS,
    RUNS,
    Case,
    all_cases,
    color_of,
    draw,
    parse_feedback,
    setup,
    window_of,
)
from compat_tests.glu.runner import run_script
from fixedgl.glu import constants as glu_constants
from fixedgl.glu import drawing_to
from fixedgl.glu.recording import Primitive, Recorder

CASES = all_cases()
FEEDBACK_CASES = [case for case in CASES if all(a <= 64 for a in case.args if isinstance(a, int))]
POSITION_TOLERANCE = 1e-6   # window z = 0.5 - z / 8 is rounded to float32 by Mesa
COLOR_TOLERANCE = 1e-6      # colors are the normal's components, computed exactly by Mesa
TEXCOORD_TOLERANCE = 0.0    # texture coordinates pass through feedback untouched


def fixedgl_calls(case: Case) -> Recorder:
    """What fixedgl.GLU sends to GL for ``case``, GLU_ERROR callbacks included."""
    with drawing_to(Recorder()) as recorder:
        quadric = GLU.gluNewQuadric()
        GLU.gluQuadricCallback(quadric, GLU.GLU_ERROR, lambda code: recorder.calls.append(("error", code)))
        draw(GLU, quadric, case)
        GLU.gluDeleteQuadric(quadric)
    return recorder


# --- 1. call traces ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def libglu_quadrics() -> dict[str, list[list[Any]]]:
    results = run_script("libglu_trace", {"ops": [{"kind": "quadric", "case": c.to_json()} for c in CASES]})
    return {case.name: result["calls"] for case, result in zip(CASES, results["results"], strict=True)}


def _same(a: float, b: float) -> bool:
    return a.hex() == b.hex() if not (math.isnan(a) and math.isnan(b)) else True


def compare_calls(libglu: list[list[Any]], fixed: list[tuple[Any, ...]], garbage: str | None = None
                  ) -> list[str]:
    """Where fixedgl's calls differ from libGLU's (floats bit for bit), skipping garbage normals."""
    problems: list[str] = []
    if [c[0] for c in libglu] != [c[0] for c in fixed]:
        names_l, names_f = [c[0] for c in libglu], [c[0] for c in fixed]
        first = next((k for k, (a, b) in enumerate(zip(names_l, names_f)) if a != b),
                     min(len(names_l), len(names_f)))
        return [f"call sequences differ at call {first}: libGLU {libglu[first:first + 3]}, "
                f"fixedgl {list(fixed[first:first + 3])} ({len(libglu)} vs {len(fixed)} calls)"]
    inside, fans = False, 0
    for k, (ours, theirs) in enumerate(zip(fixed, libglu)):
        name = ours[0]
        if name == "glBegin":
            inside = True
            fans += ours[1] == 6  # GL_TRIANGLE_FAN
        elif name == "glEnd":
            inside = False
        skip: set[int] = set()
        if name == "glNormal3f" and garbage:
            if garbage == "all normals" or (garbage.startswith("normals outside") and not inside):
                skip = {1, 2, 3}
            elif garbage.startswith("x and y") and fans == 1 and libglu[k + 1][:2] == ["glBegin", 6]:
                skip = {1, 2}
        for position, (a, b) in enumerate(zip(ours[1:], theirs[1:]), start=1):
            if position in skip:
                continue
            same = _same(float(a), float(b)) if isinstance(b, float) else a == b
            if not same:
                problems.append(f"call {k} {name}: argument {position}: libGLU {b!r}, fixedgl {a!r}")
    return problems


def test_case_names_are_unique() -> None:
    assert len({c.name for c in CASES}) == len(CASES)


def test_enum_values_are_glus() -> None:
    assert {name: int(getattr(glu_constants, name)) for name in GLU_ENUMS} == GLU_ENUMS


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.name)
def test_quadric_calls_match_libglu(case: Case, libglu_quadrics: dict[str, list[list[Any]]]) -> None:
    problems = compare_calls(libglu_quadrics[case.name], fixedgl_calls(case).calls, case.libglu_garbage())
    assert not problems, f"{case.name}: {len(problems)} differences:\n  " + "\n  ".join(problems[:12])


def test_libglu_trace_summary(libglu_quadrics: dict[str, list[list[Any]]]) -> None:
    """Counts what the traces compared (run with -s to see it)."""
    counts: dict[str, int] = defaultdict(int)
    largest: dict[str, float] = defaultdict(float)
    for case in CASES:
        for ours, theirs in zip(fixedgl_calls(case).calls, libglu_quadrics[case.name]):
            counts[ours[0]] += 1
            compared = ours[0] in ("glVertex3f", "glTexCoord2f") or (
                ours[0] == "glNormal3f" and not case.libglu_garbage())
            if compared:
                diff = max(abs(float(a) - float(b)) for a, b in zip(ours[1:], theirs[1:]))
                largest[ours[0]] = max(largest[ours[0]], diff)
    print(f"\nlibGLU traces: {len(CASES)} quadric calls, calls compared {dict(counts)}, "
          f"largest differences {dict(largest)}")
    assert counts["glVertex3f"] > 10000 and all(v == 0.0 for v in largest.values())


# --- matrix helpers, projections, strings --------------------------------------------------------

RNG = np.random.default_rng(20240611)
PERSPECTIVES = [[60.0, 1.5, 0.1, 100.0], [45.0, 1.0, 1.0, 10.0], [90.0, 0.5, 2.0, 3.0],
                [1e-3, 1.0, 0.1, 1.0], [179.0, 2.0, 0.01, 1e4], [-30.0, 1.0, 1.0, 5.0],
                [360.0, 1.0, 1.0, 2.0], [0.0, 1.0, 1.0, 2.0], [60.0, 0.0, 1.0, 2.0], [60.0, 1.0, 3.0, 3.0],
                *[[float(RNG.uniform(1, 170)), float(RNG.uniform(0.2, 4)), float(RNG.uniform(0.01, 2)),
                   float(RNG.uniform(3, 1000))] for _ in range(40)]]
LOOKATS = [[0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0], [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 0.0, 0.0, 1.0],
           [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
           *[[float(v) for v in RNG.uniform(-10, 10, 9)] for _ in range(40)]]
ORTHO2DS = [[0.0, 640.0, 0.0, 480.0], [-1.0, 1.0, -1.0, 1.0], [3.5, -2.0, 7.0, 7.0]]
PICKS = [[10.0, 20.0, 3.0, 4.0, [0, 0, 100, 80]], [50.5, 12.25, 5.0, 5.0, [10, 20, 200, 100]],
         [1.0, 1.0, 0.0, 1.0, [0, 0, 10, 10]], [1.0, 1.0, 1.0, -1.0, [0, 0, 10, 10]],
         *[[float(RNG.uniform(0, 500)), float(RNG.uniform(0, 500)), float(RNG.uniform(0.5, 20)),
            float(RNG.uniform(0.5, 20)), [int(v) for v in RNG.integers(-50, 50, 2)]
            + [int(v) for v in RNG.integers(1, 1000, 2)]] for _ in range(40)]]


def _random_matrix(kind: str) -> list[float]:
    if kind == "singular":
        return [0.0] * 16
    m = RNG.normal(size=(4, 4))
    if kind == "affine":
        m[3] = (0.0, 0.0, 0.0, 1.0)
    return [float(v) for v in m.T.reshape(-1)]  # column-major


PERSPECTIVE_44 = [1.5, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, -1.2, -1.0, 0.0, 0.0, -2.2, 0.0]
PROJECTS = [[float(v) for v in RNG.uniform(-5, 5, 3)] + [_random_matrix("affine"), m, [0, 0, 640, 480]]
            for m in [_random_matrix("general") for _ in range(30)] + [PERSPECTIVE_44] * 10]
IDENTITY = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
PROJECTS += [[0.0, 0.0, 0.0, IDENTITY, PERSPECTIVE_44, [0, 0, 10, 10]]]  # eye z = 0 in a perspective: w = 0
UNPROJECTS = [[float(RNG.uniform(0, 640)), float(RNG.uniform(0, 480)), float(RNG.uniform(0, 1)),
               _random_matrix("affine"), m, [int(RNG.integers(-10, 10)), 5, 640, 480]]
              for m in [_random_matrix("general") for _ in range(30)] + [PERSPECTIVE_44] * 10]
UNPROJECTS += [[1.0, 2.0, 0.5, _random_matrix("singular"), PERSPECTIVE_44, [0, 0, 10, 10]]]
UNPROJECT4S = [[*args[:3], float(RNG.uniform(0.5, 2)), *args[3:], float(RNG.uniform(0, 0.4)),
                float(RNG.uniform(0.6, 1))] for args in UNPROJECTS]
ERROR_CODES = [*range(0x500, 0x508), 0x8031, *range(100900, 100905), *range(100150, 100158),
               *range(100250, 100289), 1, 12345, 100000]


@pytest.fixture(scope="module")
def libglu_helpers() -> dict[str, list[Any]]:
    ops: dict[str, list[dict[str, Any]]] = {
        "gluPerspective": [{"kind": "calls", "function": "gluPerspective", "args": a} for a in PERSPECTIVES],
        "gluLookAt": [{"kind": "calls", "function": "gluLookAt", "args": a} for a in LOOKATS],
        "gluOrtho2D": [{"kind": "calls", "function": "gluOrtho2D", "args": a} for a in ORTHO2DS],
        "gluPickMatrix": [{"kind": "calls", "function": "gluPickMatrix", "args": a} for a in PICKS],
        "gluProject": [{"kind": "project", "function": "gluProject", "args": a} for a in PROJECTS],
        "gluUnProject": [{"kind": "project", "function": "gluUnProject", "args": a} for a in UNPROJECTS],
        "gluUnProject4": [{"kind": "project", "function": "gluUnProject4", "args": a} for a in UNPROJECT4S],
        "gluErrorString": [{"kind": "string", "function": "gluErrorString", "args": [c]}
                           for c in ERROR_CODES],
        "gluGetString": [{"kind": "string", "function": "gluGetString", "args": [c]}
                         for c in (100800, 100801, 0, 7)],
    }
    flat = [op for group in ops.values() for op in group]
    results = iter(run_script("libglu_trace", {"ops": flat})["results"])
    return {name: [next(results) for _ in group] for name, group in ops.items()}


def _helper_calls(function: str, args: list[Any]) -> list[tuple[Any, ...]]:
    with drawing_to(Recorder()) as recorder:
        getattr(GLU, function)(*args)
    return recorder.calls


@pytest.mark.parametrize("function, arguments", [("gluPerspective", PERSPECTIVES), ("gluOrtho2D", ORTHO2DS)])
def test_matrix_helpers_are_libglus_bit_for_bit(function: str, arguments: list[Any],
                                                libglu_helpers: dict[str, list[Any]]) -> None:
    for args, theirs in zip(arguments, libglu_helpers[function], strict=True):
        problems = compare_calls(theirs["calls"], _helper_calls(function, args))
        assert not problems, f"{function}{tuple(args)}: {problems}"


def test_look_at_agrees_with_libglu_to_float32(libglu_helpers: dict[str, list[Any]]) -> None:
    worst = 0.0
    for args, theirs in zip(LOOKATS, libglu_helpers["gluLookAt"], strict=True):
        ours = _helper_calls("gluLookAt", args)
        assert [c[0] for c in ours] == ["glMultMatrixd", "glTranslated"]
        assert [c[0] for c in theirs["calls"]] == ["glMultMatrixf", "glTranslated"]
        assert list(ours[1]) == theirs["calls"][1]
        worst = max(worst, max(abs(a - b) for a, b in zip(ours[0][1:], theirs["calls"][0][1:])))
    print(f"\ngluLookAt: fixedgl (float64) vs libGLU (float32): largest matrix difference {worst:.3g}")
    assert worst < 1e-6


def test_pick_matrix_is_libglus_before_rounding(libglu_helpers: dict[str, list[Any]]) -> None:
    """libGLU computes gluPickMatrix in double and rounds on calling glTranslatef/glScalef."""
    for args, theirs in zip(PICKS, libglu_helpers["gluPickMatrix"], strict=True):
        ours = _helper_calls("gluPickMatrix", args)
        assert [c[0] for c in ours] == [c[0].replace("f", "d") for c in theirs["calls"]]
        for mine, libglu in zip(ours, theirs["calls"]):
            assert [float(np.float32(v)) for v in mine[1:]] == libglu[1:], args


@pytest.mark.parametrize("function, arguments", [
    ("gluProject", PROJECTS), ("gluUnProject", UNPROJECTS), ("gluUnProject4", UNPROJECT4S)])
def test_projections_are_libglus_bit_for_bit(function: str, arguments: list[Any],
                                             libglu_helpers: dict[str, list[Any]]) -> None:
    failures = 0
    for args, theirs in zip(arguments, libglu_helpers[function], strict=True):
        if theirs["value"] is None:
            failures += 1
            with pytest.raises(ValueError, match="Projection failed"):
                getattr(GLU, function)(*args)
        else:
            assert list(getattr(GLU, function)(*args)) == theirs["value"], args
    assert failures == 1  # the one singular (or w = 0) case of each list


def test_error_strings_are_libglus(libglu_helpers: dict[str, list[Any]]) -> None:
    for code, theirs in zip(ERROR_CODES, libglu_helpers["gluErrorString"], strict=True):
        ours = GLU.gluErrorString(code)
        assert (None if ours is None else ours.decode("latin-1")) == theirs["value"], code


def test_get_string(libglu_helpers: dict[str, list[Any]]) -> None:
    version, extensions, *invalid = (r["value"] for r in libglu_helpers["gluGetString"])
    assert GLU.gluGetString(GLU.GLU_VERSION).decode() == version == "1.3"
    assert "GLU_EXT_nurbs_tessellator" in extensions
    assert GLU.gluGetString(GLU.GLU_EXTENSIONS) == b""  # fixedgl has neither NURBS nor tessellation
    assert invalid == [None, None] and GLU.gluGetString(0) is None and GLU.gluGetString(7) is None


# --- 2. Mesa feedback --------------------------------------------------------------------------

def _buffer_size(primitives: list[Primitive]) -> int:
    return 64 + sum(3 * 14 * len(p) + 16 for p in primitives)  # at most 3 tokens per vertex


@pytest.fixture(scope="module")
def mesa_feedback() -> dict[str, Any]:
    recordings = {case.name: fixedgl_calls(case).primitives() for case in FEEDBACK_CASES}
    shapes = sorted({(p.mode, len(p)) for prims in recordings.values() for p in prims})
    request = {"cases": [{"case": c.to_json(), "size": _buffer_size(recordings[c.name])}
                         for c in FEEDBACK_CASES],
               "calibrations": [list(s) for s in shapes]}
    output = run_script("mesa_feedback", request)
    calibrations = {}
    for shape, stream in zip(shapes, output["calibrations"], strict=True):
        calibrations[shape] = [(token, [int(round(v[8])) for v in vertices])  # s numbers the vertex
                               for token, vertices in parse_feedback(stream)]
    cases = dict(zip((c.name for c in FEEDBACK_CASES), output["cases"], strict=True))
    return {"info": output["info"], "cases": cases, "calibrations": calibrations, "recordings": recordings}


def expected_feedback(primitives: list[Primitive], calibrations: dict[tuple[int, int], Any], run: str
                      ) -> list[tuple[int, list[list[float]]]]:
    """fixedgl's recorded vertices in the records Mesa's feedback makes of those primitives."""
    records = []
    for p in primitives:
        for token, indices in calibrations[(p.mode, len(p))]:
            records.append((token, [[*window_of(run, p.vertices[k]), *color_of(run, p.normals[k]),
                                     *p.texcoords[k]] for k in indices]))
    return records


def compare_feedback(stream: list[float], expected: list[tuple[int, list[list[float]]]],
                     compare_colors: bool) -> tuple[list[str], dict[str, float]]:
    """Differences beyond tolerance, and the largest difference per quantity."""
    worst = {"position": 0.0, "color": 0.0, "texcoord": 0.0}
    mesa = parse_feedback(stream)
    if [r[0] for r in mesa] != [r[0] for r in expected] or any(
            len(m[1]) != len(e[1]) for m, e in zip(mesa, expected)):
        return [f"token sequences differ: Mesa {len(mesa)} records, expected {len(expected)}: "
                f"{[r[0] for r in mesa][:8]} vs {[r[0] for r in expected][:8]}"], worst
    problems = []
    for k, (m, e) in enumerate(zip(mesa, expected)):
        for v, (mv, ev) in enumerate(zip(m[1], e[1])):
            diff = np.abs(np.asarray(mv, dtype=np.float64) - np.asarray(ev, dtype=np.float64))
            parts = {"position": diff[0:4].max(), "color": diff[4:8].max(), "texcoord": diff[8:12].max()}
            if not compare_colors:
                parts["color"] = 0.0
            for key, value in parts.items():
                worst[key] = max(worst[key], float(value))
            if (parts["position"] > POSITION_TOLERANCE or parts["color"] > COLOR_TOLERANCE
                    or parts["texcoord"] > TEXCOORD_TOLERANCE):
                problems.append(f"record {k} vertex {v}: Mesa {mv}, expected {ev}")
    return problems, worst


def test_mesa_is_the_reference_version(mesa_feedback: dict[str, Any]) -> None:
    assert "Mesa 22.3" in mesa_feedback["info"]["version"], mesa_feedback["info"]


@pytest.mark.parametrize("case", FEEDBACK_CASES, ids=lambda c: c.name)
def test_mesa_feedback_matches_fixedgl_glu(case: Case, mesa_feedback: dict[str, Any]) -> None:
    result = mesa_feedback["cases"][case.name]
    assert "error" not in result, result.get("error")
    for run in RUNS:
        expected = expected_feedback(mesa_feedback["recordings"][case.name], mesa_feedback["calibrations"],
                                     run)
        problems, _ = compare_feedback(result[run], expected, compare_colors=case.libglu_garbage() is None)
        assert not problems, (f"{case.name}, run {run}: {len(problems)} differences:\n  "
                              + "\n  ".join(problems[:8]))


def test_mesa_feedback_summary(mesa_feedback: dict[str, Any]) -> None:
    """The largest per-vertex differences over every case (run with -s to see them)."""
    worst = {"position": 0.0, "color": 0.0, "texcoord": 0.0}
    vertices = 0
    for case in FEEDBACK_CASES:
        result = mesa_feedback["cases"][case.name]
        for run in RUNS:
            expected = expected_feedback(mesa_feedback["recordings"][case.name],
                                         mesa_feedback["calibrations"], run)
            _, largest = compare_feedback(result.get(run, []), expected, case.libglu_garbage() is None)
            vertices += sum(len(r[1]) for r in expected)
            worst = {k: max(worst[k], largest[k]) for k in worst}
    print(f"\nMesa feedback vs fixedgl.GLU: {len(FEEDBACK_CASES)} cases x 2 runs, {vertices} vertices; "
          f"largest differences: window position {worst['position']:.3g}, normal (lit color) "
          f"{worst['color']:.3g}, texcoord {worst['texcoord']:.3g}")
    assert vertices > 10000


# --- 3. fixedgl's own feedback ---------------------------------------------------------------------

def fixedgl_feedback(case: Case, size: int) -> dict[str, list[float]]:
    """fixedgl.GL + fixedgl.GLU in the runs' state, in feedback mode: the raw streams."""
    import fixedgl
    import fixedgl.GL as fgl
    from compat_tests.scenes.capture import feedback

    checking, previous = fixedgl.ERROR_CHECKING, fixedgl.current_context()
    fixedgl.ERROR_CHECKING = False
    fixedgl.make_current(fixedgl.Context())
    try:
        quadric = GLU.gluNewQuadric()
        streams = {}
        for run in RUNS:
            setup(fgl, run)
            capture = feedback(fgl, lambda gl: draw(GLU, quadric, case), "GL_4D_COLOR_TEXTURE", size)
            assert capture["parsed"] is True, capture["parsed"]
            streams[run] = capture["stream"]
        assert fgl.glGetError() == fgl.GL_NO_ERROR
        return streams
    finally:
        fixedgl.make_current(previous)
        fixedgl.ERROR_CHECKING = checking


# Every draw style, except where libGLU's normals (hence Mesa's colors) are undefined.
STREAM_CASES = [case for case in FEEDBACK_CASES if case.libglu_garbage() is None]


@pytest.mark.parametrize("case", STREAM_CASES, ids=lambda c: c.name)
def test_fixedgl_feedback_matches_mesa(case: Case, mesa_feedback: dict[str, Any]) -> None:
    """The whole stream, with the pipeline's feedback tolerances (compat_tests.scenes.capture)."""
    from compat_tests.scenes.capture import compare_feedback_streams

    mesa = mesa_feedback["cases"][case.name]
    fixed = fixedgl_feedback(case, _buffer_size(mesa_feedback["recordings"][case.name]))
    for run in RUNS:
        problems = compare_feedback_streams(mesa[run], fixed[run], "GL_4D_COLOR_TEXTURE", f"run {run}")
        assert not problems, f"{case.name}: " + "\n  ".join(problems)


def test_fixedgl_feedback_summary(mesa_feedback: dict[str, Any]) -> None:
    """The largest differences between the two streams, per field group (run with -s)."""
    from compat_tests.scenes.capture import FIELD_GROUP, feedback_layout

    worst: dict[str, float] = defaultdict(float)
    values = 0
    for case in STREAM_CASES:
        mesa = mesa_feedback["cases"][case.name]
        fixed = fixedgl_feedback(case, _buffer_size(mesa_feedback["recordings"][case.name]))
        for run in RUNS:
            if len(mesa[run]) != len(fixed[run]):
                continue  # reported by test_fixedgl_feedback_matches_mesa
            _, labels = feedback_layout(mesa[run], "GL_4D_COLOR_TEXTURE")
            for m, f, (field, _, _) in zip(mesa[run], fixed[run], labels):
                group = FIELD_GROUP.get(field, field)
                worst[group] = max(worst[group], abs(m - f))
                values += 1
    print(f"\nfixedgl feedback vs Mesa feedback, {len(STREAM_CASES)} cases x 2 runs, {values} values: "
          f"largest differences {dict(worst)}")
    assert values > 10000

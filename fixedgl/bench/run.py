"""``python -m fixedgl bench``: fixedgl.light's evaluators and Mesa's, side by side in one run.

    python -m fixedgl bench [--vertices N] [--repeats R] [--plot FILE.png] [--markdown FILE.md]

On the three scenes of :mod:`fixedgl.bench.scenes` (N = 1M vertices by default):

* fixedgl float32 fused: the numba kernels (:mod:`fixedgl.lighting.fused`), on every CPU the
  process may use; and "fused, 1 thread": the same with the calling thread pinned to one CPU
  (Linux), the fair match for Mesa, whose vertex processing runs on the calling thread only;
* fixedgl float32 numpy plan: the same evaluator on its numpy plans (``use_kernels("numpy")``);
* fixedgl float64 reference: the spec's equations, literally (timed once: it is slow);
* Mesa llvmpipe and Mesa softpipe: Mesa 22.3's fixed-function vertex program through OSMesa, in
  subprocesses (:mod:`fixedgl.bench.mesa`), GL_RASTERIZER_DISCARD: vertex processing only.
  softpipe interprets the program and is slow, so it is timed on the first
  ``min(N, 100k)`` vertices and its cost given per vertex (ms per 1M vertices, Mvertex/s).

The rows above time fixedgl's lighting alone against Mesa's whole vertex stage. The like-for-like
table then times the same draw on both sides: fixedgl's own ``glDrawArrays(GL_POINTS, 0, N)`` of
the client arrays with GL_RASTERIZER_DISCARD (:class:`FixedglDraw`: transform, lighting, clip
test, nothing rasterized), on every CPU the process may use and pinned to one, against the
llvmpipe rows' draws, timed in the same rounds.

Protocol. Each fixedgl evaluator is warmed up with one full-size call first (the fused kernels
compile or load from the disk cache there; the numpy plan is built): that time is reported apart,
with the fused kernels' compile/load counts (fixedgl's glDrawArrays: a first draw of 8192
vertices). Then R rounds (R = 7 by default), each timing every scene on every implementation
once, in turn (llvmpipe, fused, fused 1 thread, numpy plan, glDrawArrays, glDrawArrays 1 thread,
softpipe), so that Mesa and fixedgl are measured side by side on this shared machine; a row's
time is its best round. The float64 reference is timed once after its warm-up call. A fixedgl
result is dropped before the next call, as in a frame loop.

Errors: per vertex the largest RGBA difference from the float64 reference (the conformance
harness's measure); the table gives the worst and the mean. For fixedgl over all N vertices and
every color it returns (front and back under two-sided lighting); for Mesa over the front primary
colors of the first ``min(N, 20k)`` vertices, read through GL feedback (points face front).

``--plot FILE.png`` also runs two sweeps and writes three plots next to FILE: ``STEM-time-error.png``
(time per 1M vertices against worst error, a point per implementation and scene),
``STEM-vertices.png`` (time of one call against the vertex count, 1e3 to 1e7, scene b) and
``STEM-lights.png`` (time against the number of lights on, 0 to 8, scene c's spots with all eight
set up). The sweeps use 5 rounds (the numpy plan: 1 round and up to 1M vertices; 2 rounds for
the lights). ``--markdown FILE.md`` writes the table, the warm-up and the sweeps as Markdown
(``benchmarks/bench_lighting.py`` writes docs/bench/).
"""

from __future__ import annotations

import math
import os
import platform
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

import fixedgl
import fixedgl.GL as gl
from fixedgl.bench.scenes import SCENES, geometry, scene_setup, spots_name

IMPLEMENTATIONS = {
    "fused": "fixedgl float32 fused",
    "fused1": "fixedgl float32 fused, 1 thread",
    "numpy": "fixedgl float32 numpy plan",
    "float64": "fixedgl float64 reference",
    "llvmpipe": "Mesa llvmpipe",
    "softpipe": "Mesa softpipe",
}
# The like-for-like rows: fixedgl's own glDrawArrays(GL_POINTS) with GL_RASTERIZER_DISCARD, the
# draw Mesa's rows time (vertex pipeline, clip test, nothing rasterized); on every CPU the process
# may use, or pinned to one (the fused lighting kernels then run on the calling thread alone).
DRAW_MODES = {"draw": "fixedgl glDrawArrays", "draw1": "fixedgl glDrawArrays, 1 thread"}
ONE_THREAD_MODES = ("fused1", "draw1")
FIXEDGL_MODES = ("fused", "fused1", "numpy", "float64")
TIMED_MODES = ("fused", "fused1", "numpy")  # timed in every round (float64: once)
MESA_DRIVERS = ("llvmpipe", "softpipe")
SOFTPIPE_VERTICES = 100_000
FEEDBACK_VERTICES = 20_000
SWEEP_MAX = 10_000_000
SWEEP_ROUNDS = 5
SWEEP_WARM_VERTICES = 8192  # above FUSED_MIN_VERTICES: compiles the fused kernel, builds the plan
SWEEP_NUMPY_MAX = 1_000_000  # the numpy plan's vertex sweep stops here (10 s a call at 1e7)
SWEEP_NUMPY_ROUNDS = 2  # the numpy plan's rounds in the light sweep (1 in the vertex sweep)
OUTPUTS = ("primary", "secondary", "back_primary", "back_secondary")
PLOTS = {"time-error": "time against error", "vertices": "vertex count", "lights": "lights on"}


@dataclass
class Row:
    scene: str
    implementation: str  # a key of IMPLEMENTATIONS
    seconds: float  # the best time of one call on ``count`` vertices
    count: int
    worst: float = math.nan  # largest per-vertex RGBA difference from the float64 reference
    mean: float = math.nan
    compared: int = 0  # vertices the errors are over

    @property
    def ms_per_million(self) -> float:
        """Milliseconds per 1M vertices."""
        return self.seconds / self.count * 1e9

    @property
    def mvertices(self) -> float:
        return self.count / self.seconds / 1e6


@dataclass
class Results:
    count: int
    repeats: int
    softpipe_count: int
    feedback_count: int
    rows: list[Row] = field(default_factory=list)
    warmup: dict[str, dict[str, float]] = field(default_factory=dict)  # scene -> impl -> first call s
    kernels: dict[str, Any] = field(default_factory=dict)  # KERNEL_STATS after the warm-ups
    mesa: dict[str, str] = field(default_factory=dict)  # driver -> renderer, version
    mesa_missing: dict[str, str] = field(default_factory=dict)  # driver -> why not measured
    threads: int = 1
    fused_kernels: bool = True  # False: numba missing, the "fused" rows ran the numpy plan
    seconds: float = 0.0  # the main measurement (without the sweeps)
    sweep_seconds: float = 0.0
    vertex_sweep: dict[str, dict[int, float]] = field(default_factory=dict)  # impl -> count -> s
    light_sweep: dict[str, dict[int, float]] = field(default_factory=dict)  # impl -> lights -> ms/1M
    sweep_count: int = 0  # vertices of the light sweep
    draws: dict[tuple[str, str], float] = field(default_factory=dict)  # (scene, DRAW_MODES key) -> s

    def draw_ratio(self, scene: str, mode: str) -> float:
        """How many times faster than llvmpipe's glDrawArrays fixedgl's is (NaN without llvmpipe)."""
        reference = self.row(scene, "llvmpipe")
        return reference.seconds / self.draws[scene, mode] if reference else math.nan

    def row(self, scene: str, implementation: str) -> Row | None:
        return next((r for r in self.rows if r.scene == scene and r.implementation == implementation), None)

    def speedup(self, row: Row) -> float:
        """How many times faster than llvmpipe per vertex (NaN without llvmpipe)."""
        reference = self.row(row.scene, "llvmpipe")
        return reference.ms_per_million / row.ms_per_million if reference else math.nan


def one_thread_available() -> bool:
    return hasattr(os, "sched_setaffinity") and hasattr(os, "sched_getaffinity")


@contextmanager
def _threads(mode: str) -> Iterator[None]:
    """For ONE_THREAD_MODES: the calling thread pinned to one CPU, so the fused kernels run on it
    alone (they split a batch over ``len(os.sched_getaffinity(0))`` threads), as Mesa's vertex
    processing runs on the calling thread only."""
    if mode not in ONE_THREAD_MODES:
        yield
        return
    cpus = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(cpus)})
    try:
        yield
    finally:
        os.sched_setaffinity(0, cpus)


class FixedglScene:
    """A fixedgl context holding one scene's state, lit with one of FIXEDGL_MODES."""

    def __init__(self, setup: Callable[[Any], None]) -> None:
        self.context = fixedgl.Context()
        fixedgl.make_current(self.context)
        setup(gl)

    def _prepare(self, mode: str) -> str:
        from fixedgl.lighting.kernels import use_kernels

        use_kernels("numpy" if mode == "numpy" else "fused")
        fixedgl.make_current(self.context)
        return "float64" if mode == "float64" else "float32"

    def light(self, vertices: np.ndarray, normals: np.ndarray, mode: str) -> tuple[Any, float]:
        """(the Lit, seconds of the call)."""
        precision = self._prepare(mode)
        with _threads(mode):
            start = time.perf_counter()
            lit = fixedgl.light(vertices, normals, precision=precision)
            return lit, time.perf_counter() - start

    def time(self, vertices: np.ndarray, normals: np.ndarray, mode: str, repeats: int = 1) -> float:
        """Best seconds of ``repeats`` calls. Each result is dropped before the next call, as a
        frame loop does (the fused kernels then reuse its output buffers)."""
        precision = self._prepare(mode)
        best = math.inf
        with _threads(mode):
            for _ in range(repeats):
                start = time.perf_counter()
                lit = fixedgl.light(vertices, normals, precision=precision)
                best = min(best, time.perf_counter() - start)
                del lit
        return best


class FixedglDraw:
    """A fixedgl context set up as Mesa's process is (:mod:`fixedgl.bench.mesa`): its viewport and
    projection, one scene's state, GL_RASTERIZER_DISCARD on, ``vertices`` and ``normals`` as client
    arrays; timed by drawing them with glDrawArrays(GL_POINTS), as Mesa's rows are."""

    def __init__(self, setup: Callable[[Any], None], vertices: np.ndarray, normals: np.ndarray) -> None:
        from fixedgl.bench.mesa import PROJECTION
        from fixedgl.conformance.worker import SIZE

        self.context, self.count = fixedgl.Context(), len(vertices)
        fixedgl.make_current(self.context)
        gl.glViewport(0, 0, SIZE, SIZE)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(*PROJECTION)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        setup(gl)
        gl.glEnable(gl.GL_RASTERIZER_DISCARD)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)

    def time(self, mode: str, count: int | None = None) -> float:
        """Seconds of one glDrawArrays of the first ``count`` vertices (all by default) and glFinish."""
        from fixedgl.lighting.kernels import use_kernels

        use_kernels("fused")
        fixedgl.make_current(self.context)
        with _threads(mode):
            start = time.perf_counter()
            gl.glDrawArrays(gl.GL_POINTS, 0, self.count if count is None else count)
            gl.glFinish()
            seconds = time.perf_counter() - start
        error = gl.glGetError()
        if error:
            raise RuntimeError(f"fixedgl glDrawArrays: glGetError {error:#x}")
        return seconds


def colors(lit: Any) -> dict[str, np.ndarray]:
    """Float64 copies of the colors ``lit`` holds (back colors only under two-sided lighting)."""
    return {name: np.array(getattr(lit, name), dtype=np.float64) for name in OUTPUTS
            if getattr(lit, name) is not None}


def vertex_error(lit: Any, reference: dict[str, np.ndarray]) -> np.ndarray:
    """Per vertex, the largest RGBA difference over every color of ``reference``."""
    error = np.zeros(len(reference["primary"]))
    for name, expected in reference.items():
        error = np.maximum(error, np.max(np.abs(np.asarray(getattr(lit, name), dtype=np.float64) - expected),
                                         axis=-1))
    return error


def best_of_rounds(jobs: list[tuple[Any, Callable[[], float], int]], rounds: int) -> dict[Any, float]:
    """Run each job (key, function returning seconds, its number of rounds) once per round, all
    jobs in turn within a round; the best seconds per key."""
    best: dict[Any, float] = {}
    for r in range(rounds):
        for key, job, limit in jobs:
            if r < limit:
                best[key] = min(best.get(key, math.inf), job())
    return best


_STARTED = time.perf_counter()
CALLS_PER_TIMING = 3  # consecutive calls per timing of the fast implementations (best taken)


def _progress(message: str) -> None:
    print(f"[{time.perf_counter() - _STARTED:5.0f} s] {message}", file=sys.stderr, flush=True)


def measure(count: int, repeats: int, mesa: dict[str, Any], softpipe_count: int = SOFTPIPE_VERTICES,
            feedback_count: int = FEEDBACK_VERTICES) -> Results:
    """The table's measurements (see the module's docstring); ``mesa``: driver -> MesaProcess."""
    from fixedgl.lighting.fused import KERNEL_STATS, thread_count
    from fixedgl.lighting.kernels import kernels_in_use, use_kernels

    started = time.perf_counter()
    softpipe_count, feedback_count = min(count, softpipe_count), min(count, feedback_count)
    results = Results(count, repeats, softpipe_count, feedback_count, threads=thread_count())
    use_kernels("fused")
    results.fused_kernels = kernels_in_use() == "fused"
    modes = [mode for mode in TIMED_MODES if mode not in ONE_THREAD_MODES or one_thread_available()]
    draw_modes = [mode for mode in DRAW_MODES if mode not in ONE_THREAD_MODES or one_thread_available()]
    vertices, normals = geometry(count)
    scenes = {name: FixedglScene(setup) for name, setup in SCENES.items()}
    draws = {name: FixedglDraw(setup, vertices, normals) for name, setup in SCENES.items()}
    errors: dict[tuple[str, str], np.ndarray] = {}
    timed: dict[tuple[str, str], float] = {}
    compiled, loaded = KERNEL_STATS.compiled, KERNEL_STATS.loaded
    compile_seconds, load_seconds = KERNEL_STATS.compile_seconds, KERNEL_STATS.load_seconds
    front: dict[str, np.ndarray] = {}  # the reference's front colors of the feedback vertices
    for name, scene in scenes.items():
        _progress(f"warm-up, errors and float64 on {name} ...")
        warm = results.warmup.setdefault(name, {})
        lit, warm["float64"] = scene.light(vertices, normals, "float64")
        reference = colors(lit)
        del lit
        front[name] = reference["primary"][:feedback_count]
        timed[name, "float64"] = scene.time(vertices, normals, "float64")
        errors[name, "float64"] = np.zeros(count)
        for mode in modes:
            lit, warm[mode] = scene.light(vertices, normals, mode)
            errors[name, mode] = vertex_error(lit, reference)
            del lit
        del reference
        for mode in draw_modes:  # the first draw of a state compiles or loads its fused kernel
            warm[mode] = draws[name].time(mode, min(count, SWEEP_WARM_VERTICES))
    results.kernels = {"compiled": KERNEL_STATS.compiled - compiled, "loaded": KERNEL_STATS.loaded - loaded,
                       "compile_seconds": KERNEL_STATS.compile_seconds - compile_seconds,
                       "load_seconds": KERNEL_STATS.load_seconds - load_seconds}
    for driver, process in mesa.items():
        results.mesa[driver] = f"{process.renderer}, {process.version}"
        for name in SCENES:
            _progress(f"Mesa {driver}: feedback of {name} ...")
            try:
                mesa_colors = process.feedback(name, count, feedback_count)
            except RuntimeError as exc:  # the row stays, its errors not measured
                _progress(f"Mesa {driver}: no feedback of {name}: {exc}")
                mesa_colors = np.full_like(front[name], np.nan)
            errors[name, driver] = np.max(np.abs(mesa_colors - front[name]), axis=-1)
    counts = {**dict.fromkeys(FIXEDGL_MODES, count), "llvmpipe": count, "softpipe": softpipe_count}

    # Each timing of a round is the best of a few consecutive calls (draws), on both sides: a
    # frame loop's steady state, not the first call after another implementation ran.
    def mesa_job(driver: str, name: str) -> Callable[[], float]:
        def job() -> float:
            seconds, first = mesa[driver].time(name, count, counts[driver],
                                               1 if driver == "softpipe" else CALLS_PER_TIMING)
            results.warmup[name].setdefault(driver, first)  # the first draw compiles the vertex program
            return seconds
        return job

    def fixedgl_job(name: str, mode: str) -> Callable[[], float]:
        calls = CALLS_PER_TIMING if mode in ("fused", "fused1") else 1
        return lambda: scenes[name].time(vertices, normals, mode, calls)

    jobs: list[tuple[Any, Callable[[], float], int]] = []
    for name in SCENES:
        if "llvmpipe" in mesa:
            jobs.append(((name, "llvmpipe"), mesa_job("llvmpipe", name), repeats))
        jobs += [((name, mode), fixedgl_job(name, mode), repeats) for mode in modes]
        jobs += [((name, mode), lambda d=draws[name], m=mode: d.time(m), repeats) for mode in draw_modes]
        if "softpipe" in mesa:
            jobs.append(((name, "softpipe"), mesa_job("softpipe", name), repeats))
    _progress(f"{repeats} rounds of {len(jobs)} timings ...")
    timed.update(best_of_rounds(jobs, repeats))
    results.draws = {key: timed.pop(key) for key in list(timed) if key[1] in DRAW_MODES}
    for name in SCENES:
        for implementation in IMPLEMENTATIONS:
            if (name, implementation) in timed:
                error = errors[name, implementation]
                results.rows.append(Row(name, implementation, timed[name, implementation],
                                        counts[implementation], float(error.max()), float(error.mean()),
                                        len(error)))
    fixedgl.make_current(None)
    results.seconds = time.perf_counter() - started
    return results


def sweep_counts(high: int, low: int = 1000) -> list[int]:
    """1e3, 3e3, 1e4, ... up to ``high`` (and ``high`` itself)."""
    counts = [c for k in range(3, 9) for c in (10**k, 3 * 10**k) if low <= c <= high]
    return counts + [high] if high not in counts and high >= low else counts


def sweep(results: Results, mesa: dict[str, Any], sweep_max: int = SWEEP_MAX, rounds: int = SWEEP_ROUNDS
          ) -> None:
    """The vertex-count sweep (scene b) and the light-count sweep (scene c's spots, 0..8 on)."""
    started = time.perf_counter()
    scene_b = list(SCENES)[1]
    counts = sweep_counts(sweep_max)
    vertices, normals = geometry(counts[-1])
    b = FixedglScene(SCENES[scene_b])
    fused = ["fused", "fused1"] if one_thread_available() else ["fused"]
    jobs: list[tuple[Any, Callable[[], float], int]] = []
    for n in counts:
        inner = max(1, min(50, 300_000 // n))  # small batches: the best of several calls per round
        v, nm = vertices[:n], normals[:n]
        b.time(v, nm, "fused")  # warm-up (also the fused output buffers of this size)
        jobs += [((mode, n), lambda v=v, nm=nm, k=inner, m=mode: b.time(v, nm, m, k), rounds)
                 for mode in fused]
        if n <= SWEEP_NUMPY_MAX:
            jobs.append((("numpy", n), lambda v=v, nm=nm, k=inner: b.time(v, nm, "numpy", k), 1))
        if "llvmpipe" in mesa:
            jobs.append((("llvmpipe", n),
                         lambda n=n, k=inner: mesa["llvmpipe"].time(scene_b, counts[-1], n, k)[0], rounds))
    _progress(f"vertex sweep, {counts[0]} to {counts[-1]} vertices ...")
    for (implementation, n), seconds in best_of_rounds(jobs, rounds).items():
        results.vertex_sweep.setdefault(implementation, {})[n] = seconds
    del vertices, normals
    count = results.sweep_count = results.count
    vertices, normals = geometry(count)
    jobs = []
    for lights in range(9):  # spots_name(8) is scene c
        name = spots_name(lights)
        scene = FixedglScene(scene_setup(name))
        for mode in [*fused, "numpy"]:
            scene.light(vertices[:SWEEP_WARM_VERTICES], normals[:SWEEP_WARM_VERTICES], mode)
            jobs.append(((mode, lights), lambda s=scene, m=mode: s.time(vertices, normals, m),
                         rounds if mode != "numpy" else SWEEP_NUMPY_ROUNDS))
        if "llvmpipe" in mesa:
            jobs.append((("llvmpipe", lights),
                         lambda name=name: mesa["llvmpipe"].time(name, count, count, 1)[0], rounds))
    _progress("light sweep, 0 to 8 lights ...")
    for (implementation, lights), seconds in best_of_rounds(jobs, rounds).items():
        results.light_sweep.setdefault(implementation, {})[lights] = seconds / count * 1e9
    fixedgl.make_current(None)
    results.sweep_seconds = time.perf_counter() - started


def _number(value: float, digits: int = 1) -> str:
    return "-" if not math.isfinite(value) else f"{value:.{digits}f}"


def _error(value: float) -> str:
    return "-" if not math.isfinite(value) else ("0" if value == 0 else f"{value:.1e}")


def table_rows(results: Results) -> list[list[str]]:
    rows = []
    for r in results.rows:
        speedup = results.speedup(r)
        rows.append([r.scene, IMPLEMENTATIONS[r.implementation], f"{r.count:,}", _number(r.ms_per_million),
                     _number(r.mvertices, 2), "-" if not math.isfinite(speedup) else f"{speedup:.2f}x",
                     _error(r.worst), _error(r.mean), f"{r.compared:,}"])
    return rows


COLUMNS = ("scene", "implementation", "vertices timed", "ms per 1M", "Mvertex/s", "vs llvmpipe",
           "worst err", "mean err", "err over")


def header_lines(results: Results) -> list[str]:
    from fixedgl.lighting.kernels import FUSED_MIN_VERTICES

    lines = [f"{results.count:,} vertices, best of {results.repeats} interleaved rounds; "
             f"softpipe timed on {results.softpipe_count:,} vertices (per-vertex figures); "
             f"Mesa errors over the first {results.feedback_count:,} vertices (feedback)."]
    for driver in MESA_DRIVERS:
        if driver in results.mesa:
            lines.append(f"Mesa {driver}: {results.mesa[driver]}")
        elif driver in results.mesa_missing:
            lines.append(f"Mesa {driver} not measured: {results.mesa_missing[driver]}")
    threads = f"fixedgl fused: {results.threads} thread(s), or pinned to 1 CPU in the 1-thread rows"
    if not results.fused_kernels:
        threads = "fused kernels unavailable (numba missing): the fused rows ran the numpy plan"
    elif results.count < FUSED_MIN_VERTICES:
        threads = f"fewer than {FUSED_MIN_VERTICES} vertices: the fused rows ran the numpy plan"
    lines.append(f"{threads}; Mesa's vertex processing runs on the calling thread.")
    return lines


def warmup_lines(results: Results) -> list[str]:
    k, names = results.kernels, {**IMPLEMENTATIONS, **DRAW_MODES}
    lines = [f"Warm-up, not in the times above (fixedgl: the first full-size call; Mesa: the first draw "
             f"of the timing rounds, {min(results.count, 4096)} vertices, after feedback had set the same "
             "state):"]
    for name, warm in results.warmup.items():
        parts = [f"{names[impl]} {seconds * 1e3:.0f} ms" for impl, seconds in warm.items()]
        lines.append(f"  {name}: " + ", ".join(parts))
    lines.append(f"Fused kernels in the warm-up: {k.get('compiled', 0)} compiled "
                 f"({k.get('compile_seconds', 0):.2f} s), {k.get('loaded', 0)} loaded from the disk cache "
                 f"({k.get('load_seconds', 0):.2f} s).")
    return lines


def draw_columns(results: Results) -> list[str]:
    columns = ["scene", "Mesa llvmpipe ms"]
    for mode, name in DRAW_MODES.items():
        if any(key[1] == mode for key in results.draws):
            threads = "" if mode in ONE_THREAD_MODES else f", {results.threads} threads"
            columns += [f"{name}{threads} ms", "vs llvmpipe"]
    return columns


def draw_rows(results: Results) -> list[list[str]]:
    """Per scene: llvmpipe's glDrawArrays, then each fixedgl draw mode's and its speed ratio."""
    rows = []
    for name in SCENES:
        reference = results.row(name, "llvmpipe")
        row = [name, _number(reference.seconds * 1e3, 2) if reference else "-"]
        for mode in DRAW_MODES:
            if (name, mode) in results.draws:
                ratio = results.draw_ratio(name, mode)
                row += [_number(results.draws[name, mode] * 1e3, 2),
                        "-" if not math.isfinite(ratio) else f"{ratio:.2f}x"]
        rows.append(row)
    return rows


def draw_heading(results: Results) -> str:
    return (f"Like for like: glDrawArrays(GL_POINTS, 0, {results.count:,}) of vertex and normal client "
            "arrays with GL_RASTERIZER_DISCARD, glFinish, on both sides (transform, lighting, clip test; "
            f"nothing rasterized); best of the same {results.repeats} interleaved rounds (Mesa llvmpipe: "
            "its rows above). *vs llvmpipe*: above 1, fixedgl's draw is faster.")


def _aligned(columns: list[str] | tuple[str, ...], rows: list[list[str]], left: int) -> list[str]:
    """``columns`` and ``rows`` as plain-text lines, the first ``left`` columns left-aligned."""
    widths = [max(len(c), *(len(r[i]) for r in rows)) if rows else len(c) for i, c in enumerate(columns)]

    def line(values: list[str] | tuple[str, ...]) -> str:
        return "  ".join(v.ljust(w) if i < left else v.rjust(w)
                         for i, (v, w) in enumerate(zip(values, widths)))

    return [line(columns), *map(line, rows)]


def _markdown_table(columns: list[str] | tuple[str, ...], rows: list[list[str]], left: int) -> list[str]:
    return ["| " + " | ".join(columns) + " |", "|" + "---|" * left + "---:|" * (len(columns) - left),
            *("| " + " | ".join(r) + " |" for r in rows)]


def format_table(results: Results) -> str:
    lines = [*header_lines(results), *_aligned(COLUMNS, table_rows(results), 2), *warmup_lines(results)]
    if results.draws:
        lines += ["", draw_heading(results).replace("*", ""),
                  *_aligned(draw_columns(results), draw_rows(results), 1)]
    return "\n".join(lines)


def sweep_lines(results: Results) -> list[str]:
    lines = []
    if results.vertex_sweep:
        counts = sorted({n for by in results.vertex_sweep.values() for n in by})
        lines += ["", "Vertex sweep (scene b), ms per call:", "",
                  "| implementation | " + " | ".join(f"{n:,}" for n in counts) + " |",
                  "|---|" + "---:|" * len(counts)]
        for impl, by in results.vertex_sweep.items():
            lines.append(f"| {IMPLEMENTATIONS[impl]} | "
                         + " | ".join(_number(by[n] * 1e3, 3) if n in by else "-" for n in counts) + " |")
    if results.light_sweep:
        lines += ["", f"Light sweep (scene c's spots, all 8 set, K on; {results.sweep_count:,} vertices), "
                  "ms per 1M vertices:", "",
                  "| implementation | " + " | ".join(str(k) for k in range(9)) + " |", "|---|" + "---:|" * 9]
        for impl, by in results.light_sweep.items():
            lines.append(f"| {IMPLEMENTATIONS[impl]} | "
                         + " | ".join(_number(by[k]) if k in by else "-" for k in range(9)) + " |")
    return lines


def markdown(results: Results, plots: list[Path] | None = None, command: str = "") -> str:
    rows = table_rows(results)
    lines = ["# Lighting speed: fixedgl against Mesa", "",
             f"Generated by `{command or 'python -m fixedgl bench'}` on {time.strftime('%Y-%m-%d')} "
             f"({platform.machine()}, {os.cpu_count()} cores, shared; Python {platform.python_version()}, "
             f"NumPy {np.__version__}). Only ratios measured in the same run mean something here.", "",
             *(f"{line}  " for line in header_lines(results)), "", *_markdown_table(COLUMNS, rows, 2)]
    lines += ["", "*vs llvmpipe*: llvmpipe's time per vertex divided by the row's (above 1: faster than "
              "llvmpipe). *worst/mean err*: per vertex the largest RGBA difference from the float64 "
              "reference, for fixedgl over every vertex and every color (front and back), for Mesa over "
              "the front colors of the vertices read back through GL feedback.", "",
              "Mesa runs in subprocesses (`fixedgl/bench/mesa.py`): OSMesa, `GALLIUM_DRIVER=llvmpipe` or "
              "`softpipe`, client arrays drawn as `GL_POINTS` with `GL_RASTERIZER_DISCARD`, `glFinish`; an "
              "orthographic projection keeps every point inside the clip volume (lighting is in eye space, "
              "which it does not change). softpipe interprets the vertex program; its process also sets "
              "`DRAW_USE_LLVM=0`, since GL feedback otherwise runs on the state tracker's LLVM draw module "
              "rather than on softpipe's interpreter. The 1-thread rows pin the calling thread to one CPU "
              "(the fused kernels then run on it alone), as Mesa's vertex processing uses the calling "
              "thread only.", ""]
    if results.draws:
        lines += [draw_heading(results), "",
                  *_markdown_table(draw_columns(results), draw_rows(results), 1), ""]
    warmup = warmup_lines(results)
    lines += [warmup[0], "", *(f"- {line.strip()}" for line in warmup[1:-1]), "", warmup[-1]]
    lines += sweep_lines(results)
    if plots:
        lines += ["", *(f"![{title}]({p.name})" for p, title in zip(plots, PLOTS.values()))]
    lines.append(f"\nMeasured in {results.seconds:.0f} s" + (f", sweeps {results.sweep_seconds:.0f} s."
                                                             if results.sweep_seconds else "."))
    return "\n".join(lines) + "\n"


def plot_paths(path: str | Path) -> list[Path]:
    """The three plot files ``--plot FILE.png`` writes: FILE's stem plus -time-error, -vertices, -lights."""
    path = Path(path)
    return [path.with_name(f"{path.stem}-{suffix}.png") for suffix in PLOTS]


def write_plots(results: Results, path: str | Path) -> list[Path]:
    """The three plots of ``--plot`` (see the module's docstring); their paths."""
    from fixedgl.bench.plot import MARKERS, PALETTE, Series, line_plot

    paths = plot_paths(path)
    paths[0].parent.mkdir(parents=True, exist_ok=True)
    colors = {impl: PALETTE[k] for k, impl in enumerate(IMPLEMENTATIONS)}
    markers = {name: MARKERS[k % len(MARKERS)] for k, name in enumerate(SCENES)}
    floor = 1e-9  # the float64 reference's error, 0, is drawn here
    series = [Series(r.scene, [r.worst], [r.ms_per_million], color=colors[r.implementation],
                     marker=markers[r.scene], line=False, legend=False) for r in results.rows]
    shown = [impl for impl in IMPLEMENTATIONS if results.row(next(iter(SCENES)), impl)]
    series += [Series(IMPLEMENTATIONS[impl] + (" (error 0)" if impl == "float64" else ""), [], [],
                      color=colors[impl], line=False) for impl in shown]
    series += [Series(f"scene {name}", [], [], color="#555555", marker=markers[name], line=False)
               for name in SCENES]
    title = f"Time against error, {results.count:,} vertices"
    if "softpipe" in shown:
        title += f" (softpipe: per vertex, on {results.softpipe_count:,})"
    line_plot(str(paths[0]), title, f"worst error against float64 (0 drawn at {floor:g}; Mesa: first "
              f"{results.feedback_count:,} vertices)", "ms per 1M vertices", series, log_x=True, log_y=True,
              x_floor=floor, legend="outside")
    by_count = results.vertex_sweep
    below = " (numpy plan below 4096)"
    series = [Series(IMPLEMENTATIONS[impl] + (below if impl.startswith("fused") else ""),
                     sorted(by), [by[n] * 1e3 for n in sorted(by)], color=colors[impl])
              for impl, by in by_count.items()]
    if "fused" in by_count:
        ns, top = sorted(by_count["fused"]), max(by_count["fused"])
        series.append(Series("linear, through fused's last point", ns,
                             [by_count["fused"][top] * 1e3 * n / top for n in ns], dashed=True,
                             color="#999999", marker=None))
    line_plot(str(paths[1]), "Time of one call against vertex count (scene b: the lecture state)", "vertices",
              "ms per call", series or [Series("none", [1], [1])], log_x=True, log_y=True, legend="outside")
    series = [Series(IMPLEMENTATIONS[impl], sorted(by), [by[k] for k in sorted(by)], color=colors[impl])
              for impl, by in results.light_sweep.items()]
    line_plot(str(paths[2]), f"Time against lights on (scene c's spots, all 8 set up, K on; "
              f"{results.sweep_count:,} vertices)", "lights on (K)", "ms per 1M vertices",
              series or [Series("none", [1], [1])], log_x=False, log_y=True, legend="outside")
    return paths


def run(count: int = 1_000_000, repeats: int = 7, plot: str | None = None, markdown_path: str | None = None,
        softpipe_count: int = SOFTPIPE_VERTICES, feedback_count: int = FEEDBACK_VERTICES,
        sweep_max: int = SWEEP_MAX, command: str = "") -> Results:
    """Measure, print the table, and write the plots and the Markdown if asked."""
    from fixedgl.bench.mesa import MesaProcess
    from fixedgl.lighting.kernels import kernels_in_use, use_kernels

    started = time.perf_counter()
    previous_kernels = kernels_in_use()
    mesa: dict[str, Any] = {}
    missing: dict[str, str] = {}
    try:
        for driver in MESA_DRIVERS:
            process = MesaProcess(driver)
            if process.error is None:
                mesa[driver] = process
            else:
                missing[driver] = process.error
        results = measure(count, repeats, mesa, softpipe_count, feedback_count)
        results.mesa_missing = missing
        print(format_table(results))
        paths = None
        if plot:
            sweep(results, mesa, sweep_max)
            paths = write_plots(results, plot)
            print("\n".join(sweep_lines(results)))
            print("wrote " + ", ".join(str(p) for p in paths))
    finally:
        for process in mesa.values():
            process.close()
        use_kernels(previous_kernels)
    if markdown_path:
        Path(markdown_path).parent.mkdir(parents=True, exist_ok=True)
        Path(markdown_path).write_text(markdown(results, paths, command))
        print(f"wrote {markdown_path}")
    print(f"bench: {time.perf_counter() - started:.0f} s in all")
    return results


def main(count: int = 1_000_000, repeats: int = 7, plot: str | None = None, markdown_path: str | None = None,
         **options: Any) -> int:
    run(count, repeats, plot, markdown_path, **options)
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000))

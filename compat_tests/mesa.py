"""Run the same GL *scene* on real Mesa and on fixedgl, and compare what comes back.

A scene is a plain function ``scene(gl) -> data``. ``gl`` is a GL module: ``OpenGL.GL`` bound to
an OSMesa context, or ``fixedgl.GL`` bound to a fresh fixedgl context. ``data`` is JSON-able:
dicts with string keys, lists, ints, floats, None; numpy arrays and scalars (what PyOpenGL's and
fixedgl's ``glGet*`` return) are converted by :func:`normalize`. Error checking is off on both
sides, so scenes read errors with ``gl.glGetError()``.

Scenes are registered in :data:`SCENES` with :func:`scene` (a decorator) or :func:`add_scene`
(for generated, parametrised scenes) and each becomes one test.

* Mesa: :func:`run_on_mesa` runs many scenes in **one** subprocess
  (``python -m compat_tests._mesa_runner``, ``PYOPENGL_PLATFORM=osmesa``), each on its own fresh
  OSMesa context, with a timeout. The subprocess imports each scene's module and looks the scene
  up by name, so scene modules must be importable without side effects on GL (no GL calls, no
  ``OpenGL``/``fixedgl`` imports at module level: they receive ``gl`` as an argument).
* fixedgl: :func:`run_on_fixedgl` runs one scene in-process on a fresh ``fixedgl.Context`` with
  ``fixedgl.ERROR_CHECKING = False``.

Both paths return an :class:`Outcome` (the normalized value, or the exception a scene raised) and
:func:`differences` compares two values: error codes and other integers exactly, floats within
the scene's tolerance.

Extension points for later per-vertex and pixel comparisons: :class:`Scene` carries the
framebuffer size (``width``/``height``) the Mesa context is made current with,
``mesa_divergence`` to mark a scene where Mesa is known to be wrong (the test then xfails
strictly, so a Mesa upgrade that fixes it is noticed), and ``compare`` for a comparison of the
scene's own (feedback streams use per-field tolerances, see ``compat_tests.scenes.capture``).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
import traceback
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar, overload

# A GL module (``OpenGL.GL`` or ``fixedgl.GL``); attribute access is dynamic, so it is untyped.
GLModule = Any
# JSON-able data as :func:`normalize` produces it.
JSON = Any
SceneFunction = Callable[[GLModule], Any]
# A scene's own comparison: (Mesa's value, fixedgl's value) -> the differences, as readable lines.
Comparison = Callable[[Any, Any], list[str]]
F = TypeVar("F", bound=SceneFunction)

# Tolerances for floats. fixedgl composes matrices and transforms positions and directions in
# float64 and rounds to float32 only when a query returns; Mesa stores parameters as float32 and
# composes in float32, so each product of matrices can differ by a few float32 ulps (1 ulp is
# ~1.2e-7 relative). 1e-6 relative allows ~8 ulps. The absolute 1e-6 covers results that are 0
# in exact arithmetic but come out as tiny float32 residues (cos 90 deg = -4.37e-8 in float32).
REL_TOL = 1e-6
ABS_TOL = 1e-6

# Seconds the Mesa subprocess may take for all scenes together (it normally needs about one).
MESA_TIMEOUT = 60.0
# The Mesa release the expectations were established with (REFERENCE.md section 2).
MESA_REFERENCE_VERSION = "Mesa 22.3"
RUNNER_MODULE = "compat_tests._mesa_runner"
PROJECT_ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Scene:
    """One registered scene: a function plus how to run and compare it."""

    name: str
    function: SceneFunction
    module: str
    rel_tol: float = REL_TOL
    abs_tol: float = ABS_TOL
    width: int = 4
    height: int = 4
    # Set to the reason when Mesa is known to be wrong here; the test then xfails (strictly).
    mesa_divergence: str | None = None
    # Compares the two values instead of :func:`differences` (per-field tolerances, token streams).
    compare: Comparison | None = None


SCENES: dict[str, Scene] = {}


def add_scene(name: str, function: SceneFunction, **options: Any) -> Scene:
    """Register ``function`` as scene ``name`` (options: the other :class:`Scene` fields)."""
    if name in SCENES:
        raise ValueError(f"scene {name!r} is registered twice")
    registered = Scene(name=name, function=function, module=function.__module__, **options)
    SCENES[name] = registered
    return registered


@overload
def scene(function: F) -> F: ...
@overload
def scene(*, name: str | None = None, **options: Any) -> Callable[[F], F]: ...


def scene(function: F | None = None, *, name: str | None = None, **options: Any) -> Any:
    """Decorator registering a scene under its function name (or ``name``)."""

    def register(f: F) -> F:
        add_scene(name or f.__name__, f, **options)
        return f

    return register(function) if function is not None else register


# --- results -------------------------------------------------------------------------------------

def normalize(value: Any) -> JSON:
    """``value`` as plain JSON data: numpy arrays and scalars to lists and Python numbers,
    booleans (GLboolean) and GL enum objects to ints, tuples to lists."""
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, Mapping):
        return {str(k): normalize(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [normalize(v) for v in value]
    if hasattr(value, "tolist"):  # numpy array or numpy scalar
        return normalize(value.tolist())
    if isinstance(value, (bool, int)):
        return int(value)
    if isinstance(value, float):
        return float(value)
    raise TypeError(f"scene returned a {type(value).__name__} ({value!r}), which is not JSON data")


@dataclass(frozen=True)
class Outcome:
    """What one scene produced on one implementation: a value, or the exception it raised."""

    value: JSON = None
    error: str | None = None

    def to_json(self) -> dict[str, JSON]:
        return {"value": self.value, "error": self.error}

    @classmethod
    def from_json(cls, data: Mapping[str, JSON]) -> Outcome:
        return cls(value=data.get("value"), error=data.get("error"))


def run_scene(registered: Scene, gl: GLModule) -> Outcome:
    """Call the scene on an already current context; exceptions become an error outcome."""
    try:
        value = normalize(registered.function(gl))
        # The round trip makes both sides' values identical in form (and proves they are JSON).
        return Outcome(value=json.loads(json.dumps(value)))
    except Exception as exc:  # noqa: BLE001 - reported as the scene's outcome
        lines = traceback.format_exception_only(type(exc), exc)
        return Outcome(error="".join(lines).strip())


# --- fixedgl --------------------------------------------------------------------------------------

def run_on_fixedgl(registered: Scene) -> Outcome:
    """Run one scene on a fresh fixedgl context, with error checking off."""
    import fixedgl
    import fixedgl.GL

    checking = fixedgl.ERROR_CHECKING
    fixedgl.ERROR_CHECKING = False
    fixedgl.make_current(fixedgl.Context(registered.width, registered.height))
    try:
        return run_scene(registered, fixedgl.GL)
    finally:
        fixedgl.make_current(None)
        fixedgl.ERROR_CHECKING = checking


# --- Mesa -----------------------------------------------------------------------------------------

class MesaUnavailable(RuntimeError):
    """The Mesa subprocess could not run (no OSMesa, a crash, or a timeout)."""


@dataclass(frozen=True)
class MesaRun:
    """The results of one Mesa subprocess: outcomes by scene name, and the driver's strings."""

    outcomes: dict[str, Outcome]
    info: dict[str, str] = field(default_factory=dict)


def run_on_mesa(scenes: Iterable[Scene], *, timeout: float = MESA_TIMEOUT) -> MesaRun:
    """Run ``scenes`` in one OSMesa subprocess; raise :class:`MesaUnavailable` if it fails."""
    request = {
        "scenes": [{"name": s.name, "module": s.module, "width": s.width, "height": s.height}
                   for s in scenes],
    }
    env = dict(os.environ)
    env["PYOPENGL_PLATFORM"] = "osmesa"
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(PROJECT_ROOT), env.get("PYTHONPATH")]))
    with tempfile.TemporaryDirectory(prefix="fixedgl-mesa-") as tmp:
        output = Path(tmp) / "results.json"
        try:
            process = subprocess.run(
                [sys.executable, "-m", RUNNER_MODULE, str(output)],
                input=json.dumps(request), capture_output=True, text=True, timeout=timeout,
                env=env, cwd=PROJECT_ROOT, check=False,
            )
        except subprocess.TimeoutExpired as exc:
            raise MesaUnavailable(f"the Mesa runner took longer than {timeout:g} s; stderr:\n"
                                  f"{_text(exc.stderr)}") from None
        if process.returncode != 0 or not output.exists():
            raise MesaUnavailable(
                f"the Mesa runner failed (exit status {process.returncode}). Is libosmesa6 "
                f"installed? stderr:\n{process.stderr}")
        data = json.loads(output.read_text())
    outcomes = {name: Outcome.from_json(result) for name, result in data["outcomes"].items()}
    return MesaRun(outcomes=outcomes, info=data.get("info", {}))


def _text(stream: bytes | str | None) -> str:
    if isinstance(stream, bytes):
        return stream.decode(errors="replace")
    return stream or ""


# --- comparison -----------------------------------------------------------------------------------

def differences(mesa: JSON, fixed: JSON, *, rel_tol: float = REL_TOL, abs_tol: float = ABS_TOL,
                path: str = "result") -> list[str]:
    """Every place where fixedgl's value disagrees with Mesa's, as readable lines.

    Structures must match exactly (same keys, same lengths, int where Mesa has an int); ints
    compare exactly, floats with ``math.isclose`` (NaN equals NaN).
    """
    if isinstance(mesa, dict) and isinstance(fixed, dict):
        found = [f"{path}.{k}: missing in fixedgl" for k in mesa if k not in fixed]
        found += [f"{path}.{k}: not in Mesa's result" for k in fixed if k not in mesa]
        for key in (k for k in mesa if k in fixed):
            found += differences(mesa[key], fixed[key], rel_tol=rel_tol, abs_tol=abs_tol,
                                 path=f"{path}.{key}")
        return found
    if isinstance(mesa, list) and isinstance(fixed, list):
        if len(mesa) != len(fixed):
            return [f"{path}: Mesa {mesa!r} ({len(mesa)} values), fixedgl {fixed!r} ({len(fixed)})"]
        found = []
        for i, (m, f) in enumerate(zip(mesa, fixed, strict=True)):
            found += differences(m, f, rel_tol=rel_tol, abs_tol=abs_tol, path=f"{path}[{i}]")
        return found
    if type(mesa) is not type(fixed):
        return [f"{path}: Mesa {mesa!r} ({type(mesa).__name__}), "
                f"fixedgl {fixed!r} ({type(fixed).__name__})"]
    if isinstance(mesa, float) and not _close(mesa, fixed, rel_tol, abs_tol):
        return [f"{path}: Mesa {mesa!r}, fixedgl {fixed!r} (difference {fixed - mesa:.3g})"]
    if not isinstance(mesa, float) and mesa != fixed:
        return [f"{path}: Mesa {mesa!r}, fixedgl {fixed!r}"]
    return []


def _close(a: float, b: float, rel_tol: float, abs_tol: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return math.isclose(a, b, rel_tol=rel_tol, abs_tol=abs_tol)


def report(registered: Scene, mesa: Outcome, fixed: Outcome) -> list[str]:
    """Why fixedgl's outcome disagrees with Mesa's for this scene (empty: they agree)."""
    if mesa.error is not None:
        return [f"the scene failed on Mesa (a harness or scene bug): {mesa.error}"]
    if fixed.error is not None:
        return [f"the scene raised on fixedgl: {fixed.error}"]
    if registered.compare is not None:
        return registered.compare(mesa.value, fixed.value)
    return differences(mesa.value, fixed.value, rel_tol=registered.rel_tol, abs_tol=registered.abs_tol)

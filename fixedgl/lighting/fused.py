"""Fused lighting kernels: one compiled loop per state key, run over all cores.

:mod:`fixedgl.lighting.codegen` writes a kernel's source from its :class:`KernelKey` (what the
key needs); this module supplies the state values it reads, compiles it with numba, caches it
in memory and on disk, and runs it (how it is computed). One pass per vertex does everything:
the eye transform (skipped when every light is directional and the viewer infinite: the lights
are carried into object space instead), the normal transform and normalization, every light,
both faces and the clamp.

A kernel covers the common case. A vertex outside it (see :mod:`fixedgl.lighting.codegen`) is
flagged and relit by the float64 reference; a state outside it (huge or non-finite values, the
Phong and falloff extensions) is left to the numpy plan. So the kernels change an answer's
cost, never its meaning.

Generated sources go to the kernel cache directory (``FIXEDGL_CACHE_DIR``, by default
``~/.cache/fixedgl/kernels``) and compile with numba's on-disk cache: a key compiles once per
machine (about a second), later processes load it (tens of milliseconds). :data:`KERNEL_STATS`
counts both and their seconds.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fixedgl.lighting.codegen import (
    POSITION_LIMIT,
    RGB,
    VALUE_LIMIT,
    KernelKey,
    generate,
    light_kind,
    light_kinds,
    weighted,
)
from fixedgl.lighting.eye_space import normal_matrix, rescale_factor, safe_normalize
from fixedgl.lighting.geometry import EYE_AT_INFINITY, cutoff_cosine
from fixedgl.lighting.kernels import FUSED_MIN_VERTICES, FUSED_SMALL_VERTICES
from fixedgl.lighting.key import LightingKey, LightKey
from fixedgl.lighting.result import Lit
from fixedgl.lighting.simd_math import POWER_CONSTANTS
from fixedgl.state import LightingState, LightState, MaterialState

# Each thread takes at least this many vertices (the kernels release the GIL); the calling
# thread takes the first share itself.
MIN_VERTICES_PER_THREAD = 32768
MIN_WORK_FOR_THREADS = 3  # see vertex_work


@dataclass
class KernelStats:
    """Warm-up and use of the fused kernels in this process."""

    compiled: int = 0  # keys compiled from source
    loaded: int = 0  # keys loaded from the on-disk cache
    compile_seconds: float = 0.0
    load_seconds: float = 0.0
    calls: int = 0
    hits: int = 0  # kernels found compiled in this process
    flagged_vertices: int = 0  # relit by the float64 reference
    per_key_seconds: dict[str, float] = field(default_factory=dict)


KERNEL_STATS = KernelStats()


def supported(key: LightingKey) -> bool:
    """Whether the fused kernels cover ``key`` (the extensions' models run in the numpy plan)."""
    return not key.phong and all(light.falloff is None for light in key.lights)


# --- the state values a kernel reads -----------------------------------------------------------

def _scaled_orthogonal(matrix: np.ndarray) -> float | None:
    """``c`` if ``matrix`` is ``c`` times an orthogonal matrix (a rigid motion, a uniform scale),
    else None."""
    gram = matrix.T @ matrix
    c2 = gram[0, 0]
    if not c2 > 0 or not np.allclose(gram, c2 * np.eye(3), rtol=0, atol=1e-12 * c2):
        return None
    return float(np.sqrt(c2))


def _vector(values: dict[str, float], name: str, vector) -> None:
    for c, value in zip("xyz", vector):
        values[f"{name}_{c}"] = float(value)


def state_values(key: LightingKey, lighting: LightingState,
                 materials: tuple[MaterialState, MaterialState], modelview: np.ndarray) -> dict[str, float]:
    """The values a kernel may read outside its light passes, by the names of
    :mod:`fixedgl.lighting.codegen`.

    ``scene_`` is the scene's ambient plus the ambient of every light without attenuation or
    cone (for those, ``a_cm a_cli`` is the same at every vertex: no pass adds it per vertex)."""
    values: dict[str, float] = {}
    ambient = np.array(lighting.model.ambient[:3], dtype=np.float64)
    for light in key.lights:
        if light.ambient and not weighted(light):
            ambient = ambient + lighting.lights[light.index].ambient[:3]
    for r in range(4):
        for c in range(4):
            values[f"mv{r}{c}"] = float(modelview[r, c])
    normals = normal_matrix(modelview)
    for r in range(3):
        for c in range(3):
            values[f"nm{r}{c}"] = float(normals[r, c])
    values["rescale"] = rescale_factor(modelview)
    for c, value in zip(RGB, ambient):
        values[f"scene_{c}"] = float(value)
    for face, material in zip(("f", "b"), materials):
        for term in ("ambient", "diffuse", "specular", "emission"):
            for ch, value in enumerate(getattr(material, term)):
                values[f"{face}_{term}_{ch}"] = value
        values[f"{face}_shininess"] = material.shininess
        for c, e, a, scene in zip(RGB, material.emission, material.ambient, ambient):
            values[f"{face}_base_{c}"] = e + a * scene
    return values


def light_values(light_key: LightKey, light: LightState, light_space: np.ndarray | None) -> dict[str, float]:
    """The values a light pass reads for one light (names prefixed ``lt_``).

    ``light_space`` (3x3) takes eye-space light directions to the space the normals are lit in
    (object space), or is None for eye space."""
    values: dict[str, float] = {}
    position = np.asarray(light.position, dtype=np.float64)
    if light_key.directional:
        direction = safe_normalize(position[:3])
        half = safe_normalize(direction + EYE_AT_INFINITY)
        if light_space is not None:
            direction, half = light_space @ direction, light_space @ half
        _vector(values, "lt_dir", direction)
        _vector(values, "lt_half", half)
    else:
        point = position[:3] / position[3]
        high = point.astype(np.float32)
        _vector(values, "lt_pos_high", high)
        _vector(values, "lt_pos_low", (point - high).astype(np.float32))
    for n, value in enumerate(light.attenuation):
        values[f"lt_k{n}"] = value
    _vector(values, "lt_spot", safe_normalize(np.asarray(light.spot_direction, dtype=np.float64)))
    if light_key.spot:
        values["lt_cutoff"] = cutoff_cosine(light.spot_cutoff)
    values["lt_exponent"] = light.spot_exponent
    for term, short in (("ambient", "amb"), ("diffuse", "dif"), ("specular", "spec")):
        for c, value in zip(RGB, getattr(light, term)):
            values[f"lt_{short}_{c}"] = value
    return values


def pack_uniforms(kernel: CompiledKernel, key: LightingKey, lighting: LightingState,
                  materials: tuple[MaterialState, MaterialState], modelview: np.ndarray,
                  light_space: np.ndarray | None) -> np.ndarray | None:
    """The ``u`` array of ``kernel``: its state values, then each light kind's lights' values
    (None if a value is out of the kernel's range: the numpy plan then lights the batch)."""
    values = state_values(key, lighting, materials, modelview)
    rows: list[float] = []
    offset = len(kernel.uniforms)
    for group, kind in enumerate(light_kinds(key)):
        names = kernel.group_uniforms[group]
        members = [light for light in key.lights if light_kind(light) == kind]
        values[f"group{group}_count"] = len(members)
        values[f"group{group}_offset"] = offset + len(rows)
        for member in members:
            per_light = light_values(member, lighting.lights[member.index], light_space)
            if not _in_range(per_light, names):
                return None
            rows += [per_light[name] for name, _ in names]
    if not _in_range(values, kernel.uniforms):
        return None
    return np.array([values[name] for name, _ in kernel.uniforms] + rows, dtype=np.float64)


def light_space_for(key: LightingKey, normal_mode: str, modelview: np.ndarray) -> np.ndarray | None:
    """The matrix taking eye-space light directions into object space, when lighting there gives
    the same ``n . VP`` and ``n . h`` (every light directional and no spot, infinite viewer, and a
    normal length the modelview does not change, or no normalization), else None. A spot's cone
    is measured from the unit eye-space ``VP``, which object space does not keep.

    With ``n_eye = s A n`` (A the normal matrix, s the rescale factor or 1), ``n_eye . L =
    n . (s A^T L)``; GL_NORMALIZE divides by ``|A n|``, which is ``c |n|`` only when ``A`` is ``c``
    times a rotation: then ``L`` goes by ``A^T / c`` and the normal is normalized where it is.
    """
    if key.positional or key.local_viewer or any(light.spot for light in key.lights):
        return None
    a = normal_matrix(modelview)
    if normal_mode == "normalize":
        c = _scaled_orthogonal(a)
        return None if c is None else a.T / c
    return a.T * (rescale_factor(modelview) if normal_mode == "rescale" else 1.0)


# --- compiling and caching ----------------------------------------------------------------------

def _generator_version() -> str:
    here = Path(__file__).with_name
    digest = hashlib.sha256()
    for name in ("codegen.py", "simd_math.py"):
        digest.update(here(name).read_bytes())
    return digest.hexdigest()[:12]


def cache_directory() -> Path:
    """Where generated kernel sources (and numba's cache of them) live."""
    configured = os.environ.get("FIXEDGL_CACHE_DIR")
    if configured:
        return Path(configured)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "fixedgl" / "kernels"


@dataclass
class CompiledKernel:
    function: Callable
    uniforms: list[tuple[str, str]]  # (name, kind) in the kernel's order
    group_uniforms: list[list[tuple[str, str]]]  # per light kind, each light's values
    warm: set[tuple[str, ...]] = field(default_factory=set)  # input dtypes compiled or loaded


_KERNELS: dict[KernelKey, CompiledKernel] = {}
_LOCK = threading.Lock()


_WRITABLE: dict[Path, Path] = {}


def _writable(directory: Path) -> Path:
    """``directory``, created, or a temporary one where it cannot be written (checked once)."""
    known = _WRITABLE.get(directory)
    if known is None:
        known = _WRITABLE[directory] = _probe(directory)
    return known


def _probe(directory: Path) -> Path:
    try:
        directory.mkdir(parents=True, exist_ok=True)
        probe = directory / ".probe"
        probe.write_text("")
        probe.unlink()
        return directory
    except OSError:
        fallback = Path(tempfile.gettempdir()) / "fixedgl-kernels"
        fallback.mkdir(parents=True, exist_ok=True)
        return fallback


_BY_SOURCE: dict[str, CompiledKernel] = {}
_SOURCES: dict[KernelKey, tuple] = {}  # key -> (module name, source, uniforms, group uniforms)


def _source(key: KernelKey) -> tuple:
    known = _SOURCES.get(key)
    if known is None:
        source, uniforms, group_uniforms = generate(key)
        name = "fixedgl_kernel_" + hashlib.sha256((_generator_version() + source).encode()).hexdigest()[:24]
        known = _SOURCES[key] = (name, source, uniforms, group_uniforms)
    return known


def kernel_for(key: KernelKey, compile: bool = True) -> CompiledKernel | None:
    """The compiled kernel of ``key``: from this process, from the disk cache, or generated
    (only if ``compile``; else None). Keys that differ only in how many lights of each kind
    there are share one kernel."""
    kernel = _KERNELS.get(key)
    if kernel is not None:
        KERNEL_STATS.hits += 1
        return kernel
    with _LOCK:
        name, source, uniforms, group_uniforms = _source(key)
        kernel = _BY_SOURCE.get(name)
        if kernel is None:
            if not compile and not _on_disk(name):
                return None
            kernel = _BY_SOURCE[name] = CompiledKernel(_load(name, source), uniforms, group_uniforms)
        _KERNELS[key] = kernel
        return kernel


_NOT_ON_DISK: set[tuple[Path, str]] = set()


def _on_disk(name: str) -> bool:
    """Whether numba has machine code of kernel ``name`` in the cache directory. The directory is
    read once per kernel: a kernel compiled later in this process is found in ``_BY_SOURCE``."""
    directory = _writable(cache_directory())
    if (directory, name) in _NOT_ON_DISK:
        return False
    if any((directory / "__pycache__").glob(f"{name}.kernel-*.nbi")):
        return True
    _NOT_ON_DISK.add((directory, name))
    return False


def _load(name: str, source: str) -> Callable:
    """Write ``source`` to the cache directory (once) and import it; numba caches its machine
    code beside it."""
    path = _writable(cache_directory()) / f"{name}.py"
    if not path.exists():
        temporary = path.with_suffix(f".{os.getpid()}.tmp")
        temporary.write_text(source)
        temporary.replace(path)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]
    sys.modules[name] = module
    spec.loader.exec_module(module)  # type: ignore[union-attr]
    return module.kernel


def _warm(kernel: CompiledKernel, key: KernelKey, args: tuple, signature: tuple[str, ...]) -> None:
    """Compile (or load) ``kernel`` for these argument types, and account for the time."""
    loads_before = sum(kernel.function.stats.cache_hits.values())
    start = time.perf_counter()
    kernel.function(*_rows(args, 0, 0, False, False))
    seconds = time.perf_counter() - start
    if sum(kernel.function.stats.cache_hits.values()) > loads_before:
        KERNEL_STATS.loaded += 1
        KERNEL_STATS.load_seconds += seconds
    else:
        KERNEL_STATS.compiled += 1
        KERNEL_STATS.compile_seconds += seconds
    KERNEL_STATS.per_key_seconds[repr(key)] = seconds
    kernel.warm.add(signature)


# --- running ------------------------------------------------------------------------------------

_POOL: ThreadPoolExecutor | None = None


def thread_count() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


def _pool() -> ThreadPoolExecutor:
    global _POOL
    if _POOL is None:
        _POOL = ThreadPoolExecutor(max(1, thread_count() - 1), thread_name_prefix="fixedgl-light")
    return _POOL


def _rows(args: tuple, start: int, stop: int, one_normal: bool, one_color: bool) -> tuple:
    """The kernel's arguments for vertices ``start:stop``: flat views, no copies.

    Flat arrays have a stride LLVM knows, so ``out[4 * i + c]`` is an interleaved access it
    vectorizes (a 2-D index uses the runtime strides: gathers and scatters); and the loop runs
    from 0 over its own slice, so the index is provably non-negative."""
    pos, nrm, col, uniforms, outs, flags = args
    part = slice(start, stop)
    return (pos[part].ravel(), (nrm if one_normal else nrm[part]).ravel(),
            (col if one_color else col[part]).ravel(), uniforms, POWER_CONSTANTS,
            tuple(o[part].ravel() for o in outs), flags[part])


def vertex_work(key: KernelKey) -> int:
    """A rough count of the passes' work per vertex, in units of a directional diffuse light."""
    work = 1 + key.lighting.local_viewer
    for light in key.lighting.lights:
        work += 1 + light.specular + light.spot + light.attenuated + (not light.directional)
    return work


def _run(kernel: CompiledKernel, key: KernelKey, count: int, args: tuple) -> int:
    # A batch whose work is mostly streaming memory (one directional diffuse light: 28 bytes
    # per vertex) is not faster on two cores, which share the memory bus; it stays on this one.
    threads = min(thread_count(), count // MIN_VERTICES_PER_THREAD)
    if threads <= 1 or vertex_work(key) < MIN_WORK_FOR_THREADS:
        return kernel.function(*_rows(args, 0, count, key.one_normal, key.one_color))
    bounds = np.linspace(0, count, threads + 1).astype(int)
    jobs = [_pool().submit(kernel.function, *_rows(args, int(a), int(b), key.one_normal, key.one_color))
            for a, b in zip(bounds[1:-1], bounds[2:])]
    flagged = kernel.function(*_rows(args, 0, int(bounds[1]), key.one_normal, key.one_color))
    return flagged + sum(job.result() for job in jobs)


def _input(array: np.ndarray) -> tuple[np.ndarray, bool]:
    """A float32/float64 C-contiguous view of ``array`` (a copy only when needed), and whether it
    is one row standing for every vertex (a broadcast)."""
    if array.ndim == 2 and array.shape[0] > 1 and array.strides[0] == 0:
        array, one = array[:1], True
    else:
        one = len(array) == 1
    if array.dtype not in (np.float32, np.float64) or not array.flags.c_contiguous:
        array = np.ascontiguousarray(array, dtype=np.float64)
    return array, one


def _in_range(values: dict[str, float], uniforms: list[tuple[str, str]]) -> bool:
    """Whether every state value the kernel reads is within its limit (False for NaN too)."""
    return all(abs(values[name]) < (VALUE_LIMIT if kind == "value" else POSITION_LIMIT)
               for name, kind in uniforms)


def light_fused(key: LightingKey, lighting: LightingState, materials: tuple[MaterialState, MaterialState],
                modelview: np.ndarray, normal_mode: str, positions: np.ndarray, eye_input: bool,
                normals: np.ndarray, colors: np.ndarray | None,
                relight: Callable[[np.ndarray], Lit]) -> Lit | None:
    """Light with the fused kernel of ``key``, or None when the fused path does not apply.

    ``positions`` (N, 3|4) are object-space (eye space if ``eye_input``), ``normals`` (N, 3) in
    object space; ``colors`` (N, 4) feed color material. ``relight(rows)`` lights the given rows
    with the float64 reference; it is called for the flagged rows.
    """
    count = len(positions)
    if count < FUSED_SMALL_VERTICES or not supported(key):
        return None
    pos, _ = _input(positions)
    nrm, one_normal = _input(normals)
    tracked = bool(key.tracked_front or key.tracked_back)
    col, one_color = _input(colors) if tracked and colors is not None else (_NO_COLORS, True)
    # The state records are immutable: the same objects and modelview give the same kernel and
    # state values (a frame loop pays for packing them once per state change).
    memo = (key, normal_mode, eye_input, pos.shape[1], one_normal, one_color, modelview.tobytes(),
            id(lighting), id(materials[0]), id(materials[1]))
    prepared = _PREPARED.get(memo)
    if prepared is None or prepared[0] is not lighting or prepared[1] is not materials[0] \
            or prepared[2] is not materials[1]:
        light_space = light_space_for(key, normal_mode, modelview)
        kernel_key = KernelKey(key, normal_mode, eye_input, pos.shape[1], light_space is not None,
                               one_normal, one_color, bool(np.array_equal(modelview, _IDENTITY)))
        # A small batch takes a kernel already compiled (here or on disk), never waits for one.
        kernel = kernel_for(kernel_key, compile=count >= FUSED_MIN_VERTICES)
        if kernel is None:
            return None
        uniforms = pack_uniforms(kernel, key, lighting, materials, modelview, light_space)
        if uniforms is None:
            return None
        if len(_PREPARED) >= 64:
            _PREPARED.clear()
        prepared = _PREPARED[memo] = (lighting, materials[0], materials[1], kernel_key, kernel, uniforms)
    kernel_key, kernel, uniforms = prepared[3:]
    outputs = kernel_key.outputs
    out = tuple(_recycled((count, 4), np.float32) for _ in outputs)
    flags = _recycled((count,), np.bool_)
    args = (pos, nrm, col, uniforms, out, flags)
    signature = (pos.dtype.char, nrm.dtype.char, col.dtype.char)
    if signature not in kernel.warm:
        _warm(kernel, kernel_key, args, signature)
    flagged = _run(kernel, kernel_key, count, args)
    KERNEL_STATS.calls += 1
    lit = _lit(out, outputs, count)
    if flagged:
        KERNEL_STATS.flagged_vertices += flagged
        rows = np.flatnonzero(flags)
        _patch(lit, rows, relight(rows))
    return lit


_BLACK = np.array([0.0, 0.0, 0.0, 1.0], dtype=np.float32)
_IDENTITY = np.eye(4)
_NO_COLORS = np.zeros((1, 4))
_PREPARED: dict[tuple, tuple] = {}
_POOL_LOCK = threading.Lock()
_RECYCLABLE: dict[tuple, list[np.ndarray]] = {}
_POOL_DEPTH = 4  # arrays kept per shape


def _recycled(shape: tuple[int, ...], dtype) -> np.ndarray:
    """An uninitialized array, reusing one this module handed out before and nobody holds now.

    Fresh large arrays cost a page fault per page on first write (about 0.5 ms per 16 MB, as
    much as lighting a million vertices with one light); a frame loop lighting the same batch
    sizes reuses the same memory instead. An array still referenced (a Lit kept, a view of it)
    is never reused."""
    key = (shape, np.dtype(dtype).str)
    with _POOL_LOCK:
        arrays = _RECYCLABLE.setdefault(key, [])
        for position in range(len(arrays)):  # (enumerate's cached tuple would hold a reference)
            if sys.getrefcount(arrays[position]) <= 2:  # the list and the argument: nobody else
                array = arrays.pop(position)
                arrays.append(array)  # most recently used last
                return array
        array = np.empty(shape, dtype=dtype)
        arrays.append(array)
        if len(arrays) > _POOL_DEPTH:
            arrays.pop(0)
        return array


def _lit(out: tuple[np.ndarray, ...], outputs: tuple[str, ...], count: int) -> Lit:
    colors = dict(zip(outputs, out))
    constant = np.broadcast_to(_BLACK, (count, 4))  # no separate specular: (0, 0, 0, 1)
    lit = Lit(colors["front_primary"], colors.get("front_secondary", constant))
    if "back_primary" in colors:
        lit.back_primary = colors["back_primary"]
        lit.back_secondary = colors.get("back_secondary", constant)
    return lit


def _patch(lit: Lit, rows: np.ndarray, exact: Lit) -> None:
    """Overwrite ``rows`` of ``lit`` with the reference's colors (constant outputs are already
    right: they are constant there too)."""
    for name in ("primary", "secondary", "back_primary", "back_secondary"):
        target = getattr(lit, name)
        if target is not None and target.flags.writeable:
            target[rows] = getattr(exact, name)

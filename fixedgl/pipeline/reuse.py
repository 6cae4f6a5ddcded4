"""Reuse of unchanged work: the lit colors of geometry drawn again with the same state.

The per-vertex colors :func:`fixedgl.pipeline.vertices.process_vertices` computes for a batch are
a function of

* the batch's positions, normals, colors and per-vertex materials;
* the lighting state: the lighting records, the enables lighting reads and the current secondary
  color, all covered by the context's ``lighting_version`` (a part of
  :attr:`fixedgl.context.Context.version`);
* the modelview (the normal matrix and the eye positions: light positions and spot directions are
  stored in eye space when they are set, so the modelview at draw time matters only here);
* the evaluator (the precision, and whether the fused kernels or the numpy plans run).

So the colors of a batch that is drawn again can be reused when all of these are unchanged:

* **display lists**: a batch recorded at compile time (``VertexBatch.static``: vertex arrays drawn
  into a list, glBegin/glEnd blocks compiled by :mod:`fixedgl.api.recorded`) is immutable, so
  its identity stands for its geometry;
* **client vertex arrays** drawn again (glDrawArrays / glDrawElements of at least
  :data:`MIN_ARRAY_VERTICES`): arrays are the caller's memory and may have been written since,
  so the cache keeps the pointers' layout, the indices and a copy of the bytes that were lit,
  and compares them before reusing (about 1 ms per 10 MB, far less than lighting them). The
  current normal and color stand in for disabled arrays, so they are part of the key.

The state is reduced to a *token*: when the context's lighting version has moved since the last
draw, the state is serialised (exactly: floats by their bits, so -0.0 and 0.0 differ) and
interned; equal states get the same token, so a frame loop that sets the same materials every
frame, or goes back and forth between two, keeps hitting. While the version has not moved,
nothing is computed. The modelview is compared by its bytes.

The cache is bounded: least recently used entries go once the colors and copies held exceed
:data:`max_bytes`. :data:`REUSE_STATS` counts hits, misses and bytes; ``enabled = False``
switches reuse off (for benchmarks and tests); :func:`clear` empties the cache.
"""

from __future__ import annotations

import pickle
import threading
import weakref
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from fixedgl.lighting.kernels import kernels_in_use
from fixedgl.pipeline.arrays import ARRAY_DTYPES, ArrayPointer
from fixedgl.state import LIGHTING_INPUT_CAPABILITIES

if TYPE_CHECKING:
    from fixedgl.context import Context
    from fixedgl.pipeline.batch import VertexBatch

enabled = True  # False: every batch is lit afresh
MIN_ARRAY_VERTICES = 4096  # smaller array draws are cheaper to light than to check
max_bytes = 512 * 2**20  # colors and array copies held, at most


@dataclass
class ReuseStats:
    """What the cache did in this process (:func:`clear` resets it)."""

    hits: int = 0  # batches whose colors were reused
    misses: int = 0  # reusable batches lit afresh (new, or something changed)
    stale_arrays: int = 0  # of the misses: client arrays whose bytes had changed
    evictions: int = 0
    entries: int = 0  # held now
    bytes: int = 0  # held now (colors and array copies)
    compared_bytes: int = 0  # client-array bytes compared to decide "unchanged"
    tokens: int = 0  # distinct lighting states seen


REUSE_STATS = ReuseStats()


@dataclass
class _Entry:
    key: tuple[Any, ...]
    token: int
    modelview: bytes
    evaluator: tuple[str, str]
    colors: np.ndarray
    copies: tuple[np.ndarray, ...]  # client arrays: the bytes that were lit, then the indices
    nbytes: int
    batch: weakref.ref | None = None  # static batches: the batch itself (ids are reused)


_LOCK = threading.Lock()
_ENTRIES: OrderedDict[tuple[Any, ...], _Entry] = OrderedDict()
_INTERNED: dict[bytes, int] = {}
_MAX_INTERNED = 4096
_TOKENS: weakref.WeakKeyDictionary[Any, tuple[int, int]] = weakref.WeakKeyDictionary()
# (key, weak reference) of static batches garbage-collected; their entries are dropped at the
# next store (not in the weak reference's callback, which may run while the lock is held).
_FREED: list[tuple[tuple[Any, ...], weakref.ref]] = []


def clear() -> None:
    """Drop every cached result and reset :data:`REUSE_STATS`."""
    with _LOCK:
        _ENTRIES.clear()
        _FREED.clear()
        _INTERNED.clear()
        _TOKENS.clear()
        for name, value in vars(ReuseStats()).items():
            setattr(REUSE_STATS, name, value)


def state_token(ctx: Context) -> int:
    """A number standing for the lighting state of ``ctx`` other than the modelview: equal states
    get equal tokens. Computed only when the context's version has moved."""
    seen = _TOKENS.get(ctx)
    version = ctx.lighting_version  # (the current color and normal are not in the token)
    if seen is not None and seen[0] == version:
        return seen[1]
    state = (ctx.lighting, tuple(ctx.enabled[cap] for cap in LIGHTING_INPUT_CAPABILITIES),
             ctx.current.secondary_color)
    exact = pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL)
    with _LOCK:
        token = _INTERNED.get(exact)
        if token is None:
            if len(_INTERNED) >= _MAX_INTERNED:
                _INTERNED.clear()  # older tokens just stop matching
            REUSE_STATS.tokens += 1
            token = _INTERNED[exact] = REUSE_STATS.tokens
        _TOKENS[ctx] = (version, token)
    return token


# --- client arrays -----------------------------------------------------------------------------

@dataclass
class ArraySource:
    """What an array draw read: ``key`` (the pointers' layout and addresses, the current values
    standing in for disabled arrays, which vertices), and the bytes to compare when the key
    matches (views of the caller's memory, and the indices)."""

    key: tuple[Any, ...]
    regions: tuple[np.ndarray, ...]


def _region(pointer: ArrayPointer, first: int, last: int) -> tuple[tuple[Any, ...], np.ndarray]:
    """The bytes of elements ``first..last`` of an enabled array, and its layout."""
    assert pointer.data is not None
    element = ARRAY_DTYPES[pointer.type].itemsize * pointer.size
    stride = pointer.stride or element
    start, stop = first * stride, last * stride + element
    address = pointer.data.__array_interface__["data"][0]
    layout = (address, len(pointer.data), pointer.size, pointer.type, stride, pointer.normalized, start, stop)
    return layout, pointer.data[start:stop]


def array_source(ctx: Context, indices: np.ndarray, first: int | None = None) -> ArraySource | None:
    """The source of an array draw of ``indices`` (``first``: they are first, first + 1, ...), or
    None when it is too small to be worth checking or reuse is off. Disabled arrays take the
    current normal and color, which are then part of the key."""
    count = len(indices)
    if not enabled or count < MIN_ARRAY_VERTICES:
        return None
    arrays, current = ctx.arrays, ctx.current
    if first is not None:
        low, high, which, regions = first, first + count - 1, ("range", first, count), []
    else:
        low, high, which, regions = int(indices.min()), int(indices.max()), ("elements", count), [indices]
    key: list[Any] = [which]
    for name, pointer, default in (("vertex", arrays.vertex, None), ("normal", arrays.normal, current.normal),
                                   ("color", arrays.color, current.color)):
        if pointer.enabled and pointer.data is not None:
            layout, region = _region(pointer, low, high)
            key.append((name, *layout))
            regions.append(region)
        else:
            key.append((name, default))
    return ArraySource(tuple(key), tuple(regions))


def _same_bytes(copy: np.ndarray, now: np.ndarray) -> bool:
    if copy.dtype != now.dtype or copy.shape != now.shape:
        return False
    a, b = copy.reshape(-1).view(np.uint8), np.ascontiguousarray(now).reshape(-1).view(np.uint8)
    REUSE_STATS.compared_bytes += len(a)
    words = len(a) // 8 * 8
    return bool(np.array_equal(a[:words].view(np.uint64), b[:words].view(np.uint64))
                and np.array_equal(a[words:], b[words:]))


# --- the cache ---------------------------------------------------------------------------------

def lit_colors(ctx: Context, batch: VertexBatch, precision: str,
               compute: Callable[[], np.ndarray]) -> np.ndarray:
    """``compute()`` (the batch's (N, 4, 4) lit colors), or the colors it returned for this batch
    before, when nothing they depend on has changed. Reused colors are read-only."""
    if not enabled or not (batch.static or batch.source is not None):
        return compute()
    source: ArraySource | None = None if batch.static else batch.source
    key = ("static", id(batch)) if source is None else ("arrays", *source.key)
    token = state_token(ctx)
    modelview = ctx.modelview.tobytes()
    evaluator = (precision, kernels_in_use())
    with _LOCK:
        entry = _ENTRIES.get(key)
        if entry is not None:
            _ENTRIES.move_to_end(key)
    if entry is not None and entry.token == token and entry.modelview == modelview \
            and entry.evaluator == evaluator and (entry.batch is None or entry.batch() is batch):
        if source is None or _unchanged(entry, source):
            REUSE_STATS.hits += 1
            return entry.colors
    REUSE_STATS.misses += 1
    colors = compute()
    colors.flags.writeable = False
    copies = () if source is None else tuple(np.array(region, copy=True) for region in source.regions)
    stored = _Entry(key, token, modelview, evaluator, colors, copies,
                    colors.nbytes + sum(c.nbytes for c in copies))
    if source is None:
        stored.batch = weakref.ref(batch, lambda ref, key=key: _FREED.append((key, ref)))
    _store(stored)
    return colors


def _unchanged(entry: _Entry, source: ArraySource) -> bool:
    if len(entry.copies) == len(source.regions) and all(
            _same_bytes(copy, now) for copy, now in zip(entry.copies, source.regions)):
        return True
    REUSE_STATS.stale_arrays += 1
    return False


def _store(entry: _Entry) -> None:
    with _LOCK:
        while _FREED:  # static batches freed since (display lists deleted): drop their entries
            key, ref = _FREED.pop()
            freed = _ENTRIES.get(key)
            if freed is not None and freed.batch is ref:
                del _ENTRIES[key]
                REUSE_STATS.bytes -= freed.nbytes
        old = _ENTRIES.pop(entry.key, None)
        if old is not None:
            REUSE_STATS.bytes -= old.nbytes
        if entry.nbytes <= max_bytes:  # (a larger one is not kept)
            _ENTRIES[entry.key] = entry
            REUSE_STATS.bytes += entry.nbytes
        while REUSE_STATS.bytes > max_bytes:
            _, evicted = _ENTRIES.popitem(last=False)
            REUSE_STATS.bytes -= evicted.nbytes
            REUSE_STATS.evictions += 1
        REUSE_STATS.entries = len(_ENTRIES)


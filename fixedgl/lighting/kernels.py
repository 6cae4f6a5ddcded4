"""Which float32 evaluator runs: the fused numba kernels or the numpy plans.

The fused kernels (:mod:`fixedgl.lighting.fused`) need numba; without it, or with
``FIXEDGL_KERNELS=numpy`` in the environment, or after ``use_kernels("numpy")``, every batch
runs in the numpy plan of its key (:mod:`fixedgl.lighting.fast`). Both give the same colors to
within float32 rounding; only the cost differs. numba is imported on first use, not at
``import fixedgl``.
"""

from __future__ import annotations

import importlib
import os

KERNELS = ("fused", "numpy")
# A batch of this many vertices compiles its state's kernel if it has none (about a second,
# once per machine: the kernels are cached on disk).
FUSED_MIN_VERTICES = 4096
# A smaller batch, down to this, uses a kernel already compiled in this process or on disk, and
# the numpy plan otherwise (it never waits for a compile).
FUSED_SMALL_VERTICES = 64

_choice = os.environ.get("FIXEDGL_KERNELS", "fused")
_numba_present: bool | None = None


def use_kernels(kind: str) -> None:
    """Choose "fused" (numba, where it is installed) or "numpy" for the float32 evaluator."""
    global _choice
    if kind not in KERNELS:
        raise ValueError(f"fixedgl: kernels must be one of {KERNELS}, got {kind!r}")
    _choice = kind


def kernels_in_use() -> str:
    """"fused" or "numpy": what a large float32 batch runs on now."""
    return "fused" if fused_available() else "numpy"


def fused_available() -> bool:
    """Whether large float32 batches run the fused kernels: chosen, and numba imports (it is
    imported here, on the first large batch, not at ``import fixedgl``)."""
    global _numba_present
    if _choice != "fused":
        return False
    if _numba_present is None:
        try:
            importlib.import_module("numba")
            _numba_present = True
        except Exception:  # absent, or installed but broken (a mismatched llvmlite): numpy plans
            _numba_present = False
    return _numba_present

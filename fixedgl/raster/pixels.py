"""Pixel transfer: client pixel data to RGBA (glTexImage2D's unpacking) and framebuffer data to
client pixels (glReadPixels's packing), GL 2.1 sections 3.6 and 4.3.

Client data is read as C reads it through a pointer: a numpy array, bytes or a sequence is
turned into the GL type's array (as PyOpenGL does) and its raw memory is walked with the unpack
row length, skips and alignment. Values are in native byte order (PyOpenGL turns byte swapping
off).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.state import PixelStoreState

# GL data types: numpy dtype and whether the type is signed.
TYPES: dict[int, np.dtype] = {
    gl.GL_UNSIGNED_BYTE: np.dtype(np.uint8),
    gl.GL_BYTE: np.dtype(np.int8),
    gl.GL_UNSIGNED_SHORT: np.dtype(np.uint16),
    gl.GL_SHORT: np.dtype(np.int16),
    gl.GL_UNSIGNED_INT: np.dtype(np.uint32),
    gl.GL_INT: np.dtype(np.int32),
    gl.GL_FLOAT: np.dtype(np.float32),
}

# Client formats: the RGBA (or depth) component each element of a group holds.
FORMATS: dict[int, tuple[str, ...]] = {
    gl.GL_RED: ("R",), gl.GL_GREEN: ("G",), gl.GL_BLUE: ("B",), gl.GL_ALPHA: ("A",),
    gl.GL_RGB: ("R", "G", "B"), gl.GL_BGR: ("B", "G", "R"),
    gl.GL_RGBA: ("R", "G", "B", "A"), gl.GL_BGRA: ("B", "G", "R", "A"),
    gl.GL_LUMINANCE: ("L",), gl.GL_LUMINANCE_ALPHA: ("L", "A"),
}
READ_FORMATS: dict[int, tuple[str, ...]] = {**FORMATS, gl.GL_DEPTH_COMPONENT: ("Z",)}
CHANNEL = {"R": 0, "G": 1, "B": 2, "A": 3}


def to_unit(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """Client components to floats: unsigned c / (2^b - 1), signed (2c + 1) / (2^b - 1) (GL 2.1
    Table 2.9), floats as they are."""
    if dtype.kind == "f":
        return values.astype(np.float64)
    bits = dtype.itemsize * 8
    scale = float(2**bits - 1)
    if dtype.kind == "u":
        return values.astype(np.float64) / scale
    return (2.0 * values.astype(np.float64) + 1.0) / scale


def from_unit(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """Floats in [0, 1] to client components (the inverse of :func:`to_unit`, rounded)."""
    if dtype.kind == "f":
        return values.astype(dtype)
    bits = dtype.itemsize * 8
    if dtype.kind == "u":
        return np.rint(values * float(2**bits - 1)).astype(dtype)
    return np.rint(values * float(2 ** (bits - 1) - 1)).astype(dtype)


def _raw_bytes(call: str, pixels: Any, dtype: np.dtype) -> np.ndarray:
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(pixels), dtype=np.uint8)
    try:
        array = np.ascontiguousarray(np.asarray(pixels), dtype=dtype)
    except (TypeError, ValueError):
        raise TypeError(f"{call}: pixel data must be bytes or an array of numbers, "
                        f"got {type(pixels).__name__}") from None
    return array.reshape(-1).view(np.uint8)


def unpack(call: str, pixels: Any, width: int, height: int, format: int, type: int,
           store: PixelStoreState) -> np.ndarray:
    """Client pixel data as (height, width, 4) RGBA floats (missing R, G, B are 0, missing A is 1;
    luminance goes to R, G and B), first row first. ``pixels=None`` gives zeros."""
    components = FORMATS[format]
    dtype = TYPES[type]
    rgba = np.zeros((height, width, 4))
    rgba[..., 3] = 1.0
    if pixels is None or width == 0 or height == 0:
        return rgba if pixels is not None else np.zeros((height, width, 4))
    raw = _raw_bytes(call, pixels, dtype)
    n, size = len(components), dtype.itemsize
    row_elements = n * (store.unpack_row_length or width)
    alignment = store.unpack_alignment
    stride = row_elements * size if size >= alignment else \
        alignment * -(-(row_elements * size) // alignment)
    first = store.unpack_skip_rows * stride + store.unpack_skip_pixels * n * size
    needed = first + (height - 1) * stride + width * n * size
    if raw.size < needed:
        raise ValueError(f"{call}: {width}x{height} pixels need {needed} bytes of data with this "
                         f"format, type and unpack state; got {raw.size}")
    index = first + np.arange(height)[:, None] * stride + np.arange(width * n * size)[None, :]
    values = raw[index].view(dtype).reshape(height, width, n)
    unit = to_unit(values, dtype)
    if dtype.kind == "f":
        unit = np.clip(unit, 0.0, 1.0)
    for k, name in enumerate(components):
        if name == "L":
            rgba[..., 0:3] = unit[..., k:k + 1]
        else:
            rgba[..., CHANNEL[name]] = unit[..., k]
    return rgba


def pack_color(rgba8: np.ndarray, format: int, type: int) -> np.ndarray:
    """(h, w, 4) uint8 framebuffer colors as (h, w, components) client values of ``type``."""
    dtype = TYPES[type]
    components = FORMATS[format]
    if dtype == np.uint8:  # exact: the stored bytes
        columns = []
        for name in components:
            if name == "L":
                total = rgba8[..., :3].astype(np.int32).sum(axis=-1)
                columns.append(np.minimum(total, 255).astype(np.uint8))
            else:
                columns.append(rgba8[..., CHANNEL[name]])
        return np.stack(columns, axis=-1)
    unit = rgba8.astype(np.float64) / 255.0
    columns = []
    for name in components:
        if name == "L":
            columns.append(np.minimum(unit[..., :3].sum(axis=-1), 1.0))
        else:
            columns.append(unit[..., CHANNEL[name]])
    return from_unit(np.stack(columns, axis=-1), dtype)


def pack_depth(depth24: np.ndarray, type: int) -> np.ndarray:
    """(h, w) 24-bit depth values as (h, w, 1) client values of ``type`` (Mesa's conversions:
    32-bit integers replicate the top bits)."""
    depth = depth24.astype(np.uint32)
    dtype = TYPES[type]
    if type == gl.GL_UNSIGNED_INT:
        out = (depth << 8) | (depth >> 16)
    elif type == gl.GL_UNSIGNED_SHORT:
        out = depth >> 8
    elif type == gl.GL_UNSIGNED_BYTE:
        out = depth >> 16
    else:
        out = from_unit(depth.astype(np.float64) / float((1 << 24) - 1), dtype)
    return out.astype(dtype)[..., None]

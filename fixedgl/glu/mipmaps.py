"""GLU image scaling and mipmap building (libGLU ``mipmap.c``, SGI's code as Mesa ships it).

* :func:`gluScaleImage` converts the client image to 16-bit components (``fill_image``: unsigned
  bytes times 257, floats times 65535 truncated), resamples it with libGLU's area filter
  (``scale_internal``: each output pixel averages the input box it covers, weighted by the covered
  fraction, ``(total + 0.5) / area`` truncated) and converts back (bytes: the high byte, floats:
  ``/ 65535``), through the pack modes.
* :func:`gluBuild2DMipmaps` scales the image to the nearest power of two of each size
  (``nearestPower``: 3 * 2^k rounds up, anything else down), clamped to GL_MAX_TEXTURE_SIZE, with
  ``scale_internal_<type>`` (a box filter walked in float32, with libGLU's arithmetic and its
  quirk: the first and last columns of a box taller than two rows are read one pixel further
  right on each row), then halves each level with ``halveImage_<type>`` (``(a + b + c + d + 2) / 4``
  for integers, ``(a + b + c + d) / 4`` in float32 for floats; a one-pixel-wide or -high image
  averages pairs, ``halve1Dimage``) until 1x1. Each level goes to glTexImage2D in the client's
  format and type, uploaded with alignment 1 and no skips; the unpack modes are restored.
* :func:`gluBuild1DMipmaps` works as libGLU's 1D builder does: 16-bit components throughout
  (``fill_image`` and ``scale_internal``), each level uploaded as GL_UNSIGNED_SHORT.
* :func:`gluBuild3DMipmaps` halves with ``halveImage3D`` (eight texels summed in double precision,
  divided by 8, integers truncated; one-wide or one-high blocks and single slices as libGLU
  does them). A size that is not a power of two is scaled with the 16-bit ``scale_internal``
  applied per axis (x and y on each slice, then z): libGLU's own ``gluScaleImage3D`` was not
  transcribed; the scenes in ``compat_tests/scenes/glu_mipmaps.py`` check the result against it.
* The ``*MipmapLevels`` variants build levels ``base..max_level`` of an image whose sizes are taken
  as they are (the number of levels is log2 of the largest size, so a size that is not a power of
  two is accepted only with a power-of-two other size; its odd halvings drop the last column
  and row, where libGLU reads misaligned memory).

Return codes are libGLU's: 0, GLU_INVALID_ENUM (an unknown format or type, GL_STENCIL_INDEX),
GLU_INVALID_OPERATION (a packed type with a format of another size), GLU_INVALID_VALUE (a size
below 1, levels out of order). Types: GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT and GL_FLOAT in every
color format. The other types libGLU accepts (signed and 32-bit integers, packed types,
GL_BITMAP) return GLU_INVALID_ENUM here. The client's image is read through its unpack modes
except byte swapping, which libGLU applies only where GL does the reading: to level 0 of an
image already of power-of-two sizes (2D; 3D follows the same rule and the 16-bit 1D builder
ignores swapping: neither compared with libGLU). Levels are uploaded with alignment 1, no skips
and no swapping, then the modes are restored.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np
from numba import njit

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.glu import constants as glu
from fixedgl.glu import target as gl_target
from fixedgl.raster import pixels as transfer
from fixedgl.raster.state import PixelStoreState

# What libGLU's legalFormat / legalType accept; only SUPPORTED_TYPES are built here.
LEGAL_FORMATS = (gl.GL_COLOR_INDEX, gl.GL_STENCIL_INDEX, gl.GL_DEPTH_COMPONENT, gl.GL_RED, gl.GL_GREEN,
                 gl.GL_BLUE, gl.GL_ALPHA, gl.GL_RGB, gl.GL_RGBA, gl.GL_LUMINANCE, gl.GL_LUMINANCE_ALPHA,
                 gl.GL_BGR, gl.GL_BGRA)
LEGAL_TYPES = (gl.GL_BITMAP, *transfer.TYPES, *transfer.PACKED_TYPES)
SUPPORTED_TYPES = {gl.GL_UNSIGNED_BYTE: np.dtype(np.uint8), gl.GL_UNSIGNED_SHORT: np.dtype(np.uint16),
                   gl.GL_FLOAT: np.dtype(np.float32)}
UNPACK_MODES = (gl.GL_UNPACK_ALIGNMENT, gl.GL_UNPACK_ROW_LENGTH, gl.GL_UNPACK_SKIP_ROWS,
                gl.GL_UNPACK_SKIP_PIXELS, gl.GL_UNPACK_SWAP_BYTES)


# --- argument checks (checkMipmapArgs, isLegalLevels) --------------------------------------------

def _format_type_code(format: int, type: int, *, mipmap: bool) -> int:
    """libGLU's verdict on a format and type (0 if they are fine)."""
    if format not in LEGAL_FORMATS or type not in LEGAL_TYPES:
        return glu.GLU_INVALID_ENUM
    if mipmap and format == gl.GL_STENCIL_INDEX:
        return glu.GLU_INVALID_ENUM
    if type in transfer.PACKED_TYPES and transfer.format_type_error(format, type) != gl.GL_NO_ERROR:
        return glu.GLU_INVALID_OPERATION
    if type not in SUPPORTED_TYPES:
        return glu.GLU_INVALID_ENUM
    return 0


def _legal_levels(user_level: int, base_level: int, max_level: int, total_levels: int) -> bool:
    return not (base_level < 0 or base_level < user_level or max_level < base_level
                or total_levels < max_level)


def nearest_power(value: int) -> int:
    """libGLU's ``nearestPower``: the power of two a size is scaled to (3 * 2^k goes up to 4 * 2^k,
    anything else down to its highest bit)."""
    power = 1
    while value != 1:
        if value == 3:
            return power * 4
        value >>= 1
        power *= 2
    return power


def compute_log(value: int) -> int:
    """log2 of a power of two; -1 for anything else (libGLU's ``computeLog``)."""
    return value.bit_length() - 1 if value > 0 and value & (value - 1) == 0 else -1


# --- client memory -------------------------------------------------------------------------------

def _pixel_store(gl_module: Any) -> PixelStoreState:
    """The client's pixel store modes, read back from GL as libGLU's ``retrieveStoreModes`` does."""
    values = {name: gl_module.glGetIntegerv(getattr(gl, f"GL_{name.upper()}"))
              for name in PixelStoreState.__dataclass_fields__}
    return PixelStoreState(**{name: type(getattr(PixelStoreState, name))(int(value))
                              for name, value in values.items()})


def _read_image(call: str, data: Any, width: int, rows: int, format: int, type: int,
                store: PixelStoreState) -> np.ndarray:
    """The client's image as (rows, width, components) values of ``type``, through the unpack modes
    but GL_UNPACK_SWAP_BYTES: libGLU's filters read the elements as they are in memory (checked
    against libGLU on Mesa)."""
    unswapped = dataclasses.replace(store, unpack_swap_bytes=False)
    groups = transfer.unpack_groups(call, data, width, rows, format, type, unswapped)
    return groups.astype(SUPPORTED_TYPES[type])


def _as_client_sent(image: np.ndarray, store: PixelStoreState) -> np.ndarray:
    """An image libGLU hands GL unchanged (level 0 at its own size), as GL unpacks it with the
    client's byte swapping, which libGLU leaves on for that upload."""
    return image.byteswap() if store.unpack_swap_bytes and image.dtype.itemsize > 1 else image


def _to_ushort(image: np.ndarray, index: bool = False) -> np.ndarray:
    """libGLU's ``fill_image``: components as GLushort (bytes * 257, floats * 65535 truncated;
    color and stencil indices as they are, floats truncated)."""
    if index:
        return np.trunc(image.astype(np.float64)).astype(np.int64).astype(np.uint32) & 0xFFFF
    if image.dtype == np.uint8:
        return image.astype(np.uint32) * 257
    if image.dtype == np.uint16:
        return image.astype(np.uint32)
    scaled = (image.astype(np.float32) * np.float32(65535)).astype(np.float64)
    return np.trunc(scaled).astype(np.int64).astype(np.uint32) & 0xFFFF


def _from_ushort(image: np.ndarray, dtype: np.dtype, index: bool = False) -> np.ndarray:
    """libGLU's ``empty_image``: GLushort components to the output type (indices as they are)."""
    if index:
        return image.astype(dtype)
    if dtype == np.uint8:
        return (image >> 8).astype(np.uint8)
    if dtype == np.uint16:
        return image.astype(np.uint16)
    return (image.astype(np.float64) / 65535.0).astype(np.float32)


def _writable_bytes(call: str, dataout: Any) -> np.ndarray:
    if isinstance(dataout, np.ndarray):
        return dataout
    try:
        return np.frombuffer(memoryview(dataout).cast("B"), dtype=np.uint8)
    except TypeError:
        raise TypeError(f"{call}: dataout must be a writable array or buffer, "
                        f"got {type(dataout).__name__}") from None


# --- the filters ---------------------------------------------------------------------------------

@njit(cache=True)
def _scale_ushort(src: np.ndarray, width_out: int, height_out: int) -> np.ndarray:  # pragma: no cover
    """libGLU's ``scale_internal`` on (h, w, c) GLushort values: float32 box filter with wrap."""
    height_in, width_in, components = src.shape
    out = np.zeros((height_out, width_out, components), dtype=np.uint32)
    f32 = np.float32
    convy = f32(height_in) / f32(height_out)
    convx = f32(width_in) / f32(width_out)
    halfconvx = convx / f32(2)
    halfconvy = convy / f32(2)
    totals = np.zeros(4, dtype=np.float32)
    for i in range(height_out):
        y = f32(np.float64(convy) * (i + 0.5))
        if height_in > height_out:
            highy = y + halfconvy
            lowy = y - halfconvy
        else:
            highy = f32(np.float64(y) + 0.5)
            lowy = f32(np.float64(y) - 0.5)
        for j in range(width_out):
            x = f32(np.float64(convx) * (j + 0.5))
            if width_in > width_out:
                highx = x + halfconvx
                lowx = x - halfconvx
            else:
                highx = f32(np.float64(x) + 0.5)
                lowx = f32(np.float64(x) - 0.5)
            totals[:] = 0
            area = f32(0)
            y = lowy
            yint = int(math.floor(y))
            while y < highy:
                yindex = (yint + height_in) % height_in
                ypercent = highy - y if highy < f32(yint + 1) else f32(yint + 1) - y
                x = lowx
                xint = int(math.floor(x))
                while x < highx:
                    xindex = (xint + width_in) % width_in
                    xpercent = highx - x if highx < f32(xint + 1) else f32(xint + 1) - x
                    percent = xpercent * ypercent
                    area += percent
                    for k in range(components):
                        totals[k] += f32(src[yindex, xindex, k]) * percent
                    xint += 1
                    x = f32(xint)
                yint += 1
                y = f32(yint)
            for k in range(components):
                value = (np.float64(totals[k]) + 0.5) / np.float64(area)
                out[i, j, k] = np.uint32(int(value) & 0xFFFF)
    return out


@njit(cache=True)
def _scale_box(src: np.ndarray, width_out: int, height_out: int) -> np.ndarray:  # pragma: no cover
    """libGLU's ``scale_internal_<type>`` on a tightly packed (h, w, c) float32 copy of the
    client's values; the result's float32 totals / area (truncated by the caller for integers).

    The walk is libGLU's, with its indices into the flat image, so its quirk is kept: the first
    and last columns of a box spanning more than two rows drift one pixel right per row."""
    height_in, width_in, components = src.shape
    flat = np.zeros(src.size + 2 * width_in * components + 8 * components, dtype=np.float32)
    flat[:src.size] = src.reshape(-1)
    out = np.zeros((height_out, width_out, components), dtype=np.float32)
    f32 = np.float32
    one = f32(1)
    group = components
    ysize = width_in * components
    convy = f32(height_in) / f32(height_out)
    convx = f32(width_in) / f32(width_out)
    convy_int = int(math.floor(convy))
    convy_float = convy - f32(convy_int)
    convx_int = int(math.floor(convx))
    convx_float = convx - f32(convx_int)
    area = convx * convy
    totals = np.zeros(4, dtype=np.float32)
    lowy_int = 0
    lowy_float = f32(0)
    highy_int = convy_int
    highy_float = convy_float
    for i in range(height_out):
        if highy_int >= height_in:
            highy_int = height_in - 1
        lowx_int = 0
        lowx_float = f32(0)
        highx_int = convx_int
        highx_float = convx_float
        for j in range(width_out):
            totals[:] = 0
            xindex = lowx_int * group
            if highy_int > lowy_int and highx_int > lowx_int:
                y_percent = one - lowy_float
                temp = xindex + lowy_int * ysize
                percent = y_percent * (one - lowx_float)
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
                left = temp
                for _ in range(lowx_int + 1, highx_int):
                    temp += group
                    for k in range(components):
                        totals[k] += flat[temp + k] * y_percent
                temp += group
                right = temp
                percent = y_percent * highx_float
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
                y_percent = highy_float
                percent = y_percent * (one - lowx_float)
                temp = xindex + highy_int * ysize
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
                for _ in range(lowx_int + 1, highx_int):
                    temp += group
                    for k in range(components):
                        totals[k] += flat[temp + k] * y_percent
                temp += group
                percent = y_percent * highx_float
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
                for _ in range(lowy_int + 1, highy_int):
                    left += ysize
                    right += ysize
                    for k in range(components):
                        totals[k] += flat[left] * (one - lowx_float) + flat[right] * highx_float
                        left += 1
                        right += 1
            elif highy_int > lowy_int:
                x_percent = highx_float - lowx_float
                percent = (one - lowy_float) * x_percent
                temp = xindex + lowy_int * ysize
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
                for _ in range(lowy_int + 1, highy_int):
                    temp += ysize
                    for k in range(components):
                        totals[k] += flat[temp + k] * x_percent
                percent = x_percent * highy_float
                temp += ysize
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
            elif highx_int > lowx_int:
                y_percent = highy_float - lowy_float
                percent = (one - lowx_float) * y_percent
                temp = xindex + lowy_int * ysize
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
                for _ in range(lowx_int + 1, highx_int):
                    temp += group
                    for k in range(components):
                        totals[k] += flat[temp + k] * y_percent
                temp += group
                percent = y_percent * highx_float
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
            else:
                percent = (highy_float - lowy_float) * (highx_float - lowx_float)
                temp = xindex + lowy_int * ysize
                for k in range(components):
                    totals[k] += flat[temp + k] * percent
            temp0 = xindex + group + (lowy_int + 1) * ysize
            for _ in range(lowy_int + 1, highy_int):
                temp = temp0
                for _ in range(lowx_int + 1, highx_int):
                    for k in range(components):
                        totals[k] += flat[temp + k]
                    temp += group
                temp0 += ysize
            for k in range(components):
                out[i, j, k] = totals[k] / area
            lowx_int = highx_int
            lowx_float = highx_float
            highx_int += convx_int
            highx_float += convx_float
            if highx_float > one:
                highx_float -= one
                highx_int += 1
        lowy_int = highy_int
        lowy_float = highy_float
        highy_int += convy_int
        highy_float += convy_float
        if highy_float > one:
            highy_float -= one
            highy_int += 1
    return out


def _truncate_to(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """A C conversion of float32 results to ``dtype`` (integers truncated, kept to their bits)."""
    if dtype.kind == "f":
        return values.astype(dtype)
    bits = dtype.itemsize * 8
    return (np.trunc(values.astype(np.float64)).astype(np.int64) & ((1 << bits) - 1)).astype(dtype)


def scale_box(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """An (h, w, c) image of a supported type resized to (height, width) as libGLU's mipmap
    builder does it (``scale_internal_<type>``, which halves exactly when the sizes halve)."""
    if image.shape[1] == 2 * width and image.shape[0] == 2 * height:
        return halve(image)
    scaled = _scale_box(np.ascontiguousarray(image, dtype=np.float32), width, height)
    return _truncate_to(scaled, image.dtype)


def halve(image: np.ndarray) -> np.ndarray:
    """One mipmap step (``halveImage_<type>``): 2x2 boxes, or pairs when a size is 1."""
    height, width = image.shape[:2]
    if width == 1 or height == 1:
        line = image.reshape(width * height, -1)
        a, b = line[0:(len(line) // 2) * 2:2], line[1::2][:len(line) // 2]
        if image.dtype.kind == "f":
            result = (a + b) / np.float32(2)
        else:
            result = ((a.astype(np.int64) + b) // 2).astype(image.dtype)
        shape = (1, len(result)) if height == 1 else (len(result), 1)
        return result.reshape(*shape, image.shape[2])
    rows, columns = (height // 2) * 2, (width // 2) * 2
    a, b = image[0:rows:2, 0:columns:2], image[0:rows:2, 1:columns:2]
    c, d = image[1:rows:2, 0:columns:2], image[1:rows:2, 1:columns:2]
    if image.dtype.kind == "f":
        return ((a + b + c + d) / np.float32(4)).astype(np.float32)
    total = a.astype(np.int64) + b + c + d + 2
    return (total // 4).astype(image.dtype)


def scale_ushort(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """libGLU's ``scale_internal`` on GLushort components (``halveImage`` when both sizes halve)."""
    if image.shape[1] == 2 * width and image.shape[0] == 2 * height:
        a, b = image[0::2, 0::2], image[0::2, 1::2]
        c, d = image[1::2, 0::2], image[1::2, 1::2]
        return (a.astype(np.int64) + b + c + d + 2) // 4
    return _scale_ushort(np.ascontiguousarray(image, dtype=np.uint32), width, height)


# --- uploads -------------------------------------------------------------------------------------

class _TightUnpack:
    """Unpack alignment 1, no row length, skips or byte swapping while GLU uploads, then the
    client's modes."""

    def __init__(self, gl_module: Any, extra: tuple[int, ...] = ()) -> None:
        self.gl = gl_module
        self.modes = UNPACK_MODES + extra

    def __enter__(self) -> _TightUnpack:
        self.saved = [int(self.gl.glGetIntegerv(mode)) for mode in self.modes]
        for mode in self.modes:
            self.gl.glPixelStorei(mode, 1 if mode == gl.GL_UNPACK_ALIGNMENT else 0)
        return self

    def __exit__(self, *exc: object) -> None:
        for mode, value in zip(self.modes, self.saved, strict=True):
            self.gl.glPixelStorei(mode, value)


def _int(call: str, *values: Any) -> list[int]:
    return [convert.integer(call, v) for v in values]


# --- gluScaleImage -------------------------------------------------------------------------------

def gluScaleImage(format: int, widthin: int, heightin: int, typein: int, datain: Any, widthout: int,
                  heightout: int, typeout: int, dataout: Any) -> int:
    """Resample ``datain`` (unpack modes) into ``dataout`` (pack modes); libGLU's return code."""
    call = "gluScaleImage"
    format, widthin, heightin, typein, widthout, heightout, typeout = _int(
        call, format, widthin, heightin, typein, widthout, heightout, typeout)
    if 0 in (widthin, heightin, widthout, heightout):
        return 0
    if min(widthin, heightin, widthout, heightout) < 0:
        return glu.GLU_INVALID_VALUE
    for type in (typein, typeout):
        code = _format_type_code(format, type, mipmap=False)
        if code:
            return code
    gl_module = gl_target()
    store = _pixel_store(gl_module)
    index = format in transfer.INDEX_FORMATS
    before = _to_ushort(_read_image(call, datain, widthin, heightin, format, typein, store), index)
    after = scale_ushort(before, widthout, heightout)
    transfer.pack_into(call, _from_ushort(after, SUPPORTED_TYPES[typeout], index), store,
                       _writable_bytes(call, dataout))
    return 0


# --- 1D ------------------------------------------------------------------------------------------

def _build_1d(call: str, target: int, internal: int, width: int, width_pow2: int, format: int, type: int,
              user_level: int, base_level: int, max_level: int, data: Any) -> int:
    gl_module = gl_target()
    levels = compute_log(width_pow2) + user_level
    image = _to_ushort(_read_image(call, data, width, 1, format, type, _pixel_store(gl_module)),
                       format in transfer.INDEX_FORMATS)
    new_width = width_pow2
    with _TightUnpack(gl_module):
        for level in range(user_level, levels + 1):
            if image.shape[1] != new_width:
                image = scale_ushort(image, new_width, 1)
            if base_level <= level <= max_level:
                gl_module.glTexImage1D(target, level, internal, new_width, 0, format, gl.GL_UNSIGNED_SHORT,
                                       np.ascontiguousarray(image, dtype=np.uint16))
            new_width = max(new_width // 2, 1)
    return 0


def gluBuild1DMipmaps(target: int, internalFormat: int, width: int, format: int, type: int, data: Any) -> int:
    """Scale a 1D image to a power of two and upload it and all its halvings."""
    call = "gluBuild1DMipmaps"
    target, internalFormat, width, format, type = _int(call, target, internalFormat, width, format, type)
    code = _format_type_code(format, type, mipmap=True)
    if code:
        return code
    if width < 1:
        return glu.GLU_INVALID_VALUE
    width_pow2 = _closest_fit(gl_target(), width)
    levels = compute_log(width_pow2)
    return _build_1d(call, target, internalFormat, width, width_pow2, format, type, 0, 0, levels, data)


def gluBuild1DMipmapLevels(target: int, internalFormat: int, width: int, format: int, type: int, level: int,
                           base: int, max_level: int, data: Any) -> int:
    """Upload levels ``base..max_level`` of ``data`` (its width as given) taken as level ``level``."""
    call = "gluBuild1DMipmapLevels"
    target, internalFormat, width, format, type, level, base, max_level = _int(
        call, target, internalFormat, width, format, type, level, base, max_level)
    code = _format_type_code(format, type, mipmap=True)
    if code:
        return code
    if width < 1:
        return glu.GLU_INVALID_VALUE
    if not _legal_levels(level, base, max_level, compute_log(width) + level):
        return glu.GLU_INVALID_VALUE
    return _build_1d(call, target, internalFormat, width, width, format, type, level, base, max_level, data)


def _closest_fit(gl_module: Any, *sizes: int) -> int | tuple[int, ...]:
    """Each size's nearest power of two, at most GL_MAX_TEXTURE_SIZE (libGLU asks a proxy texture
    whether level 1 fits; with fixedgl's and Mesa's limits that is the same clamp)."""
    limit = int(gl_module.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE))
    fitted = tuple(min(nearest_power(size), limit) for size in sizes)
    return fitted[0] if len(fitted) == 1 else fitted


# --- 2D ------------------------------------------------------------------------------------------

def _build_2d(call: str, target: int, internal: int, width: int, height: int, width_pow2: int,
              height_pow2: int, format: int, type: int, user_level: int, base_level: int, max_level: int,
              data: Any) -> int:
    gl_module = gl_target()
    levels = max(compute_log(width_pow2), compute_log(height_pow2)) + user_level
    store = _pixel_store(gl_module)
    image = _read_image(call, data, width, height, format, type, store)
    scaled = (width, height) != (width_pow2, height_pow2)
    if scaled:
        image = scale_box(image, width_pow2, height_pow2)
    with _TightUnpack(gl_module):
        for level in range(user_level, levels + 1):
            if level > user_level:
                image = halve(image)
            upload = image if scaled or level > user_level else _as_client_sent(image, store)
            if base_level <= level <= max_level:
                gl_module.glTexImage2D(target, level, internal, image.shape[1], image.shape[0], 0, format,
                                       type, np.ascontiguousarray(upload))
    return 0


def gluBuild2DMipmaps(target: int, internalFormat: int, width: int, height: int, format: int, type: int,
                      data: Any) -> int:
    """Scale an image to powers of two and upload it and all its halvings (libGLU's return code)."""
    call = "gluBuild2DMipmaps"
    target, internalFormat, width, height, format, type = _int(
        call, target, internalFormat, width, height, format, type)
    code = _format_type_code(format, type, mipmap=True)
    if code:
        return code
    if width < 1 or height < 1:
        return glu.GLU_INVALID_VALUE
    width_pow2, height_pow2 = _closest_fit(gl_target(), width, height)
    levels = max(compute_log(width_pow2), compute_log(height_pow2))
    return _build_2d(call, target, internalFormat, width, height, width_pow2, height_pow2, format, type,
                     0, 0, levels, data)


def gluBuild2DMipmapLevels(target: int, internalFormat: int, width: int, height: int, format: int, type: int,
                           level: int, base: int, max_level: int, data: Any) -> int:
    """Upload levels ``base..max_level`` of ``data`` (its sizes as given) taken as level ``level``."""
    call = "gluBuild2DMipmapLevels"
    target, internalFormat, width, height, format, type, level, base, max_level = _int(
        call, target, internalFormat, width, height, format, type, level, base, max_level)
    code = _format_type_code(format, type, mipmap=True)
    if code:
        return code
    if width < 1 or height < 1:
        return glu.GLU_INVALID_VALUE
    total = max(compute_log(width), compute_log(height)) + level
    if not _legal_levels(level, base, max_level, total):
        return glu.GLU_INVALID_VALUE
    return _build_2d(call, target, internalFormat, width, height, width, height, format, type, level, base,
                     max_level, data)



# --- 3D ------------------------------------------------------------------------------------------

def halve_3d(image: np.ndarray) -> np.ndarray:
    """One 3D mipmap step on a (d, h, w, c) image: libGLU's ``halveImage3D`` (eight texels summed
    in double precision, divided by 8 and converted as C converts: integers truncated) and its
    ``halveImageSlice`` for a one-wide or one-high block (four texels, two if both are 1). A
    single slice halves as a 2D image."""
    depth, height, width = image.shape[:3]
    if depth == 1:
        return halve(image[0])[None]
    steps = [(axis, 2) if size > 1 else (axis, 1) for axis, size in enumerate((depth, height, width))]
    view = image.astype(np.float64)
    shape = [max(size // 2, 1) for size in (depth, height, width)]
    total = np.zeros((*shape, image.shape[3]))
    count = 0
    for dz in range(steps[0][1]):
        for dy in range(steps[1][1]):
            for dx in range(steps[2][1]):
                total = total + view[dz:dz + 2 * shape[0]:steps[0][1], dy:dy + 2 * shape[1]:steps[1][1],
                                     dx:dx + 2 * shape[2]:steps[2][1]][:shape[0], :shape[1], :shape[2]]
                count += 1
    return _truncate_to(total / count, image.dtype)


def _build_3d(call: str, target: int, internal: int, sizes: tuple[int, int, int],
              fitted: tuple[int, int, int], format: int, type: int, user_level: int, base_level: int,
              max_level: int, data: Any) -> int:
    gl_module = gl_target()
    width, height, depth = sizes
    levels = max(compute_log(size) for size in fitted) + user_level
    store = _pixel_store(gl_module)
    image = _read_image(call, data, width, height * depth, format, type, store)
    image = image.reshape(depth, height, width, -1)
    if sizes != fitted:
        index = format in transfer.INDEX_FORMATS
        wide = _to_ushort(image, index)
        planes = np.stack([scale_ushort(wide[z], fitted[0], fitted[1]) for z in range(depth)])
        scaled = np.stack([scale_ushort(np.ascontiguousarray(planes[:, y]), fitted[0], fitted[2])
                           for y in range(fitted[1])], axis=1)
        image = _from_ushort(scaled, SUPPORTED_TYPES[type], index)
    with _TightUnpack(gl_module, (gl.GL_UNPACK_IMAGE_HEIGHT, gl.GL_UNPACK_SKIP_IMAGES)):
        for level in range(user_level, levels + 1):
            if level > user_level:
                image = halve_3d(image)
            upload = image if sizes != fitted or level > user_level else _as_client_sent(image, store)
            if base_level <= level <= max_level:
                depth, height, width = image.shape[:3]
                gl_module.glTexImage3D(target, level, internal, width, height, depth, 0, format, type,
                                       np.ascontiguousarray(upload))
    return 0


def gluBuild3DMipmaps(target: int, internalFormat: int, width: int, height: int, depth: int, format: int,
                      type: int, data: Any) -> int:
    """Scale a 3D image to powers of two and upload it and all its halvings (libGLU's return code)."""
    call = "gluBuild3DMipmaps"
    target, internalFormat, width, height, depth, format, type = _int(
        call, target, internalFormat, width, height, depth, format, type)
    code = _format_type_code(format, type, mipmap=True)
    if code:
        return code
    if min(width, height, depth) < 1:
        return glu.GLU_INVALID_VALUE
    limit = int(gl_target().glGetIntegerv(gl.GL_MAX_3D_TEXTURE_SIZE))
    fitted = tuple(min(nearest_power(size), limit) for size in (width, height, depth))
    levels = max(compute_log(size) for size in fitted)
    return _build_3d(call, target, internalFormat, (width, height, depth), fitted, format, type, 0, 0, levels,
                     data)


def gluBuild3DMipmapLevels(target: int, internalFormat: int, width: int, height: int, depth: int, format: int,
                           type: int, level: int, base: int, max_level: int, data: Any) -> int:
    """Upload levels ``base..max_level`` of a 3D image (its sizes as given) taken as level ``level``."""
    call = "gluBuild3DMipmapLevels"
    target, internalFormat, width, height, depth, format, type, level, base, max_level = _int(
        call, target, internalFormat, width, height, depth, format, type, level, base, max_level)
    code = _format_type_code(format, type, mipmap=True)
    if code:
        return code
    if min(width, height, depth) < 1:
        return glu.GLU_INVALID_VALUE
    sizes = (width, height, depth)
    if not _legal_levels(level, base, max_level, max(compute_log(size) for size in sizes) + level):
        return glu.GLU_INVALID_VALUE
    return _build_3d(call, target, internalFormat, sizes, sizes, format, type, level, base, max_level, data)

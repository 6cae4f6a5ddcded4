"""Pixel transfer: client pixel data to RGBA (glTexImage2D's and glDrawPixels's unpacking), the
pixel transfer operations, and framebuffer data to client pixels (glReadPixels's packing), GL 2.1
sections 3.6 and 4.3.

Client data is read as C reads it through a pointer: a numpy array, bytes or a sequence is
turned into the GL type's array (as PyOpenGL does) and its raw memory is walked with the unpack
row length, skips and alignment, in native byte order unless GL_(UN)PACK_SWAP_BYTES is set, and
bitmaps most significant bit first unless GL_UNPACK_LSB_FIRST is.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.pixel_state import (
    COLOR_TO_COLOR_MAPS,
    INDEX_TO_COLOR_MAPS,
    PixelMapState,
    PixelTransferState,
)
from fixedgl.raster.state import DEPTH_MAX, PixelStoreState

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


# Packed types (GL 2.1 Table 3.8): the container's dtype and the field widths from the most
# significant bit down. The first component of the format takes the first field, or, for the
# _REV types, the last one (the least significant bits).
PACKED_TYPES: dict[int, tuple[np.dtype, tuple[int, ...], bool]] = {
    gl.GL_UNSIGNED_BYTE_3_3_2: (np.dtype(np.uint8), (3, 3, 2), False),
    gl.GL_UNSIGNED_BYTE_2_3_3_REV: (np.dtype(np.uint8), (2, 3, 3), True),
    gl.GL_UNSIGNED_SHORT_5_6_5: (np.dtype(np.uint16), (5, 6, 5), False),
    gl.GL_UNSIGNED_SHORT_5_6_5_REV: (np.dtype(np.uint16), (5, 6, 5), True),
    gl.GL_UNSIGNED_SHORT_4_4_4_4: (np.dtype(np.uint16), (4, 4, 4, 4), False),
    gl.GL_UNSIGNED_SHORT_4_4_4_4_REV: (np.dtype(np.uint16), (4, 4, 4, 4), True),
    gl.GL_UNSIGNED_SHORT_5_5_5_1: (np.dtype(np.uint16), (5, 5, 5, 1), False),
    gl.GL_UNSIGNED_SHORT_1_5_5_5_REV: (np.dtype(np.uint16), (1, 5, 5, 5), True),
    gl.GL_UNSIGNED_INT_8_8_8_8: (np.dtype(np.uint32), (8, 8, 8, 8), False),
    gl.GL_UNSIGNED_INT_8_8_8_8_REV: (np.dtype(np.uint32), (8, 8, 8, 8), True),
    gl.GL_UNSIGNED_INT_10_10_10_2: (np.dtype(np.uint32), (10, 10, 10, 2), False),
    gl.GL_UNSIGNED_INT_2_10_10_10_REV: (np.dtype(np.uint32), (2, 10, 10, 10), True),
}
INDEX_FORMATS = (gl.GL_COLOR_INDEX, gl.GL_STENCIL_INDEX)
# Every format glDrawPixels and glReadPixels name, with the components of one group.
IMAGE_FORMATS: dict[int, tuple[str, ...]] = {
    **READ_FORMATS, gl.GL_COLOR_INDEX: ("I",), gl.GL_STENCIL_INDEX: ("S",),
}
# Which formats each packed type allows (anything else with it is GL_INVALID_OPERATION, as Mesa).
PACKED_FORMATS = {3: (gl.GL_RGB,), 4: (gl.GL_RGBA, gl.GL_BGRA)}


def format_type_error(format: int, type: int) -> int:
    """The error Mesa's format/type check gives ``format`` with ``type`` (GL_NO_ERROR if none):
    a packed type with a format of another size is GL_INVALID_OPERATION, GL_BITMAP with anything
    but an index format and unknown formats or types are GL_INVALID_ENUM."""
    if type == gl.GL_BITMAP:
        return gl.GL_NO_ERROR if format in INDEX_FORMATS else gl.GL_INVALID_ENUM
    if type in PACKED_TYPES:
        widths = PACKED_TYPES[type][1]
        return gl.GL_NO_ERROR if format in PACKED_FORMATS[len(widths)] else gl.GL_INVALID_OPERATION
    if format not in IMAGE_FORMATS or type not in TYPES:
        return gl.GL_INVALID_ENUM
    return gl.GL_NO_ERROR


def element_type(type: int) -> np.dtype:
    """The numpy dtype of one element of ``type`` (a packed type's container; GL_BITMAP: bytes)."""
    if type in PACKED_TYPES:
        return PACKED_TYPES[type][0]
    return np.dtype(np.uint8) if type == gl.GL_BITMAP else TYPES[type]


def _raw_bytes(call: str, pixels: Any, dtype: np.dtype) -> np.ndarray:
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(pixels), dtype=np.uint8)
    try:
        array = np.ascontiguousarray(np.asarray(pixels), dtype=dtype)
    except (TypeError, ValueError):
        raise TypeError(f"{call}: pixel data must be bytes or an array of numbers, "
                        f"got {type(pixels).__name__}") from None
    return array.reshape(-1).view(np.uint8)


def _packed_fields(type: int, count: int) -> list[tuple[int, int]]:
    """(shift, bits) of each of the ``count`` components of a packed type, in format order."""
    _, widths, reverse = PACKED_TYPES[type]
    shifts = [sum(widths[k + 1:]) for k in range(len(widths))]
    fields = list(zip(shifts, widths))
    return fields[::-1][:count] if reverse else fields[:count]


def _row_stride(elements_per_row: int, size: int, alignment: int) -> int:
    """Bytes from one row to the next (GL 2.1 eq. 3.13): rows start on ``alignment`` boundaries."""
    row = elements_per_row * size
    return row if size >= alignment else alignment * -(-row // alignment)


def byte_layout(width: int, height: int, per_group: int, size: int, row_length: int, skip_rows: int,
                skip_pixels: int, alignment: int) -> np.ndarray:
    """(height, width * per_group * size) offsets of an image's bytes in client memory, rows first
    (GL 2.1 section 3.6.4's row length, skips and alignment; packing uses the same layout)."""
    stride = _row_stride(per_group * (row_length or width), size, alignment)
    first = skip_rows * stride + skip_pixels * per_group * size
    return first + np.arange(height)[:, None] * stride + np.arange(width * per_group * size)[None, :]


def pack_into(call: str, data: np.ndarray, store: PixelStoreState, target: Any) -> None:
    """Write (h, w[, n]) client values into the numpy array ``target``'s memory through the pack
    row length, skips and alignment, as glReadPixels writes through a pointer."""
    height, width = data.shape[:2]
    per_group = 1 if data.ndim == 2 else data.shape[2]
    if not isinstance(target, np.ndarray) or not target.flags.c_contiguous or not target.flags.writeable:
        raise TypeError(f"{call}: the array to read into must be a writable contiguous numpy array")
    raw = target.reshape(-1).view(np.uint8)
    if width == 0 or height == 0:
        return
    index = byte_layout(width, height, per_group, data.dtype.itemsize, store.pack_row_length,
                        store.pack_skip_rows, store.pack_skip_pixels, store.pack_alignment)
    if raw.size <= index.max():
        raise ValueError(f"{call}: the array holds {raw.size} bytes, {index.max() + 1} needed with "
                         f"these pack modes")
    values = np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if store.pack_swap_bytes and data.dtype.itemsize > 1:  # each element's bytes in reverse order
        values = values.reshape(-1, data.dtype.itemsize)[:, ::-1].reshape(-1)
    raw[index.reshape(-1)] = values


def unpack_groups(call: str, pixels: Any, width: int, height: int, format: int, type: int,
                  store: PixelStoreState) -> np.ndarray:
    """Client pixel data as (height, width, components) float64, first row first: for base
    types the stored numbers, for packed types each field's integer, for GL_BITMAP 0 or 1 (the
    most significant bit first). The unpack row length, skips and alignment are applied."""
    components = len(IMAGE_FORMATS[format])
    if width == 0 or height == 0:
        return np.zeros((height, width, components))
    row_length = store.unpack_row_length or width
    alignment = store.unpack_alignment
    if type == gl.GL_BITMAP:
        raw = _raw_bytes(call, pixels, np.dtype(np.uint8))
        stride = _row_stride(-(-row_length // 8), 1, alignment)
        first_bit = store.unpack_skip_pixels
        needed = store.unpack_skip_rows * stride + (height - 1) * stride + -(-(first_bit + width) // 8)
        if raw.size < needed:
            raise ValueError(f"{call}: a {width}x{height} bitmap needs {needed} bytes with this unpack "
                             f"state; got {raw.size}")
        rows = raw[store.unpack_skip_rows * stride + np.arange(height)[:, None] * stride
                   + np.arange(-(-(first_bit + width) // 8))[None, :]]
        bits = np.unpackbits(rows, axis=1, bitorder="little" if store.unpack_lsb_first else "big")
        bits = bits[:, first_bit:first_bit + width]
        return bits.astype(np.float64)[..., None]
    packed = type in PACKED_TYPES
    dtype = element_type(type)
    per_group = 1 if packed else components
    raw = _raw_bytes(call, pixels, dtype)
    index = byte_layout(width, height, per_group, dtype.itemsize, row_length, store.unpack_skip_rows,
                        store.unpack_skip_pixels, alignment)
    if raw.size <= index.max():
        raise ValueError(f"{call}: {width}x{height} pixels need {index.max() + 1} bytes of data with "
                         f"this format, type and unpack state; got {raw.size}")
    gathered = raw[index]
    if store.unpack_swap_bytes and dtype.itemsize > 1:  # each element's bytes in reverse order
        gathered = np.ascontiguousarray(gathered.reshape(height, -1, dtype.itemsize)[..., ::-1])
    values = gathered.reshape(height, -1).view(dtype).reshape(height, width, per_group)
    if not packed:
        return values.astype(np.float64)
    word = values[..., 0].astype(np.uint64)
    return np.stack([((word >> shift) & ((1 << bits) - 1)).astype(np.float64)
                     for shift, bits in _packed_fields(type, components)], axis=-1)


def groups_to_unit(groups: np.ndarray, type: int) -> np.ndarray:
    """Color or depth components of :func:`unpack_groups` as floats (GL 2.1 Table 2.9; packed
    fields map c / (2^bits - 1)). Floats are left unclamped."""
    if type in PACKED_TYPES:
        widths = [bits for _, bits in _packed_fields(type, groups.shape[-1])]
        return groups / (2.0 ** np.array(widths, dtype=np.float64) - 1.0)
    return to_unit(groups, TYPES[type])


def to_rgba(components: tuple[str, ...], unit: np.ndarray) -> np.ndarray:
    """(h, w, n) components named by ``components`` as (h, w, 4) RGBA: missing R, G, B are 0,
    missing A is 1, luminance goes to R, G and B."""
    rgba = np.zeros(unit.shape[:-1] + (4,))
    rgba[..., 3] = 1.0
    for k, name in enumerate(components):
        if name == "L":
            rgba[..., 0:3] = unit[..., k:k + 1]
        else:
            rgba[..., CHANNEL[name]] = unit[..., k]
    return rgba


def unpack(call: str, pixels: Any, width: int, height: int, format: int, type: int,
           store: PixelStoreState) -> np.ndarray:
    """Client color data as (height, width, 4) RGBA floats in [0, 1] (see :func:`to_rgba`),
    first row first. ``pixels=None`` gives zeros (a texture image without data)."""
    if pixels is None:
        return np.zeros((height, width, 4))
    unit = groups_to_unit(unpack_groups(call, pixels, width, height, format, type, store), type)
    return np.clip(to_rgba(FORMATS[format], unit), 0.0, 1.0)


# --- pixel transfer (GL 2.1 section 3.6.5) ------------------------------------------------------

def transfer_color(rgba: np.ndarray, transfer: PixelTransferState, maps: PixelMapState) -> np.ndarray:
    """Scale and bias, then (with GL_MAP_COLOR) the R_TO_R .. A_TO_A lookups, then the final
    clamp to [0, 1]: (..., 4) RGBA in, (..., 4) out."""
    if transfer.color_identity:
        return np.clip(rgba, 0.0, 1.0)
    out = rgba * np.asarray(transfer.scale) + np.asarray(transfer.bias)
    out = np.clip(out, 0.0, 1.0)
    if transfer.map_color:
        for channel, name in enumerate(COLOR_TO_COLOR_MAPS):
            table = np.asarray(maps.get(name))
            out[..., channel] = table[np.rint(out[..., channel] * (len(table) - 1)).astype(np.intp)]
    return out


def shift_index(indices: np.ndarray, transfer: PixelTransferState) -> np.ndarray:
    """GL_INDEX_SHIFT (left for positive, right for negative) and GL_INDEX_OFFSET, on integers."""
    values = np.asarray(indices, dtype=np.int64)
    shift = transfer.index_shift
    shifted = values << shift if shift >= 0 else values >> -shift
    return shifted + transfer.index_offset


def index_to_rgba(indices: np.ndarray, transfer: PixelTransferState, maps: PixelMapState) -> np.ndarray:
    """Color indices through shift and offset and the I_TO_R .. I_TO_A maps (always applied in
    RGBA mode; the index is masked by the map's size): (...,) in, (..., 4) RGBA out."""
    shifted = shift_index(indices, transfer)
    channels = []
    for name in INDEX_TO_COLOR_MAPS:
        table = np.asarray(maps.get(name))
        channels.append(table[shifted & (len(table) - 1)])
    return np.stack(channels, axis=-1)


def transfer_stencil(indices: np.ndarray, transfer: PixelTransferState, maps: PixelMapState) -> np.ndarray:
    """Stencil indices through shift and offset and, with GL_MAP_STENCIL, the S_TO_S map."""
    shifted = shift_index(indices, transfer)
    if transfer.map_stencil:
        table = np.asarray(maps.get(gl.GL_PIXEL_MAP_S_TO_S)).astype(np.int64)
        shifted = table[shifted & (len(table) - 1)]
    return shifted


def transfer_depth(depth: np.ndarray, transfer: PixelTransferState) -> np.ndarray:
    """Depth scale and bias, clamped to [0, 1]."""
    return np.clip(depth * transfer.depth_scale + transfer.depth_bias, 0.0, 1.0)


# --- packing for glReadPixels (GL 2.1 section 4.3.2) --------------------------------------------
# Mesa 22.3 packs 8-bit colors into unsigned-normalized integers exactly (_mesa_unorm_to_unorm)
# when no transfer operation applies and no luminance is summed; otherwise it goes through float32
# (_mesa_float_to_unorm / _snorm: a float32 product rounded to even, wrapped to the type's bits,
# so 1.0 as GL_UNSIGNED_INT is 2^32, i.e. 0). fixedgl reproduces both paths bit for bit.


def _field_bits(type: int, count: int) -> list[tuple[int, int]]:
    """(shift, bits) of each component: a packed type's fields, or whole elements of a base type."""
    if type in PACKED_TYPES:
        return _packed_fields(type, count)
    return [(0, TYPES[type].itemsize * 8)] * count


def unorm8_to_unorm(c: np.ndarray, bits: int) -> np.ndarray:
    """8-bit unsigned-normalized values as ``bits``-bit ones, with Mesa's integer arithmetic."""
    c = c.astype(np.int64)
    if bits > 8:
        extra = c >> (8 - bits % 8) if bits % 8 else 0
        return c * (((1 << bits) - 1) // 255) + extra
    if bits < 8:
        return (c * ((1 << bits) - 1) + 127) // 255
    return c


def _float32_normalized(values: np.ndarray, bits: int, signed: bool) -> np.ndarray:
    """Mesa's float to unorm / snorm: clamp, a float32 product, round half to even, wrap."""
    top = (1 << (bits - 1)) - 1 if signed else (1 << bits) - 1
    x = np.clip(values.astype(np.float32), -1.0 if signed else 0.0, 1.0)
    product = (x * np.float32(top)).astype(np.float32)
    rounded = np.rint(product.astype(np.float64)).astype(np.int64)
    wrapped = rounded & ((1 << bits) - 1)
    if signed:
        wrapped = np.where(wrapped >= 1 << (bits - 1), wrapped - (1 << bits), wrapped)
    return wrapped


def _assemble(values: list[np.ndarray], type: int) -> np.ndarray:
    """Per-component integers (or floats for GL_FLOAT) as the client array of ``type``."""
    if type in PACKED_TYPES:
        word = np.zeros(values[0].shape, dtype=np.uint64)
        for value, (shift, _) in zip(values, _field_bits(type, len(values))):
            word |= value.astype(np.uint64) << np.uint64(shift)
        return word.astype(PACKED_TYPES[type][0])
    return np.stack(values, axis=-1).astype(TYPES[type])


def encode(unit: np.ndarray, type: int) -> np.ndarray:
    """(h, w, n) floats as client values of ``type`` through float32, as Mesa's float path does:
    (h, w, n) for base types, (h, w) words for packed types."""
    if type == gl.GL_FLOAT:
        return unit.astype(np.float32)
    signed = type in TYPES and TYPES[type].kind == "i"
    fields = _field_bits(type, unit.shape[-1])
    return _assemble([_float32_normalized(unit[..., k], bits, signed) for k, (_, bits) in enumerate(fields)],
                     type)


def _components(rgba: np.ndarray, format: int) -> np.ndarray:
    """(h, w, 4) RGBA as the components of ``format`` (luminance: R + G + B, clamped to 1)."""
    columns = []
    for name in FORMATS[format]:
        if name == "L":
            columns.append(np.minimum(rgba[..., :3].sum(axis=-1, dtype=rgba.dtype), 1.0))
        else:
            columns.append(rgba[..., CHANNEL[name]])
    return np.stack(columns, axis=-1)


def pack_color(rgba8: np.ndarray, format: int, type: int, transfer: PixelTransferState | None = None,
               maps: PixelMapState | None = None) -> np.ndarray:
    """(h, w, 4) uint8 framebuffer colors as client values of ``type``, after the pixel transfer
    operations: (h, w, components) for base types, (h, w) for packed ones."""
    identity = transfer is None or transfer.color_identity
    names = FORMATS[format]
    if identity and "L" not in names:
        channels = rgba8[..., [CHANNEL[name] for name in names]]
        if type == gl.GL_UNSIGNED_BYTE:  # the stored bytes
            return channels
        if type == gl.GL_FLOAT:
            return (channels.astype(np.float32) / np.float32(255.0)).astype(np.float32)
        signed = type in TYPES and TYPES[type].kind == "i"
        fields = _field_bits(type, len(names))
        return _assemble([unorm8_to_unorm(channels[..., k], bits - signed)
                          for k, (_, bits) in enumerate(fields)], type)
    unit = (rgba8.astype(np.float32) * np.float32(1.0 / 255.0)).astype(np.float32)  # llvmpipe's unpack
    if not identity:
        assert transfer is not None and maps is not None
        unit = transfer_color(unit.astype(np.float64), transfer, maps).astype(np.float32)
    return encode(_components(unit, format), type)


# Depth as Mesa 22.3 packs it from its float32 depth: integer types by truncation (FLOAT_TO_UBYTE,
# FLOAT_TO_*_TEX, FLOAT_TO_INT), except the unsigned short and int types read from Z24 directly.
DEPTH_TRUNCATED = {gl.GL_UNSIGNED_BYTE: np.float32(255.0), gl.GL_BYTE: np.float32(127.0),
                   gl.GL_SHORT: np.float32(32767.0)}


def pack_depth(depth24: np.ndarray, type: int, transfer: PixelTransferState | None = None) -> np.ndarray:
    """(h, w) 24-bit depth values as (h, w, 1) client values of ``type``, after depth scale and
    bias (Mesa's conversions: 32-bit unsigned integers replicate the top bits)."""
    depth = depth24.astype(np.uint32)
    dtype = TYPES[type]
    scaled = transfer is not None and (transfer.depth_scale, transfer.depth_bias) != (1.0, 0.0)
    if not scaled and type == gl.GL_UNSIGNED_INT:
        return ((depth << 8) | (depth >> 16)).astype(dtype)[..., None]
    if not scaled and type == gl.GL_UNSIGNED_SHORT:
        return (depth >> 8).astype(dtype)[..., None]
    z = (depth.astype(np.float32) / np.float32(DEPTH_MAX)).astype(np.float32)
    if scaled:
        assert transfer is not None
        z = transfer_depth(z.astype(np.float64), transfer).astype(np.float32)
    if type in DEPTH_TRUNCATED:
        out = np.trunc((z * DEPTH_TRUNCATED[type]).astype(np.float32))
    elif type == gl.GL_INT:
        out = np.trunc(z.astype(np.float64) * 2147483647.0)
    elif type == gl.GL_UNSIGNED_INT:
        out = np.trunc(z.astype(np.float64) * 4294967295.0)
    elif type == gl.GL_UNSIGNED_SHORT:
        out = np.rint(z.astype(np.float64) * 65535.0)
    else:
        out = z
    return out.astype(dtype)[..., None]


def pack_index(indices: np.ndarray, type: int) -> np.ndarray:
    """(h, w) integer indices as (h, w, 1) client values of ``type`` (GL_BITMAP: (h, bytes)
    rows of bits, the most significant first, one bit per index's lowest bit)."""
    if type == gl.GL_BITMAP:
        return np.packbits((indices & 1).astype(np.uint8), axis=1)
    dtype = TYPES[type]
    if dtype.kind == "f":
        return indices.astype(dtype)[..., None]
    info = np.iinfo(dtype)
    return np.clip(indices, info.min, info.max).astype(dtype)[..., None]

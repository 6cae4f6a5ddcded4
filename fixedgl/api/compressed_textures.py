"""Compressed texture images (GL 1.3, ARB_texture_compression): glCompressedTexImage{1,2,3}D,
glCompressedTexSubImage{1,2,3}D, glGetCompressedTexImage, GL_COMPRESSED_TEXTURE_FORMATS.

The formats are the ones Mesa llvmpipe supports (:data:`fixedgl.raster.textures.COMPRESSED_FORMATS`);
their blocks are stored as given, validated as Mesa validates them (block sizes, the image size,
the targets that can be compressed: 2D and cube-map faces), and read back unchanged. S3TC images
are decoded for sampling and glGetTexImage as Mesa decodes them; FXT1 and ETC2/EAC images are
not (their texels are zeros: state only).

PyOpenGL computes ``imageSize`` from the data (``glCompressedTexImage2D(target, level, format,
width, height, border, data)``); the C form with ``imageSize`` before the data is accepted too.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.texture_images import DIMS, PROXY_TARGETS, Dimensionality, legal_size, object_target
from fixedgl.api.textures import bound_texture
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.pipeline.arrays import as_bytes
from fixedgl.raster.textures import (
    COMPRESSED_FORMATS,
    CUBE_MAP_FACES,
    LISTED_COMPRESSED_FORMATS,
    CompressedFormat,
    TextureImage,
    decode_s3tc,
)

__all__ = [
    "glCompressedTexImage1D", "glCompressedTexImage2D", "glCompressedTexImage3D",
    "glCompressedTexSubImage1D", "glCompressedTexSubImage2D", "glCompressedTexSubImage3D",
    "glGetCompressedTexImage",
]

# The targets Mesa can compress these formats for: 2D images (none of them is 1D or 3D).
COMPRESSIBLE_TARGETS = (gl.GL_TEXTURE_2D, gl.GL_PROXY_TEXTURE_2D, *CUBE_MAP_FACES,
                        gl.GL_PROXY_TEXTURE_CUBE_MAP)


def _data(call: str, rest: tuple[Any, ...]) -> bytes:
    """The blocks from ``(data,)`` (PyOpenGL) or ``(imageSize, data)`` (C)."""
    if len(rest) == 1:
        return as_bytes(call, rest[0], np.dtype(np.uint8)).tobytes()
    if len(rest) == 2:
        size = convert.integer(call, rest[0])
        data = as_bytes(call, rest[1], np.dtype(np.uint8)).tobytes()
        if size < 0 or size > len(data):
            raise ValueError(f"{call}: imageSize {size} but {len(data)} bytes of data")
        return data[:size]
    raise TypeError(f"{call}: expected data, or imageSize and data, after the other arguments")


def _compressed_format(call: str, kind: Dimensionality, target: int, internal: int) -> CompressedFormat:
    if target not in kind.targets:
        raise invalid_enum(f"{call}: {target!r} is not a {kind.dims}D texture image target")
    if target not in COMPRESSIBLE_TARGETS:
        raise invalid_enum(f"{call}: no compressed format supports {target!r}")
    compressed = COMPRESSED_FORMATS.get(internal)
    if compressed is None:
        raise invalid_enum(f"{call}: {internal!r} is not a compressed internal format")
    return compressed


def _compressed_image(ctx: Context, kind: Dimensionality, call: str, target: int, level: Any,
                      internalformat: Any, sizes: tuple[Any, ...], border: Any,
                      rest: tuple[Any, ...]) -> None:
    level, internal, border = (convert.integer(call, v) for v in (level, internalformat, border))
    sizes = tuple(convert.integer(call, v) for v in sizes)
    data = _data(call, rest)
    compressed = _compressed_format(call, kind, target, internal)
    if not 0 <= level < kind.levels:
        raise invalid_value(f"{call}: level {level} is outside 0..{kind.levels - 1}")
    if any(size < 0 for size in sizes) or not legal_size(kind, target, level, sizes, 0):
        raise invalid_value(f"{call}: size {sizes} is not a legal size at level {level}")
    if border != 0:
        raise invalid_operation(f"{call}: compressed images have no border")
    width, height = sizes
    if len(data) != compressed.image_size(width, height):
        raise invalid_value(f"{call}: {len(data)} bytes of data, a {width} x {height} image takes "
                            f"{compressed.image_size(width, height)}")
    texels = _texels(internal, data, width, height)
    image = TextureImage(width, height, internal, compressed.base_format, texels, compressed=data)
    if target in PROXY_TARGETS:
        ctx.textures.proxies[(int(target), level)] = image
        return
    bound_texture(ctx, object_target(target)).images(target)[level] = image


@entry_point()
def glCompressedTexImage1D(ctx: Context, target: int, level: int, internalformat: int, width: int,
                           border: int, *rest: Any) -> None:
    """No compressed format has 1D images: always GL_INVALID_ENUM, as Mesa."""
    _compressed_format("glCompressedTexImage1D", DIMS[1], target, convert.integer("glCompressedTexImage1D",
                                                                                  internalformat))


@entry_point()
def glCompressedTexImage2D(ctx: Context, target: int, level: int, internalformat: int, width: int,
                           height: int, border: int, *rest: Any) -> None:
    """Specify a level of the 2D texture or of a cube-map face from compressed blocks."""
    _compressed_image(ctx, DIMS[2], "glCompressedTexImage2D", target, level, internalformat, (width, height),
                      border, rest)


@entry_point()
def glCompressedTexImage3D(ctx: Context, target: int, level: int, internalformat: int, width: int,
                           height: int, depth: int, border: int, *rest: Any) -> None:
    """No supported compressed format has 3D images: always GL_INVALID_ENUM, as Mesa."""
    _compressed_format("glCompressedTexImage3D", DIMS[3], target, convert.integer("glCompressedTexImage3D",
                                                                                  internalformat))


def _compressed_sub_image(ctx: Context, call: str, target: int, level: Any, offsets: tuple[Any, ...],
                          sizes: tuple[Any, ...], format: Any, rest: tuple[Any, ...]) -> None:
    kind = DIMS[2]
    if target not in kind.targets or target in PROXY_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a 2D texture image target")
    level = convert.integer(call, level)
    (x, y), (width, height) = (tuple(convert.integer(call, v) for v in values) for values in (offsets, sizes))
    data = _data(call, rest)
    if not 0 <= level < kind.levels:
        raise invalid_value(f"{call}: level {level} is outside 0..{kind.levels - 1}")
    texture = bound_texture(ctx, object_target(target))
    image = texture.images(target).get(level)
    if image is None or image.compressed is None or image.internal_format != format:
        raise invalid_operation(f"{call}: the level is not a compressed image of format {format!r}")
    compressed = COMPRESSED_FORMATS[image.internal_format]
    if len(data) != compressed.image_size(width, height):
        raise invalid_value(f"{call}: {len(data)} bytes of data, the region takes "
                            f"{compressed.image_size(width, height)}")
    if min(x, y, width, height) < 0 or x + width > image.width or y + height > image.height:
        raise invalid_value(f"{call}: the region ({x}, {y}, {width}, {height}) is outside the image")
    bw, bh = compressed.block_width, compressed.block_height
    aligned = x % bw == 0 and y % bh == 0 and (width % bw == 0 or x + width == image.width) and \
        (height % bh == 0 or y + height == image.height)
    if not aligned:
        raise invalid_operation(f"{call}: the region is not made of whole {bw} x {bh} blocks")
    blocks = _replace_blocks(image, compressed, x, y, width, height, data)
    texels = _texels(image.internal_format, blocks, image.width, image.height)
    texture.images(target)[level] = replace(image, compressed=blocks, texels=texels)


def _texels(internal: int, data: bytes, width: int, height: int) -> np.ndarray:
    """The decoded texels (S3TC), or zeros for the formats fixedgl does not decode."""
    decoded = decode_s3tc(internal, data, width, height)
    return np.zeros((height, width, 4), dtype=np.float32) if decoded is None else decoded


def _replace_blocks(image: TextureImage, compressed: CompressedFormat, x: int, y: int, width: int,
                    height: int, data: bytes) -> bytes:
    """The image's blocks with the region's replaced (block rows are stored bottom first)."""
    bw, bh, size = compressed.block_width, compressed.block_height, compressed.block_bytes
    per_row = -(-image.width // bw)
    blocks = np.frombuffer(image.compressed or b"", dtype=np.uint8).reshape(-1, per_row, size).copy()
    region = np.frombuffer(data, dtype=np.uint8).reshape(-(-height // bh), -(-width // bw), size)
    blocks[y // bh:y // bh + region.shape[0], x // bw:x // bw + region.shape[1]] = region
    return blocks.tobytes()


@entry_point()
def glCompressedTexSubImage1D(ctx: Context, target: int, level: int, xoffset: int, width: int, format: int,
                              *rest: Any) -> None:
    """No 1D texture can be compressed: GL_INVALID_ENUM for the 1D target, as Mesa."""
    raise invalid_enum(f"glCompressedTexSubImage1D: no compressed format supports {target!r}")


@entry_point()
def glCompressedTexSubImage2D(ctx: Context, target: int, level: int, xoffset: int, yoffset: int,
                              width: int, height: int, format: int, *rest: Any) -> None:
    """Replace whole blocks of a compressed 2D image (offsets and sizes multiples of the block,
    or reaching the image's edge)."""
    _compressed_sub_image(ctx, "glCompressedTexSubImage2D", target, level, (xoffset, yoffset),
                          (width, height), format, rest)


@entry_point()
def glCompressedTexSubImage3D(ctx: Context, target: int, level: int, xoffset: int, yoffset: int,
                              zoffset: int, width: int, height: int, depth: int, format: int,
                              *rest: Any) -> None:
    """No 3D texture can be compressed with the supported formats: GL_INVALID_ENUM, as Mesa."""
    raise invalid_enum(f"glCompressedTexSubImage3D: no compressed format supports {target!r}")


@entry_point(listable=False)
def glGetCompressedTexImage(ctx: Context, target: int, level: int, img: Any = None) -> Any:
    """A compressed level's blocks, written into ``img`` (a uint8 array) and returned; a new uint8
    array when ``img`` is omitted (PyOpenGL 4.0 returns None there; the data is what matters)."""
    call = "glGetCompressedTexImage"
    if target not in (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, *CUBE_MAP_FACES):
        raise invalid_enum(f"{call}: {target!r} is not a texture image target")
    level = convert.integer(call, level)
    if not 0 <= level < DIMS[2].levels:
        raise invalid_value(f"{call}: level {level} is outside 0..{DIMS[2].levels - 1}")
    image = bound_texture(ctx, object_target(target)).images(target).get(level)
    if image is None or image.compressed is None:
        raise invalid_operation(f"{call}: the level is not a compressed image")
    data = np.frombuffer(image.compressed, dtype=np.uint8)
    if img is None:
        return data.copy()
    out = np.asarray(img)
    if out.nbytes < data.size:
        raise ValueError(f"{call}: img holds {out.nbytes} bytes, {data.size} needed")
    out.reshape(-1).view(np.uint8)[:data.size] = data
    return img


QUERIES = {
    gl.GL_NUM_COMPRESSED_TEXTURE_FORMATS: (lambda c: len(LISTED_COMPRESSED_FORMATS), "exact"),
    gl.GL_COMPRESSED_TEXTURE_FORMATS: (lambda c: LISTED_COMPRESSED_FORMATS, "exact"),
}

"""Texture images (GL 2.1 sections 3.8.1-3.8.6, 6.1.4): glTexImage{1,2,3}D (with the cube-map
faces and the proxy targets), glTexSubImage{1,2,3}D, glCopyTexImage{1,2}D, glCopyTexSubImage{1,2,3}D,
glGetTexImage, glGetTexLevelParameter{iv,fv}.

An image is stored as RGBA float32 texels (depth, height, width, 4) for 3D textures and (height,
width, 4) otherwise (a 1D image is one row), rounded to the bits of each component that Mesa
llvmpipe's format for the internal format stores. A border is stripped, as Mesa does; a proxy
target records the size and format only (with its border), or a cleared image when the texture
would be too large (no error, as GL specifies). Checks are made in Mesa's order (teximage.c):
target, level, border, sizes, format and type, internal format, then the dimensions.
3D client data is read with the default image height and skip (consecutive images).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.framebuffer import framebuffer_of
from fixedgl.api.textures import bound_texture
from fixedgl.context import Context, current_context
from fixedgl.entry import entry_point
from fixedgl.errors import GLFailure, invalid_enum, invalid_operation, invalid_value
from fixedgl.raster import pixels as transfer
from fixedgl.raster.state import (
    MAX_3D_TEXTURE_LEVELS,
    MAX_3D_TEXTURE_SIZE,
    MAX_TEXTURE_LEVELS,
    MAX_TEXTURE_SIZE,
)
from fixedgl.raster.textures import (
    BASE_FORMATS,
    COMPRESSED_FORMATS,
    CUBE_MAP_FACES,
    TextureImage,
    TextureObject,
    depth_bits_for,
    format_bits,
    generate_mipmaps,
    texel_bits,
    to_depth,
    to_internal,
    widen_to_byte,
)

__all__ = [
    "glCopyTexImage1D", "glCopyTexImage2D", "glCopyTexSubImage1D", "glCopyTexSubImage2D",
    "glCopyTexSubImage3D", "glGetTexImage", "glGetTexLevelParameterfv", "glGetTexLevelParameteriv",
    "glTexImage1D", "glTexImage2D", "glTexImage3D", "glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D",
]

PROXY_TARGETS = (gl.GL_PROXY_TEXTURE_1D, gl.GL_PROXY_TEXTURE_2D, gl.GL_PROXY_TEXTURE_3D,
                 gl.GL_PROXY_TEXTURE_CUBE_MAP)
EMPTY_TEXELS = np.zeros((0, 0, 4), dtype=np.float32)  # a proxy's image has a size, no texels


@dataclass(frozen=True)
class Dimensionality:
    """What glTex*Image{1,2,3}D accept: the targets (image targets and proxies) and the limits."""

    dims: int
    targets: tuple[int, ...]
    max_size: int
    levels: int


DIMS = {
    1: Dimensionality(1, (gl.GL_TEXTURE_1D, gl.GL_PROXY_TEXTURE_1D), MAX_TEXTURE_SIZE,
                      MAX_TEXTURE_LEVELS),
    2: Dimensionality(2, (gl.GL_TEXTURE_2D, gl.GL_PROXY_TEXTURE_2D, *CUBE_MAP_FACES,
                          gl.GL_PROXY_TEXTURE_CUBE_MAP), MAX_TEXTURE_SIZE, MAX_TEXTURE_LEVELS),
    3: Dimensionality(3, (gl.GL_TEXTURE_3D, gl.GL_PROXY_TEXTURE_3D), MAX_3D_TEXTURE_SIZE,
                      MAX_3D_TEXTURE_LEVELS),
}


def _is_cube(target: int) -> bool:
    return target in CUBE_MAP_FACES or target == gl.GL_PROXY_TEXTURE_CUBE_MAP


def object_target(target: int) -> int:
    """The texture object target an image target belongs to (a face: GL_TEXTURE_CUBE_MAP)."""
    return gl.GL_TEXTURE_CUBE_MAP if target in CUBE_MAP_FACES else int(target)


def _levels_for(target: int) -> int:
    three_d = target in (gl.GL_TEXTURE_3D, gl.GL_PROXY_TEXTURE_3D)
    return MAX_3D_TEXTURE_LEVELS if three_d else MAX_TEXTURE_LEVELS


def _check_pixel_format(call: str, format: int, type: int) -> None:
    """Mesa's format and type check (shared with glDrawPixels and glReadPixels); stencil indices
    are not texture data (GL_INVALID_OPERATION, as Mesa)."""
    error = transfer.format_type_error(format, type)
    if error != gl.GL_NO_ERROR:
        raise GLFailure(error, f"{call}: {format!r} with {type!r} is not a pixel format and type")
    if format == gl.GL_STENCIL_INDEX:
        raise invalid_operation(f"{call}: stencil indices are not texture data")


def _check_formats_agree(call: str, target: int, base_format: int, format: int) -> None:
    """Depth data only for depth textures and the other way round, and no 3D depth textures
    (GL_INVALID_OPERATION, as Mesa)."""
    depth = base_format == gl.GL_DEPTH_COMPONENT
    if depth != (format == gl.GL_DEPTH_COMPONENT):
        raise invalid_operation(f"{call}: {format!r} data does not match the texture's format")
    if depth and target in (gl.GL_TEXTURE_3D, gl.GL_PROXY_TEXTURE_3D):
        raise invalid_operation(f"{call}: 3D textures cannot hold depth")


def _check_level(call: str, level: int, levels: int = MAX_TEXTURE_LEVELS) -> None:
    if not 0 <= level < levels:
        raise invalid_value(f"{call}: level {level} is outside 0..{levels - 1}")


def _check_internal_format(call: str, internal: int) -> int:
    base_format = BASE_FORMATS.get(internal)
    if base_format is None:
        raise invalid_value(f"{call}: {internal!r} is not a color internal format")
    return base_format


def legal_size(kind: Dimensionality, target: int, level: int, sizes: tuple[int, ...], border: int) -> bool:
    """Whether the sizes (with border) fit at ``level`` (Mesa's _mesa_legal_texture_dimensions)."""
    limit = (kind.max_size >> level) + 2 * border
    if not all(2 * border <= size <= limit for size in sizes):
        return False
    return not _is_cube(target) or sizes[0] == sizes[1]


def _regenerates(texture: TextureObject, target: int, level: int) -> bool:
    """Whether writing ``level`` rebuilds the mipmaps: GL_GENERATE_MIPMAP on and the base level of
    a color 1D or 2D texture written (3D and cube map mipmaps are not generated: state only)."""
    base = texture.base_image()
    return (texture.params.generate_mipmap and level == texture.params.base_level
            and target in (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D)
            and base is not None and base.base_format != gl.GL_DEPTH_COMPONENT)


def _store(ctx: Context, target: int, level: int, image: TextureImage) -> TextureObject:
    texture = bound_texture(ctx, object_target(target))
    texture.images(target)[level] = image
    if _regenerates(texture, target, level) \
            and image.width and image.height:
        generate_mipmaps(texture)
    return texture


@dataclass(frozen=True)
class CompiledImage:
    """Image data a display list holds: unpacked when the list is compiled, with the unpack modes
    of that moment (GL 2.1 section 5.4), as :func:`fixedgl.raster.pixels.unpack_groups` gives it."""

    groups: np.ndarray


def _client_format(format: int) -> int:
    """Depth data is one component: unpacked as red (the same conversions), depth in R."""
    return gl.GL_RED if format == gl.GL_DEPTH_COMPONENT else format


def _recorder(call: str, sizes_at: tuple[int, ...], format_at: int) -> Any:
    """The ``record`` of a glTex(Sub)Image call whose sizes, format, type and data are at these
    positions: the data unpacked now, if the call can use it (an erroring call keeps its
    arguments, and gives its error when the list is executed)."""

    def record(args: tuple[Any, ...]) -> tuple[Any, ...]:
        format, type, data = args[format_at:format_at + 3]
        sizes = [convert.integer(call, args[i]) for i in sizes_at]
        width, height, depth = (*sizes, 1, 1)[:3]
        if (data is None or min(sizes) <= 0 or transfer.format_type_error(format, type) != gl.GL_NO_ERROR
                or format == gl.GL_STENCIL_INDEX):
            return args
        groups = transfer.unpack_groups(call, data, width, height * depth, _client_format(format), type,
                                        current_context().pixel_store)
        return (*args[:format_at + 2], CompiledImage(groups), *args[format_at + 3:])

    return record


def _unpack(ctx: Context, call: str, pixels: Any, sizes: tuple[int, ...], format: int,
            type: int) -> np.ndarray:
    """Client data as RGBA, (depth, height, width, 4) for 3D images, else (height, width, 4)."""
    width, height, depth = (*sizes, 1, 1)[:3]
    client_format = _client_format(format)
    if format == gl.GL_COLOR_INDEX and pixels is not None:
        # Indices: shifted, offset and looked up in the I_TO_R .. I_TO_A maps (GL 2.1 section 3.6.5).
        groups = pixels.groups if isinstance(pixels, CompiledImage) else transfer.unpack_groups(
            call, pixels, width, height * depth, format, type, ctx.pixel_store)
        rgba = transfer.index_to_rgba(groups[..., 0].astype(np.int64), ctx.pixel_transfer, ctx.pixel_maps)
    elif isinstance(pixels, CompiledImage):
        unit = transfer.groups_to_unit(pixels.groups, type)
        rgba = np.clip(transfer.to_rgba(transfer.FORMATS[client_format], unit), 0.0, 1.0)
        rgba = _transferred(ctx, rgba, format == gl.GL_DEPTH_COMPONENT)
    elif format == gl.GL_COLOR_INDEX:
        rgba = np.zeros((height * depth, width, 4))
    else:
        rgba = transfer.unpack(call, pixels, width, height * depth, client_format, type, ctx.pixel_store)
        rgba = _transferred(ctx, rgba, format == gl.GL_DEPTH_COMPONENT) if pixels is not None else rgba
    return rgba.reshape(depth, height, width, 4) if len(sizes) == 3 else rgba


def _transferred(ctx: Context, rgba: np.ndarray, depth: bool) -> np.ndarray:
    """The pixel transfer operations (GL 2.1 section 3.6.5) on unpacked or copied data: scale,
    bias and maps of colors, or depth scale and bias (depth in R)."""
    if depth:
        state = ctx.pixel_transfer
        if (state.depth_scale, state.depth_bias) == (1.0, 0.0):
            return rgba
        rgba = rgba.copy()
        rgba[..., 0] = transfer.transfer_depth(rgba[..., 0], state)
        return rgba
    if ctx.pixel_transfer.color_identity:
        return rgba
    return transfer.transfer_color(rgba, ctx.pixel_transfer, ctx.pixel_maps)


def _strip_border(rgba: np.ndarray, dims: int) -> np.ndarray:
    """The image inside its one-texel border (a 1D image is one row)."""
    if dims == 1:
        return rgba[:, 1:-1]
    return rgba[1:-1, 1:-1, 1:-1] if dims == 3 else rgba[1:-1, 1:-1]


def _tex_image(ctx: Context, kind: Dimensionality, call: str, target: int, level: Any, internalformat: Any,
               sizes: tuple[Any, ...], border: Any, format: int, type: int, pixels: Any) -> None:
    if target not in kind.targets:
        raise invalid_enum(f"{call}: {target!r} is not a {kind.dims}D texture image target")
    level, internal, border = (convert.integer(call, v) for v in (level, internalformat, border))
    sizes = tuple(convert.integer(call, v) for v in sizes)
    _check_level(call, level, MAX_TEXTURE_LEVELS)
    if border not in (0, 1):
        raise invalid_value(f"{call}: border {border} is not 0 or 1")
    if any(size < 0 for size in sizes):
        raise invalid_value(f"{call}: negative size {sizes}")
    _check_pixel_format(call, format, type)
    base_format = _check_internal_format(call, internal)
    _check_formats_agree(call, target, base_format, format)
    legal = level < kind.levels and legal_size(kind, target, level, sizes, border)
    width, height, depth = (*sizes, 1, 1)[:3]
    if target in PROXY_TARGETS:
        bits = depth_bits_for(internal, type) if base_format == gl.GL_DEPTH_COMPONENT else 0
        proxy = TextureImage(width, height, internal, base_format, EMPTY_TEXELS, border, depth,
                             depth_bits=bits) if legal else TextureImage(0, 0, 0, gl.GL_RGBA, EMPTY_TEXELS)
        ctx.textures.proxies[(int(target), level)] = proxy
        return
    if not legal:
        raise invalid_value(f"{call}: size {sizes} is not a legal size at level {level}")
    rgba = _unpack(ctx, call, pixels, sizes, format, type)
    if border:
        rgba = _strip_border(rgba, kind.dims)
    stored = [max(size - 2 * border, 0) for size in sizes] + [1, 1]
    _store(ctx, target, level, _image(stored, internal, base_format, rgba, type))


def _image(sizes: list[int], internal: int, base_format: int, rgba: np.ndarray, type: int | None
           ) -> TextureImage:
    """A stored image of ``rgba`` (depth in R for depth textures)."""
    width, height, depth = sizes[:3]
    if base_format != gl.GL_DEPTH_COMPONENT:
        return TextureImage(width, height, internal, base_format, to_internal(rgba, base_format, internal), 0,
                            depth)
    bits = depth_bits_for(internal, type)
    return TextureImage(width, height, internal, base_format, _depth_texels(rgba, bits), 0, depth,
                        depth_bits=bits)


def _depth_texels(rgba: np.ndarray, bits: int) -> np.ndarray:
    """Depths (in R of ``rgba``) stored with ``bits`` bits, as (d, d, d, 1) texels."""
    z = to_depth(rgba[..., 0], bits)
    return np.stack([z, z, z, np.ones_like(z)], axis=-1).astype(np.float32)


@entry_point(record=_recorder("glTexImage1D", (3,), 5))
def glTexImage1D(ctx: Context, target: int, level: int, internalformat: int, width: int, border: int,
                 format: int, type: int, pixels: Any = None) -> None:
    """Specify a level of the 1D texture of the active unit (GL_PROXY_TEXTURE_1D: check only)."""
    _tex_image(ctx, DIMS[1], "glTexImage1D", target, level, internalformat, (width,), border, format, type,
               pixels)


@entry_point(record=_recorder("glTexImage2D", (3, 4), 6))
def glTexImage2D(ctx: Context, target: int, level: int, internalformat: int, width: int, height: int,
                 border: int, format: int, type: int, pixels: Any = None) -> None:
    """Specify a level of the 2D texture or of a cube-map face of the active unit (a proxy target:
    check only)."""
    _tex_image(ctx, DIMS[2], "glTexImage2D", target, level, internalformat, (width, height), border,
               format, type, pixels)


@entry_point(record=_recorder("glTexImage3D", (3, 4, 5), 7))
def glTexImage3D(ctx: Context, target: int, level: int, internalformat: int, width: int, height: int,
                 depth: int, border: int, format: int, type: int, pixels: Any = None) -> None:
    """Specify a level of the 3D texture of the active unit (GL_PROXY_TEXTURE_3D: check only)."""
    _tex_image(ctx, DIMS[3], "glTexImage3D", target, level, internalformat, (width, height, depth), border,
               format, type, pixels)


# --- sub-images ----------------------------------------------------------------------------------

def _sub_image_target(ctx: Context, kind: Dimensionality, call: str, target: int, level: Any
                      ) -> tuple[int, TextureImage, TextureObject]:
    """The existing image a sub-image command replaces part of (proxies are not targets here)."""
    if target not in kind.targets or target in PROXY_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a {kind.dims}D texture image target")
    level = convert.integer(call, level)
    _check_level(call, level, kind.levels)
    texture = bound_texture(ctx, object_target(target))
    image = texture.images(target).get(level)
    if image is None:
        raise invalid_operation(f"{call}: level {level} has no image")
    return level, image, texture


def _check_region(call: str, image: TextureImage, offsets: tuple[int, ...], sizes: tuple[int, ...]) -> None:
    extents = (image.width, image.height, image.depth)
    for offset, size, extent in zip(offsets, sizes, extents):
        if size < 0 or offset < 0 or offset + size > extent:
            raise invalid_value(f"{call}: the region at {offsets} of size {sizes} is outside the "
                                f"{extents[:len(sizes)]} image")


def _replace_region(ctx: Context, target: int, level: int, texture: TextureObject, image: TextureImage,
                    offsets: tuple[int, ...], rgba: np.ndarray) -> None:
    """Write client RGBA (shaped like the image's texels) into the image at ``offsets`` (x, y, z)."""
    texels = image.texels.copy()
    x, y, z = (*offsets, 0, 0)[:3]
    if image.base_format == gl.GL_DEPTH_COMPONENT:
        block = _depth_texels(rgba, image.depth_bits)
    else:
        block = to_internal(rgba, image.base_format, image.internal_format)
    if image.texels.ndim == 4:
        texels[z:z + block.shape[0], y:y + block.shape[1], x:x + block.shape[2]] = block
    else:
        texels[y:y + block.shape[0], x:x + block.shape[1]] = block
    texture.images(target)[level] = replace(image, texels=texels)
    if _regenerates(texture, target, level):
        generate_mipmaps(texture)


def _tex_sub_image(ctx: Context, kind: Dimensionality, call: str, target: int, level: Any,
                   offsets: tuple[Any, ...], sizes: tuple[Any, ...], format: int, type: int,
                   pixels: Any) -> None:
    offsets = tuple(convert.integer(call, v) for v in offsets)
    sizes = tuple(convert.integer(call, v) for v in sizes)
    level, image, texture = _sub_image_target(ctx, kind, call, target, level)
    _check_region(call, image, offsets, sizes)
    _check_pixel_format(call, format, type)
    _check_formats_agree(call, target, image.base_format, format)
    rgba = _unpack(ctx, call, pixels, sizes, format, type)
    _replace_region(ctx, int(target), level, texture, image, offsets, rgba)


@entry_point(record=_recorder("glTexSubImage1D", (3,), 4))
def glTexSubImage1D(ctx: Context, target: int, level: int, xoffset: int, width: int, format: int, type: int,
                    pixels: Any) -> None:
    """Replace texels of an existing level of the 1D texture."""
    _tex_sub_image(ctx, DIMS[1], "glTexSubImage1D", target, level, (xoffset,), (width,), format, type, pixels)


@entry_point(record=_recorder("glTexSubImage2D", (4, 5), 6))
def glTexSubImage2D(ctx: Context, target: int, level: int, xoffset: int, yoffset: int, width: int,
                    height: int, format: int, type: int, pixels: Any) -> None:
    """Replace a rectangle of an existing level of the 2D texture or of a cube-map face."""
    _tex_sub_image(ctx, DIMS[2], "glTexSubImage2D", target, level, (xoffset, yoffset), (width, height),
                   format, type, pixels)


@entry_point(record=_recorder("glTexSubImage3D", (5, 6, 7), 8))
def glTexSubImage3D(ctx: Context, target: int, level: int, xoffset: int, yoffset: int, zoffset: int,
                    width: int, height: int, depth: int, format: int, type: int, pixels: Any) -> None:
    """Replace a box of an existing level of the 3D texture."""
    _tex_sub_image(ctx, DIMS[3], "glTexSubImage3D", target, level, (xoffset, yoffset, zoffset),
                   (width, height, depth), format, type, pixels)


# --- copies from the framebuffer -----------------------------------------------------------------

def _framebuffer_rgba(ctx: Context, x: Any, y: Any, width: int, height: int, call: str,
                      depth_bits: int = 0) -> np.ndarray:
    """The color buffer's (height, width) rectangle at (x, y) as RGBA floats (outside: zeros), or
    for a depth texture of ``depth_bits`` the depth buffer's, in R, converted as integers the way
    Mesa copies them (16 bits: the top ones; 32: the 24 repeated) and placed mid-step so that
    :func:`to_depth` stores exactly them."""
    x, y = convert.integer(call, x), convert.integer(call, y)
    framebuffer = framebuffer_of(ctx)
    scaled = (ctx.pixel_transfer.depth_scale, ctx.pixel_transfer.depth_bias) != (1.0, 0.0)
    if depth_bits and scaled:
        rgba = np.zeros((height, width, 4))
        rgba[..., 0] = framebuffer.read_depth(x, y, width, height)
        return _transferred(ctx, rgba, True)
    if depth_bits:
        z24 = framebuffer.read_depth24(x, y, width, height).astype(np.int64)
        z = {16: z24 >> 8, 24: z24}.get(depth_bits, (z24 << 8) | (z24 >> 16))
        top = float(2**depth_bits - 1)
        rgba = np.zeros((height, width, 4))
        rgba[..., 0] = z / top if depth_bits >= 32 else (z + 0.5) / top
        return rgba
    return _transferred(ctx, framebuffer.read_color(x, y, width, height).astype(np.float64) / 255.0, False)


def _copy_tex_image(ctx: Context, kind: Dimensionality, call: str, target: int, level: Any,
                    internalformat: Any, x: Any, y: Any, sizes: tuple[Any, ...], border: Any) -> None:
    if target not in kind.targets or target in PROXY_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a {kind.dims}D texture image target")
    level, internal, border = (convert.integer(call, v) for v in (level, internalformat, border))
    sizes = tuple(convert.integer(call, v) for v in sizes)
    _check_level(call, level, kind.levels)
    if border not in (0, 1):
        raise invalid_value(f"{call}: border {border} is not 0 or 1")
    if any(size < 0 for size in sizes):
        raise invalid_value(f"{call}: negative size {sizes}")
    base_format = BASE_FORMATS.get(internal)
    if base_format is None:  # GL_INVALID_ENUM here, as Mesa's copytexture_error_check gives
        raise invalid_enum(f"{call}: {internal!r} is not a color internal format")
    if not legal_size(kind, target, level, sizes, border):
        raise invalid_value(f"{call}: size {sizes} is not a legal size at level {level}")
    width, height = (*sizes, 1)[:2]
    bits = depth_bits_for(internal, gl.GL_FLOAT) if base_format == gl.GL_DEPTH_COMPONENT else 0
    rgba = _framebuffer_rgba(ctx, x, y, width, height, call, bits)
    if border:
        rgba = _strip_border(rgba, kind.dims)
    stored = [max(size - 2 * border, 0) for size in sizes] + [1, 1]
    _store(ctx, target, level, _image(stored, internal, base_format, rgba, gl.GL_FLOAT))


@entry_point()
def glCopyTexImage1D(ctx: Context, target: int, level: int, internalformat: int, x: int, y: int, width: int,
                     border: int) -> None:
    """Specify a 1D texture level from a row of the color buffer."""
    _copy_tex_image(ctx, DIMS[1], "glCopyTexImage1D", target, level, internalformat, x, y, (width,), border)


@entry_point()
def glCopyTexImage2D(ctx: Context, target: int, level: int, internalformat: int, x: int, y: int, width: int,
                     height: int, border: int) -> None:
    """Specify a 2D texture (or cube-map face) level from a rectangle of the color buffer."""
    _copy_tex_image(ctx, DIMS[2], "glCopyTexImage2D", target, level, internalformat, x, y, (width, height),
                    border)


def _copy_tex_sub_image(ctx: Context, kind: Dimensionality, call: str, target: int, level: Any,
                        offsets: tuple[Any, ...], x: Any, y: Any, sizes: tuple[Any, ...]) -> None:
    offsets = tuple(convert.integer(call, v) for v in offsets)
    sizes = tuple(convert.integer(call, v) for v in sizes)
    level, image, texture = _sub_image_target(ctx, kind, call, target, level)
    region = sizes + (1,) if kind.dims == 3 else sizes  # a 3D copy writes one slice
    _check_region(call, image, offsets, region)
    width, height = (*sizes, 1)[:2]
    rgba = _framebuffer_rgba(ctx, x, y, width, height, call, image.depth_bits)
    _replace_region(ctx, int(target), level, texture, image, offsets, rgba[None] if kind.dims == 3 else rgba)


@entry_point()
def glCopyTexSubImage1D(ctx: Context, target: int, level: int, xoffset: int, x: int, y: int,
                        width: int) -> None:
    _copy_tex_sub_image(ctx, DIMS[1], "glCopyTexSubImage1D", target, level, (xoffset,), x, y, (width,))


@entry_point()
def glCopyTexSubImage2D(ctx: Context, target: int, level: int, xoffset: int, yoffset: int, x: int, y: int,
                        width: int, height: int) -> None:
    _copy_tex_sub_image(ctx, DIMS[2], "glCopyTexSubImage2D", target, level, (xoffset, yoffset), x, y,
                        (width, height))


@entry_point()
def glCopyTexSubImage3D(ctx: Context, target: int, level: int, xoffset: int, yoffset: int, zoffset: int,
                        x: int, y: int, width: int, height: int) -> None:
    """Replace part of slice ``zoffset`` of a 3D texture level with a rectangle of the color buffer."""
    _copy_tex_sub_image(ctx, DIMS[3], "glCopyTexSubImage3D", target, level, (xoffset, yoffset, zoffset), x, y,
                        (width, height))


# --- reading images back -------------------------------------------------------------------------

# The RGBA a texel of each base format reads back as (GL 2.1 Table 6.1): luminance and intensity
# go to red only, the missing components are 0 (color) or 1 (alpha).
_READ_BACK = {
    gl.GL_ALPHA: ((), True), gl.GL_LUMINANCE: ((0,), False), gl.GL_LUMINANCE_ALPHA: ((0,), True),
    gl.GL_INTENSITY: ((0,), False), gl.GL_RGB: ((0, 1, 2), False), gl.GL_RGBA: ((0, 1, 2), True),
}


RGBA8_FORMATS = frozenset({gl.GL_RGBA, gl.GL_RGBA8, 4})


def _read_back(image: TextureImage) -> tuple[np.ndarray, np.ndarray]:
    """The image's components in Table 6.1's arrangement, as Mesa reads them back: floats (float64
    holding Mesa's values: exactly the unorm levels for RGBA8, so that 32-bit integer reads
    replicate the bytes; the float32 conversion n * (1.0f / max) otherwise) and bytes (components
    narrower than 8 bits widened by repeating their bits)."""
    bits = texel_bits(image.internal_format, image.base_format)
    levels = 2.0 ** bits - 1.0
    stored = np.rint(image.texels.astype(np.float64) * levels).astype(np.int64)
    if image.internal_format in RGBA8_FORMATS:
        floats = stored / levels
    else:
        scale = np.float32(1.0) / levels.astype(np.float32)
        floats = (stored.astype(np.float32) * scale).astype(np.float64)
    as_bytes = np.rint(floats * 255.0).astype(np.int64)
    for channel, b in enumerate(bits.tolist()):
        if b < 8:
            as_bytes[..., channel] = widen_to_byte(stored[..., channel], b)
    colors, alpha = _READ_BACK[image.base_format]
    rgba, rgba8 = np.zeros(floats.shape), np.zeros(floats.shape, dtype=np.int64)
    for channel in colors:
        rgba[..., channel], rgba8[..., channel] = floats[..., channel], as_bytes[..., channel]
    rgba[..., 3], rgba8[..., 3] = (floats[..., 3], as_bytes[..., 3]) if alpha else (1.0, 255)
    return rgba, rgba8


def _pack(image: TextureImage, format: int, type: int) -> np.ndarray:
    """The image as client values of ``format`` (luminance from red) and ``type`` (packed types:
    one word per texel), by glReadPixels' conversions (:mod:`fixedgl.raster.pixels`): Mesa
    converts an 8-bit RGBA texture exactly, any other texture or a luminance format through
    float32 (bytes of narrower components repeat their bits)."""
    rgba, rgba8 = _read_back(image)
    names = transfer.FORMATS[format]
    bytewise = type in (gl.GL_UNSIGNED_INT_8_8_8_8, gl.GL_UNSIGNED_INT_8_8_8_8_REV)  # bytes as they are
    if (image.internal_format in RGBA8_FORMATS or bytewise) and "L" not in names:
        return transfer.pack_color(rgba8.astype(np.uint8), format, type)
    channels = [0 if name == "L" else transfer.CHANNEL[name] for name in names]
    if type == gl.GL_UNSIGNED_BYTE:
        return rgba8[..., channels].astype(np.uint8)
    return transfer.encode(rgba[..., channels], type)


def _pack_depth(ctx: Context, image: TextureImage, type: int) -> np.ndarray:
    """A depth image as client values of ``type`` (..., 1), after the depth scale and bias (Mesa
    applies them when reading depth textures back too), by Mesa's conversions of the float32
    depth: rounded to GL_UNSIGNED_SHORT, truncated (in double) to the other integer types."""
    texels = _transferred(ctx, image.texels.astype(np.float64), True)
    depth = texels[..., :1].astype(np.float32).astype(np.float64)
    dtype = transfer.TYPES[type]
    if dtype.kind == "f":
        return depth.astype(dtype)
    if type == gl.GL_UNSIGNED_SHORT:
        return np.rint(depth * 65535.0).astype(dtype)
    return np.trunc(depth * float(np.iinfo(dtype).max)).astype(dtype)


def glGetTexImage(target: int, level: int, format: int, type: int, array: Any = None,
                  outputType: Any = bytes) -> Any:
    """A texture level's image in PyOpenGL's conventions: an array shaped (width[, height[, depth]]
    [, components]) (bytes for GL_UNSIGNED_BYTE unless ``outputType`` is not bytes), or written
    into ``array``. An undefined level reads as an empty image."""
    return _get_tex_image(target, level, format, type, array, outputType)


@entry_point(listable=False)
def _get_tex_image(ctx: Context, target: int, level: Any, format: int, type: int, array: Any,
                   outputType: Any) -> Any:
    call = "glGetTexImage"
    if target not in (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, *CUBE_MAP_FACES):
        raise invalid_enum(f"{call}: {target!r} is not a texture image target")
    level = convert.integer(call, level)
    _check_level(call, level, _levels_for(target))
    _check_pixel_format(call, format, type)
    image = bound_texture(ctx, object_target(target)).images(target).get(level)
    depth_image = image is not None and image.base_format == gl.GL_DEPTH_COMPONENT
    if image is not None and depth_image != (format == gl.GL_DEPTH_COMPONENT):
        raise invalid_operation(f"{call}: {format!r} does not match the texture's format")
    if image is None:
        data = np.zeros((0, len(transfer.FORMATS.get(format, "Z"))), dtype=transfer.element_type(type))
        dims: tuple[int, ...] = (0,)
    else:
        if format in transfer.INDEX_FORMATS:  # Mesa reads red as the index, truncated
            red = np.trunc(_read_back(image)[0][..., :1]) if type != gl.GL_BITMAP else 0.0
            data = (np.zeros(image.texels.shape[:-1] + (1,)) + red).astype(transfer.element_type(type))
        elif format == gl.GL_DEPTH_COMPONENT:
            data = _pack_depth(ctx, image, type)
        else:
            data = _pack(image, format, type)
        # PyOpenGL asks for the width, the height unless 1D, the depth unless 2D (cube faces too).
        dims = {gl.GL_TEXTURE_1D: (image.width,), gl.GL_TEXTURE_2D: (image.width, image.height)
                }.get(target, (image.width, image.height, image.depth))
    flat = np.ascontiguousarray(data).reshape(-1)
    if array is not None:
        out = np.asarray(array)
        if out.size < flat.size:
            raise ValueError(f"{call}: the array holds {out.size} values, {flat.size} needed")
        out.reshape(-1)[:flat.size] = flat
        return array
    components = 1 if type in transfer.PACKED_TYPES else data.shape[-1]
    result = flat.reshape(dims + ((components,) if components > 1 else ()))
    if outputType is bytes and type == gl.GL_UNSIGNED_BYTE:
        return result.tobytes()
    return result


_get_tex_image.__name__ = _get_tex_image.__qualname__ = "glGetTexImage"  # as errors name it


# --- level parameters ----------------------------------------------------------------------------

SIZE_PNAMES = (gl.GL_TEXTURE_RED_SIZE, gl.GL_TEXTURE_GREEN_SIZE, gl.GL_TEXTURE_BLUE_SIZE,
               gl.GL_TEXTURE_ALPHA_SIZE, gl.GL_TEXTURE_LUMINANCE_SIZE, gl.GL_TEXTURE_INTENSITY_SIZE,
               gl.GL_TEXTURE_DEPTH_SIZE)
# The components each base format has, in SIZE_PNAMES order.
_BASE_COMPONENTS = {
    gl.GL_ALPHA: (0, 0, 0, 1, 0, 0, 0), gl.GL_LUMINANCE: (0, 0, 0, 0, 1, 0, 0),
    gl.GL_LUMINANCE_ALPHA: (0, 0, 0, 1, 1, 0, 0), gl.GL_INTENSITY: (0, 0, 0, 0, 0, 1, 0),
    gl.GL_RGB: (1, 1, 1, 0, 0, 0, 0), gl.GL_RGBA: (1, 1, 1, 1, 0, 0, 0),
    gl.GL_DEPTH_COMPONENT: (0, 0, 0, 0, 0, 0, 1),
}
def component_sizes(image: TextureImage) -> tuple[int, ...]:
    """The bits of each component (SIZE_PNAMES order) of ``image``'s format, as Mesa reports them."""
    compressed = COMPRESSED_FORMATS.get(image.internal_format)
    if compressed is not None:
        return (*compressed.bits, 0, 0, 0)
    bits = format_bits(image.internal_format)
    present = _BASE_COMPONENTS[image.base_format]
    return tuple(b if has else 0 for b, has in zip((*bits, image.depth_bits), present))


IMAGE_TARGETS = (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, *CUBE_MAP_FACES)
LEVEL_PNAMES = (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_DEPTH, gl.GL_TEXTURE_INTERNAL_FORMAT,
                gl.GL_TEXTURE_BORDER, gl.GL_TEXTURE_COMPRESSED, gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE,
                *SIZE_PNAMES)


def _level_image(ctx: Context, call: str, target: int, level: int) -> TextureImage | None:
    if target not in IMAGE_TARGETS and target not in PROXY_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a texture image target")
    _check_level(call, level, _levels_for(target))
    if target in PROXY_TARGETS:
        return ctx.textures.proxies.get((int(target), level))
    return bound_texture(ctx, object_target(target)).images(target).get(level)


def _level_parameter(ctx: Context, call: str, target: int, level: Any, pname: int) -> int:
    image = _level_image(ctx, call, target, convert.integer(call, level))
    if pname not in LEVEL_PNAMES:
        raise invalid_enum(f"{call}: {pname!r} is not a texture level parameter")
    if image is None or image.width == 0:  # undefined: GL_RGBA and zeros, as Mesa answers
        if pname == gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
            raise invalid_operation(f"{call}: the image is not compressed")
        return gl.GL_RGBA if pname == gl.GL_TEXTURE_INTERNAL_FORMAT else 0
    if pname == gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
        if image.compressed is None:
            raise invalid_operation(f"{call}: the image is not compressed")
        return len(image.compressed)
    values = {gl.GL_TEXTURE_WIDTH: image.width, gl.GL_TEXTURE_HEIGHT: image.height,
              gl.GL_TEXTURE_DEPTH: image.depth, gl.GL_TEXTURE_INTERNAL_FORMAT: image.internal_format,
              gl.GL_TEXTURE_BORDER: image.border,
              gl.GL_TEXTURE_COMPRESSED: int(image.compressed is not None),
              **dict(zip(SIZE_PNAMES, component_sizes(image)))}
    return int(values[pname])


@entry_point(listable=False)
def glGetTexLevelParameteriv(ctx: Context, target: int, level: int, pname: int) -> Any:
    """One parameter of a level's image (``numpy.int32``, PyOpenGL's shape)."""
    return np.int32(_level_parameter(ctx, "glGetTexLevelParameteriv", target, level, pname))


@entry_point(listable=False)
def glGetTexLevelParameterfv(ctx: Context, target: int, level: int, pname: int) -> Any:
    return np.float32(_level_parameter(ctx, "glGetTexLevelParameterfv", target, level, pname))

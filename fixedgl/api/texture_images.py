"""Texture images: glTexImage2D (2D, cube-map faces, proxies), glTexSubImage2D,
glGetTexLevelParameter{iv,fv}.

Images are stored with 8-bit components (texels of :class:`fixedgl.raster.textures.TextureImage`);
a border is stripped, as Mesa does. A proxy target validates and records the image's size and
format without texels, or a cleared image when it is too large.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.textures import bound_texture
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.raster import pixels as transfer
from fixedgl.raster.state import MAX_3D_TEXTURE_LEVELS, MAX_TEXTURE_LEVELS, MAX_TEXTURE_SIZE
from fixedgl.raster.textures import (
    BASE_FORMATS,
    CUBE_MAP_FACES,
    TextureImage,
    generate_mipmaps,
    to_internal,
)

TEXIMAGE_2D_TARGETS = (gl.GL_TEXTURE_2D, gl.GL_PROXY_TEXTURE_2D, gl.GL_PROXY_TEXTURE_CUBE_MAP,
                       *CUBE_MAP_FACES)
EMPTY_TEXELS = np.zeros((0, 0, 4), dtype=np.float32)  # a proxy's image has a size, no texels

__all__ = ["glGetTexLevelParameterfv", "glGetTexLevelParameteriv", "glTexImage2D", "glTexSubImage2D"]


def _check_pixel_format(call: str, format: int, type: int) -> None:
    if format not in transfer.FORMATS:
        raise invalid_enum(f"{call}: {format!r} is not a texture image format")
    if type not in transfer.TYPES:
        raise invalid_enum(f"{call}: {type!r} is not a supported pixel type")


def _check_level(call: str, level: int) -> None:
    if not 0 <= level < MAX_TEXTURE_LEVELS:
        raise invalid_value(f"{call}: level {level} is outside 0..{MAX_TEXTURE_LEVELS - 1}")


@entry_point()
def glTexImage2D(ctx: Context, target: int, level: int, internalformat: int, width: int, height: int,
                 border: int, format: int, type: int, pixels: Any = None) -> None:
    """Specify level ``level`` of the 2D texture or of a cube-map face of the active unit; a proxy
    target (GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_CUBE_MAP) records the size and format only, or a
    cleared image when the texture would be too large (no error, as GL specifies). Checks in
    Mesa's order (teximage.c): target, level, border, sizes, format and type, internal format,
    then the dimensions."""
    call = "glTexImage2D"
    if target not in TEXIMAGE_2D_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a 2D texture image target")
    level, internal, width, height, border = (
        convert.integer(call, v) for v in (level, internalformat, width, height, border))
    _check_level(call, level)
    if border not in (0, 1):
        raise invalid_value(f"{call}: border {border} is not 0 or 1")
    if width < 0 or height < 0:
        raise invalid_value(f"{call}: negative size {width} x {height}")
    _check_pixel_format(call, format, type)
    base_format = BASE_FORMATS.get(internal)
    if base_format is None:
        raise invalid_value(f"{call}: {internalformat!r} is not a color internal format")
    limit = (MAX_TEXTURE_SIZE >> level) + 2 * border
    cube = target in CUBE_MAP_FACES or target == gl.GL_PROXY_TEXTURE_CUBE_MAP
    legal = 2 * border <= width <= limit and 2 * border <= height <= limit and (not cube or width == height)
    stored_size = (max(width - 2 * border, 0), max(height - 2 * border, 0))
    if target in PROXY_TARGETS:
        image = TextureImage(width, height, internal, base_format, EMPTY_TEXELS, border) if legal else None
        ctx.textures.proxies[(int(target), level)] = image or TextureImage(0, 0, 0, gl.GL_RGBA, EMPTY_TEXELS)
        return
    if not legal:
        raise invalid_value(f"{call}: size {width} x {height} is not a legal size at level {level}")
    rgba = transfer.unpack(call, pixels, width, height, format, type, ctx.pixel_store)
    if border:
        rgba = rgba[1:-1, 1:-1]
    width, height = stored_size
    texture = bound_texture(ctx, gl.GL_TEXTURE_CUBE_MAP if cube else gl.GL_TEXTURE_2D)
    texture.images(target)[level] = TextureImage(width, height, internal, base_format,
                                                 to_internal(rgba, base_format))
    if level == 0 and not cube and texture.params.generate_mipmap and width and height:
        generate_mipmaps(texture)


@entry_point()
def glTexSubImage2D(ctx: Context, target: int, level: int, xoffset: int, yoffset: int, width: int,
                    height: int, format: int, type: int, pixels: Any) -> None:
    """Replace a rectangle of an existing level of the bound 2D texture."""
    call = "glTexSubImage2D"
    if target != gl.GL_TEXTURE_2D:
        raise invalid_enum(f"{call}: {target!r} is not GL_TEXTURE_2D")
    level, x, y, width, height = (convert.integer(call, v) for v in (level, xoffset, yoffset, width, height))
    _check_level(call, level)
    _check_pixel_format(call, format, type)
    texture = bound_texture(ctx, gl.GL_TEXTURE_2D)
    image = texture.levels.get(level)
    if image is None:
        raise invalid_operation(f"{call}: level {level} has no image")
    if width < 0 or height < 0 or x < 0 or y < 0 or x + width > image.width or y + height > image.height:
        raise invalid_value(f"{call}: the rectangle ({x}, {y}, {width}, {height}) is outside the "
                            f"{image.width} x {image.height} image")
    rgba = transfer.unpack(call, pixels, width, height, format, type, ctx.pixel_store)
    texels = image.texels.copy()
    texels[y:y + height, x:x + width] = to_internal(rgba, image.base_format)
    texture.levels[level] = replace(image, texels=texels)
    if level == 0 and texture.params.generate_mipmap:
        generate_mipmaps(texture)




# --- level parameters ----------------------------------------------------------------------------

SIZE_PNAMES = (gl.GL_TEXTURE_RED_SIZE, gl.GL_TEXTURE_GREEN_SIZE, gl.GL_TEXTURE_BLUE_SIZE,
               gl.GL_TEXTURE_ALPHA_SIZE, gl.GL_TEXTURE_LUMINANCE_SIZE, gl.GL_TEXTURE_INTENSITY_SIZE,
               gl.GL_TEXTURE_DEPTH_SIZE)
# The components each base format has, in SIZE_PNAMES order.
_BASE_COMPONENTS = {
    gl.GL_ALPHA: (0, 0, 0, 1, 0, 0, 0), gl.GL_LUMINANCE: (0, 0, 0, 0, 1, 0, 0),
    gl.GL_LUMINANCE_ALPHA: (0, 0, 0, 1, 1, 0, 0), gl.GL_INTENSITY: (0, 0, 0, 0, 0, 1, 0),
    gl.GL_RGB: (1, 1, 1, 0, 0, 0, 0), gl.GL_RGBA: (1, 1, 1, 1, 0, 0, 0),
}
# Bits per component of the formats Mesa llvmpipe chooses, where they are not 8 for every component
# (measured with glGetTexLevelParameteriv): (red, green, blue, alpha, luminance, intensity).
_FORMAT_BITS: dict[int, tuple[int, ...]] = {
    **{f: (16,) * 6 for f in (gl.GL_ALPHA12, gl.GL_ALPHA16, gl.GL_LUMINANCE12, gl.GL_LUMINANCE16,
                              gl.GL_LUMINANCE12_ALPHA4, gl.GL_LUMINANCE12_ALPHA12, gl.GL_LUMINANCE16_ALPHA16,
                              gl.GL_INTENSITY12, gl.GL_INTENSITY16, gl.GL_RGB12, gl.GL_RGB16, gl.GL_RGBA12,
                              gl.GL_RGBA16)},
    gl.GL_LUMINANCE4_ALPHA4: (4,) * 6, gl.GL_R3_G3_B2: (3, 3, 2, 0, 0, 0), gl.GL_RGB4: (4,) * 6,
    gl.GL_RGB5: (5,) * 6, gl.GL_RGB10: (10,) * 6, gl.GL_RGBA2: (4,) * 6, gl.GL_RGBA4: (4,) * 6,
    gl.GL_RGB5_A1: (5, 5, 5, 1, 0, 0), gl.GL_RGB10_A2: (10, 10, 10, 2, 0, 0),
}


def component_sizes(image: TextureImage) -> tuple[int, ...]:
    """The bits of each component (SIZE_PNAMES order) of ``image``'s format, as Mesa reports them."""
    bits = _FORMAT_BITS.get(image.internal_format, (8,) * 6)
    present = _BASE_COMPONENTS[image.base_format]
    return tuple(b if has else 0 for b, has in zip((*bits, 0), present))


IMAGE_TARGETS = (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, *CUBE_MAP_FACES)
PROXY_TARGETS = (gl.GL_PROXY_TEXTURE_1D, gl.GL_PROXY_TEXTURE_2D, gl.GL_PROXY_TEXTURE_3D,
                 gl.GL_PROXY_TEXTURE_CUBE_MAP)
LEVEL_PNAMES = (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_DEPTH, gl.GL_TEXTURE_INTERNAL_FORMAT,
                gl.GL_TEXTURE_BORDER, gl.GL_TEXTURE_COMPRESSED, gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE,
                *SIZE_PNAMES)


def _level_image(ctx: Context, call: str, target: int, level: int) -> TextureImage | None:
    if target not in IMAGE_TARGETS and target not in PROXY_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a texture image target")
    three_d = target in (gl.GL_TEXTURE_3D, gl.GL_PROXY_TEXTURE_3D)
    levels = MAX_3D_TEXTURE_LEVELS if three_d else MAX_TEXTURE_LEVELS
    if not 0 <= level < levels:
        raise invalid_value(f"{call}: level {level} is outside 0..{levels - 1}")
    if target in PROXY_TARGETS:
        return ctx.textures.proxies.get((int(target), level))
    object_target = gl.GL_TEXTURE_CUBE_MAP if target in CUBE_MAP_FACES else target
    return bound_texture(ctx, object_target).images(target).get(level)


def _level_parameter(ctx: Context, call: str, target: int, level: Any, pname: int) -> int:
    image = _level_image(ctx, call, target, convert.integer(call, level))
    if pname not in LEVEL_PNAMES:
        raise invalid_enum(f"{call}: {pname!r} is not a texture level parameter")
    if image is None or image.width == 0:  # undefined: GL_RGBA and zeros, as Mesa answers
        if pname == gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
            raise invalid_operation(f"{call}: the image is not compressed")
        return gl.GL_RGBA if pname == gl.GL_TEXTURE_INTERNAL_FORMAT else 0
    if pname == gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
        raise invalid_operation(f"{call}: the image is not compressed")
    values = {gl.GL_TEXTURE_WIDTH: image.width, gl.GL_TEXTURE_HEIGHT: image.height,
              gl.GL_TEXTURE_DEPTH: 1, gl.GL_TEXTURE_INTERNAL_FORMAT: image.internal_format,
              gl.GL_TEXTURE_BORDER: image.border, gl.GL_TEXTURE_COMPRESSED: 0,
              **dict(zip(SIZE_PNAMES, component_sizes(image)))}
    return int(values[pname])


@entry_point(listable=False)
def glGetTexLevelParameteriv(ctx: Context, target: int, level: int, pname: int) -> Any:
    """One parameter of a level's image (``numpy.int32``, PyOpenGL's shape)."""
    return np.int32(_level_parameter(ctx, "glGetTexLevelParameteriv", target, level, pname))


@entry_point(listable=False)
def glGetTexLevelParameterfv(ctx: Context, target: int, level: int, pname: int) -> Any:
    return np.float32(_level_parameter(ctx, "glGetTexLevelParameterfv", target, level, pname))

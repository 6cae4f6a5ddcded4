"""Texture images: glTexImage2D, glTexSubImage2D (moved from textures.py)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.textures import bound_texture
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.raster import pixels as transfer
from fixedgl.raster.state import MAX_TEXTURE_LEVELS, MAX_TEXTURE_SIZE
from fixedgl.raster.textures import BASE_FORMATS, TextureImage, generate_mipmaps, to_internal

__all__ = ["glTexImage2D", "glTexSubImage2D"]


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
    """Specify level ``level`` of the 2D texture bound to GL_TEXTURE_2D (GL_PROXY_TEXTURE_2D:
    validate only). A border of 1 is accepted and stripped, as Mesa does."""
    call = "glTexImage2D"
    if target not in (gl.GL_TEXTURE_2D, gl.GL_PROXY_TEXTURE_2D):
        raise invalid_enum(f"{call}: {target!r} is not GL_TEXTURE_2D")
    level, internal, width, height, border = (
        convert.integer(call, v) for v in (level, internalformat, width, height, border))
    _check_level(call, level)
    if border not in (0, 1):
        raise invalid_value(f"{call}: border {border} is not 0 or 1")
    limit = (MAX_TEXTURE_SIZE >> level) + 2 * border
    if not (0 <= width <= limit and 0 <= height <= limit):
        raise invalid_value(f"{call}: size {width} x {height} is outside 0..{limit} at level {level}")
    _check_pixel_format(call, format, type)
    base_format = BASE_FORMATS.get(internal)
    if base_format is None:
        raise invalid_value(f"{call}: {internalformat!r} is not a color internal format")
    if target == gl.GL_PROXY_TEXTURE_2D:
        return
    rgba = transfer.unpack(call, pixels, width, height, format, type, ctx.pixel_store)
    if border:
        rgba = rgba[1:-1, 1:-1]
        width, height = max(width - 2, 0), max(height - 2, 0)
    texture = bound_texture(ctx, gl.GL_TEXTURE_2D)
    texture.levels[level] = TextureImage(width, height, internal, base_format, to_internal(rgba, base_format))
    if level == 0 and texture.params.generate_mipmap and width and height:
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



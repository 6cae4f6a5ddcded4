"""Texture objects, texture images and sampling (GL 2.1 section 3.8), for 2D textures.

A texture image is stored in its *base* internal format, expanded to RGBA float32 texels
(L as (L, L, L, 1), LA as (L, L, L, A), I as (I, I, I, I), ALPHA as (0, 0, 0, A)), quantized to
8 bits per component as Mesa stores the unsized and 8-bit internal formats. Rows are stored
bottom first (row 0 is t = 0), as GL specifies them.

Sampling implements the minification/magnification switch, NEAREST and LINEAR filtering, the
four mipmap filters (level of detail per fragment when the rasterizer provides one), and the wrap
modes REPEAT, MIRRORED_REPEAT, CLAMP, CLAMP_TO_EDGE and CLAMP_TO_BORDER. :func:`apply_env`
is the texture environment (Table 3.22: REPLACE, MODULATE, DECAL, BLEND, ADD).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fixedgl import constants as gl

Vec4 = tuple[float, float, float, float]

MIPMAP_FILTERS = (gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_LINEAR_MIPMAP_NEAREST,
                  gl.GL_NEAREST_MIPMAP_LINEAR, gl.GL_LINEAR_MIPMAP_LINEAR)
MIN_FILTERS = (gl.GL_NEAREST, gl.GL_LINEAR, *MIPMAP_FILTERS)
MAG_FILTERS = (gl.GL_NEAREST, gl.GL_LINEAR)
WRAP_MODES = (gl.GL_REPEAT, gl.GL_CLAMP, gl.GL_CLAMP_TO_EDGE, gl.GL_CLAMP_TO_BORDER,
              gl.GL_MIRRORED_REPEAT)
ENV_MODES = (gl.GL_MODULATE, gl.GL_REPLACE, gl.GL_DECAL, gl.GL_BLEND, gl.GL_ADD, gl.GL_COMBINE)
COMPARE_MODES = (gl.GL_NONE, gl.GL_COMPARE_R_TO_TEXTURE)
COMPARE_FUNCS = (gl.GL_LEQUAL, gl.GL_GEQUAL, gl.GL_LESS, gl.GL_GREATER, gl.GL_EQUAL, gl.GL_NOTEQUAL,
                 gl.GL_ALWAYS, gl.GL_NEVER)
DEPTH_TEXTURE_MODES = (gl.GL_LUMINANCE, gl.GL_INTENSITY, gl.GL_ALPHA, gl.GL_RED)

# Internal formats accepted by glTexImage2D, by the base format they select (Table 3.16).
BASE_FORMATS: dict[int, int] = {
    1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB, 4: gl.GL_RGBA,
    **{f: gl.GL_ALPHA for f in (gl.GL_ALPHA, gl.GL_ALPHA4, gl.GL_ALPHA8, gl.GL_ALPHA12, gl.GL_ALPHA16)},
    **{f: gl.GL_LUMINANCE for f in (gl.GL_LUMINANCE, gl.GL_LUMINANCE4, gl.GL_LUMINANCE8,
                                    gl.GL_LUMINANCE12, gl.GL_LUMINANCE16)},
    **{f: gl.GL_LUMINANCE_ALPHA for f in (gl.GL_LUMINANCE_ALPHA, gl.GL_LUMINANCE4_ALPHA4,
                                          gl.GL_LUMINANCE6_ALPHA2, gl.GL_LUMINANCE8_ALPHA8,
                                          gl.GL_LUMINANCE12_ALPHA4, gl.GL_LUMINANCE12_ALPHA12,
                                          gl.GL_LUMINANCE16_ALPHA16)},
    **{f: gl.GL_INTENSITY for f in (gl.GL_INTENSITY, gl.GL_INTENSITY4, gl.GL_INTENSITY8,
                                    gl.GL_INTENSITY12, gl.GL_INTENSITY16)},
    **{f: gl.GL_RGB for f in (gl.GL_RGB, gl.GL_R3_G3_B2, gl.GL_RGB4, gl.GL_RGB5, gl.GL_RGB8,
                              gl.GL_RGB10, gl.GL_RGB12, gl.GL_RGB16)},
    **{f: gl.GL_RGBA for f in (gl.GL_RGBA, gl.GL_RGBA2, gl.GL_RGBA4, gl.GL_RGB5_A1, gl.GL_RGBA8,
                               gl.GL_RGB10_A2, gl.GL_RGBA12, gl.GL_RGBA16)},
}
CUBE_MAP_FACES = tuple(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6))


@dataclass(frozen=True)
class CompressedFormat:
    """A compressed internal format: its blocks, the base format its texels have, and the bits
    per component Mesa reports (red, green, blue, alpha)."""

    block_width: int
    block_height: int
    block_bytes: int
    base_format: int
    bits: tuple[int, int, int, int]

    def image_size(self, width: int, height: int, depth: int = 1) -> int:
        """The bytes of a width x height (x depth) image: whole blocks."""
        blocks_x = -(-width // self.block_width)
        blocks_y = -(-height // self.block_height)
        return blocks_x * blocks_y * depth * self.block_bytes


# The compressed formats Mesa llvmpipe lists in GL_COMPRESSED_TEXTURE_FORMATS, in its order, then
# GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, which it accepts without listing. The S3TC (DXT) formats are
# decoded (:func:`decode_s3tc`); the FXT1 and ETC2/EAC ones are not (their texels read as zeros).
COMPRESSED_FORMATS: dict[int, CompressedFormat] = {
    0x86B0: CompressedFormat(8, 4, 16, gl.GL_RGB, (4, 4, 4, 0)),  # GL_COMPRESSED_RGB_FXT1_3DFX
    0x86B1: CompressedFormat(8, 4, 16, gl.GL_RGBA, (4, 4, 4, 1)),  # GL_COMPRESSED_RGBA_FXT1_3DFX
    0x83F0: CompressedFormat(4, 4, 8, gl.GL_RGB, (4, 4, 4, 0)),  # GL_COMPRESSED_RGB_S3TC_DXT1_EXT
    0x83F2: CompressedFormat(4, 4, 16, gl.GL_RGBA, (4, 4, 4, 4)),  # GL_COMPRESSED_RGBA_S3TC_DXT3_EXT
    0x83F3: CompressedFormat(4, 4, 16, gl.GL_RGBA, (4, 4, 4, 4)),  # GL_COMPRESSED_RGBA_S3TC_DXT5_EXT
    0x9274: CompressedFormat(4, 4, 8, gl.GL_RGB, (8, 8, 8, 0)),  # GL_COMPRESSED_RGB8_ETC2
    0x9278: CompressedFormat(4, 4, 16, gl.GL_RGBA, (8, 8, 8, 8)),  # GL_COMPRESSED_RGBA8_ETC2_EAC
    0x9270: CompressedFormat(4, 4, 8, gl.GL_RGB, (11, 0, 0, 0)),  # GL_COMPRESSED_R11_EAC
    0x9272: CompressedFormat(4, 4, 16, gl.GL_RGB, (11, 11, 0, 0)),  # GL_COMPRESSED_RG11_EAC
    0x9271: CompressedFormat(4, 4, 8, gl.GL_RGB, (11, 0, 0, 0)),  # GL_COMPRESSED_SIGNED_R11_EAC
    0x9273: CompressedFormat(4, 4, 16, gl.GL_RGB, (11, 11, 0, 0)),  # GL_COMPRESSED_SIGNED_RG11_EAC
    0x9276: CompressedFormat(4, 4, 8, gl.GL_RGBA, (8, 8, 8, 1)),  # ..._RGB8_PUNCHTHROUGH_ALPHA1_ETC2
    0x83F1: CompressedFormat(4, 4, 8, gl.GL_RGBA, (4, 4, 4, 4)),  # GL_COMPRESSED_RGBA_S3TC_DXT1_EXT
}
LISTED_COMPRESSED_FORMATS = tuple(COMPRESSED_FORMATS)[:12]
S3TC_FORMATS = {0x83F0: "dxt1_rgb", 0x83F1: "dxt1_rgba", 0x83F2: "dxt3", 0x83F3: "dxt5"}


def _expand565(color: np.ndarray) -> np.ndarray:
    """RGB565 colors as (n, 3) bytes, the bits repeated (Mesa's EXP5TO8 / EXP6TO8)."""
    r, g, b = (color >> 11) & 0x1F, (color >> 5) & 0x3F, color & 0x1F
    return np.stack([(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)], axis=-1)


def _color_block(block: np.ndarray, four_colors: bool | np.ndarray, alpha_black: bool) -> np.ndarray:
    """The 16 RGBA bytes of each 8-byte DXT color block (n, 16, 4), as Mesa's s3tc decoder."""
    words = block.astype(np.int64)
    c0, c1 = words[:, 0] | (words[:, 1] << 8), words[:, 2] | (words[:, 3] << 8)
    bits = words[:, 4] | (words[:, 5] << 8) | (words[:, 6] << 16) | (words[:, 7] << 24)
    e0, e1 = _expand565(c0), _expand565(c1)
    opaque = np.asarray(four_colors | (c0 > c1))[:, None]  # four colors, else three and black
    # llvmpipe interpolates in 8 bits: a + ((b - a) * w >> 8) with w = 85, 170; halves round up.
    third, two_thirds = e0 + (((e1 - e0) * 85) >> 8), e0 + (((e1 - e0) * 170) >> 8)
    palette = np.stack([e0, e1, np.where(opaque, third, (e0 + e1 + 1) >> 1),
                        np.where(opaque, two_thirds, 0)], axis=1)  # (n, 4, 3)
    codes = (bits[:, None] >> (2 * np.arange(16))) & 3
    rgb = np.take_along_axis(palette, codes[..., None], axis=1)
    alpha = np.full(codes.shape, 255)
    if alpha_black:
        alpha = np.where((codes == 3) & ~opaque, 0, 255)
    return np.concatenate([rgb, alpha[..., None]], axis=-1)


def _dxt5_alpha(block: np.ndarray) -> np.ndarray:
    a0, a1 = block[:, 0].astype(np.int64), block[:, 1].astype(np.int64)
    bits = sum(block[:, 2 + k].astype(np.int64) << (8 * k) for k in range(6))
    codes = (bits[:, None] >> (3 * np.arange(16))) & 7
    a0, a1 = a0[:, None], a1[:, None]
    # llvmpipe's 8-bit lerp: a0 + ((a1 - a0) * w >> 8), w = floor(255 * step / 7 or 5).
    eight = a0 + (((a1 - a0) * ((255 * (codes - 1)) // 7)) >> 8)
    six = a0 + (((a1 - a0) * ((255 * (codes - 1)) // 5)) >> 8)
    six = np.where(codes == 6, 0, np.where(codes == 7, 255, six))
    interpolated = np.where(a0 > a1, eight, six)
    return np.where(codes == 0, a0, np.where(codes == 1, a1, interpolated))


def decode_s3tc(internal_format: int, data: bytes, width: int, height: int) -> np.ndarray | None:
    """The texels (height, width, 4) float32 of an S3TC image, decoded as Mesa decodes them (None for
    the other compressed formats)."""
    kind = S3TC_FORMATS.get(internal_format)
    if kind is None:
        return None
    size = 8 if kind.startswith("dxt1") else 16
    blocks_x, blocks_y = -(-width // 4), -(-height // 4)
    raw = np.frombuffer(data, dtype=np.uint8).reshape(blocks_y * blocks_x, size)
    if kind.startswith("dxt1"):
        rgba = _color_block(raw, False, kind == "dxt1_rgba")
    else:
        rgba = _color_block(raw[:, 8:], True, False)
        if kind == "dxt3":
            nibbles = np.stack([raw[:, :8] & 0xF, raw[:, :8] >> 4], axis=-1).reshape(-1, 16).astype(np.int64)
            rgba[..., 3] = nibbles * 17
        else:
            rgba[..., 3] = _dxt5_alpha(raw)
    texels = rgba.reshape(blocks_y, blocks_x, 4, 4, 4).transpose(0, 2, 1, 3, 4).reshape(
        blocks_y * 4, blocks_x * 4, 4)[:height, :width]
    return (texels / 255.0).astype(np.float32)

# Depth internal formats (GL 1.4) and the bits Mesa llvmpipe stores; the unsized GL_DEPTH_COMPONENT
# takes its size from the client data's type (32 for GL_UNSIGNED_INT, 16 for GL_UNSIGNED_SHORT).
DEPTH_FORMATS: dict[int, int] = {gl.GL_DEPTH_COMPONENT: 24, gl.GL_DEPTH_COMPONENT16: 16,
                                 gl.GL_DEPTH_COMPONENT24: 24, gl.GL_DEPTH_COMPONENT32: 32}
BASE_FORMATS.update({f: gl.GL_DEPTH_COMPONENT for f in DEPTH_FORMATS})


def depth_bits_for(internal_format: int, type: int | None) -> int:
    """The depth bits llvmpipe stores for ``internal_format`` given client data of ``type``."""
    if internal_format == gl.GL_DEPTH_COMPONENT:
        return {gl.GL_UNSIGNED_INT: 32, gl.GL_UNSIGNED_SHORT: 16}.get(type, 24)  # type: ignore[arg-type]
    return DEPTH_FORMATS[internal_format]


def to_depth(values: np.ndarray, bits: int) -> np.ndarray:
    """[0, 1] depths as stored with ``bits`` bits (truncated, as Mesa packs floats to Z16/Z24), as
    float64; 32 bits keep the value."""
    values = np.clip(values, 0.0, 1.0)
    if bits >= 32:
        return values.astype(np.float32).astype(np.float64)
    top = float(2**bits - 1)
    return np.trunc(values * top) / top


HAS_COLOR = frozenset({gl.GL_LUMINANCE, gl.GL_LUMINANCE_ALPHA, gl.GL_INTENSITY, gl.GL_RGB, gl.GL_RGBA})
HAS_ALPHA = frozenset({gl.GL_ALPHA, gl.GL_LUMINANCE_ALPHA, gl.GL_INTENSITY, gl.GL_RGBA})


@dataclass(frozen=True)
class TextureParams:
    """glTexParameter state of one texture object (saved by GL_TEXTURE_BIT for bound objects)."""

    min_filter: int = gl.GL_NEAREST_MIPMAP_LINEAR
    mag_filter: int = gl.GL_LINEAR
    wrap_s: int = gl.GL_REPEAT
    wrap_t: int = gl.GL_REPEAT
    wrap_r: int = gl.GL_REPEAT
    border_color: Vec4 = (0.0, 0.0, 0.0, 0.0)
    priority: float = 1.0
    generate_mipmap: bool = False
    # Stored and queried; sampling always uses levels 0..q (GL's defaults for these) and
    # ignores the bias and the depth comparison (state only).
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    base_level: int = 0
    max_level: int = 1000
    lod_bias: float = 0.0
    compare_mode: int = gl.GL_NONE
    compare_func: int = gl.GL_LEQUAL
    depth_texture_mode: int = gl.GL_LUMINANCE


@dataclass(frozen=True)
class TextureImage:
    """One mipmap level: RGBA texels (height, width, 4) float32, bottom row first (a 1D image is one
    row; a 3D image's texels are (depth, height, width, 4))."""

    width: int
    height: int
    internal_format: int
    base_format: int
    texels: np.ndarray
    border: int = 0  # only a proxy's image keeps its border (stored images have it stripped)
    depth: int = 1  # 3D images: texels are (depth, height, width, 4)
    compressed: bytes | None = None  # a compressed image's blocks, as glCompressedTexImage* gave them
    depth_bits: int = 0  # a depth image's stored bits (its texels are (d, d, d, 1), state only)


@dataclass
class TextureObject:
    name: int
    target: int | None = None  # fixed by the first glBindTexture
    params: TextureParams = field(default_factory=TextureParams)
    levels: dict[int, TextureImage] = field(default_factory=dict)
    # A cube map's images: face target (GL_TEXTURE_CUBE_MAP_POSITIVE_X ...) -> level -> image.
    faces: dict[int, dict[int, TextureImage]] = field(default_factory=dict)

    def images(self, image_target: int) -> dict[int, TextureImage]:
        """The levels of ``image_target``: a cube face, or the object's own target."""
        if image_target in CUBE_MAP_FACES:
            return self.faces.setdefault(image_target, {})
        return self.levels

    def base_image(self) -> TextureImage | None:
        """The GL_TEXTURE_BASE_LEVEL image (sampling's level 0)."""
        return self.levels.get(self.params.base_level)

    def top_level(self) -> int:
        """The last mipmap level sampling uses: q = min(base + log2 of the largest size, max level)."""
        base = self.base_image()
        assert base is not None
        return min(self.params.base_level + mip_levels(base.width, base.height) - 1, self.params.max_level)

    def complete(self) -> bool:
        """Whether texturing with this object is possible (GL 2.1 section 3.8.10): the base level
        exists, and with a mipmap filter every level base + 1 .. q has its size and format."""
        base = self.base_image()
        if base is None or base.width == 0 or base.height == 0:
            return False
        if self.params.min_filter not in MIPMAP_FILTERS:
            return True
        first = self.params.base_level
        if first > self.params.max_level:
            return False
        for level in range(first + 1, self.top_level() + 1):
            image = self.levels.get(level)
            expected = (max(base.width >> (level - first), 1), max(base.height >> (level - first), 1))
            if image is None or (image.width, image.height) != expected or \
                    image.internal_format != base.internal_format:
                return False
        return True


def mip_levels(width: int, height: int) -> int:
    """The number of levels of a complete mipmap pyramid over a ``width`` x ``height`` base."""
    return int(max(width, height)).bit_length()


class TextureObjects:
    """The texture objects of a context; name 0 is the default texture of each target."""

    def __init__(self) -> None:
        self.objects: dict[int, TextureObject] = {}
        self.defaults: dict[int, TextureObject] = {}
        self.reserved: set[int] = set()
        # The images of the proxy targets, by (proxy target, level): what glTexImage* with a proxy
        # target would have made (a cleared image when the texture is too large).
        self.proxies: dict[tuple[int, int], TextureImage] = {}
        self._next = 1

    def generate(self, count: int) -> list[int]:
        names = list(range(self._next, self._next + count))
        self._next += count
        self.reserved.update(names)
        return names

    def bind(self, target: int, name: int) -> TextureObject:
        """The object ``name`` for ``target``, created on first bind (the caller checks the target)."""
        if name == 0:
            return self.defaults.setdefault(target, TextureObject(0, target))
        texture = self.objects.get(name)
        if texture is None:
            texture = self.objects[name] = TextureObject(name)
            self.reserved.add(name)
            self._next = max(self._next, name + 1)
        texture.target = target
        return texture

    def get(self, target: int, name: int) -> TextureObject:
        return self.bind(target, 0) if name == 0 else self.objects[name]

    def delete(self, name: int) -> None:
        self.objects.pop(name, None)
        self.reserved.discard(name)


# --- image conversion -------------------------------------------------------------------------

def quantize8(values: np.ndarray) -> np.ndarray:
    """Round [0, 1] values to the nearest 8-bit unorm level (what an RGBA8 texture stores)."""
    return quantize(values, 8)


def quantize(values: np.ndarray, bits: int | np.ndarray) -> np.ndarray:
    """Round [0, 1] values to the nearest ``bits``-bit unorm level (per component when an array)."""
    levels = 2.0 ** np.asarray(bits, dtype=np.float64) - 1.0
    return (np.rint(np.clip(values, 0.0, 1.0) * levels) / levels).astype(np.float32)


def widen_to_byte(levels: np.ndarray, bits: int) -> np.ndarray:
    """``bits``-bit unorm levels (fewer than 8 bits) as bytes by repeating their bits, as llvmpipe
    unpacks them to 8 bits (a 5-bit 7 is the byte 57, not round(7 * 255 / 31))."""
    widened = np.zeros_like(levels)
    position = 8 - bits
    while position > -bits:
        widened |= levels << position if position >= 0 else levels >> -position
        position -= bits
    return widened


# Bits per component of the formats Mesa llvmpipe chooses for the sized internal formats that do
# not store 8 bits per component (measured with glGetTexLevelParameteriv): red, green, blue,
# alpha, luminance, intensity.
FORMAT_BITS: dict[int, tuple[int, int, int, int, int, int]] = {
    **{f: (16,) * 6 for f in (gl.GL_ALPHA12, gl.GL_ALPHA16, gl.GL_LUMINANCE12, gl.GL_LUMINANCE16,
                              gl.GL_LUMINANCE12_ALPHA4, gl.GL_LUMINANCE12_ALPHA12, gl.GL_LUMINANCE16_ALPHA16,
                              gl.GL_INTENSITY12, gl.GL_INTENSITY16, gl.GL_RGB12, gl.GL_RGB16, gl.GL_RGBA12,
                              gl.GL_RGBA16)},
    gl.GL_LUMINANCE4_ALPHA4: (4,) * 6, gl.GL_R3_G3_B2: (3, 3, 2, 0, 0, 0), gl.GL_RGB4: (4,) * 6,
    gl.GL_RGB5: (5,) * 6, gl.GL_RGB10: (10,) * 6, gl.GL_RGBA2: (4,) * 6, gl.GL_RGBA4: (4,) * 6,
    gl.GL_RGB5_A1: (5, 5, 5, 1, 0, 0), gl.GL_RGB10_A2: (10, 10, 10, 2, 0, 0),
}


def format_bits(internal_format: int) -> tuple[int, int, int, int, int, int]:
    return FORMAT_BITS.get(internal_format, (8,) * 6)


def texel_bits(internal_format: int, base_format: int) -> np.ndarray:
    """Bits of the stored R, G, B, A texel components (luminance and intensity fill R, G, B)."""
    red, green, blue, alpha, luminance, intensity = format_bits(internal_format)
    if base_format in (gl.GL_LUMINANCE, gl.GL_LUMINANCE_ALPHA):
        return np.array([luminance] * 3 + [alpha if base_format == gl.GL_LUMINANCE_ALPHA else 8])
    if base_format == gl.GL_INTENSITY:
        return np.array([intensity] * 4)
    return np.array([red, green, blue, alpha if base_format != gl.GL_RGB else 8])


def to_internal(rgba: np.ndarray, base_format: int, internal_format: int = gl.GL_RGBA8) -> np.ndarray:
    """RGBA groups (GL's conversion of the client data) to the base format's texels (Table 3.15),
    rounded to the bits the internal format stores."""
    r, a = rgba[..., 0:1], rgba[..., 3:4]
    ones = np.ones_like(r)
    if base_format == gl.GL_ALPHA:
        texels = np.concatenate([0 * r, 0 * r, 0 * r, a], axis=-1)
    elif base_format == gl.GL_LUMINANCE:
        texels = np.concatenate([r, r, r, ones], axis=-1)
    elif base_format == gl.GL_LUMINANCE_ALPHA:
        texels = np.concatenate([r, r, r, a], axis=-1)
    elif base_format == gl.GL_INTENSITY:
        texels = np.concatenate([r, r, r, r], axis=-1)
    elif base_format == gl.GL_RGB:
        texels = np.concatenate([rgba[..., :3], ones], axis=-1)
    else:
        texels = rgba
    bits = texel_bits(internal_format, base_format)
    bits = np.where(bits == 0, 8, bits)  # a component the format lacks stays as the base format makes it
    return quantize(texels, bits)


def generate_mipmaps(texture: TextureObject) -> None:
    """Levels base + 1 .. up to 1 x 1 (at most GL_TEXTURE_MAX_LEVEL) from the base level by 2x2 box
    filtering (GL_GENERATE_MIPMAP), rounded to the format's bits."""
    first = texture.params.base_level
    image = texture.levels[first]
    for level in range(first + 1, min(first + mip_levels(image.width, image.height) - 1,
                                       texture.params.max_level) + 1):
        texels = image.texels.astype(np.float64)
        if texels.shape[0] > 1:
            texels = 0.5 * (texels[0:-1:2] + texels[1::2])
        if texels.shape[1] > 1:
            texels = 0.5 * (texels[:, 0:-1:2] + texels[:, 1::2])
        image = TextureImage(max(image.width >> 1, 1), max(image.height >> 1, 1), image.internal_format,
                             image.base_format, quantize(texels, texel_bits(image.internal_format,
                                                                           image.base_format)))
        texture.levels[level] = image


# --- sampling ---------------------------------------------------------------------------------

def _mirror(coord: np.ndarray) -> np.ndarray:
    whole = np.floor(coord)
    fraction = coord - whole
    return np.where(np.mod(whole, 2) == 0, fraction, 1.0 - fraction)


def _nearest_index(coord: np.ndarray, size: int, wrap: int) -> tuple[np.ndarray, np.ndarray | None]:
    """Texel indices for NEAREST along one axis, and where the border color is used instead."""
    if wrap == gl.GL_REPEAT:
        return np.mod(np.floor(coord * size), size).astype(np.intp), None
    if wrap == gl.GL_MIRRORED_REPEAT:
        coord = _mirror(coord)
    elif wrap in (gl.GL_CLAMP, gl.GL_CLAMP_TO_EDGE):
        coord = np.clip(coord, 0.0, 1.0)
    index = np.floor(coord * size)
    if wrap == gl.GL_CLAMP_TO_BORDER:
        border = (index < 0) | (index >= size)
        return np.clip(index, 0, size - 1).astype(np.intp), border
    return np.clip(index, 0, size - 1).astype(np.intp), None


def _linear_indices(coord: np.ndarray, size: int, wrap: int
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None, np.ndarray | None]:
    """The two texel indices and the weight of the second for LINEAR along one axis, and where
    each falls on the border (GL_CLAMP, GL_CLAMP_TO_BORDER)."""
    if wrap == gl.GL_MIRRORED_REPEAT:
        coord = _mirror(coord)
    elif wrap == gl.GL_CLAMP:
        coord = np.clip(coord, 0.0, 1.0)
    elif wrap == gl.GL_CLAMP_TO_EDGE:
        coord = np.clip(coord, 0.5 / size, 1.0 - 0.5 / size)
    elif wrap == gl.GL_CLAMP_TO_BORDER:
        coord = np.clip(coord, -0.5 / size, 1.0 + 0.5 / size)
    u = coord * size - 0.5
    first = np.floor(u)
    weight = u - first
    i0, i1 = first.astype(np.intp), first.astype(np.intp) + 1
    if wrap == gl.GL_REPEAT:
        return np.mod(i0, size), np.mod(i1, size), weight, None, None
    border0 = border1 = None
    if wrap in (gl.GL_CLAMP, gl.GL_CLAMP_TO_BORDER):
        border0, border1 = (i0 < 0) | (i0 >= size), (i1 < 0) | (i1 >= size)
    return np.clip(i0, 0, size - 1), np.clip(i1, 0, size - 1), weight, border0, border1


def _fetch(image: TextureImage, i: np.ndarray, j: np.ndarray, border: np.ndarray | None,
           border_color: np.ndarray) -> np.ndarray:
    texels = image.texels[j, i]
    if border is not None and border.any():
        texels = np.where(border[:, None], border_color, texels)
    return texels


def _either(a: np.ndarray | None, b: np.ndarray | None) -> np.ndarray | None:
    if a is None:
        return b
    return a if b is None else a | b


def sample_level(image: TextureImage, s: np.ndarray, t: np.ndarray, linear: bool,
                 params: TextureParams) -> np.ndarray:
    """Filter one level at (s, t): (n, 4) float32 texel colors."""
    border_color = np.asarray(params.border_color, dtype=np.float32)
    if not linear:
        i, border_i = _nearest_index(s, image.width, params.wrap_s)
        j, border_j = _nearest_index(t, image.height, params.wrap_t)
        return _fetch(image, i, j, _either(border_i, border_j), border_color)
    i0, i1, alpha, bi0, bi1 = _linear_indices(s, image.width, params.wrap_s)
    j0, j1, beta, bj0, bj1 = _linear_indices(t, image.height, params.wrap_t)
    alpha, beta = alpha[:, None].astype(np.float32), beta[:, None].astype(np.float32)
    t00 = _fetch(image, i0, j0, _either(bi0, bj0), border_color)
    t10 = _fetch(image, i1, j0, _either(bi1, bj0), border_color)
    t01 = _fetch(image, i0, j1, _either(bi0, bj1), border_color)
    t11 = _fetch(image, i1, j1, _either(bi1, bj1), border_color)
    return ((1 - alpha) * (1 - beta) * t00 + alpha * (1 - beta) * t10
            + (1 - alpha) * beta * t01 + alpha * beta * t11)


def sample(texture: TextureObject, s: np.ndarray, t: np.ndarray, lod: np.ndarray | None,
           bias: float = 0.0) -> np.ndarray:
    """Texel colors of a complete texture at (s, t) with level of detail ``lod`` (None: 0, i.e.
    magnification), plus ``bias`` (the unit's and the texture's GL_TEXTURE_LOD_BIAS), clamped to
    GL_TEXTURE_MIN_LOD..MAX_LOD; levels count from GL_TEXTURE_BASE_LEVEL up to :meth:`top_level`.
    (n, 4) float32."""
    params = texture.params
    base = texture.base_image()
    assert base is not None
    n = len(s)
    lod = np.zeros(n) if lod is None else lod
    if bias or params.min_lod > -1000.0 or params.max_lod < 1000.0:
        lod = np.clip(lod + bias, params.min_lod, params.max_lod)
    # Magnification where lod <= c (GL 2.1 section 3.8.8).
    c = 0.5 if params.mag_filter == gl.GL_LINEAR and params.min_filter in (
        gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_NEAREST_MIPMAP_LINEAR) else 0.0
    magnify = lod <= c
    result = np.empty((n, 4), dtype=np.float32)
    if magnify.any():
        m = np.flatnonzero(magnify)
        result[m] = sample_level(base, s[m], t[m], params.mag_filter == gl.GL_LINEAR, params)
    minify = np.flatnonzero(~magnify)
    if len(minify) == 0:
        return result
    min_filter = params.min_filter
    if min_filter in (gl.GL_NEAREST, gl.GL_LINEAR):
        result[minify] = sample_level(base, s[minify], t[minify], min_filter == gl.GL_LINEAR, params)
        return result
    linear = min_filter in (gl.GL_LINEAR_MIPMAP_NEAREST, gl.GL_LINEAR_MIPMAP_LINEAR)
    first_level = params.base_level
    top = texture.top_level() - first_level  # levels above the base
    lam = lod[minify]
    if min_filter in (gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_LINEAR_MIPMAP_NEAREST):
        level = np.where(lam <= 0.5, 0, np.ceil(lam + 0.5) - 1)
        result[minify] = _by_level(texture, first_level + np.clip(level, 0, top).astype(int), s[minify],
                                   t[minify], linear)
        return result
    first = np.clip(np.floor(lam), 0, top).astype(int)
    second = np.minimum(first + 1, top)
    weight = np.where(lam >= top, 0.0, lam - np.floor(lam))[:, None].astype(np.float32)
    a = _by_level(texture, first_level + first, s[minify], t[minify], linear)
    b = _by_level(texture, first_level + second, s[minify], t[minify], linear)
    result[minify] = (1 - weight) * a + weight * b
    return result


def _by_level(texture: TextureObject, levels: np.ndarray, s: np.ndarray, t: np.ndarray,
              linear: bool) -> np.ndarray:
    out = np.empty((len(s), 4), dtype=np.float32)
    for level in np.unique(levels).tolist():
        where = np.flatnonzero(levels == level)
        out[where] = sample_level(texture.levels[level], s[where], t[where], linear, texture.params)
    return out


def apply_env(mode: int, base_format: int, fragment: np.ndarray, texel: np.ndarray,
              env_color: Vec4) -> np.ndarray:
    """The texture environment function (GL 2.1 Table 3.22): the textured fragment color
    (GL_COMBINE is :func:`combine`)."""
    cf, af = fragment[:, :3], fragment[:, 3:]
    ct, at = texel[:, :3], texel[:, 3:]
    color, alpha = base_format in HAS_COLOR, base_format in HAS_ALPHA
    if mode == gl.GL_REPLACE:
        rgb, a = (ct if color else cf), (at if alpha else af)
    elif mode == gl.GL_MODULATE:
        rgb, a = (cf * ct if color else cf), (af * at if alpha else af)
    elif mode == gl.GL_DECAL:
        rgb = cf * (1 - at) + ct * at if base_format in (gl.GL_RGB, gl.GL_RGBA) else cf
        a = af
    elif mode == gl.GL_BLEND:
        cc = np.asarray(env_color, dtype=np.float32)
        rgb = cf * (1 - ct) + cc[:3] * ct if color else cf
        if base_format == gl.GL_INTENSITY:
            a = af * (1 - at) + cc[3] * at
        else:
            a = af * at if alpha else af
    else:  # GL_ADD
        rgb = np.minimum(cf + ct, 1.0) if color else cf
        if base_format == gl.GL_INTENSITY:
            a = np.minimum(af + at, 1.0)
        else:
            a = af * at if alpha else af
    return np.concatenate([rgb, a], axis=1).astype(np.float32)


def _combine_argument(source: int, operand: int, texel: np.ndarray, primary: np.ndarray,
                      previous: np.ndarray, constant: np.ndarray, alpha: bool) -> np.ndarray:
    """One argument of the combiner (GL 2.1 Tables 3.24, 3.25): (n, 3) for color, (n, 1) for alpha."""
    if source in (gl.GL_TEXTURE, gl.GL_TEXTURE0):
        value = texel
    elif source == gl.GL_CONSTANT:
        value = np.broadcast_to(constant, texel.shape)
    elif source == gl.GL_PRIMARY_COLOR:
        value = primary
    elif source == gl.GL_PREVIOUS:
        value = previous
    else:  # another unit's texture: only unit 0 is sampled (state only)
        value = np.zeros_like(texel)
    if operand in (gl.GL_SRC_COLOR, gl.GL_ONE_MINUS_SRC_COLOR) and not alpha:
        part = value[:, :3]
    else:
        part = value[:, 3:] if alpha else np.repeat(value[:, 3:], 3, axis=1)
    return 1.0 - part if operand in (gl.GL_ONE_MINUS_SRC_COLOR, gl.GL_ONE_MINUS_SRC_ALPHA) else part


def _combine_function(function: int, a: list[np.ndarray]) -> np.ndarray:
    if function == gl.GL_REPLACE:
        return a[0]
    if function == gl.GL_MODULATE:
        return a[0] * a[1]
    if function == gl.GL_ADD:
        return a[0] + a[1]
    if function == gl.GL_ADD_SIGNED:
        return a[0] + a[1] - 0.5
    if function == gl.GL_INTERPOLATE:
        return a[0] * a[2] + a[1] * (1.0 - a[2])
    if function == gl.GL_SUBTRACT:
        return a[0] - a[1]
    dot = 4.0 * np.sum((a[0] - 0.5) * (a[1] - 0.5), axis=1, keepdims=True)  # GL_DOT3_RGB(A)
    return np.repeat(dot, 3, axis=1)


def combine(env: Any, fragment: np.ndarray, texel: np.ndarray, primary: np.ndarray) -> np.ndarray:
    """GL_COMBINE (GL 2.1 section 3.8.13) for unit 0: the previous color is the primary color.
    ``env`` is the unit's :class:`fixedgl.raster.state.TextureEnvState`."""
    constant = np.asarray(env.color, dtype=np.float32)
    rgb_args = [_combine_argument(env.source_rgb[i], env.operand_rgb[i], texel, primary, fragment, constant,
                                  False) for i in range(3)]
    alpha_args = [_combine_argument(env.source_alpha[i], env.operand_alpha[i], texel, primary, fragment,
                                    constant, True) for i in range(3)]
    rgb = _combine_function(env.combine_rgb, rgb_args) * env.rgb_scale
    if env.combine_rgb == gl.GL_DOT3_RGBA:
        alpha = rgb[:, :1]  # the dot product in every component; GL_COMBINE_ALPHA is not used
    else:
        alpha = _combine_function(env.combine_alpha, alpha_args) * env.alpha_scale
    return np.clip(np.concatenate([rgb, alpha], axis=1), 0.0, 1.0).astype(np.float32)

"""fixedgl.GLU's mipmap builders and gluScaleImage on small images, worked out by hand from
libGLU's algorithm (``mipmap.c``); ``compat_tests/scenes/glu_mipmaps.py`` compares larger images
with the real libGLU on Mesa."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl.GL as gl
import fixedgl.GLU as GLU
from fixedgl.glu.mipmaps import nearest_power


def level(target: int, number: int, format: int = gl.GL_RGBA, type: int = gl.GL_UNSIGNED_BYTE) -> np.ndarray:
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    data = gl.glGetTexImage(target, number, format, type)
    if isinstance(data, bytes):  # PyOpenGL returns unsigned bytes as a string
        return np.frombuffer(data, dtype=np.uint8)
    return np.asarray(data).reshape(-1)


def size(target: int, number: int) -> tuple[int, int]:
    return (int(gl.glGetTexLevelParameteriv(target, number, gl.GL_TEXTURE_WIDTH)),
            int(gl.glGetTexLevelParameteriv(target, number, gl.GL_TEXTURE_HEIGHT)))


@pytest.mark.parametrize(("value", "power"), [(1, 1), (2, 2), (3, 4), (4, 4), (5, 4), (6, 8), (7, 8),
                                              (12, 16), (13, 16), (23, 16), (37, 32), (48, 64)])
def test_nearest_power_rounds_three_times_a_power_up(value: int, power: int) -> None:
    # libGLU's nearestPower shifts the size right until it is 1 (giving its highest bit) or 3
    # (giving twice that): sizes whose two highest bits are set round up.
    assert nearest_power(value) == power


def test_2x2_to_1x1_averages_with_libglu_rounding() -> None:
    # halveImage_ubyte: (a + b + c + d + 2) / 4 in integers, so 0.5 rounds up and 0.25 down.
    texels = np.array([[0, 0, 0, 10], [0, 0, 1, 20]] + [[0, 1, 1, 30], [2, 1, 1, 41]], dtype=np.uint8)
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA8, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                 texels) == 0
    assert size(gl.GL_TEXTURE_2D, 1) == (1, 1) and size(gl.GL_TEXTURE_2D, 2) == (0, 0)
    # R: 2 / 4 -> (2 + 2) / 4 = 1; G: 2 -> 1; B: 3 -> 5 / 4 = 1; A: 101 -> 103 / 4 = 25.
    assert level(gl.GL_TEXTURE_2D, 1).tolist() == [1, 1, 1, 25]
    assert level(gl.GL_TEXTURE_2D, 0).tolist() == texels.reshape(-1).tolist()


def test_float_levels_are_float32_averages() -> None:
    # halveImage_float: (a + b + c + d) / 4; then a 2x1 level halves by pairs: (a + b) / 2.
    texels = np.array([0.0, 1.0, 0.5, 0.25, 1.0, 1.0, 0.0, 0.75], dtype=np.float32).reshape(2, 4, 1)
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_LUMINANCE, 4, 2, gl.GL_LUMINANCE, gl.GL_FLOAT,
                                 texels) == 0
    assert [size(gl.GL_TEXTURE_2D, n) for n in range(3)] == [(4, 2), (2, 1), (1, 1)]
    level1 = level(gl.GL_TEXTURE_2D, 1, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE)
    assert level1.tolist() == [191, 96]          # 0.75 and 0.375 stored in 8 bits (x 255, rounded)
    assert level(gl.GL_TEXTURE_2D, 2, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE).tolist() == [143]  # 0.5625


def test_3x5_is_scaled_to_4x4_by_the_box_filter() -> None:
    # scale_internal_ubyte: output pixel (x, y) covers input x in [0.75 x, 0.75 (x + 1)) and y in
    # [1.25 y, 1.25 (y + 1)); each input pixel is weighted by the area it shares with that box and
    # the total divided by the box's area 0.9375, truncated to a byte.
    # Pixel (0, 0): 0.75 * I(0, 0) + 0.1875 * I(0, 1) -> (75 + 37.5) / 0.9375 = 120.
    # Pixel (1, 0): 0.25 I(0,0) + 0.5 I(1,0) + 0.0625 I(0,1) + 0.125 I(1,1)
    #   = 25 + 100 + 12.5 + 25 = 162.5 -> 162.5 / 0.9375 = 173.3 -> 173.
    image = np.zeros((5, 3), dtype=np.uint8)
    image[0] = [100, 200, 0]
    image[1] = [200, 200, 0]
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_LUMINANCE8, 3, 5, gl.GL_LUMINANCE,
                                 gl.GL_UNSIGNED_BYTE, image) == 0
    assert size(gl.GL_TEXTURE_2D, 0) == (4, 4)
    first_row = level(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE)[:2]
    assert first_row.tolist() == [120, 173]


def test_gluScaleImage_1d_non_power_of_two() -> None:
    # fill_image keeps 16-bit values; scale_internal with 5 -> 4: output 0 covers [0, 1.25):
    # (0 * 1 + 65535 * 0.25 + 0.5) / 1.25 = 13107.4 -> 13107; output 3 covers [3.75, 5):
    # (1000 * 0.25 + 3000 * 1 + 0.5) / 1.25 = 2600.4 -> 2600.
    data = np.array([0, 65535, 7, 1000, 3000], dtype=np.uint16)
    out = np.zeros(4, dtype=np.uint16)
    assert GLU.gluScaleImage(gl.GL_LUMINANCE, 5, 1, gl.GL_UNSIGNED_SHORT, data, 4, 1, gl.GL_UNSIGNED_SHORT,
                             out) == 0
    assert out[0] == 13107 and out[3] == 2600


def test_gluBuild1DMipmaps_non_power_of_two() -> None:
    # Width 5 -> 4 as above, bytes first widened to 16 bits (x 257) and uploaded as GLushort;
    # the next level halves by pairs: (a + b + 0.5) / 2 truncated (scale_internal with 2 -> 1).
    data = np.array([0, 255, 0, 0, 0], dtype=np.uint8)
    assert GLU.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, gl.GL_LUMINANCE16, 5, gl.GL_LUMINANCE,
                                 gl.GL_UNSIGNED_BYTE, data) == 0
    assert [size(gl.GL_TEXTURE_1D, n)[0] for n in range(4)] == [4, 2, 1, 0]
    level0 = level(gl.GL_TEXTURE_1D, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_SHORT)
    assert level0[0] == 13107
    level1 = level(gl.GL_TEXTURE_1D, 1, gl.GL_LUMINANCE, gl.GL_UNSIGNED_SHORT)
    assert level1[0] == (13107 + int(level0[1])) // 2


def test_unpack_modes_are_used_then_restored() -> None:
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 3)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    data = np.array([9, 1, 2, 9, 3, 4], dtype=np.uint8)   # rows of 3, the first pixel skipped
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_LUMINANCE8, 2, 2, gl.GL_LUMINANCE,
                                 gl.GL_UNSIGNED_BYTE, data) == 0
    assert level(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE).tolist() == [1, 2, 3, 4]
    assert level(gl.GL_TEXTURE_2D, 1, gl.GL_LUMINANCE).tolist() == [(10 + 2) // 4]
    assert [int(gl.glGetIntegerv(p)) for p in (gl.GL_UNPACK_ROW_LENGTH, gl.GL_UNPACK_SKIP_PIXELS,
                                                gl.GL_UNPACK_ALIGNMENT)] == [3, 1, 1]


@pytest.mark.parametrize(("format", "type", "width", "code"), [
    (gl.GL_RGB, 0x1234, 2, GLU.GLU_INVALID_ENUM),
    (0x1234, gl.GL_UNSIGNED_BYTE, 2, GLU.GLU_INVALID_ENUM),
    (gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, 2, GLU.GLU_INVALID_ENUM),
    (gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_5_6_5, 2, GLU.GLU_INVALID_OPERATION),
    (gl.GL_RGB, gl.GL_UNSIGNED_BYTE, 0, GLU.GLU_INVALID_VALUE),
])
def test_return_codes_upload_nothing(format: int, type: int, width: int, code: int) -> None:
    data = np.zeros(64, dtype=np.uint8)
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA8, width, 2, format, type, data) == code
    assert GLU.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, gl.GL_RGBA8, width, format, type, data) == code
    assert size(gl.GL_TEXTURE_2D, 0) == (0, 0) and size(gl.GL_TEXTURE_1D, 0) == (0, 0)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert GLU.gluErrorString(code) is not None


def test_levels_out_of_order_are_invalid_value() -> None:
    data = np.zeros((4, 4, 4), dtype=np.uint8)
    args = (gl.GL_TEXTURE_2D, gl.GL_RGBA8, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    # isLegalLevels: 0 <= base, level <= base <= max <= level + log2(4).
    for user, base, top in ((0, -1, 1), (1, 0, 1), (0, 2, 1), (0, 0, 3)):
        assert GLU.gluBuild2DMipmapLevels(*args, user, base, top, data) == GLU.GLU_INVALID_VALUE
    assert GLU.gluBuild2DMipmapLevels(*args, 0, 1, 2, data) == 0
    assert [size(gl.GL_TEXTURE_2D, n) for n in range(3)] == [(0, 0), (2, 2), (1, 1)]


def test_malformed_data_names_the_call() -> None:
    with pytest.raises(TypeError, match="gluBuild2DMipmaps"):
        GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA8, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, object())
    with pytest.raises(ValueError, match="gluBuild2DMipmaps"):
        GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA8, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                              b"\0" * 15)


def test_data_as_bytes_and_sequences() -> None:
    texels = [1, 2, 3, 4]
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for data in (bytes(texels), texels, np.array(texels, dtype=np.uint8)):
        assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_LUMINANCE8, 2, 2, gl.GL_LUMINANCE,
                                     gl.GL_UNSIGNED_BYTE, data) == 0
        assert level(gl.GL_TEXTURE_2D, 1, gl.GL_LUMINANCE).tolist() == [3]   # (10 + 2) / 4


def test_3d_levels_truncate_eight_texel_averages() -> None:
    # halveImage3D sums the eight texels in double precision, divides by 8 and converts to a byte
    # by truncation (no rounding term, unlike the 2D filter): R 7 / 8 -> 0, G 15 / 8 -> 1,
    # B 8 * 255 / 8 = 255, A (0 + 1 + ... + 7) / 8 = 3.5 -> 3.
    texels = np.zeros((2, 2, 2, 4), dtype=np.uint8)
    texels[1, 1, 1, 0] = 7
    texels[..., 1] = [[[1, 2], [1, 2]], [[2, 2], [2, 3]]]
    texels[..., 2] = 255
    texels[..., 3] = np.arange(8).reshape(2, 2, 2)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    assert GLU.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA8, 2, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                 texels) == 0
    assert int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_3D, 1, gl.GL_TEXTURE_DEPTH)) == 1
    assert level(gl.GL_TEXTURE_3D, 1).tolist() == [0, 1, 255, 3]


def test_3d_return_codes() -> None:
    data = np.zeros(64, dtype=np.uint8)
    assert GLU.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA8, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                 data) == GLU.GLU_INVALID_VALUE
    assert GLU.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA8, 2, 2, 2, gl.GL_RGBA, 0x1234,
                                 data) == GLU.GLU_INVALID_ENUM
    assert GLU.gluBuild3DMipmapLevels(gl.GL_TEXTURE_3D, gl.GL_RGBA8, 2, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                      0, 0, 2, data) == GLU.GLU_INVALID_VALUE

"""GLU's mipmap builders and gluScaleImage against the real libGLU (PyOpenGL's ``OpenGL.GLU`` on
Mesa's libGLU.so.1) and Mesa: every level each builder uploads is read back with glGetTexImage,
with its size, and compared exactly; return codes and the restored unpack modes too.

The images are fixed pseudo-random data (a seeded generator), so both sides get the same bytes.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, scene


def _glu(gl: GLModule) -> Any:
    """The GLU that goes with ``gl``: PyOpenGL's on Mesa, fixedgl's on fixedgl."""
    if gl.__name__.startswith("OpenGL"):
        import OpenGL.GLU as glu_module
    else:
        import fixedgl.GLU as glu_module
    return glu_module


def _image(shape: tuple[int, ...], dtype: Any, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    if np.dtype(dtype).kind == "f":
        return rng.random(shape, dtype=np.float64).astype(np.float32)
    return rng.integers(0, np.iinfo(dtype).max + 1, size=shape).astype(dtype)


def _flat(data: Any, dtype: Any) -> list[Any]:
    if isinstance(data, (bytes, bytearray)):
        return np.frombuffer(data, dtype=dtype).tolist()
    return np.asarray(data, dtype=dtype).reshape(-1).tolist()


def _levels(gl: GLModule, target: int, format: int, type: int, dtype: Any) -> list[dict[str, Any]]:
    """Every level of the bound texture: its size and its texels (glGetTexImage)."""
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    levels = []
    for level in range(16):
        width = int(gl.glGetTexLevelParameteriv(target, level, gl.GL_TEXTURE_WIDTH))
        if width == 0:
            break
        height = int(gl.glGetTexLevelParameteriv(target, level, gl.GL_TEXTURE_HEIGHT))
        levels.append({"level": level, "size": [width, height],
                       "texels": _flat(gl.glGetTexImage(target, level, format, type), dtype)})
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 4)
    return levels


def _unpack_modes(gl: GLModule) -> list[int]:
    return [int(gl.glGetIntegerv(p)) for p in (gl.GL_UNPACK_ALIGNMENT, gl.GL_UNPACK_ROW_LENGTH,
                                                gl.GL_UNPACK_SKIP_ROWS, gl.GL_UNPACK_SKIP_PIXELS)]


def _build_2d(gl: GLModule, width: int, height: int, internal: int, format: int, type: int, dtype: Any,
              components: int, seed: int) -> dict[str, Any]:
    glu = _glu(gl)
    data = _image((height, width, components), dtype, seed)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)  # the rows are not padded
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    code = glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, internal, width, height, format, type, data)
    read_type, read_dtype = (gl.GL_UNSIGNED_BYTE, np.uint8) if dtype == np.float32 else (type, dtype)
    return {"code": int(code), "error": gl.glGetError(), "unpack": _unpack_modes(gl),
            "levels": _levels(gl, gl.GL_TEXTURE_2D, format, read_type, read_dtype)}


@scene
def glu_mipmaps_2d_rgb_ubyte_37x23(gl: GLModule) -> dict[str, Any]:
    """Scaled to 32x16 by the box filter, then halved to 1x1 (the last steps one row high)."""
    return _build_2d(gl, 37, 23, gl.GL_RGB8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.uint8, 3, 1)


@scene
def glu_mipmaps_2d_rgba_float_16x16(gl: GLModule) -> dict[str, Any]:
    """Already a power of two: level 0 as given, then float32 2x2 averages."""
    return _build_2d(gl, 16, 16, gl.GL_RGBA8, gl.GL_RGBA, gl.GL_FLOAT, np.float32, 4, 2)


@scene
def glu_mipmaps_2d_luminance_ubyte_13x6(gl: GLModule) -> dict[str, Any]:
    """3 * 2 and 13 (binary 1101) round up, to 8 and 16."""
    return _build_2d(gl, 13, 6, gl.GL_LUMINANCE8, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, np.uint8, 1, 3)


@scene
def glu_mipmaps_2d_luminance_alpha_ushort_5x9(gl: GLModule) -> dict[str, Any]:
    return _build_2d(gl, 5, 9, gl.GL_LUMINANCE16_ALPHA16, gl.GL_LUMINANCE_ALPHA, gl.GL_UNSIGNED_SHORT,
                     np.uint16, 2, 4)


@scene
def glu_mipmaps_2d_alpha_float_7x3(gl: GLModule) -> dict[str, Any]:
    return _build_2d(gl, 7, 3, gl.GL_ALPHA16, gl.GL_ALPHA,
                     gl.GL_FLOAT, np.float32, 1, 5)


@scene
def glu_mipmaps_2d_unpack_modes(gl: GLModule) -> dict[str, Any]:
    """The client's row length, skips and alignment select the image; they are restored after."""
    glu = _glu(gl)
    data = _image((12, 11, 3), np.uint8, 6)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 9)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    code = glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB8, 6, 5, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
    return {"code": int(code), "error": gl.glGetError(), "unpack": _unpack_modes(gl),
            "levels": _levels(gl, gl.GL_TEXTURE_2D, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.uint8)}


@scene
def glu_mipmaps_2d_levels(gl: GLModule) -> dict[str, Any]:
    """gluBuild2DMipmapLevels: levels 1..2 of an 8x4 image taken as level 0, and its checks."""
    glu = _glu(gl)
    data = _image((4, 8, 4), np.uint8, 7)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    args = (gl.GL_TEXTURE_2D, gl.GL_RGBA8, 8, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    codes = [int(glu.gluBuild2DMipmapLevels(*args, level, base, top, data))
             for level, base, top in ((0, 1, 4), (0, -1, 2), (2, 1, 2), (0, 2, 1), (1, 1, 3))]
    code = glu.gluBuild2DMipmapLevels(*args, 0, 1, 2, data)
    sizes = [[int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, p))
              for p in (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT)] for level in range(4)]
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    texels = [_flat(gl.glGetTexImage(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
              for level in (1, 2)]
    return {"codes": codes, "code": int(code), "error": gl.glGetError(), "sizes": sizes, "texels": texels}


@scene
def glu_mipmaps_1d(gl: GLModule) -> dict[str, Any]:
    """gluBuild1DMipmaps of 5, 6 and 16 texels (scaled to 4, 8; as given) in three types."""
    glu = _glu(gl)
    results = []
    for width, format, type, dtype, components, internal in (
            (5, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.uint8, 3, gl.GL_RGB16),
            (6, gl.GL_LUMINANCE, gl.GL_FLOAT, np.float32, 1, gl.GL_LUMINANCE16),
            (16, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT, np.uint16, 4, gl.GL_RGBA16)):
        data = _image((width, components), dtype, width)
        gl.glBindTexture(gl.GL_TEXTURE_1D, width)
        code = glu.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, internal, width, format, type, data)
        levels = []
        for level in range(8):
            size = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_1D, level, gl.GL_TEXTURE_WIDTH))
            if size == 0:
                break
            levels.append([size, _flat(gl.glGetTexImage(gl.GL_TEXTURE_1D, level, format,
                                                         gl.GL_UNSIGNED_SHORT), np.uint16)])
        results.append({"code": int(code), "error": gl.glGetError(), "levels": levels})
    return {"results": results, "unpack": _unpack_modes(gl)}


@scene
def glu_mipmaps_return_codes(gl: GLModule) -> dict[str, Any]:
    """libGLU's checks: unknown format or type, GL_STENCIL_INDEX, packed type with the wrong
    format, sizes below 1; nothing is uploaded then."""
    glu = _glu(gl)
    data = np.zeros(64, dtype=np.uint8)
    cases = ((gl.GL_RGB, 0x1234, 2), (0x1234, gl.GL_UNSIGNED_BYTE, 2),
             (gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, 2),
             (gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_5_6_5, 2), (gl.GL_RGB, gl.GL_UNSIGNED_BYTE, 0),
             (gl.GL_RGB, gl.GL_UNSIGNED_BYTE, -1))
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    codes_2d = [int(glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA8, size, 2, format, type, data))
                for format, type, size in cases]
    codes_1d = [int(glu.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, gl.GL_RGBA8, size, format, type, data))
                for format, type, size in cases]
    out = np.zeros(64, dtype=np.uint8)
    scale = [int(glu.gluScaleImage(format, size, 2, type, data, 2, 2, gl.GL_UNSIGNED_BYTE, out))
             for format, type, size in cases]
    width = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH))
    return {"2d": codes_2d, "1d": codes_1d, "scale": scale, "width": width, "error": gl.glGetError()}


@scene
def glu_scale_image(gl: GLModule) -> dict[str, Any]:
    """gluScaleImage: 3x5 RGB bytes to 4x4, 7x2 luminance floats to 3x5, 6x6 RGBA shorts to 3x3,
    bytes to floats, through the pack modes."""
    glu = _glu(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    results = []
    for format, w_in, h_in, type_in, dtype_in, n, w_out, h_out, type_out, dtype_out in (
            (gl.GL_RGB, 3, 5, gl.GL_UNSIGNED_BYTE, np.uint8, 3, 4, 4, gl.GL_UNSIGNED_BYTE, np.uint8),
            (gl.GL_LUMINANCE, 7, 2, gl.GL_FLOAT, np.float32, 1, 3, 5, gl.GL_FLOAT, np.float32),
            (gl.GL_RGBA, 6, 6, gl.GL_UNSIGNED_SHORT, np.uint16, 4, 3, 3, gl.GL_UNSIGNED_SHORT, np.uint16),
            (gl.GL_LUMINANCE_ALPHA, 5, 3, gl.GL_UNSIGNED_BYTE, np.uint8, 2, 2, 7, gl.GL_FLOAT, np.float32),
            (gl.GL_COLOR_INDEX, 4, 4, gl.GL_UNSIGNED_BYTE, np.uint8, 1, 3, 2, gl.GL_UNSIGNED_SHORT,
             np.uint16)):
        data = _image((h_in, w_in, n), dtype_in, w_in * h_in)
        out = np.zeros(h_out * w_out * n + 16, dtype=dtype_out)
        code = glu.gluScaleImage(format, w_in, h_in, type_in, data, w_out, h_out, type_out, out)
        results.append({"code": int(code), "out": out.tolist()})
    return {"results": results, "error": gl.glGetError()}


def _build_3d(gl: GLModule, sizes: tuple[int, int, int], format: int, type: int, dtype: Any, components: int,
              seed: int) -> dict[str, Any]:
    glu = _glu(gl)
    width, height, depth = sizes
    data = _image((depth, height, width, components), dtype, seed)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 1)
    code = glu.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA8, width, height, depth, format, type, data)
    error = gl.glGetError()
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    levels = []
    for level in range(12):
        size = [int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_3D, level, p))
                for p in (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_DEPTH)]
        if size[0] == 0:
            break
        levels.append([size, _flat(gl.glGetTexImage(gl.GL_TEXTURE_3D, level, format, gl.GL_UNSIGNED_BYTE),
                                   np.uint8)])
    return {"code": int(code), "error": error, "levels": levels}


@scene
def glu_mipmaps_3d_power_of_two(gl: GLModule) -> dict[str, Any]:
    """8x2x4 RGBA bytes: eight-texel averages, then one-high slices, then pairs in depth."""
    return _build_3d(gl, (8, 2, 4), gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.uint8, 4, 8)


@scene
def glu_mipmaps_3d_scaled(gl: GLModule) -> dict[str, Any]:
    """5x3x6 luminance bytes scaled to 4x4x8 first."""
    return _build_3d(gl, (5, 3, 6), gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, np.uint8, 1, 9)


@scene
def glu_mipmaps_3d_scaled_rgb_ushort(gl: GLModule) -> dict[str, Any]:
    """11x7x3 RGB shorts scaled to 8x8x4 (one size shrinks, two grow)."""
    return _build_3d(gl, (11, 7, 3), gl.GL_RGB, gl.GL_UNSIGNED_SHORT, np.uint16, 3, 10)


@scene
def glu_mipmaps_3d_scaled_float(gl: GLModule) -> dict[str, Any]:
    """3x9x5 luminance-alpha floats scaled to 4x8x4."""
    return _build_3d(gl, (3, 9, 5), gl.GL_LUMINANCE_ALPHA, gl.GL_FLOAT, np.float32, 2, 11)


@scene
def glu_mipmaps_2d_swap_bytes(gl: GLModule) -> dict[str, Any]:
    """GL_UNPACK_SWAP_BYTES with 16-bit data, scaled (6x3) and as given (4x2); restored after."""
    glu = _glu(gl)
    results = []
    for width, height in ((6, 3), (4, 2)):
        data = _image((height, width, 2), np.uint16, width)
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, width)
        code = glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_LUMINANCE16_ALPHA16, width, height,
                                     gl.GL_LUMINANCE_ALPHA, gl.GL_UNSIGNED_SHORT, data)
        swap = int(gl.glGetIntegerv(gl.GL_UNPACK_SWAP_BYTES))
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 0)
        results.append({"code": int(code), "swap": swap, "error": gl.glGetError(),
                        "levels": _levels(gl, gl.GL_TEXTURE_2D, gl.GL_LUMINANCE_ALPHA, gl.GL_UNSIGNED_SHORT,
                                          np.uint16)})
    return {"results": results}

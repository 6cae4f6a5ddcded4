"""Texturing state where Mesa cannot be the reference: PyOpenGL's argument forms and return shapes,
malformed Python arguments, and how the per-unit state is kept. (Values, errors, attribute groups
and display lists are compared with Mesa in compat_tests/scenes/texture_state.py.)"""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl.GL as gl
from fixedgl import constants as c
from fixedgl.errors import GLError


def test_query_shapes_follow_pyopengl() -> None:
    mode = gl.glGetTexGenfv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE)
    plane = gl.glGetTexGendv(gl.GL_T, gl.GL_OBJECT_PLANE)
    assert isinstance(mode, np.float32) and mode == gl.GL_EYE_LINEAR
    assert plane.dtype == np.float64 and plane.tolist() == [0.0, 1.0, 0.0, 0.0]
    assert isinstance(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB), np.int32)
    assert gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR).shape == (4,)
    assert isinstance(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH), np.int32)


def test_malformed_arguments_are_python_errors_naming_the_call() -> None:
    with pytest.raises(ValueError, match="glTexGenfv"):
        gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (1.0, 2.0, 3.0))
    with pytest.raises(TypeError, match="glMultiTexCoord2f"):
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, "a", 1.0)
    with pytest.raises(TypeError, match="glMultiTexCoord3fv"):
        gl.glMultiTexCoord3fv(gl.GL_TEXTURE1, 1.0, 2.0, 3.0)
    with pytest.raises(ValueError, match="glTexImage2D"):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\0" * 15)


def test_gl_errors_raise_with_checking_on() -> None:
    with pytest.raises(GLError) as raised:
        gl.glActiveTexture(gl.GL_TEXTURE0 + 8)
    assert raised.value.err == gl.GL_INVALID_ENUM
    with pytest.raises(GLError) as raised:
        gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    assert raised.value.err == gl.GL_INVALID_ENUM


def test_enables_are_kept_per_unit(ctx) -> None:
    gl.glActiveTexture(gl.GL_TEXTURE3)
    gl.glEnable(gl.GL_TEXTURE_2D)
    assert ctx.enabled[(3, c.GL_TEXTURE_2D)] and not ctx.enabled[(0, c.GL_TEXTURE_2D)]
    assert gl.glIsEnabled(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    assert not gl.glIsEnabled(gl.GL_TEXTURE_2D)


def test_each_unit_has_its_texture_matrix_stack(ctx) -> None:
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glPushMatrix()
    gl.glTranslatef(1.0, 2.0, 3.0)
    assert ctx.texture_stacks[2].depth == 2 and ctx.texture_stacks[0].depth == 1
    assert ctx.stacks[gl.GL_TEXTURE] is ctx.texture_stacks[2]
    gl.glActiveTexture(gl.GL_TEXTURE0)
    assert np.array_equal(gl.glGetFloatv(gl.GL_TEXTURE_MATRIX), np.eye(4))


def test_are_textures_resident_forms() -> None:
    names = gl.glGenTextures(2)
    assert gl.glAreTexturesResident(names).tolist() == [1, 1]
    out = np.zeros(2, dtype=np.uint8)
    assert gl.glAreTexturesResident(2, names, out) is out and out.tolist() == [1, 1]


def test_prioritize_textures_forms() -> None:
    names = [int(n) for n in gl.glGenTextures(2)]
    for name in names:
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPrioritizeTextures(names, (0.25, 0.75))
    assert gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY) == pytest.approx(0.75)
    gl.glPrioritizeTextures(1, names[1:], (-1.0,))  # the C form; clamped to [0, 1]
    assert gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY) == 0.0


def test_get_tex_image_forms() -> None:
    data = np.arange(16, dtype=np.uint8)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    assert gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == data.tobytes()
    array = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, outputType=None)
    assert array.shape == (2, 2, 3) and array.reshape(-1, 3).tolist() == data.reshape(-1, 4)[:, :3].tolist()
    out = np.zeros(16, dtype=np.uint8)
    assert gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, out) is out
    assert out.tolist() == data.tolist()


def test_compressed_images_take_the_c_form_too() -> None:
    blocks = np.arange(16, dtype=np.uint8)
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, 0x83F0, 8, 4, 0, 16, blocks)  # with imageSize
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE) == 16
    assert gl.glGetCompressedTexImage(gl.GL_TEXTURE_2D, 0).tolist() == blocks.tolist()
    gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 4, 0, 4, 4, 0x83F0, bytes(range(100, 108)))
    assert gl.glGetCompressedTexImage(gl.GL_TEXTURE_2D, 0).tolist() == [*range(8), *range(100, 108)]


def test_dxt1_decodes_the_four_color_palette() -> None:
    """A block whose 16 texels use codes 0, 1, 2, 3 in turn: color0 = pure red, color1 = pure blue
    (565), so code 2 is 2/3 red + 1/3 blue, interpolated in 8 bits (a + (b - a) * 85 >> 8) as
    llvmpipe does; the expected texels are what Mesa 22.3 returned for this block."""
    codes = sum(code << (2 * k) for k, code in enumerate([0, 1, 2, 3] * 4))
    block = bytes([0x00, 0xF8, 0x1F, 0x00, *codes.to_bytes(4, "little")])
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, 0x83F0, 4, 4, 0, block)
    texels = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                           dtype=np.uint8).reshape(16, 4)
    assert texels[:4].tolist() == [[255, 0, 0, 255], [0, 0, 255, 255], [170, 0, 84, 255], [85, 0, 169, 255]]


def test_object_linear_generation_picks_the_texel(ctx) -> None:
    """s generated from x (plane (0.5, 0, 0, 0.5)) over a 2-texel-wide texture: the left half of the
    framebuffer samples texel 0, the right half texel 1, whatever the vertices' own coordinates."""
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 1, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    bytes([255, 0, 0, 0, 0, 255]))
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.5, 0.0, 0.0, 0.5))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTexCoord2f(0.9, 0.5)
    gl.glRectf(-1.0, -1.0, 1.0, 1.0)
    row = np.frombuffer(gl.glReadPixels(0, ctx.height // 2, ctx.width, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE),
                        dtype=np.uint8).reshape(-1, 3)
    assert row[: ctx.width // 2 - 1].tolist() == [[255, 0, 0]] * (ctx.width // 2 - 1)
    assert row[ctx.width // 2 + 1:].tolist() == [[0, 0, 255]] * (ctx.width // 2 - 1)

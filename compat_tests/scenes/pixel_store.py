"""glPixelStore: every pack and unpack mode set, read back, rejected and saved as Mesa does, and
byte swapping and LSB-first bitmaps applied to the pixels drawn and read."""

from __future__ import annotations

from typing import Any

from compat_tests.mesa import GLModule, add_scene
from compat_tests.scenes.common import errors

MODES = ("SWAP_BYTES", "LSB_FIRST", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "ALIGNMENT", "IMAGE_HEIGHT",
         "SKIP_IMAGES")
PNAMES = tuple(f"GL_{side}_{mode}" for side in ("PACK", "UNPACK") for mode in MODES)


def _modes(gl: GLModule) -> dict[str, Any]:
    return {name: int(gl.glGetIntegerv(getattr(gl, name))) for name in PNAMES}


def set_and_read(gl: GLModule) -> Any:
    """Defaults, every mode set (glPixelStorei and glPixelStoref), bad values, push/pop."""
    result: dict[str, Any] = {"defaults": _modes(gl)}
    for k, name in enumerate(PNAMES):
        value = 8 if name.endswith("ALIGNMENT") else (1 if name.endswith(("BYTES", "FIRST")) else 3 + k)
        if k % 2:
            gl.glPixelStoref(getattr(gl, name), float(value))
        else:
            gl.glPixelStorei(getattr(gl, name), value)
    result["set"] = _modes(gl)
    result["set errors"] = errors(gl)
    gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 7)  # any nonzero is true
    result["swap 7"] = int(gl.glGetIntegerv(gl.GL_UNPACK_SWAP_BYTES))
    for name, bad in (("GL_PACK_ALIGNMENT", 3), ("GL_UNPACK_IMAGE_HEIGHT", -1), ("GL_PACK_SKIP_IMAGES", -2)):
        gl.glPixelStorei(getattr(gl, name), bad)
        result[f"{name} {bad}"] = errors(gl)
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, 0)
    gl.glPixelStorei(gl.GL_UNPACK_IMAGE_HEIGHT, 0)
    gl.glPopClientAttrib()
    result["popped"] = _modes(gl)
    result["errors"] = errors(gl)
    return result


def swapped_and_lsb_first_pixels(gl: GLModule) -> Any:
    """A luminance image of unsigned shorts drawn with its bytes swapped, a bitmap read least
    significant bit first, and the frame read back with the bytes swapped."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 8, 0, 8, -1, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 1)
    image = bytes([0x00, 0xFF, 0xFF, 0x00, 0x80, 0x40, 0x40, 0x80] * 2)  # 4x2 shorts, swapped in place
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(4, 2, gl.GL_LUMINANCE, gl.GL_UNSIGNED_SHORT, image)
    gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 0)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glRasterPos2i(0, 4)
    gl.glBitmap(8, 2, 0, 0, 0, 0, bytes([0b00000111, 0b10000001]))
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, 1)
    shorts = gl.glReadPixels(0, 0, 8, 8, gl.GL_RED, gl.GL_UNSIGNED_SHORT)
    gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, 0)
    frame = gl.glReadPixels(0, 0, 8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    gl.glFinish()
    return {"swapped reds": [int(v) for v in bytes(memoryview(shorts).cast("B"))],
            "frame": list(bytes(frame)), "errors": errors(gl)}


add_scene("pixel_store_modes", set_and_read)
add_scene("pixel_store_swapped_and_lsb_first_pixels", swapped_and_lsb_first_pixels, width=8, height=8)

"""GLUT's fonts: the font handles and the bitmap and stroke text functions (freeglut 3.4's).

The glyphs and metrics are freeglut's own (:mod:`fixedgl.glut.font_data`, read from libglut by
``tools/gen_glut_fonts.py``), so widths, lengths and heights are exactly freeglut's.

* Stroke text is drawn as freeglut draws it: each stroke a ``glBegin(GL_LINE_STRIP)`` of
  ``glVertex2f`` (plus GL_POINTS at the joints with GLUT_STROKE_FONT_DRAW_JOIN_DOTS), then
  ``glTranslatef(advance, 0, 0)``; a newline in glutStrokeString moves back and down one line.
* Bitmap text calls ``glBitmap`` with freeglut's arguments and unpack state (rows of bytes,
  alignment 1, set inside glPushClientAttrib as freeglut does).

A font argument is one of the handles below (what ``GLUT_BITMAP_HELVETICA_18`` & co. are), or
the small integers freeglut uses for them on Windows (0 = GLUT_STROKE_ROMAN ...
8 = GLUT_BITMAP_HELVETICA_18). A bitmap function given a stroke font (or the reverse) does
nothing and returns 0, as freeglut does after its warning.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl.glut import session, target


@dataclass(frozen=True)
class FontHandle:
    """An opaque GLUT font, like the ``void *`` of freeglut's GLUT_BITMAP_* / GLUT_STROKE_*."""

    name: str
    stroke: bool

    def __repr__(self) -> str:
        return self.name


GLUT_STROKE_ROMAN = FontHandle("GLUT_STROKE_ROMAN", True)
GLUT_STROKE_MONO_ROMAN = FontHandle("GLUT_STROKE_MONO_ROMAN", True)
GLUT_BITMAP_9_BY_15 = FontHandle("GLUT_BITMAP_9_BY_15", False)
GLUT_BITMAP_8_BY_13 = FontHandle("GLUT_BITMAP_8_BY_13", False)
GLUT_BITMAP_TIMES_ROMAN_10 = FontHandle("GLUT_BITMAP_TIMES_ROMAN_10", False)
GLUT_BITMAP_TIMES_ROMAN_24 = FontHandle("GLUT_BITMAP_TIMES_ROMAN_24", False)
GLUT_BITMAP_HELVETICA_10 = FontHandle("GLUT_BITMAP_HELVETICA_10", False)
GLUT_BITMAP_HELVETICA_12 = FontHandle("GLUT_BITMAP_HELVETICA_12", False)
GLUT_BITMAP_HELVETICA_18 = FontHandle("GLUT_BITMAP_HELVETICA_18", False)
BY_NUMBER = (GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13,
             GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10,
             GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18)


@dataclass(frozen=True)
class BitmapFont:
    font_name: str
    height: int
    xorig: float
    yorig: float
    widths: tuple[int, ...]              # -1: no glyph
    glyphs: tuple[bytes | None, ...]     # rows bottom first, (width + 7) // 8 bytes each


@dataclass(frozen=True)
class StrokeFont:
    font_name: str
    height: float
    characters: tuple[tuple[float, tuple[np.ndarray, ...]] | None, ...]   # (advance, strips)


@functools.cache
def _bitmap_font(name: str) -> BitmapFont:
    from fixedgl.glut.font_data import BITMAP_FONTS

    font_name, height, xorig, yorig, widths, blob = BITMAP_FONTS[name]
    data = bytes.fromhex(blob)
    glyphs: list[bytes | None] = []
    offset = 0
    for width in widths:
        if width < 0:
            glyphs.append(None)
            continue
        size = height * ((width + 7) // 8)
        glyphs.append(data[offset:offset + size])
        offset += size
    return BitmapFont(font_name, height, float(xorig), float(yorig), tuple(widths), tuple(glyphs))


@functools.cache
def _stroke_font(name: str) -> StrokeFont:
    from fixedgl.glut.font_data import STROKE_FONTS

    font_name, height, characters = STROKE_FONTS[name]
    converted: list[tuple[float, tuple[np.ndarray, ...]] | None] = []
    for character in characters:
        if character is None:
            converted.append(None)
            continue
        advance, strips = character
        converted.append((float(np.float32(advance)),
                          tuple(np.asarray(s, dtype=np.float32).reshape(-1, 2) for s in strips)))
    return StrokeFont(font_name, float(np.float32(height)), tuple(converted))


def _handle(font: Any) -> FontHandle | None:
    if isinstance(font, FontHandle):
        return font
    if isinstance(font, int) and 0 <= font < len(BY_NUMBER):
        return BY_NUMBER[font]
    return None


def bitmap_font(font: Any) -> BitmapFont | None:
    handle = _handle(font)
    return None if handle is None or handle.stroke else _bitmap_font(handle.name)


def stroke_font(font: Any) -> StrokeFont | None:
    handle = _handle(font)
    return None if handle is None or not handle.stroke else _stroke_font(handle.name)


def _code(character: Any) -> int:
    if isinstance(character, (str, bytes, bytearray)):
        if len(character) != 1:
            raise TypeError(f"expected one character, got {character!r}")
        return ord(character)
    return int(character)


def _codes(string: Any) -> bytes:
    if string is None:
        return b""
    if isinstance(string, str):
        return string.encode("latin-1", "replace")
    return bytes(string)


# --- bitmap fonts -----------------------------------------------------------------------------------

# The unpack state freeglut sets (inside glPushClientAttrib) to draw its tightly packed glyph rows.
GLYPH_UNPACK = ((gl.GL_UNPACK_SWAP_BYTES, 0), (gl.GL_UNPACK_LSB_FIRST, 0), (gl.GL_UNPACK_ROW_LENGTH, 0),
                (gl.GL_UNPACK_SKIP_ROWS, 0), (gl.GL_UNPACK_SKIP_PIXELS, 0), (gl.GL_UNPACK_ALIGNMENT, 1))


def _draw_bitmap(gl_: Any, font: BitmapFont, code: int) -> float:
    width = font.widths[code]
    glyph = font.glyphs[code]
    if width < 0 or glyph is None:
        return 0.0
    draw = getattr(gl_, "glBitmap", None)
    if draw is not None:
        gl_.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
        for pname, value in GLYPH_UNPACK:
            gl_.glPixelStorei(pname, value)
        draw(width, font.height, font.xorig, font.yorig, float(width), 0.0, glyph)
        gl_.glPopClientAttrib()
    return float(width)


def glutBitmapCharacter(font: Any, character: Any) -> None:
    """Draw one character at the raster position and advance it."""
    session.require_init("glutBitmapCharacter")
    found, code = bitmap_font(font), _code(character)
    if found is None or not 1 <= code < 256:
        return
    _draw_bitmap(target(), found, code)


def glutBitmapString(font: Any, string: Any) -> None:
    session.require_init("glutBitmapString")
    found = bitmap_font(font)
    if found is None:
        return
    gl_, x = target(), 0.0
    for code in _codes(string):
        if code == 0:
            break
        if code == ord("\n"):
            draw = getattr(gl_, "glBitmap", None)
            if draw is not None:
                draw(0, 0, 0.0, 0.0, -x, float(-found.height), None)
            x = 0.0
        else:
            x += _draw_bitmap(gl_, found, code)


def glutBitmapWidth(font: Any, character: Any) -> int:
    session.require_init("glutBitmapWidth")
    found, code = bitmap_font(font), _code(character)
    if found is None or not 0 < code < 256:
        return 0
    return max(found.widths[code], 0)


def glutBitmapLength(font: Any, string: Any) -> int:
    session.require_init("glutBitmapLength")
    found = bitmap_font(font)
    if found is None:
        return 0
    length = line = 0
    for code in _codes(string):
        if code == 0:
            break
        if code == ord("\n"):
            length, line = max(length, line), 0
        else:
            line += max(found.widths[code], 0)
    return max(length, line)


def glutBitmapHeight(font: Any) -> int:
    session.require_init("glutBitmapHeight")
    found = bitmap_font(font)
    return found.height if found is not None else 0


# --- stroke fonts -----------------------------------------------------------------------------------

def _draw_strokes(gl_: Any, strips: tuple[np.ndarray, ...]) -> None:
    dots = session.STATE.stroke_join_dots
    for strip in strips:
        for mode in (gl.GL_LINE_STRIP, gl.GL_POINTS) if dots else (gl.GL_LINE_STRIP,):
            gl_.glBegin(mode)
            for x, y in strip:
                gl_.glVertex2f(float(x), float(y))
            gl_.glEnd()


def glutStrokeCharacter(font: Any, character: Any) -> None:
    """Draw one character with line strips at the origin, then glTranslatef by its advance."""
    session.require_init("glutStrokeCharacter")
    found, code = stroke_font(font), _code(character)
    if found is None or not 0 <= code < len(found.characters):
        return
    entry = found.characters[code]
    if entry is None:
        return
    gl_ = target()
    advance, strips = entry
    _draw_strokes(gl_, strips)
    gl_.glTranslatef(advance, 0.0, 0.0)


def glutStrokeString(font: Any, string: Any) -> None:
    session.require_init("glutStrokeString")
    found = stroke_font(font)
    if found is None:
        return
    gl_ = target()
    length = 0.0
    for code in _codes(string):
        if code == 0:
            break
        if code >= len(found.characters):
            continue
        if code == ord("\n"):
            gl_.glTranslatef(-length, -found.height, 0.0)
            length = 0.0
            continue
        entry = found.characters[code]
        if entry is not None:
            advance, strips = entry
            _draw_strokes(gl_, strips)
            length = float(np.float32(length) + np.float32(advance))
            gl_.glTranslatef(advance, 0.0, 0.0)


def glutStrokeWidthf(font: Any, character: Any) -> float:
    session.require_init("glutStrokeWidthf")
    found, code = stroke_font(font), _code(character)
    entry = found.characters[code] if found is not None and 0 <= code < len(found.characters) else None
    return entry[0] if entry is not None else 0.0


def glutStrokeWidth(font: Any, character: Any) -> int:
    return int(glutStrokeWidthf(font, character) + 0.5)


def glutStrokeLengthf(font: Any, string: Any) -> float:
    session.require_init("glutStrokeLengthf")
    found = stroke_font(font)
    if found is None:
        return 0.0
    length = line = np.float32(0)
    for code in _codes(string):
        if code == 0:
            break
        if code >= len(found.characters):
            continue
        if code == ord("\n"):
            length, line = max(length, line), np.float32(0)
        elif (entry := found.characters[code]) is not None:
            line = line + np.float32(entry[0])
    return float(max(length, line))


def glutStrokeLength(font: Any, string: Any) -> int:
    return int(glutStrokeLengthf(font, string) + 0.5)


def glutStrokeHeight(font: Any) -> float:
    session.require_init("glutStrokeHeight")
    found = stroke_font(font)
    return found.height if found is not None else 0.0


__all__ = [name for name in dir() if name.startswith(("glut", "GLUT_"))]

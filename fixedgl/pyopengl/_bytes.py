"""``OpenGL._bytes`` for fixedgl: PyOpenGL's text/bytes helpers, which programs import for ``as_8_bit``."""

from __future__ import annotations

import sys
from typing import Any

STR_IS_BYTES = False
STR_IS_UNICODE = True
bytes = bytes  # noqa: PLW0127 - PyOpenGL's names for the built-in types
unicode = str
long = int
integer_types = (int,)
maxsize = sys.maxsize
_NULL_8_BYTE = b"\000"


def as_8_bit(x: Any, encoding: str = "utf-8") -> bytes:
    """``x`` as bytes: text encoded, bytes unchanged, anything else its ``str`` encoded."""
    if isinstance(x, str):
        return x.encode(encoding)
    if isinstance(x, bytes):
        return x
    return str(x).encode(encoding)


def as_str(x: Any, encoding: str = "utf-8") -> str:
    """``x`` as text: bytes decoded, anything else its ``str``."""
    return x.decode(encoding) if isinstance(x, bytes) else str(x)


as_unicode = as_str

__all__ = ["STR_IS_BYTES", "STR_IS_UNICODE", "as_8_bit", "as_str", "as_unicode", "bytes", "integer_types",
           "long", "maxsize", "unicode"]

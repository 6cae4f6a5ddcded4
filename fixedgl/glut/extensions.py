"""glutExtensionSupported and glutGetProcAddress: fixedgl offers no GL extensions to look up."""

from __future__ import annotations

from fixedgl.glut.session import require_window


def glutExtensionSupported(name: str | bytes) -> int:
    require_window("glutExtensionSupported")
    return 0


def glutGetProcAddress(name: str | bytes) -> None:
    return None


__all__ = [name for name in dir() if name.startswith("glut")]

"""The colormap functions of color-index windows; fixedgl's windows are RGBA, so they answer as
freeglut does for an RGBA window."""

from __future__ import annotations

from fixedgl.glut.session import require_window


def glutSetColor(index: int, red: float, green: float, blue: float) -> None:
    """Color-index mode is not supported (fixedgl is RGBA); accepted and ignored."""
    require_window("glutSetColor")


def glutGetColor(index: int, component: int) -> float:
    require_window("glutGetColor")
    return -1.0  # freeglut's answer for an RGBA window


def glutCopyColormap(window: int) -> None:
    require_window("glutCopyColormap")


__all__ = [name for name in dir() if name.startswith("glut")]

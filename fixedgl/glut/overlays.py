"""Overlays are not available (as on X11 with Mesa): the overlay functions are accepted and do
nothing beyond freeglut's checks."""

from __future__ import annotations

from fixedgl.glut.session import require_init, require_window


def glutPostOverlayRedisplay() -> None:
    require_window("glutPostOverlayRedisplay")


def glutPostWindowOverlayRedisplay(window: int) -> None:
    require_init("glutPostWindowOverlayRedisplay")


def glutEstablishOverlay() -> None:
    require_window("glutEstablishOverlay")


def glutRemoveOverlay() -> None:
    require_window("glutRemoveOverlay")


def glutUseLayer(layer: int) -> None:
    require_window("glutUseLayer")


def glutShowOverlay() -> None:
    require_window("glutShowOverlay")


def glutHideOverlay() -> None:
    require_window("glutHideOverlay")


__all__ = [name for name in dir() if name.startswith("glut")]

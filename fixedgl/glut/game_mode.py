"""Game mode and video resizing are not available: the answers of a system without them."""

from __future__ import annotations

from fixedgl.glut.session import require_init


def glutGameModeString(string: str | bytes) -> None:
    require_init("glutGameModeString")


def glutEnterGameMode() -> int:
    """Game mode is not supported: no window is made (returns 0, as when freeglut fails)."""
    require_init("glutEnterGameMode")
    return 0


def glutLeaveGameMode() -> None:
    require_init("glutLeaveGameMode")


def glutGameModeGet(what: int) -> int:
    require_init("glutGameModeGet")
    return 0


def glutVideoResizeGet(what: int) -> int:
    require_init("glutVideoResizeGet")
    return 0


def glutSetupVideoResizing() -> None:
    require_init("glutSetupVideoResizing")


def glutStopVideoResizing() -> None:
    require_init("glutStopVideoResizing")


def glutVideoResize(x: int, y: int, width: int, height: int) -> None:
    require_init("glutVideoResize")


def glutVideoPan(x: int, y: int, width: int, height: int) -> None:
    require_init("glutVideoPan")


__all__ = [name for name in dir() if name.startswith("glut")]

"""A virtual X display (Xvfb) for running the window driver, or real freeglut, without a screen.

``with virtual_display() as display: ...`` starts ``Xvfb`` on a display number it picks itself
(``-displayfd``, so concurrent runs never collide), yields the ``DISPLAY`` value (``":N"``) and
stops the server afterwards. Mesa's GLX on Xvfb (llvmpipe) gives OpenGL 4.5 compatibility and
3.3+ core contexts. Debian/Ubuntu: ``apt-get install -y xvfb``.
"""

from __future__ import annotations

import os
import select
import shutil
import subprocess
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager


class XvfbUnavailable(RuntimeError):
    """Xvfb is not installed or did not start."""


@contextmanager
def virtual_display(width: int = 1280, height: int = 1024, depth: int = 24,
                    timeout: float = 20.0) -> Iterator[str]:
    """Run Xvfb for the duration of the block; yields its DISPLAY string."""
    executable = shutil.which("Xvfb")
    if executable is None:
        raise XvfbUnavailable("Xvfb is not installed (Debian/Ubuntu: apt-get install -y xvfb)")
    read_end, write_end = os.pipe()
    log = tempfile.TemporaryFile()
    try:
        process = subprocess.Popen(
            [executable, "-displayfd", str(write_end), "-screen", "0", f"{width}x{height}x{depth}",
             "-nolisten", "tcp", "-noreset"],
            pass_fds=(write_end,), stdin=subprocess.DEVNULL, stdout=log, stderr=log)
    finally:
        os.close(write_end)
    try:
        number = _read_display_number(read_end, timeout)
        if number is None:
            log.seek(0)
            raise XvfbUnavailable(f"Xvfb did not report a display within {timeout:g} s:\n"
                                  f"{log.read().decode(errors='replace')[-2000:]}")
        yield f":{number}"
    finally:
        os.close(read_end)
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
        log.close()


def _read_display_number(fd: int, timeout: float) -> int | None:
    """Xvfb writes the display number and a newline to the -displayfd descriptor when ready."""
    text = b""
    while not text.endswith(b"\n"):
        ready, _, _ = select.select([fd], [], [], timeout)
        if not ready:
            return None
        chunk = os.read(fd, 64)
        if not chunk:
            return None
        text += chunk
    return int(text.strip())

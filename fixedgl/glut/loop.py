"""glutMainLoop, glutMainLoopEvent, glutLeaveMainLoop, and the drivers they run on.

The loop is freeglut's (``fg_main.c``): each *event pass* (glutMainLoopEvent) takes the events the
platform reported (reshape, window status, input) and calls their callbacks, then the timers
that are due, then each window's pending work (its first-time checks, size/position/visibility
requests, and the display callback if a redisplay is pending and the window is visible), then
destroys the windows glutDestroyWindow scheduled. glutMainLoop repeats passes, calling the idle
callback between them or, without one, waiting for the next event or timer. So a new window sees
reshape, then visibility, then timers already due, then display. When glutLeaveMainLoop is
called or the last window is gone, the session ends (windows destroyed, glutInit needed again)
and, with GLUT_ACTION_ON_WINDOW_CLOSE at its default GLUT_ACTION_EXIT, the program exits
(``SystemExit(0)``), as freeglut's ``exit(0)`` does.

The platform is a *driver* (:class:`Driver`):

* :class:`HeadlessDriver`, the default: no display needed. A window "appears" at once (reshape
  to its size, then GLUT_FULLY_RETAINED), resize and visibility requests come back as the
  corresponding events, glutFullScreen changes nothing. Time is virtual by default: it advances
  by ``frame_interval_ms`` per frame, by 1 ms per idle call that drew nothing, and jumps to the
  next timer when nothing else is pending, so runs are fast and reproducible. A frame budget
  stops the loop (see :func:`run_headless`); so does having nothing left to do (no idle callback,
  no timers, no pending redisplay), or ``stall_limit`` passes in a row without a frame. These
  stops return from glutMainLoop and keep the session (windows and their frames) for inspection.
* :class:`~fixedgl.glut.glfw_driver.GlfwDriver`: a real window per GLUT window (glfw, OpenGL 3.3
  core) showing the window's software framebuffer, with keyboard, mouse and resize events
  forwarded to the GLUT callbacks.

The driver is the one installed with :func:`use_driver` / :func:`run_headless`, else chosen by
the environment variable ``FIXEDGL_GLUT_DRIVER`` (``headless``, the default, or ``window``).

Frames: :func:`fixedgl.frames.frame_finished` is called by glutSwapBuffers (and by glFlush /
glFinish). The driver counts a frame at every glutSwapBuffers, and at glFlush/glFinish only for
single-buffered GLUT windows (or contexts that belong to no GLUT window), since a flush of a
double-buffered window shows nothing.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from fixedgl import frames
from fixedgl.context import Context
from fixedgl.glut import GLUTError, events, session
from fixedgl.glut import constants as glut
from fixedgl.glut.init import deinitialize
from fixedgl.glut.windows import close_destroyed_windows

DRIVER_VARIABLE = "FIXEDGL_GLUT_DRIVER"


class FrameBudgetReached(BaseException):  # noqa: N818 - named for what happened, like SystemExit
    """Raised by a driver created with ``on_budget="raise"`` from the call that finished the last
    frame of its budget. A BaseException, so a program's ``except Exception`` lets it through."""

    def __init__(self, frame: Frame) -> None:
        super().__init__(f"frame budget reached at frame {frame.index}")
        self.frame = frame


@dataclass(frozen=True)
class Frame:
    """A finished frame, as a driver counted it."""

    index: int                 # 1-based count of the frames this driver counted
    context: Context           # whose framebuffer holds the frame (``context.raster``)
    window: int | None         # the GLUT window id, None for a context of no GLUT window
    how: str                   # "glutSwapBuffers", "glFlush" or "glFinish"
    time_ms: float             # the driver's clock (glutGet(GLUT_ELAPSED_TIME))


FrameCallback = Callable[[Frame], Any]


class Driver:
    """What the main loop needs from a platform. The base class keeps the frame count and a
    real-time clock; subclasses make windows appear, report events and wait for them."""

    name = "base"

    def __init__(self, frames: int | None = None, on_frame: FrameCallback | None = None,
                 on_budget: str = "return") -> None:
        if on_budget not in ("return", "raise"):
            raise ValueError(f"on_budget must be 'return' or 'raise', not {on_budget!r}")
        if frames is not None and frames < 1:
            raise ValueError(f"the frame budget must be at least 1, not {frames}")
        self.budget = frames
        self.on_frame = on_frame
        self.on_budget = on_budget
        self.frame_count = 0
        self.finished = False              # the frame budget is spent
        self.stop_reason: str | None = None
        self.started = False
        self._origin = time.perf_counter()

    # --- life cycle ---------------------------------------------------------------------------
    def start(self) -> None:
        """glutInit: the clock starts; frames are counted from now on."""
        self._origin = time.perf_counter()
        if not self.started:
            frames.add_listener(self._frame_finished)
            self.started = True

    def stop(self) -> None:
        """The session ended (glutMainLoop's end or a reset)."""
        if self.started:
            frames.remove_listener(self._frame_finished)
            self.started = False

    # --- clock and screen ------------------------------------------------------------------------
    def now(self) -> float:
        """Milliseconds since glutInit."""
        return (time.perf_counter() - self._origin) * 1000.0

    def screen_size(self) -> tuple[int, int]:
        return (1920, 1080)

    def screen_size_mm(self) -> tuple[int, int]:
        width, height = self.screen_size()
        return (round(width * 25.4 / 96), round(height * 25.4 / 96))

    # --- windows -------------------------------------------------------------------------------------
    def window_created(self, window: session.Window) -> None:
        """Make the window appear; report its size and status (as events)."""

    def window_destroyed(self, window: session.Window) -> None: ...

    def window_changed(self, window: session.Window, what: str) -> None:
        """The title or cursor of ``window`` changed."""

    def warp_pointer(self, window: session.Window, x: int, y: int) -> None: ...

    def apply_geometry(self, window: session.Window, work: set[str]) -> None:
        """Carry out glutReshapeWindow / glutPositionWindow / glutFullScreen requests."""

    def apply_visibility(self, window: session.Window) -> None:
        """Carry out glutShowWindow / glutHideWindow / glutIconifyWindow."""

    # --- events -------------------------------------------------------------------------------------
    def poll(self) -> None:
        """Queue the events the platform has (without waiting)."""

    def wait(self, timeout_ms: float | None) -> bool:
        """Wait up to ``timeout_ms`` (None: no timer pending) for an event. False: nothing can
        ever happen any more, so the main loop should stop."""
        return timeout_ms is not None

    def after_pass(self, drew: bool, idled: bool) -> None:
        """Called after every main-loop iteration."""

    def stalled(self, passes_without_frame: int) -> bool:
        return False

    # --- frames --------------------------------------------------------------------------------------
    def counts(self, ctx: Context, how: str) -> bool:
        return session.finishes_frame(ctx, how)

    def _frame_finished(self, ctx: Context, how: str) -> None:
        if self.finished or not self.counts(ctx, how):
            return
        self.frame_count += 1
        window = session.window_of(ctx)
        frame = Frame(self.frame_count, ctx, window.id if window else None, how, self.now())
        self.frame_done(frame, window)
        if self.on_frame is not None:
            self.on_frame(frame)
        if self.budget is not None and self.frame_count >= self.budget:
            self.finished = True
            self.stop_reason = "frames"
            if self.on_budget == "raise":
                raise FrameBudgetReached(frame)

    def frame_done(self, frame: Frame, window: session.Window | None) -> None:
        """A frame was counted (the window driver shows it here)."""


class HeadlessDriver(Driver):
    """Windows without a display (see the module docstring).

    ``frames``: stop glutMainLoop after this many frames (None: no budget). ``on_frame(frame)``
    is called for each counted :class:`Frame`. ``on_budget``: ``"return"`` (glutMainLoop returns
    when the budget is spent; a later glutMainLoop returns at once) or ``"raise"``
    (:class:`FrameBudgetReached` is raised from the glutSwapBuffers that finished the last frame,
    also outside glutMainLoop). ``clock``: ``"virtual"`` or ``"real"``. ``screen``: what
    glutGet(GLUT_SCREEN_WIDTH/HEIGHT) reports.
    """

    name = "headless"

    def __init__(self, frames: int | None = None, on_frame: FrameCallback | None = None, *,
                 on_budget: str = "return", clock: str = "virtual", frame_interval_ms: float = 1000 / 60,
                 idle_step_ms: float = 1.0, screen: tuple[int, int] = (1920, 1080),
                 stall_limit: int = 100_000) -> None:
        super().__init__(frames, on_frame, on_budget)
        if clock not in ("virtual", "real"):
            raise ValueError(f"clock must be 'virtual' or 'real', not {clock!r}")
        self.clock = clock
        self.frame_interval_ms = frame_interval_ms
        self.idle_step_ms = idle_step_ms
        self.screen = screen
        self.stall_limit = stall_limit
        self._virtual = 0.0

    def start(self) -> None:
        super().start()
        self._virtual = 0.0

    def now(self) -> float:
        return self._virtual if self.clock == "virtual" else super().now()

    def screen_size(self) -> tuple[int, int]:
        return self.screen

    def window_created(self, window: session.Window) -> None:
        events.post_event(window, "reshape", window.width, window.height)
        events.post_event(window, "status", glut.GLUT_FULLY_RETAINED)
        events.post_event(window, "expose")

    def apply_geometry(self, window: session.Window, work: set[str]) -> None:
        if session.SIZE_WORK in work and window.requested_size is not None:
            width, height = window.requested_size
            window.requested_size = None
            events.post_event(window, "reshape", max(width, 1), max(height, 1))
        if session.POSITION_WORK in work and window.requested_position is not None:
            x, y = window.requested_position
            window.requested_position = None
            events.post_event(window, "position", x, y)

    def apply_visibility(self, window: session.Window) -> None:
        if window.shown:
            events.post_event(window, "status", glut.GLUT_FULLY_RETAINED)
            events.post_event(window, "expose")
        else:
            events.post_event(window, "status", glut.GLUT_HIDDEN)

    def wait(self, timeout_ms: float | None) -> bool:
        if timeout_ms is None:
            return False                      # no idle, no timers, nothing pending: done
        if self.clock == "virtual":
            self._virtual += max(timeout_ms, 0.0)
        else:
            time.sleep(max(timeout_ms, 0.0) / 1000.0)
        return True

    def after_pass(self, drew: bool, idled: bool) -> None:
        if self.clock == "virtual" and idled and not drew:
            self._virtual += self.idle_step_ms

    def frame_done(self, frame: Frame, window: session.Window | None) -> None:
        if self.clock == "virtual":
            self._virtual += self.frame_interval_ms

    def stalled(self, passes_without_frame: int) -> bool:
        return passes_without_frame >= self.stall_limit


# --- the active driver -----------------------------------------------------------------------------

_active: Driver | None = None


def driver() -> Driver:
    """The driver GLUT runs on: the installed one, else the one FIXEDGL_GLUT_DRIVER names."""
    global _active
    if _active is None:
        choice = os.environ.get(DRIVER_VARIABLE, "headless").strip().lower()
        if choice in ("window", "glfw"):
            from fixedgl.glut.glfw_driver import GlfwDriver

            _active = GlfwDriver()
        elif choice in ("", "headless"):
            _active = HeadlessDriver()
        else:
            raise ValueError(f"{DRIVER_VARIABLE}={choice!r}: expected 'headless' or 'window'")
    return _active


def use_driver(new: Driver) -> Driver:
    """Run GLUT on ``new`` from now on (the open windows, if any, are handed over to it)."""
    global _active
    previous, _active = _active, new
    if previous is not None and previous is not new:
        for window in session.STATE.windows.values():
            previous.window_destroyed(window)
        previous.stop()
    if session.STATE.initialized:
        new.start()
        for window in events.windows_in_order():
            new.window_created(window)
    return new


def run_headless(frames: int | None = None, on_frame: FrameCallback | None = None,
                 **options: Any) -> HeadlessDriver:
    """Install a :class:`HeadlessDriver` with a frame budget; returns it.

    The next glutMainLoop runs reshape, then display (and idle/timer callbacks in between) and
    returns once ``frames`` frames are finished, calling ``on_frame(frame)`` for each (a
    :class:`Frame`: ``frame.context.raster`` holds the picture). ``options`` go to
    :class:`HeadlessDriver` (``on_budget="raise"`` to stop programs that run their own loop with
    glutMainLoopEvent, ``clock="real"``, ``screen=(w, h)``, ...). After the run,
    ``driver.frame_count`` and ``driver.stop_reason`` ("frames", "leave", "no windows", "idle" or
    "stalled") tell what happened.
    """
    headless = HeadlessDriver(frames, on_frame, **options)
    use_driver(headless)
    return headless


def reset() -> None:
    """End any GLUT session and forget the driver (for tests and repeated runs in one process)."""
    global _active
    if session.STATE.initialized or session.STATE.windows:
        deinitialize()
    if _active is not None:
        _active.stop()
    _active = None


# --- the loop -----------------------------------------------------------------------------------------

def _run_timers(now: float) -> None:
    """fghCheckTimers: every timer due at ``now``, earliest first (new ones due by then too)."""
    timers = session.STATE.timers
    while timers and timers[0].due <= now:
        timer = timers.pop(0)
        timer.callback(timer.value)


def glutMainLoopEvent() -> None:
    """One pass of freeglut's loop: platform events, due timers, each window's work, then the
    destruction of windows glutDestroyWindow scheduled."""
    session.require_init("glutMainLoopEvent")
    active = driver()
    active.poll()
    for window in events.windows_in_order():
        while window.events and not window.destroyed:
            events.handle_event(window, window.events.popleft())
    if session.STATE.timers:
        _run_timers(active.now())
    for window in events.windows_in_order():
        if window.work and not window.destroyed:
            events.process_work(window)
    close_destroyed_windows()


def _next_timer(active: Driver) -> float | None:
    timers = session.STATE.timers
    if not timers:
        return None
    return max(timers[0].due - active.now(), 0.0)


def glutMainLoop() -> None:
    """freeglut's glutMainLoop on the active driver (see the module docstring for how it ends)."""
    session.require_init("glutMainLoop")
    if not session.STATE.windows:
        raise GLUTError(" ERROR:  glutMainLoop called with no windows created.")
    active = driver()
    if active.finished:
        return
    active.stop_reason = None
    session.STATE.running = True
    idle_passes = 0
    reason = None
    while reason is None:
        before = active.frame_count
        glutMainLoopEvent()
        idled = False
        if active.finished:
            reason = "frames"
        elif not session.STATE.running:
            reason = "leave"
        elif not any(w.parent is None for w in session.STATE.windows.values()):
            reason = "no windows"
        elif session.STATE.idle is not None:
            session.STATE.idle()
            idled = True
            if active.finished:
                reason = "frames"
        elif not events.pending_work() and not active.wait(_next_timer(active)):
            reason = "idle"
        drew = active.frame_count > before
        active.after_pass(drew, idled)
        idle_passes = 0 if drew else idle_passes + 1
        if reason is None and active.stalled(idle_passes):
            reason = "stalled"
    session.STATE.running = False
    active.stop_reason = reason
    if reason in ("frames", "idle", "stalled"):
        return          # the driver stopped the program: keep the session for inspection
    action = session.STATE.action_on_window_close
    deinitialize()
    if action == glut.GLUT_ACTION_EXIT:
        raise SystemExit(0)


def glutLeaveMainLoop() -> None:
    """End glutMainLoop after the current pass (and, with GLUT_ACTION_EXIT, the program)."""
    session.require_init("glutLeaveMainLoop")
    session.STATE.running = False


def glutCheckLoop() -> None:
    """GLUT for Mac's single pass, as glutMainLoopEvent."""
    glutMainLoopEvent()


__all__ = [name for name in dir() if name.startswith("glut")]

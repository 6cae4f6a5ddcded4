"""``python -m fixedgl run PROGRAM.py``: run an unmodified legacy PyOpenGL program on fixedgl.

``OpenGL.GL``, ``OpenGL.GLU`` and ``OpenGL.GLUT`` resolve to fixedgl (star imports included).
Headless by default: the program's own window size, reshape then display, and the frame finished
by its N-th ``glutSwapBuffers`` / ``glFlush`` is written to a PNG; then the program is stopped.
"""

from __future__ import annotations

import os
import runpy
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from fixedgl import frames, pyopengl_hook
from fixedgl.context import Context
from fixedgl.glut.session import finishes_frame
from fixedgl.pyopengl.error import NullFunctionError


class StopProgram(BaseException):  # noqa: N818 - a stop signal, like SystemExit
    """Raised from the frame hook to stop the program once its frames are captured.

    A BaseException, so a program's own ``except Exception`` does not swallow it.
    """


@dataclass
class RunResult:
    status: int
    frames: int
    message: str = ""
    written: list[Path] = field(default_factory=list)


def _save(ctx: Context, out: str) -> None:
    from PIL import Image

    import fixedgl

    Image.fromarray(fixedgl.image(ctx)).save(out)


def _missing_name(error: BaseException) -> str | None:
    """The GL/GLU/GLUT name behind a NameError, AttributeError or NullFunctionError, if it is one."""
    name = getattr(error, "name", None)
    if isinstance(name, str) and name.startswith(("gl", "GL", "glu", "GLU", "glut", "GLUT")):
        return name
    return None


def run_program(program: str, args: list[str], out: str | None = None, frame_count: int = 1,
                window: bool = False) -> RunResult:
    """Run ``program`` with ``args``; write its ``frame_count``-th frame to ``out`` (PNG)."""
    path = Path(program)
    if not path.is_file():
        return RunResult(2, 0, f"fixedgl run: no such program: {program}")
    captured: list[int] = []
    result = RunResult(0, 0)

    def on_frame(ctx: Context, how: str) -> None:
        if not finishes_frame(ctx, how):  # glFlush before glutSwapBuffers is not a frame
            return
        captured.append(1)
        if len(captured) >= frame_count and not window:
            if out:
                _save(ctx, out)
                result.written.append(Path(out))
            raise StopProgram

    if window:
        os.environ["FIXEDGL_GLUT_DRIVER"] = "window"
    saved_argv, saved_path = sys.argv, list(sys.path)
    sys.argv = [str(path), *args]
    sys.path.insert(0, str(path.resolve().parent))
    pyopengl_hook.install()
    frames.add_listener(on_frame)
    try:
        runpy.run_path(str(path), run_name="__main__")
    except StopProgram:
        pass
    except SystemExit as exit_request:
        code = exit_request.code
        if code not in (None, 0) and not captured:
            return RunResult(code if isinstance(code, int) else 1, 0,
                             f"{path.name} exited with status {code} before drawing a frame")
    except (NameError, AttributeError, NullFunctionError) as error:
        name = _missing_name(error)
        if name is None:
            return RunResult(1, len(captured), _traceback(path, error))
        return RunResult(3, len(captured), f"{path.name} calls {name}, which fixedgl does not provide yet")
    except Exception as error:  # noqa: BLE001 - any failure of the program is reported, not raised
        return RunResult(1, len(captured), _traceback(path, error))
    finally:
        frames.remove_listener(on_frame)
        pyopengl_hook.uninstall()
        sys.argv, sys.path[:] = saved_argv, saved_path
    result.frames = len(captured)
    if not captured:
        return RunResult(4, 0, f"{path.name} finished without drawing a frame "
                               "(no glutSwapBuffers, glFlush or glFinish)")
    if out and not result.written:
        from fixedgl.context import current_context

        _save(current_context(), out)
        result.written.append(Path(out))
    return result


def _traceback(path: Path, error: BaseException) -> str:
    text = "".join(traceback.format_exception(type(error), error, error.__traceback__))
    return f"{text}\n{path.name} raised {type(error).__name__}: {error}"


def split_options(words: list[str]) -> tuple[list[str], str | None, int, bool]:
    """The program's own arguments, and fixedgl's --out FILE, --frames N, --window among them."""
    program_args: list[str] = []
    out, frame_count, window = None, 1, False
    it = iter(words)
    for word in it:
        if word == "--out":
            out = next(it, None)
        elif word.startswith("--out="):
            out = word.split("=", 1)[1]
        elif word == "--frames":
            frame_count = int(next(it, "1"))
        elif word.startswith("--frames="):
            frame_count = int(word.split("=", 1)[1])
        elif word == "--window":
            window = True
        else:
            program_args.append(word)
    return program_args, out, max(frame_count, 1), window

"""Frame times of animated GLUT programs: fixedgl (headless) against real Mesa + freeglut (Xvfb).

    python benchmarks/bench_frames.py [--frames N] [--skip K] [PROGRAM.py ...]

runs each program (default: the ones in ``benchmarks/frames/``) unmodified on both sides, one
after the other, and prints the median milliseconds per frame over frames K+1..N (the first K
warm up: kernels compile or load, display lists are built) and their ratio. Mesa's time per
frame is taken at each ``glutSwapBuffers`` after a ``glFinish``, so llvmpipe has finished
drawing; it includes presenting the frame to Xvfb, which fixedgl (headless) does not do.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
PROGRAMS = sorted((HERE / "frames").glob("*.py"))


def _mesa_child(program: str, frames: int) -> None:
    """Run ``program`` on real PyOpenGL + Mesa; print the swap times after ``frames`` frames."""
    from OpenGL import GL, GLUT

    stamps: list[float] = []
    real_swap = GLUT.glutSwapBuffers

    def swap() -> None:
        GL.glFinish()
        stamps.append(time.perf_counter())
        real_swap()
        if len(stamps) >= frames:
            print(json.dumps(stamps), flush=True)
            os._exit(0)

    GLUT.glutSwapBuffers = swap
    sys.argv = [program]
    import runpy

    runpy.run_path(program, run_name="__main__")


def _fixedgl_child(program: str, frames: int) -> None:
    from fixedgl import frames as frame_events
    from fixedgl.runner import run_program

    stamps: list[float] = []
    frame_events.add_listener(lambda ctx, how: stamps.append(time.perf_counter()))
    result = run_program(program, [], frame_count=frames)
    if result.status != 0:
        raise SystemExit(result.message)
    print(json.dumps(stamps[:frames]), flush=True)


def _per_frame(command: list[str], skip: int) -> float:
    done = subprocess.run(command, capture_output=True, text=True, timeout=900, cwd=ROOT)
    lines = [line for line in done.stdout.splitlines() if line.startswith("[")]
    if not lines:
        raise RuntimeError(f"{' '.join(command)} failed:\n{done.stderr[-2000:]}")
    stamps = json.loads(lines[-1])
    return 1000 * statistics.median(b - a for a, b in zip(stamps[skip:], stamps[skip + 1:]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("programs", nargs="*", type=Path, default=PROGRAMS)
    parser.add_argument("--frames", type=int, default=25)
    parser.add_argument("--skip", type=int, default=5)
    parser.add_argument("--mesa-child", help=argparse.SUPPRESS)
    parser.add_argument("--fixedgl-child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.mesa_child:
        return _mesa_child(args.mesa_child, args.frames)
    if args.fixedgl_child:
        return _fixedgl_child(args.fixedgl_child, args.frames)
    me = [sys.executable, str(Path(__file__).resolve()), "--frames", str(args.frames)]
    print("| program | Mesa llvmpipe ms/frame | fixedgl ms/frame | fixedgl / Mesa speed |")
    print("|---|---:|---:|---:|")
    for program in args.programs:
        xvfb = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24"]
        mesa = _per_frame([*xvfb, *me, "--mesa-child", str(program)], args.skip)
        ours = _per_frame([*me, "--fixedgl-child", str(program)], args.skip)
        print(f"| {program.stem} | {mesa:.1f} | {ours:.1f} | {mesa / ours:.2f}x |", flush=True)


if __name__ == "__main__":
    main()

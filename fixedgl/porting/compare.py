"""``python -m fixedgl compare PROGRAM.py``: one legacy program's frame on fixedgl against real Mesa.

The program runs unmodified twice: on fixedgl, headless, as ``python -m fixedgl run`` runs it,
and on real PyOpenGL + Mesa + freeglut under Xvfb (:mod:`fixedgl.porting.mesa_frame`). Both
N-th frames, the difference and a side-by-side picture are written to the output directory and
the statistics of :mod:`fixedgl.porting.frame_diff` printed. ``--calls`` also lists the GL/GLU/GLUT
calls the program made on Mesa that fixedgl does not provide, with their counts.

Exit status: 0 the frames match; 1 they differ; 2 the comparison cannot run (no such program,
no Xvfb, no Mesa/PyOpenGL/freeglut); 3 a side failed (the program raised, called a name fixedgl
lacks, drew no frame, or timed out).
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fixedgl.porting import frame_diff, namespaces

MESA_FRAME = Path(__file__).with_name("mesa_frame.py")
TIMEOUT = 120.0  # seconds for the Mesa side
SHORT_WAIT = 10.0  # seconds for the Mesa side when fixedgl already ran out of frames
STOP_GRACE = 10.0  # seconds for the Mesa side to report once asked to stop
MATCH, MISMATCH, CANNOT_RUN, SIDE_FAILED = 0, 1, 2, 3


@dataclass
class MesaRun:
    """How the Mesa side went: ``status`` is mesa_frame's ("frame", "no frame", "raised", "exited",
    "environment") or "timeout"; ``calls`` counts calls by PyOpenGL module and name (``--calls``)."""

    status: str
    reason: str = ""
    frames: int = 0
    calls: dict[str, dict[str, int]] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == "frame"


class MesaMissing(RuntimeError):
    """The Mesa side cannot run here (no xvfb-run)."""


class MesaProcess:
    """The Mesa side running: mesa_frame.py under xvfb-run, in a scratch directory for its report.

    mesa_frame.py stops itself after ``timeout`` seconds, or at once when asked (:meth:`stop`),
    and reports what it counted; killing its process group is the last resort.
    """

    def __init__(self, program: Path, out: Path, frames: int = 1, args: list[str] | None = None,
                 calls: bool = False, timeout: float = TIMEOUT) -> None:
        if shutil.which("xvfb-run") is None:
            raise MesaMissing("xvfb-run not found: the Mesa side runs under Xvfb (apt-get install -y xvfb)")
        self._scratch = tempfile.TemporaryDirectory(prefix="fixedgl-mesa-")
        scratch = Path(self._scratch.name)
        self.report, self.stop_file = scratch / "report.json", scratch / "stop"
        self.timeout = timeout
        command = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", sys.executable, str(MESA_FRAME),
                   "--frames", str(frames), "--report", str(self.report), "--stop-file", str(self.stop_file),
                   "--timeout", str(timeout), *(["--calls"] if calls else []), str(program), str(out),
                   *(args or [])]
        env = {key: value for key, value in os.environ.items() if key != "PYOPENGL_PLATFORM"}  # GLX on Xvfb
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                        env=env, start_new_session=True)  # its own group: Xvfb goes too

    def stop(self) -> None:
        """Ask the Mesa side to stop now and report (its frame will not come)."""
        self.stop_file.touch()

    def finish(self, wait: float | None = None) -> MesaRun:
        """Wait for the Mesa side (at most ``wait`` seconds before asking it to stop) and read its report."""
        try:
            try:
                _, stderr = self.process.communicate(timeout=self.timeout if wait is None else wait)
            except subprocess.TimeoutExpired:
                self.stop()
                try:
                    _, stderr = self.process.communicate(timeout=STOP_GRACE)
                except subprocess.TimeoutExpired:
                    os.killpg(self.process.pid, signal.SIGKILL)
                    self.process.communicate()
                    return MesaRun("timeout", "the Mesa side did not stop when asked")
            if not self.report.is_file():
                tail = "\n".join(stderr.strip().splitlines()[-15:])
                return MesaRun("raised", f"the Mesa side ended with status {self.process.returncode} and "
                                         f"no report:\n{tail}")
            data = json.loads(self.report.read_text())
            return MesaRun(data["status"], data.get("reason", ""), data.get("frames", 0),
                           data.get("calls", {}))
        finally:
            self._scratch.cleanup()


def mesa_frame(program: Path, out: Path, frames: int = 1, args: list[str] | None = None,
               calls: bool = False, timeout: float = TIMEOUT) -> MesaRun:
    """Run ``program`` on real Mesa + freeglut under Xvfb; its ``frames``-th frame goes to ``out`` (PNG).

    Raises MesaMissing when Xvfb is not installed; any other failure is in the returned MesaRun.
    """
    return MesaProcess(Path(program), Path(out), frames, args, calls, timeout).finish()


def _load(path: Path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"))


def _save(path: Path, pixels: np.ndarray) -> None:
    from PIL import Image

    Image.fromarray(pixels).save(path)


def write_comparison(mesa: np.ndarray, ours: np.ndarray, out: Path) -> frame_diff.FrameComparison:
    """The statistics of two frames of one size; diff.png and side_by_side.png written into ``out``."""
    comparison = frame_diff.compare_frames(mesa, ours)
    _save(out / "diff.png", frame_diff.diff_image(mesa, ours))
    _save(out / "side_by_side.png", frame_diff.side_by_side(mesa, ours))
    (out / "stats.json").write_text(json.dumps({
        "match": comparison.match, "within_share": comparison.within_share, "drawn": comparison.drawn,
        "mean": comparison.mean, "max": comparison.maximum, "differing": comparison.differing,
        "bounding_box": comparison.bounding_box, "background": comparison.background}, indent=1))
    return comparison


def _report_calls(mesa: MesaRun, out: Path) -> None:
    """Print the program's calls on Mesa that fixedgl lacks (count, PyOpenGL module, name); write
    every call to ``out``/calls.json as {module: {name: [count, provided by fixedgl]}}."""
    counts = mesa.calls
    if not any(counts.values()):
        print("calls: none counted on Mesa" + ("" if mesa.ok else " (the Mesa side did not run the program)"))
        return
    lacking = namespaces.missing(counts)
    (out / "calls.json").write_text(json.dumps(
        {module: {name: [count, name not in lacking[module]] for name, count in sorted(names.items())}
         for module, names in sorted(counts.items())}, indent=1))
    distinct = sum(len(names) for names in counts.values())
    total = sum(sum(names.values()) for names in counts.values())
    print(f"calls on Mesa up to the frame: {total:,} to {distinct} GL/GLU/GLUT functions")
    rows = sorted(((counts[module][name], module, name) for module, names in lacking.items()
                   for name in names), key=lambda row: (-row[0], *row[1:]))
    if not rows:
        print("fixedgl provides every one of them")
        return
    print(f"fixedgl does not provide {len(rows)} of them (calls, module, name):")
    count_width, module_width = len(f"{rows[0][0]:,}"), max(len(row[1]) for row in rows)
    for count, module, name in rows:
        print(f"  {count:>{count_width},}  {module:<{module_width}}  {name}")


def compare_program(program: str, args: list[str], out: str | None = None, frames: int = 1,
                    calls: bool = False, timeout: float = TIMEOUT) -> int:
    """Run ``program`` on both sides, write the frames and their comparison into ``out``, print
    the statistics; the exit status of the module docstring."""
    from fixedgl.runner import run_program

    path = Path(program)
    if not path.is_file():
        print(f"fixedgl compare: no such program: {program}", file=sys.stderr)
        return CANNOT_RUN
    directory = Path(out) if out else Path(f"fixedgl-compare-{path.stem}")
    directory.mkdir(parents=True, exist_ok=True)
    mesa_png, ours_png = directory / "mesa.png", directory / "fixedgl.png"
    for stale in ("mesa.png", "fixedgl.png", "diff.png", "side_by_side.png", "stats.json", "calls.json"):
        (directory / stale).unlink(missing_ok=True)
    try:
        mesa_process = MesaProcess(path, mesa_png, frames, args, calls, timeout)
    except MesaMissing as error:
        print(f"fixedgl compare: {error}", file=sys.stderr)
        return CANNOT_RUN
    try:
        ours = run_program(str(path), args, out=str(ours_png), frame_count=frames)  # meanwhile
    except BaseException:  # an interrupt: the Mesa side is not left behind
        mesa_process.finish(wait=0)
        raise
    # A program that ended short of the frame on fixedgl most likely waits for events on freeglut.
    mesa = mesa_process.finish(wait=SHORT_WAIT if ours.frames < frames else None)
    print(f"{path.name}, frame {frames}: Mesa + freeglut (Xvfb) against fixedgl; files in {directory}")
    if calls:
        _report_calls(mesa, directory)
    failures = []
    if not mesa.ok:
        failures.append(f"Mesa side failed ({mesa.status}): {mesa.reason}")
    if ours.status != 0 or not ours_png.is_file():
        hint = " (--calls lists every call fixedgl lacks)" if ours.status == 3 and not calls else ""
        failures.append(f"fixedgl side failed: {ours.message or 'no frame written'}{hint}")
    elif ours.frames < frames:  # fixedgl run then writes the last frame there was: not the one asked for
        failures.append(f"fixedgl side failed: {path.name} ended after {ours.frames} of {frames} frames")
    if failures:
        for failure in failures:
            print(failure, file=sys.stderr)
        return CANNOT_RUN if mesa.status == "environment" else SIDE_FAILED
    mesa_pixels, our_pixels = _load(mesa_png), _load(ours_png)
    if mesa_pixels.shape != our_pixels.shape:
        print(f"frames MISMATCH: sizes differ: Mesa {mesa_pixels.shape[1]}x{mesa_pixels.shape[0]}, "
              f"fixedgl {our_pixels.shape[1]}x{our_pixels.shape[0]}")
        return MISMATCH
    comparison = write_comparison(mesa_pixels, our_pixels, directory)
    for line in comparison.summary():
        print(line)
    print(f"wrote {mesa_png}, {ours_png}, {directory / 'diff.png'} ({frame_diff.DIFF_SCALE}x the "
          f"difference), {directory / 'side_by_side.png'} (Mesa | fixedgl | diff), "
          f"{directory / 'stats.json'}")
    return MATCH if comparison.match else MISMATCH


def split_options(words: list[str]) -> tuple[list[str], str | None, int, bool, float]:
    """The program's own arguments, and compare's --out DIR, --frames N, --calls, --timeout S among them."""
    from fixedgl.runner import split_options as split_run_options

    calls, timeout, rest = False, TIMEOUT, []
    it = iter(words)
    for word in it:
        if word == "--calls":
            calls = True
        elif word == "--timeout" or word.startswith("--timeout="):
            timeout = float(word.split("=", 1)[1] if "=" in word else next(it, str(TIMEOUT)))
        else:
            rest.append(word)
    program_args, out, frames, window = split_run_options(rest)
    if window:
        raise ValueError("--window is an option of fixedgl run; compare runs headless")
    return program_args, out, frames, calls, timeout

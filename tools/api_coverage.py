"""Count the GL 1.0-1.5, GLU and GLUT entry points fixedgl provides, from PyOpenGL's own name lists.

    python tools/api_coverage.py [--markdown] [--no-missing]

The names are PyOpenGL's: ``OpenGL.raw.GL.VERSION.GL_1_0`` ... ``GL_1_5`` (a version's module
repeats the earlier versions' names, GL_1_1 all of 1.0's: each name is counted once, in the first
version that lists it), the GL 1.2 imaging subset last (``OpenGL.raw.GL.ARB.imaging``, optional
in 1.2; its glBlendColor and glBlendEquation became core in 1.4), ``OpenGL.raw.GLU`` and ``OpenGL.raw.GLUT``
(freeglut's additions included). Whether fixedgl provides a name is asked of fixedgl
(:func:`fixedgl.porting.namespaces.provided`). Prints a table (Markdown with ``--markdown``, for the
README) and the names still missing.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fixedgl.porting.mesa_frame import library_of  # noqa: E402
from fixedgl.porting.namespaces import provided  # noqa: E402

# (row label, library, PyOpenGL module listing its names), in the order names are attributed.
GROUPS = (
    ("GL 1.0", "GL", "OpenGL.raw.GL.VERSION.GL_1_0"),
    ("GL 1.1", "GL", "OpenGL.raw.GL.VERSION.GL_1_1"),
    ("GL 1.2", "GL", "OpenGL.raw.GL.VERSION.GL_1_2"),
    ("GL 1.3", "GL", "OpenGL.raw.GL.VERSION.GL_1_3"),
    ("GL 1.4", "GL", "OpenGL.raw.GL.VERSION.GL_1_4"),
    ("GL 1.5", "GL", "OpenGL.raw.GL.VERSION.GL_1_5"),
    ("GL 1.2 imaging", "GL", "OpenGL.raw.GL.ARB.imaging"),
    ("GLU", "GLU", "OpenGL.raw.GLU"),
    ("GLUT", "GLUT", "OpenGL.raw.GLUT"),
)
OPTIONAL = {"GL 1.2 imaging"}  # left out of the GL total


@dataclass(frozen=True)
class Row:
    label: str
    library: str
    names: tuple[str, ...]  # the names this row introduces, sorted
    missing: tuple[str, ...]  # of those, the ones fixedgl does not provide

    @property
    def total(self) -> int:
        return len(self.names)

    @property
    def provided(self) -> int:
        return self.total - len(self.missing)

    @property
    def share(self) -> float:
        return self.provided / self.total if self.total else 1.0


def entry_points(module: ModuleType, library: str) -> list[str]:
    """The functions of ``library`` a PyOpenGL module lists (its constants and helpers left out)."""
    return [name for name in dir(module)
            if library_of(name) == library and callable(getattr(module, name, None))]


def coverage(groups: Iterable[tuple[str, str, Iterable[str]]],
             provides: Callable[[str, str], bool]) -> list[Row]:
    """One Row per (label, library, names) group; a name already counted for its library in an
    earlier group is left out; ``provides(library, name)`` says whether fixedgl has it."""
    seen: dict[str, set[str]] = {}
    rows = []
    for label, library, names in groups:
        counted = seen.setdefault(library, set())
        new = sorted(set(names) - counted)
        counted.update(new)
        rows.append(Row(label, library, tuple(new), tuple(n for n in new if not provides(library, n))))
    return rows


def _pyopengl_groups() -> list[tuple[str, str, list[str]]]:
    groups = []
    for label, library, module_name in GROUPS:
        try:
            module = importlib.import_module(module_name)
        except ImportError:  # an older PyOpenGL without this list: the later lists still have the names
            continue
        groups.append((label, library, entry_points(module, library)))
    return groups


def table(rows: list[Row], markdown: bool) -> str:
    header = ("API", "PyOpenGL entry points", "fixedgl provides", "missing", "share")
    body = [(row.label, str(row.total), str(row.provided), str(len(row.missing)), f"{row.share:.0%}")
            for row in rows]
    gl = [row for row in rows if row.library == "GL" and row.label not in OPTIONAL]
    if gl:
        total, have = sum(row.total for row in gl), sum(row.provided for row in gl)
        body.insert(len(gl), ("GL 1.0-1.5 total", str(total), str(have), str(total - have),
                              f"{have / total:.0%}" if total else "100%"))
    if markdown:
        lines = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] + ["---:"] * 4) + "|"]
        return "\n".join(lines + ["| " + " | ".join(cells) + " |" for cells in body])
    widths = [max(len(cells[i]) for cells in (header, *body)) for i in range(len(header))]
    return "\n".join("  ".join(cell.ljust(w) if i == 0 else cell.rjust(w)
                               for i, (cell, w) in enumerate(zip(cells, widths)))
                     for cells in (header, *body))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--markdown", action="store_true", help="print the table as Markdown")
    parser.add_argument("--no-missing", action="store_true", help="leave out the list of missing names")
    args = parser.parse_args(argv)
    groups = _pyopengl_groups()
    import OpenGL

    names: dict[str, set[str]] = {}
    for _, library, group in groups:
        names.setdefault(f"OpenGL.{library}", set()).update(group)
    have = provided(names)
    rows = coverage(groups, lambda library, name: name in have[f"OpenGL.{library}"])
    print(f"fixedgl against PyOpenGL {OpenGL.__version__}'s name lists (each name counted once, in the "
          "first version listing it)\n")
    print(table(rows, args.markdown))
    if not args.no_missing:
        for row in rows:
            if row.missing:
                print(f"\n{row.label}: missing {len(row.missing)}: {', '.join(row.missing)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

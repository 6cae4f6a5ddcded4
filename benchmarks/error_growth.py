"""Error-growth figures and the measured tables of docs/stability.md.

    python benchmarks/error_growth.py [--no-mesa] [--docs DIR]

For fixedgl at both precisions, and for Mesa 22.3 through the compat harness (OSMesa feedback,
``compat_tests.stability_scenes``) unless ``--no-mesa`` or OSMesa is missing: the error against
the float64 equations as the world offset, the exponent and the normal's length grow
(``fixedgl.stability.growth``), written as PNG plots (``stability-*.png``) and tables; and each
degenerate case of the catalogue with fixedgl's, Mesa's and the equations' values. The tables
replace the text between ``<!-- generated: NAME -->`` and ``<!-- end: NAME -->`` in
``DIR/stability.md`` (default: docs/). ``python -m fixedgl stability`` prints fixedgl's part.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fixedgl.bench.plot import PALETTE, Series, line_plot  # noqa: E402
from fixedgl.stability.catalogue import CASES, DRIFT_CALLS, FACING_HEIGHTS, facing_case  # noqa: E402
from fixedgl.stability.equations import clamped, equations, window_area  # noqa: E402
from fixedgl.stability.growth import Errors, Sweep, fixedgl_errors, markdown_table, scene_error, sweeps  # noqa: E402
from fixedgl.stability.measure import feedback_with_fixedgl, light_with_fixedgl, parse_feedback, point_colors  # noqa: E402
from fixedgl.stability.scene import Scene, compose  # noqa: E402

MESA = "Mesa 22.3"
IMPLEMENTATIONS = ("fixedgl float32", "fixedgl float64", MESA)
PLOT_FLOOR = 1e-17  # errors of exactly 0 are drawn here on the log axis
PLOTS = {"world offset": "stability-offset.png", "exponent": "stability-exponent.png",
         "normal length": "stability-normal-length.png"}


def run_mesa_scenes() -> dict[str, Any] | None:
    """Every stability scene's outcome on Mesa, by scene name; None without OSMesa."""
    from compat_tests.mesa import SCENES, MesaUnavailable, run_on_mesa
    from compat_tests.stability_scenes import SCENE_NAMES, SWEEP_SCENE_NAMES

    names = [*SCENE_NAMES.values(), *SWEEP_SCENE_NAMES.values()]
    try:
        run = run_on_mesa([SCENES[name] for name in names], timeout=600.0)
    except MesaUnavailable as exc:
        print(f"Mesa is not available, fixedgl only: {exc}".splitlines()[0], file=sys.stderr)
        return None
    print(f"Mesa: {run.info.get('renderer')}, {run.info.get('version')}")
    return {name: outcome.value for name, outcome in run.outcomes.items()}


def _mesa_points(values: dict[str, Any], scene_name: str, s: Scene) -> np.ndarray:
    return point_colors(parse_feedback(values[scene_name]["feedback"]["stream"]), len(s.vertices))


def sweep_errors(sweep: Sweep, mesa: dict[str, Any] | None) -> Errors:
    errors = fixedgl_errors(sweep)
    if mesa is not None:
        from compat_tests.stability_scenes import SWEEP_SCENE_NAMES

        for series, points in sweep.series.items():
            names = [SWEEP_SCENE_NAMES[(sweep.name, series, k)] for k in range(len(points))]
            errors[series][MESA] = [scene_error(s, _mesa_points(mesa, name, s))
                                    for name, (_, s) in zip(names, points)]
    return errors


def plot_sweep(sweep: Sweep, errors: Errors, path: Path) -> None:
    series = []  # a color per implementation, solid or dashed per series
    for k, (name, by_impl) in enumerate(errors.items()):
        xs = [x for x, _ in sweep.series[name]]
        series += [Series(f"{name}: {impl}", xs, by_impl[impl], dashed=k % 2 == 1, color=PALETTE[i])
                   for i, impl in enumerate(IMPLEMENTATIONS) if impl in by_impl]
    line_plot(str(path), f"Error against the float64 equations, by {sweep.name}", sweep.axis,
              "largest RGB error (log)", series, log_x=sweep.log_x, log_y=True, y_floor=PLOT_FLOOR,
              legend_y=1e-11)


def _rgb(color: np.ndarray) -> str:
    return "(" + ", ".join("NaN" if math.isnan(v) else f"{v:.5g}" for v in color[:3]) + ")"


def catalogue_table(mesa: dict[str, Any] | None) -> str:
    """One row per vertex of each degenerate points case: fixedgl, Mesa, the equations."""
    from compat_tests.stability_scenes import MESA_DIVERGENCES, SCENE_NAMES

    lines = ["| case | vertex | fixedgl (float32) | float32 - float64 | Mesa 22.3 | float64 equations |",
             "|---|---|---|---|---|---|"]
    for name, s in CASES.items():
        if s.primitive != "points" or name.startswith(("far world", "drift")):
            continue
        fixed = light_with_fixedgl(s)
        reference = clamped(equations(s))
        on_mesa = _mesa_points(mesa, SCENE_NAMES[name], s) if mesa is not None else None
        for k, label in enumerate(s.labels):
            precisions = np.abs(fixed["float32"][k, :3] - fixed["float64"][k, :3]).max()
            divergence = MESA_DIVERGENCES.get((name, label))
            mesa_cell = "—" if on_mesa is None else _rgb(on_mesa[k]) + (" **≠**" if divergence else "")
            lines.append(f"| {name if k == 0 else ''} | {label} | {_rgb(fixed['float32'][k])} | "
                         f"{precisions:.1e} | {mesa_cell} | {_rgb(reference[k])} |")
    return "\n".join(lines)


def _matrix_row(name: str, m: np.ndarray, exact: np.ndarray, color_error: str) -> str:
    orthogonality = np.abs(m[:3, :3] @ m[:3, :3].T - np.eye(3)).max()
    return f"| {name} | {np.abs(m - exact).max():.2g} | {orthogonality:.2g} | {color_error} |"


def drift_table(mesa: dict[str, Any] | None) -> str:
    """The modelview after 1e5 glRotatef calls against the one exact rotation, and the colors."""
    from compat_tests.stability_scenes import SCENE_NAMES

    s = CASES["drift after 1e5 glRotatef"]
    exact, fixed = compose(s.draw_ops), light_with_fixedgl(s)
    rows = ["| 1e5 x glRotatef(0.0123, 1, 2, 3) | matrix vs the exact rotation | max abs(M M^T - I) "
            "| color error |", "|---|---|---|---|",
            _matrix_row("fixedgl", _fixedgl_drift_matrix(s), exact,
                        f"{scene_error(s, fixed['float32']):.2g} (float32), "
                        f"{scene_error(s, fixed['float64']):.2g} (float64)")]
    if mesa is not None:
        value = mesa[SCENE_NAMES[s.name]]
        rows.append(_matrix_row(MESA, np.array(value["modelview"]).reshape(4, 4).T, exact,
                                f"{scene_error(s, _mesa_points(mesa, SCENE_NAMES[s.name], s)):.2g}"))
    return "\n".join(rows)


def facing_table(mesa: dict[str, Any] | None) -> str:
    """Per sliver, the face chosen by the exact area, fixedgl and Mesa (plain and rotated)."""
    from compat_tests.stability_scenes import SCENE_NAMES

    columns: dict[str, list[str]] = {}
    for rotated in (False, True):
        s = facing_case(rotated)
        suffix = ", rotated" if rotated else ""
        columns["exact (float64 area)" + suffix] = ["front" if a >= 0 else "back" for a in window_area(s)]
        columns["fixedgl" + suffix] = [_face(r.color) for r in feedback_with_fixedgl(s)]
        if mesa is not None:
            stream = mesa[SCENE_NAMES[s.name]]["feedback"]["stream"]
            columns[MESA + suffix] = [_face(r.color) for r in parse_feedback(stream)]
    names = [n for n in columns if not n.startswith("exact (float64 area), rotated")]
    exact = columns["exact (float64 area)"]
    lines = ["| sliver height e | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    for k, e in enumerate(FACING_HEIGHTS):
        cells = [columns[n][k] + ("" if columns[n][k] == exact[k] else " (wrong)") for n in names]
        lines.append(f"| {e:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _face(color: np.ndarray) -> str:
    return "front" if color[0, 0] == 1.0 else "back"


def _fixedgl_drift_matrix(s: Scene) -> np.ndarray:
    import fixedgl
    import fixedgl.GL as gl

    previous = fixedgl.current_context()
    fixedgl.make_current(fixedgl.Context())
    try:
        (_, count, (_, angle, x, y, z)), = s.draw_ops
        assert count == DRIFT_CALLS
        for _ in range(count):
            gl.glRotatef(angle, x, y, z)
        return np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).reshape(4, 4).T
    finally:
        fixedgl.make_current(None if previous is fixedgl.default_context() else previous)


def replace_generated(text: str, name: str, content: str) -> str:
    begin, end = f"<!-- generated: {name} -->", f"<!-- end: {name} -->"
    pattern = re.compile(f"({re.escape(begin)}\n).*?({re.escape(end)})", re.S)
    if not pattern.search(text):
        raise ValueError(f"stability.md has no '{begin}' ... '{end}' block")
    return pattern.sub(lambda m: m.group(1) + content + "\n" + m.group(2), text)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--no-mesa", action="store_true", help="fixedgl only (no OSMesa subprocess)")
    parser.add_argument("--docs", type=Path, default=ROOT / "docs",
                        help="where stability.md and the plots go (default: docs/)")
    args = parser.parse_args(argv)
    mesa = None if args.no_mesa else run_mesa_scenes()
    document = args.docs / "stability.md"
    text = document.read_text()
    for sweep in sweeps():
        errors = sweep_errors(sweep, mesa)
        table = markdown_table(sweep, errors, IMPLEMENTATIONS)
        print(f"\nError against {sweep.name}\n{table}")
        plot_sweep(sweep, errors, args.docs / PLOTS[sweep.name])
        text = replace_generated(text, sweep.name, table)
    for name, table in (("catalogue", catalogue_table(mesa)), ("drift", drift_table(mesa)),
                        ("facing", facing_table(mesa))):
        print(f"\n{table}")
        text = replace_generated(text, name, table)
    document.write_text(text)
    print(f"\nwrote {document} and {', '.join(PLOTS.values())} in {args.docs}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

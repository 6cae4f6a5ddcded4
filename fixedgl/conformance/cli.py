"""``python -m fixedgl conformance``: random lighting states through real Mesa and fixedgl, a table
of the per-vertex color differences per feature of the state.

Mesa runs in ``--jobs`` worker processes (each lights a consecutive chunk of the states, see
:mod:`fixedgl.conformance.mesa`), in batches of ``BATCH_PER_JOB * jobs`` states so that memory and
the workers' input stay bounded for 100k states. Exit status 1 when fewer than 99.9 % of the
compared vertex colors are within 2e-5 of Mesa at either precision.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

from fixedgl.conformance.compare import (
    MARGIN,
    PRECISIONS,
    TOLERANCE,
    Comparison,
    compare,
    concatenate,
    divergence_summary,
    feature_rows,
    format_table,
)
from fixedgl.conformance.mesa import MesaUnavailable, run_mesa
from fixedgl.conformance.states import random_state

BATCH_PER_JOB = 500
DIVERGENCE_SOURCES = {"A": "REFERENCE.md section 2, docs/divergences.md",
                      "B": "REFERENCE.md section 2, docs/divergences.md",
                      "C": "found by this harness: two-sided, exactly one face's shininess 0"}
REQUIRED_SHARE = 0.999
DEFAULT_SEED = 2236


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m fixedgl conformance", description=__doc__.split("\n\n")[0])
    p.add_argument("--states", type=int, default=500, help="random states to compare (default 500)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="Mesa worker processes")
    p.add_argument("--seed", type=int, default=DEFAULT_SEED)
    p.add_argument("--vertices", type=int, default=16, help="vertices per state (default 16)")
    p.add_argument("--markdown", metavar="FILE", help="also write the report as Markdown")
    p.add_argument("--route", choices=("osmesa", "egl", "auto"), default=None,
                   help="how to reach Mesa (default: FIXEDGL_MESA_ROUTE, else auto: OSMesa if installed)")
    return p


def report(comparison: Comparison, seed: int, elapsed: float, markdown: bool = False) -> str:
    output = comparison.mesa_output
    rows = feature_rows(comparison)
    divergences = {bug: divergence_summary(comparison, bug) for bug in ("A", "B", "C")}
    total = comparison.excluded.size
    excluded = int(comparison.excluded.sum())
    kinds = ", ".join(f"{k} {v}" for k, v in sorted(comparison.exclusion_kinds.items()))
    bold = "**" if markdown else ""
    lines = ["# Lit vertex colors: fixedgl against Mesa", "",
             f"Written by `python -m fixedgl conformance --states {len(comparison.states)} --seed {seed} "
             f"--markdown FILE`.", ""] if markdown else []
    lines += [
        f"{bold}fixedgl vs {output['version']}{bold} ({output['renderer']}, route {output['route']}): "
        f"{len(comparison.states)} random states (seed {seed}), {total} vertices, in {elapsed:.1f} s.",
        "",
        f"Error: the largest RGBA difference of a vertex's primary color; \"within\": share of compared "
        f"vertices within {TOLERANCE:g}. Excluded: {excluded} vertices within {MARGIN:g} of a discontinuity "
        f"({kinds}). Triangles (two-sided states and a few others) are compared with fixedgl's front or "
        f"back color by their winding in Mesa's window coordinates. Known Mesa bug A, B and C states are "
        f"compared with fixedgl float64 instead (below).",
        "",
        format_table(rows, markdown=markdown),
        "",
        *(f"Known divergence {bug} ({DIVERGENCE_SOURCES[bug]}): {d['states']} states, "
          f"{d['vertices']} vertices compared with fixedgl float64; Mesa departs by more than "
          f"{TOLERANCE:g} on "
          f"{d['mesa departs']} of them (worst {d['mesa worst']:.3g}); fixedgl float32 vs float64 worst "
          f"{d['float32 vs float64 worst']:.3g}." for bug, d in divergences.items()),
    ]
    return "\n".join(lines) + "\n"


def run(states: int, jobs: int, seed: int, vertices: int = 16, route: str | None = None) -> Comparison:
    """The :class:`~fixedgl.conformance.compare.Comparison` of ``states`` random states."""
    rng = np.random.default_rng(seed)
    batch = BATCH_PER_JOB * max(jobs, 1)
    parts = []
    for start in range(0, states, batch):
        chunk = [random_state(rng, vertices) for _ in range(min(batch, states - start))]
        parts.append(compare(chunk, run_mesa(chunk, workers=jobs, route=route)))
    return concatenate(parts)


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.states < 1 or args.jobs < 1:
        print("--states and --jobs must be at least 1", file=sys.stderr)
        return 2
    began = time.monotonic()
    try:
        comparison = run(args.states, args.jobs, args.seed, args.vertices, args.route)
    except MesaUnavailable as exc:
        print(f"Mesa is not usable here (apt-get install -y libosmesa6, or Mesa's EGL): {exc}",
              file=sys.stderr)
        return 2
    elapsed = time.monotonic() - began
    print(report(comparison, args.seed, elapsed), end="")
    if args.markdown:
        with open(args.markdown, "w", encoding="utf-8") as out:
            out.write(report(comparison, args.seed, elapsed, markdown=True))
        print(f"wrote {args.markdown}")
    mask = comparison.versus_mesa
    shares = [float(np.mean(comparison.error(p)[mask] <= TOLERANCE)) for p in PRECISIONS]
    return 0 if min(shares) >= REQUIRED_SHARE else 1


if __name__ == "__main__":
    sys.exit(main())

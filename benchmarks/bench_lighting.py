"""The lighting speed benchmark with its plots, written to docs/bench/.

    python benchmarks/bench_lighting.py [--vertices N] [--repeats R] [--docs DIR]

The same measurement as ``python -m fixedgl bench --plot DIR/lighting.png --markdown
DIR/results.md`` (see ``fixedgl/bench/run.py``): fixedgl float32 (fused kernels and numpy plan)
and float64 against Mesa llvmpipe and softpipe on the three scenes, and fixedgl's glDrawArrays
with GL_RASTERIZER_DISCARD against llvmpipe's (like for like), interleaved; then the vertex and
light sweeps. Writes DIR/results.md (the table, the warm-up, the sweeps) and
DIR/lighting-time-error.png, DIR/lighting-vertices.png, DIR/lighting-lights.png (DIR defaults to
docs/bench).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fixedgl.bench.run import run  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vertices", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--docs", type=Path, default=ROOT / "docs" / "bench")
    args = parser.parse_args(argv)
    args.docs.mkdir(parents=True, exist_ok=True)
    options = "" if (args.vertices, args.repeats) == (1_000_000, 7) else \
        f" --vertices {args.vertices} --repeats {args.repeats}"
    run(args.vertices, args.repeats, plot=str(args.docs / "lighting.png"),
        markdown_path=str(args.docs / "results.md"), command=f"python benchmarks/bench_lighting.py{options}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""``python -m fixedgl``: command-line entry points."""

from __future__ import annotations

import argparse
import sys

import numpy as np


def _lecture(args: argparse.Namespace) -> int:
    from fixedgl import demos

    demos.lecture_state()
    image = demos.render_sphere(args.size, args.precision)
    reference = demos.render_sphere(args.size, "float64")
    points, normals, _ = demos.sphere_pixels(args.size)
    print("Lecture scene: light (0,-10,0,1) amb .1 diff .9 spec 1; red material, white specular,")
    print("shininess 50, local viewer, one-sided. A unit sphere at (0,0,-3), lit per pixel.")
    bottom = int(np.argmin(points[:, 1]))
    import fixedgl

    lit = fixedgl.light(points[[bottom]], normals[[bottom]], precision=args.precision)
    print(f"lit color at the sphere's lowest visible point: {np.round(lit.primary[0], 4).tolist()}")
    diff = np.abs(image.astype(int) - reference.astype(int)).max()
    print(f"{args.precision} vs float64 reference: max pixel difference {diff}/255")
    if args.out:
        from PIL import Image

        Image.fromarray(image).save(args.out)
        print(f"wrote {args.out}")
    else:
        _print_ascii(image)
    return 0


def _print_ascii(image: np.ndarray, width: int = 48) -> None:
    ramp = " .:-=+*#%@"
    step = max(1, image.shape[0] // width)
    luminance = image[::step * 2, ::step].mean(axis=-1) / 255
    for row in luminance:
        print("".join(ramp[min(int(v * len(ramp)), len(ramp) - 1)] for v in row))


def _run(args: argparse.Namespace) -> int:
    from fixedgl.runner import run_program, split_options

    program_args, out, frame_count, window = split_options(args.arguments)
    result = run_program(args.program, program_args, out=out, frame_count=frame_count, window=window)
    if result.message:
        print(result.message, file=sys.stderr)
    for path in result.written:
        print(f"wrote {path} (frame {result.frames})")
    return result.status


def _compare(args: argparse.Namespace) -> int:
    from fixedgl.porting.compare import compare_program, split_options

    try:
        program_args, out, frame_count, calls, timeout = split_options(args.arguments)
    except ValueError as error:
        print(f"fixedgl compare: bad option: {error}", file=sys.stderr)
        return 2
    return compare_program(args.program, program_args, out=out, frames=frame_count, calls=calls,
                           timeout=timeout)


def _stability(args: argparse.Namespace) -> int:
    from fixedgl.stability.catalogue import CASES
    from fixedgl.stability.growth import report
    from fixedgl.stability.measure import light_with_fixedgl

    print("Error of fixedgl's lit colors against the float64 equations (largest RGB difference);")
    print("benchmarks/error_growth.py adds Mesa 22.3 and writes the plots of docs/stability.md.\n")
    print(report())
    failures, vertices = [], 0
    points = {name: s for name, s in CASES.items() if s.primitive == "points"}
    for name, s in points.items():
        for precision, colors in light_with_fixedgl(s).items():
            vertices += len(colors)
            if not (np.all(np.isfinite(colors)) and np.all((colors >= 0) & (colors <= 1))):
                failures.append(f"{name} ({precision})")
    print(f"Degenerate-case catalogue: {vertices} lit vertices over {len(points)} cases at both precisions: "
          + ("all finite and in [0, 1]" if not failures else f"outside the contract: {failures}"))
    return 1 if failures else 0


def _bench(args: argparse.Namespace) -> int:
    from fixedgl.bench.run import main as bench

    return bench(args.vertices, args.repeats, args.plot, args.markdown, softpipe_count=args.softpipe_vertices,
                 feedback_count=args.feedback_vertices, sweep_max=args.sweep_max)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["conformance"]:  # its own options: fixedgl.conformance.cli
        from fixedgl.conformance.cli import main as conformance

        return conformance(argv[1:])
    parser = argparse.ArgumentParser(prog="python -m fixedgl", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    lecture = commands.add_parser("lecture", help="light the lecture's example scene and show it")
    lecture.add_argument("--out", help="write the frame to this PNG (default: print ASCII art)")
    lecture.add_argument("--size", type=int, default=256)
    lecture.add_argument("--precision", choices=("float32", "float64"), default="float32")
    lecture.set_defaults(run=_lecture)
    run = commands.add_parser(
        "run", help="run an unmodified legacy PyOpenGL/GLUT program on fixedgl",
        description="Run PROGRAM with OpenGL.GL/GLU/GLUT resolved to fixedgl. Options after the "
                    "program: --out FRAME.png (write the frame), --frames N (the N-th finished "
                    "frame, default 1), --window (a real window through glfw); other arguments go "
                    "to the program.")
    run.add_argument("program")
    run.add_argument("arguments", nargs=argparse.REMAINDER)
    run.set_defaults(run=_run)
    compare = commands.add_parser(
        "compare", help="run a legacy PyOpenGL/GLUT program on fixedgl and on real Mesa + freeglut "
                        "(Xvfb); write both frames and their difference, print pixel statistics",
        description="Run PROGRAM unmodified on fixedgl (headless) and on real Mesa + freeglut under "
                    "Xvfb. Options after the program: --frames N (compare the N-th finished frame, "
                    "default 1), --out DIR (default fixedgl-compare-PROGRAM: mesa.png, fixedgl.png, "
                    "diff.png, side_by_side.png, stats.json), --calls (list the GL/GLU/GLUT calls the "
                    "program made that fixedgl does not provide, with counts), --timeout S (Mesa side, "
                    "default 120); other arguments go to the program. Exit status 0 match, 1 the "
                    "frames differ, 2 cannot run (no Xvfb/Mesa), 3 a side failed.")
    compare.add_argument("program")
    compare.add_argument("arguments", nargs=argparse.REMAINDER)
    compare.set_defaults(run=_compare)
    stability = commands.add_parser(
        "stability", help="error growth against world offset, exponent and normal length; the contract "
                          "over the degenerate-case catalogue")
    stability.set_defaults(run=_stability)
    bench = commands.add_parser(
        "bench", help="fixedgl.light (fused, numpy plan, float64) against Mesa llvmpipe and softpipe on the "
                      "three benchmark scenes, side by side",
        description="Time fixedgl.light's float32 fused kernels, its float32 numpy plan and its float64 "
                    "reference against Mesa llvmpipe and softpipe (OSMesa, vertex processing only) on the "
                    "three scenes, in interleaved rounds; errors against float64. See fixedgl/bench/run.py.")
    bench.add_argument("--vertices", type=int, default=1_000_000, help="vertices per call (default 1M)")
    bench.add_argument("--repeats", type=int, default=7, help="rounds; a time is the best round (default 7)")
    bench.add_argument("--plot", metavar="FILE.png",
                       help="also run the sweeps and write FILE-time-error.png, FILE-vertices.png, "
                            "FILE-lights.png")
    bench.add_argument("--markdown", metavar="FILE.md", help="write the results as Markdown")
    bench.add_argument("--softpipe-vertices", type=int, default=100_000,
                       help="vertices softpipe is timed on (default 100k; reported per vertex)")
    bench.add_argument("--feedback-vertices", type=int, default=20_000,
                       help="vertices whose Mesa colors are read back for the errors (default 20k)")
    bench.add_argument("--sweep-max", type=int, default=10_000_000,
                       help="largest vertex count of the --plot vertex sweep (default 1e7)")
    bench.set_defaults(run=lambda args: _bench(args))
    commands.add_parser("conformance", help="random lighting states through real Mesa and fixedgl: "
                                            "a table per feature (--states N --jobs J --markdown FILE)")
    args = parser.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())

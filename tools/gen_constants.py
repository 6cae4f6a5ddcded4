"""Regenerate ``fixedgl/constants.py`` from an installed PyOpenGL.

The numeric values of GL enums are fixed by the Khronos registry; PyOpenGL
ships them as plain Python source (``OpenGL/raw/GL/VERSION/GL_*.py``), so this
reads those files as text (no libGL needed) and writes one flat table.
Run: ``python tools/gen_constants.py``.
"""

from __future__ import annotations

import importlib.util
import pathlib
import re

VERSIONS = ["GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_1_4", "GL_1_5", "GL_2_0", "GL_2_1"]
# Later enums fixedgl accepts: GL 3.0's GL_RASTERIZER_DISCARD, which Mesa's compatibility
# contexts take in glEnable (the benchmark draws with it on both sides).
LATER = {"GL_RASTERIZER_DISCARD": 0x8C89}
PATTERN = re.compile(r"^(GL_\w+)=_C\('\1',(0x[0-9A-Fa-f]+|-?\d+)\)", re.M)


def main() -> None:
    spec = importlib.util.find_spec("OpenGL")
    assert spec and spec.origin, "PyOpenGL is not installed"
    root = pathlib.Path(spec.origin).parent / "raw" / "GL" / "VERSION"
    values: dict[str, int] = {}
    for version in VERSIONS:
        for name, value in PATTERN.findall((root / f"{version}.py").read_text()):
            values.setdefault(name, int(value, 0))
    values.update(LATER)
    lines = [
        ('"""GL enum values (OpenGL 1.0-2.1 and GL_RASTERIZER_DISCARD), by tools/gen_constants.py. '
         'Do not edit."""'),
        "",
        "from fixedgl._constant import Constant",
        "",
    ]
    lines += [f"{name} = Constant({name!r}, {value:#x})" for name, value in sorted(values.items())]
    out = pathlib.Path(__file__).resolve().parent.parent / "fixedgl" / "constants.py"
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {len(values)} constants to {out}")


if __name__ == "__main__":
    main()

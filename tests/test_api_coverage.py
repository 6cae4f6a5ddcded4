"""tools/api_coverage.py: its arithmetic on a made-up namespace, and its real table adding up."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
import types
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TOOL = ROOT / "tools" / "api_coverage.py"


def _tool() -> types.ModuleType:
    """tools/api_coverage.py as a module (registered first: its dataclass looks itself up)."""
    if "api_coverage" not in sys.modules:
        spec = importlib.util.spec_from_file_location("api_coverage", TOOL)
        sys.modules["api_coverage"] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(sys.modules["api_coverage"])
    return sys.modules["api_coverage"]


ROW = r"(GL 1\.\d(?: imaging)?|GL 1\.0-1\.5 total|GLU|GLUT)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)%"
FAKE_GROUPS = [
    ("GL 1.0", "GL", ["glA", "glB", "glC"]),
    ("GL 1.1", "GL", ["glA", "glB", "glC", "glD", "glE"]),  # repeats 1.0's names, as PyOpenGL's GL_1_1
    ("GL 1.2 imaging", "GL", ["glE", "glF"]),
    ("GLU", "GLU", ["gluX", "gluY", "glA"]),  # another library: glA is new here
]
FAKE_PROVIDED = {("GL", "glA"), ("GL", "glD"), ("GL", "glF"), ("GLU", "gluY")}


def _fake_rows():
    return _tool().coverage(FAKE_GROUPS, lambda library, name: (library, name) in FAKE_PROVIDED)


def test_each_name_is_counted_once_in_the_first_group_listing_it() -> None:
    rows = {row.label: row for row in _fake_rows()}
    assert rows["GL 1.0"].names == ("glA", "glB", "glC")
    assert rows["GL 1.1"].names == ("glD", "glE")
    assert rows["GL 1.2 imaging"].names == ("glF",)
    assert rows["GLU"].names == ("glA", "gluX", "gluY")


def test_provided_and_missing_counts() -> None:
    rows = {row.label: row for row in _fake_rows()}
    assert (rows["GL 1.0"].total, rows["GL 1.0"].provided, rows["GL 1.0"].missing) == (3, 1, ("glB", "glC"))
    assert (rows["GL 1.1"].total, rows["GL 1.1"].provided, rows["GL 1.1"].missing) == (2, 1, ("glE",))
    assert rows["GL 1.2 imaging"].missing == ()
    assert (rows["GLU"].provided, rows["GLU"].missing) == (1, ("glA", "gluX"))
    assert abs(rows["GL 1.0"].share - 1 / 3) < 1e-12


def test_table_totals_leave_the_optional_imaging_subset_out() -> None:
    text = _tool().table(_fake_rows(), markdown=True)
    assert "| GL 1.0-1.5 total | 5 | 2 | 3 | 40% |" in text.splitlines()
    assert "| GL 1.2 imaging | 1 | 1 | 0 | 100% |" in text.splitlines()
    plain = _tool().table(_fake_rows(), markdown=False).splitlines()
    assert plain[0].split()[:2] == ["API", "PyOpenGL"]
    assert re.fullmatch(r"GLU\s+3\s+1\s+2\s+33%", plain[-1])


def test_entry_points_are_the_functions_of_the_library() -> None:
    module = types.ModuleType("fake")
    module.glFoo = lambda: None
    module.gluBar = lambda: None
    module.glutBaz = lambda: None
    module.GL_FOO = 1
    module.glfoo_helper = lambda: None  # not a GL name: no capital after the prefix
    tool = _tool()
    assert tool.entry_points(module, "GL") == ["glFoo"]
    assert tool.entry_points(module, "GLU") == ["gluBar"]
    assert tool.entry_points(module, "GLUT") == ["glutBaz"]


def test_the_real_table_adds_up() -> None:
    result = subprocess.run([sys.executable, str(TOOL)], capture_output=True, text=True, cwd=ROOT,
                            check=True, timeout=300)
    rows = {}
    for line in result.stdout.splitlines():
        match = re.fullmatch(ROW, line)
        if match:
            total, have, lacking = (int(v) for v in match.groups()[1:4])
            assert have + lacking == total, line
            rows[match.group(1)] = (total, have, lacking)
    versions = [f"GL 1.{minor}" for minor in range(6)]
    assert set(versions + ["GL 1.0-1.5 total", "GLU", "GLUT"]) <= set(rows)
    assert rows["GL 1.0-1.5 total"] == tuple(sum(rows[v][i] for v in versions) for i in range(3))
    assert rows["GL 1.0"][0] >= 300 and rows["GL 1.0"][1] > 0  # glBegin and its kin are there
    for label, (_, _, lacking) in rows.items():
        listed = re.search(rf"^{re.escape(label)}: missing (\d+): (.*)$", result.stdout, re.MULTILINE)
        if label != "GL 1.0-1.5 total":
            assert (int(listed.group(1)), len(listed.group(2).split(", "))) == (lacking, lacking) \
                if lacking else listed is None
    listed_names = set(re.findall(r"\b(?:gl|glu|glut)[A-Z]\w*", result.stdout))
    assert {"glBegin", "glVertex3f", "gluPerspective", "glutInit"}.isdisjoint(listed_names)

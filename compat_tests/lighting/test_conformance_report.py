"""``python -m fixedgl conformance`` on a few states: the table's shape and figures."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

from fixedgl.conformance import cli
from fixedgl.conformance.compare import COLUMNS, FEATURES

N_STATES = 20


@pytest.fixture(scope="module")
def markdown(tmp_path_factory: pytest.TempPathFactory) -> str:
    path = tmp_path_factory.mktemp("conformance") / "conformance.md"
    status = cli.main(["--states", str(N_STATES), "--jobs", "2", "--seed", "7", "--markdown", str(path)])
    assert status == 0
    return path.read_text()


def _rows(markdown: str) -> dict[str, dict[str, str]]:
    lines = [line for line in markdown.splitlines() if line.startswith("|")]
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    assert tuple(header) == COLUMNS
    assert set(lines[1].replace("|", "").replace("-", "").replace(":", "")) <= {""}
    return {cells[0]: dict(zip(header, cells)) for cells in
            ([c.strip() for c in line.strip("|").split("|")] for line in lines[2:])}


def test_table_has_a_row_per_feature(markdown: str) -> None:
    rows = _rows(markdown)
    assert list(rows) == [name for name, _ in FEATURES]
    assert all(len(row) == len(COLUMNS) for row in rows.values())


def test_table_figures(markdown: str) -> None:
    rows = _rows(markdown)
    total = rows["all states"]
    assert int(total["states"]) == N_STATES
    compared, excluded = int(total["vertices"]), int(total["excluded"])
    diverging = sum(int(total[f"bug {bug} states"]) for bug in "ABC")  # a state may count twice
    # 16 vertices per state: compared + excluded + the vertices of known-divergence states (compared
    # with float64)
    assert compared + excluded <= 16 * N_STATES and compared >= 16 * (N_STATES - diverging) - excluded
    for precision in ("f32", "f64"):
        assert float(total[f"{precision} worst"]) <= 1e-3
        assert float(total[f"{precision} median"]) <= float(total[f"{precision} worst"])
        assert float(total[f"{precision} within"].rstrip("%")) >= 99.0
    assert int(rows["1 light"]["states"]) + int(rows["2-4 lights"]["states"]) \
        + int(rows["5-8 lights"]["states"]) == N_STATES
    for name, row in rows.items():
        if row["states"] == "0":
            assert set(list(row.values())[2:]) == {"n/a"}, name
        else:
            assert 0 < int(row["states"]) <= N_STATES and int(row["vertices"]) <= compared, name
    assert re.search(rf"{N_STATES} random states \(seed 7\)", markdown)
    assert all(f"Known divergence {bug}" in markdown for bug in "ABC") and "llvmpipe" in markdown


def test_module_entry_point_prints_the_table() -> None:
    """``python -m fixedgl.conformance`` (what ``python -m fixedgl conformance`` runs), via EGL."""
    result = subprocess.run([sys.executable, "-m", "fixedgl.conformance", "--states", "4", "--jobs", "1",
                             "--route", "egl"], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert "route egl" in result.stdout
    assert re.search(r"^all states\s+4\s", result.stdout, re.MULTILINE), result.stdout

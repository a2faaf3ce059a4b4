"""scripts/plot-figures.sh against the tables it reads (docs/evaluation.md,
docs/benchmarks.md) and the figures docs/ shows (docs/figures/): regenerated,
the CSVs are those committed, hold every row of the tables, and the SVGs are
well-formed with one line per series drawn.
"""
import csv
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
FIGURES = ["agreement_by_size", "refine_table41", "analysis_fig512"]


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    """The figures, regenerated once for all tests."""
    folder = tmp_path_factory.mktemp("figures")
    subprocess.run([str(REPO / "scripts" / "plot-figures.sh"), str(folder)], check=True, capture_output=True,
                   timeout=120)
    return folder


def rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


def test_committed_figures_are_current(out):
    for name in FIGURES:
        assert (out / f"{name}.csv").read_bytes() == (REPO / "docs" / "figures" / f"{name}.csv").read_bytes(), name
        assert (out / f"{name}.png").stat().st_size > 10000, name


def test_tables_are_read_whole(out):
    agreement = rows(out / "agreement_by_size.csv")
    assert len(agreement) == 1 + 4 * 5  # 4 kinds x 5 size classes
    assert {r[0] for r in agreement[1:]} == {"box", "cylinder", "barrel", "mix"}
    box_10 = next(r for r in agreement if r[:2] == ["box", "10-19"])
    assert box_10[3:5] == ["1.000", "1.000"]  # docs/evaluation.md: removal accuracy, local and cascade
    refine = rows(out / "refine_table41.csv")
    assert len(refine) == 1 + 4 * 5  # astar, dls, slp, slp+settle at N = 10..50
    analysis = rows(out / "analysis_fig512.csv")
    assert len(analysis) == 1 + 8 * 10  # 4 kinds x {columns, packed} at N = 10..100
    assert analysis[0][:8] == ["pile", "N", "CON", "SGL", "LSG", "PLY", "ACT", "SUPP"]


def test_svgs_draw_one_line_per_series(out):
    """Each series is a clipped path through every row's point: (series, points) per figure."""
    svg = "{http://www.w3.org/2000/svg}"
    expected = {
        "agreement_by_size": (4 * 2 * 2, 5),   # kinds x {cascade, local} x {accuracy, pair recall}, 5 sizes
        "refine_table41": (4 * 3, 5),          # methods x {success, PER, time}, N = 10..50
        "analysis_fig512": (8 * 4 + 3, 10),    # piles x {GET, SET, SUPP, ACT} + 3 contact types, N = 10..100
    }
    for name, (series, points) in expected.items():
        paths = [g.find(svg + "path") for g in ET.parse(out / f"{name}.svg").getroot().iter(svg + "g")
                 if g.get("id", "").startswith("line2d_")]
        drawn = [p.get("d") for p in paths if p is not None and "clip-path" in p.attrib]
        through_all = [d for d in drawn if d.count("L") == points - 1]  # grid lines have one segment
        assert len(through_all) == series, f"{name}: {len(through_all)} series"


def test_evaluation_figures_from_the_committed_run(tmp_path):
    """scripts/plot_evaluation.py on the tables of the run docs/evaluation.md reports
    (docs/figures/evaluation/): every figure it draws is well-formed and committed."""
    tables = REPO / "docs" / "figures" / "evaluation"
    subprocess.run(["/usr/bin/python3", str(REPO / "scripts" / "plot_evaluation.py"), str(tables), str(tmp_path)],
                   check=True, capture_output=True, timeout=120)
    models = {r[0] for r in rows(tables / "summary.csv")[1:]}
    names = ["evaluation_roc", "evaluation_mse", "evaluation_learning_curve"]
    names += ["evaluation_bins_" + pathlib.Path(m).stem for m in models]
    for name in names:
        ET.parse(tmp_path / f"{name}.svg")
        assert (tmp_path / f"{name}.png").stat().st_size > 10000, name
        assert (REPO / "docs" / "figures" / f"{name}.svg").exists(), name

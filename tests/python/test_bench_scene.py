"""`hairline bench scene` end to end on a tiny scene (300 segments, 32x32 primary rays plus the
shadow rays from their hits): builds bench/ with CMake (cached in build-bench/), runs it, and
reads the printed table back. Skipped, with the reason, where hairline::Scene, CMake or Embree 3
is not available."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

bench_scene = pytest.importorskip("hairline.bench_scene", reason="hairline.bench_scene is not installed (pip install .)")

SRC = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def program():
    if not (SRC / "include" / "hairline" / "scene.hpp").is_file():
        pytest.skip("include/hairline/scene.hpp (hairline::Scene) is not in this source tree")
    if not (SRC / "bench" / "bench_scene.cpp").is_file():
        pytest.skip("bench/bench_scene.cpp is not in this source tree")
    if shutil.which("cmake") is None:
        pytest.skip("cmake is not on PATH: cannot build the scene benchmark")
    try:
        exe = bench_scene.build_binary(SRC, jobs=int(os.environ.get("HAIRLINE_JOBS", "2")))
    except bench_scene.BenchError as e:
        pytest.fail(f"building the scene benchmark failed: {e}")
    feat = bench_scene.features(exe)
    if feat["embree"] is None:
        pytest.skip("Embree 3 was not found when bench/ was built (apt-get install libembree-dev)")
    return exe


@pytest.fixture(scope="module")
def tiny_run(program, tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "tiny.json"
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        status = bench_scene.main(["--scene", "tiny", "--width", "32", "--threads", "1,2", "--min-time", "0",
                                   "--max-passes", "1", "--source-dir", str(SRC), "--json", str(out)])
    assert status == 0, buf.getvalue()
    doc = json.loads(out.read_text())
    assert [s["scene"] for s in doc["scenes"]] == ["tiny"]
    return buf.getvalue(), doc["scenes"][0]


def _num(cell):
    return float(cell)


def _half_unit(cell):
    """Half a unit of the cell's last printed decimal: what its rounding may have moved it by."""
    decimals = len(cell.split(".")[1]) if "." in cell else 0
    return 0.5 * 10.0 ** -decimals


def _assert_ratio_of(ratio_cell, a_cell, b_cell):
    """The printed ratio is a / b of the unrounded values: it lies within what the rounding of the
    two printed cells allows (a relative test fails where b is printed with few digits: an Embree
    rate of 0.003 Mrays/s is anything from 0.0025 to 0.0035), and its own rounding."""
    a, b, r = _num(a_cell), _num(b_cell), _num(ratio_cell)
    da, db, dr = _half_unit(a_cell), _half_unit(b_cell), _half_unit(ratio_cell)
    lo = (a - da) / (b + db)
    hi = (a + da) / (b - db) if b > db else float("inf")
    assert lo - dr - 1e-12 <= r <= hi + dr + 1e-12, (ratio_cell, a_cell, b_cell)


def test_table_parses(tiny_run):
    text, _ = tiny_run
    tables = bench_scene.parse_tables(text)
    assert list(tables) == ["tiny"], text
    t = tables["tiny"]
    header = t[""]
    assert header == ["hairline disc open", "embree round bezier", "disc/embree", "hairline round", "round/embree"]
    for label in ("build ms, 1 thread", "build ms, 2 threads", "bytes per segment"):
        cells = t[label]
        assert len(cells) == 5
        assert _num(cells[0]) >= 0 and _num(cells[1]) >= 0 and _num(cells[3]) >= 0
    assert _num(t["bytes per segment"][0]) > 0 and _num(t["bytes per segment"][1]) > 0
    for rs in ("primary", "shadow"):
        for q in ("first hit", "any hit", "all crossings"):
            for th in ("1 thread", "2 threads"):
                cells = t[f"{rs}: {q} Mrays/s, {th}"]
                hl, em = _num(cells[0]), _num(cells[1])
                assert hl > 0 and em > 0
                _assert_ratio_of(cells[2], cells[0], cells[1])
        assert int(t[f"{rs}: rays hit"][0]) >= 0


def test_disagreements_add_up(tiny_run):
    text, doc = tiny_run
    t = bench_scene.parse_tables(text)["tiny"]
    n_cells = 0
    for rs in ("primary", "shadow"):
        for kind in ("first hit: hit/miss disagreements", "first hit: t disagreements (> 1e-4 r)", "any hit: disagreements",
                     "agreeing rays spot-checked"):
            for col in (0, 3):  # hairline disc open vs Embree, hairline round vs Embree
                tally = bench_scene.parse_tally(t[f"{rs}: {kind}"][col])
                assert tally["hl"] + tally["em"] + tally["both"] + tally["neither"] == tally["checked"]
                assert tally["checked"] <= tally["rays"]
                n_cells += 1
    assert n_cells == 16
    # The JSON says the same as the table.
    for rs in doc["ray_sets"]:
        cmp = rs["disc_vs_embree"]
        cell = bench_scene.parse_tally(t[f"{rs['label']}: first hit: hit/miss disagreements"][0])
        assert cell["rays"] == cmp["first_hit_miss"]["rays"]
        assert cell["em"] == cmp["first_hit_miss"]["embree_wrong"]
        assert rs["hairline_disc"]["hits"] == int(t[f"{rs['label']}: rays hit"][0])


def test_mostly_agree_on_tiny_scene(tiny_run):
    """Same surface (disc solid, open caps) on thick hairs seen from afar: the two should agree on
    almost every primary ray, and hairline should never be the one judged wrong."""
    _, doc = tiny_run
    prim = next(rs for rs in doc["ray_sets"] if rs["label"] == "primary")
    n = prim["rays"]
    assert n == 32 * 32
    cmp = prim["disc_vs_embree"]
    hits_hl, hits_em = prim["hairline_disc"]["hits"], prim["embree"]["hits"]
    assert hits_hl > 0.05 * n, "the camera should see the tiny furball"
    assert abs(hits_hl - hits_em) <= max(3, 0.02 * n)
    assert cmp["first_hit_miss"]["rays"] <= max(3, 0.02 * n)
    assert cmp["any"]["rays"] <= max(3, 0.02 * n)
    for kind in ("first_hit_miss", "first_t", "any", "spot_check"):
        assert cmp[kind]["hairline_wrong"] == 0 and cmp[kind]["both_wrong"] == 0, (kind, cmp[kind])
    assert cmp["spot_check"]["checked"] > 0

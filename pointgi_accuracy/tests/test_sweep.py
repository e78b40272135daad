"""Bookkeeping of Benchmarks/accuracy.py: configurations, the Pareto front, and a
two-point sweep end to end (CSV, JSON, PNG, front printed)."""
import csv
import json
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "Benchmarks"))
import accuracy  # noqa: E402


def test_configurations_and_args():
    c = accuracy.configurations({"splat_scale": [1.0, 2.0], "points": [10, 20, 30]})
    assert len(c) == 6
    assert list(c[0]) == ["points", "splat_scale"]          # AXES order, whatever the input order
    assert accuracy.render_args({"points": 10, "bounces": 2}) == ["--points", "10", "--bounces", "2"]
    assert accuracy.render_args({"points": 10}) == ["--bounces", "0", "--points", "10"]
    assert accuracy.depth_for({"points": 1}) == 2 and accuracy.depth_for({"bounces": 3}) == 5
    # --reference-depth: one reference for every configuration (-1: unbounded)
    assert accuracy.depth_for({"bounces": 3}, -1) == -1 and accuracy.depth_for({"bounces": 1}, 5) == 5


def test_pareto_front():
    rows = [{"median_frame_ms": 10, "relmse": 0.5}, {"median_frame_ms": 20, "relmse": 0.6},
            {"median_frame_ms": 30, "relmse": 0.1}, {"median_frame_ms": 5, "relmse": 0.9},
            {"median_frame_ms": 40, "relmse": 0.1}, {"median_frame_ms": 50, "relmse": None}]
    assert accuracy.pareto_front(rows) == [3, 0, 2]
    rows = [{"median_frame_ms": 1, "ssim": 0.5}, {"median_frame_ms": 2, "ssim": 0.9}, {"median_frame_ms": 3, "ssim": 0.8}]
    assert accuracy.pareto_front(rows, y="ssim", lower_is_better=False) == [0, 1]


def test_two_point_sweep(tmp_path, capsys):
    out = tmp_path / "out"
    rc = accuracy.main(["accuracy", "--scenes", "plane", "--points", "10000", "20000", "--width", "48",
                        "--height", "36", "--frames", "2", "--spp", "16", "--out-dir", str(out),
                        "--name", "sweep", "--cache", str(tmp_path / "cache")])
    assert rc == 0
    printed = capsys.readouterr().out
    assert "Pareto front" in printed
    with open(out / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["points"] for r in rows] == ["10000", "20000"]
    for r in rows:
        assert float(r["median_frame_ms"]) > 0 and 0 <= float(r["relmse"]) < 1 and r["reference_depth"] == "2"
    data = json.loads((out / "sweep.json").read_text())
    assert len(data["rows"]) == 2 and data["axes"] == {"points": [10000, 20000]}
    front = data["front"]["plane"]
    assert 1 <= len(front) <= 2
    assert sum(r["pareto"] for r in data["rows"]) == len(front)
    assert (out / "sweep.png").stat().st_size > 1000

"""The examples in examples/python run and print (and plot) what they say."""
import os
import re
import subprocess
import sys

import pytest


def run_example(repo, name, *args, env=None):
    done = subprocess.run([sys.executable, str(repo / "examples" / "python" / name), *map(str, args)],
                          capture_output=True, text=True, cwd=repo, env={**os.environ, **(env or {})}, timeout=120)
    assert done.returncode == 0, f"{name}: exit {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done.stdout


def test_distance_example(repo):
    out = run_example(repo, "distance.py")
    assert re.search(r"cylinder \(padded 0.02 m\) to box: separated, distance 0\.\d{4} m", out)
    rows = re.findall(r"^\s+(\d\.\d\d)\s+(-?\d\.\d{4})\s+(\w+)$", out, flags=re.M)
    assert len(rows) == 11
    assert rows[0][2] == "separated" and rows[-1][2] == "penetrating"
    distances = [float(d) for _, d, _ in rows]
    assert distances == sorted(distances, reverse=True)  # the box slides in: the distance only falls


def test_hulls_example(repo, shared_data):
    out = run_example(repo, "hulls.py", env={"VEER_SHARED_DATA": str(shared_data)})
    assert "table_scene_mug_stereo_textured.pcd: 307200 points (640 x 480)" in out
    match = re.search(r"status ok: \d+ voxels, (\d+) clusters", out)
    assert match and int(match.group(1)) > 0
    assert len(re.findall(r"^\s+\d+\s+\d+\s+\d+\s+\d+\s+\d\.\d{5}", out, flags=re.M)) == int(match.group(1))


def test_hulls_example_reports_a_bad_file(repo, tmp_path):
    bad = tmp_path / "bad.ply"
    bad.write_text("ply\nformat ascii 1.0\nelement vertex 2\nend_header\n")
    done = subprocess.run([sys.executable, str(repo / "examples" / "python" / "hulls.py"), str(bad)],
                          capture_output=True, text=True, cwd=repo)
    assert done.returncode != 0 and "bad.ply" in done.stderr


def test_simulation_plot_example(repo, tmp_path):
    png = tmp_path / "plot.png"
    out = run_example(repo, "simulate_plot.py", "--duration", "2", "--resolution", "128x106", "--out", png,
                      env={"MPLBACKEND": "Agg"})
    assert re.search(r"crossing-arm: \d+ frames, collided False", out)
    assert re.search(r"minimum true clearance \d\.\d{3} m", out)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000

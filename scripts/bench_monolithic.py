#!/usr/bin/env python3
"""Coupled against monolithic on one scene, measured in one run: the wall time of each
(the best of --repeat, alternating, since these machines are noisy), their ratio, and
the coupled run's error against the monolithic one, from the master's own report
(`[output] reference`).

Run after scripts/build-fmus and `cargo build --release -p master`:
    .venv/bin/python scripts/bench_monolithic.py [--scene scenes/truck_lane_change_ancf.toml]
        [--stop 7.0] [--repeat 1]
The monolithic run writes out/<scene>_monolithic.csv, and the coupled run compares
with it."""

import argparse
import os
import pathlib
import platform
import re
import subprocess
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTER = ROOT / "target" / "release" / "master"


def scene_copy(scene, directory, stop, reference=None):
    """The scene with paths made absolute, `stop` set and `[output] reference` added."""
    text = scene.read_text()
    base = scene.parent.resolve()
    text = re.sub(r'(path|csv|plot) = "(\.\./[^"]+)"',
                  lambda m: f'{m.group(1)} = "{(base / m.group(2)).resolve()}"', text)
    text = re.sub(r"^stop = .*$", f"stop = {stop!r}", text, flags=re.M)
    text = re.sub(r'^plot = .*$', "", text, flags=re.M)
    if reference is not None:
        text = text.replace("[output]\n", f'[output]\nreference = "{reference}"\n', 1)
    path = pathlib.Path(directory) / ("coupled.toml" if reference else "monolithic.toml")
    path.write_text(text)
    return path


def timed(args):
    start = time.perf_counter()
    out = subprocess.run(args, check=True, capture_output=True, text=True)
    return time.perf_counter() - start, out.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="scenes/truck_lane_change_ancf.toml")
    parser.add_argument("--stop", type=float, default=7.0)
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args()
    scene = (ROOT / args.scene).resolve()
    reference = ROOT / "out" / f"{scene.stem}_monolithic.csv"
    reference.parent.mkdir(exist_ok=True)
    with tempfile.TemporaryDirectory() as d:
        mono = scene_copy(scene, d, args.stop)
        coupled = scene_copy(scene, d, args.stop, reference)
        walls = {"monolithic": [], "coupled": []}
        reports = {}
        for _ in range(args.repeat):
            w, reports["monolithic"] = timed(
                [str(MASTER), "run", "-q", "--monolithic", "--csv", str(reference), str(mono)])
            walls["monolithic"].append(w)
            w, reports["coupled"] = timed([str(MASTER), "run", "-q", str(coupled)])
            walls["coupled"].append(w)
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                if l.startswith("model name")), platform.processor())
    print(f"machine: {cpu}, {os.cpu_count()} cores; scene {args.scene}, {args.stop} s simulated")
    for k, v in walls.items():
        print(f"{k:10s} best of {len(v)}: {min(v):8.2f} s wall  (all: {', '.join(f'{x:.1f}' for x in v)})")
    print(f"coupled / monolithic = {min(walls['coupled']) / min(walls['monolithic']):.2f}")
    for k, text in reports.items():
        print(f"--- {k} report ---\n{text}")


if __name__ == "__main__":
    main()

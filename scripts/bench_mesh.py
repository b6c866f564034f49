"""Benchmark raytri.mesh in CPython, side by side with trimesh when it is installed.

    .venv/bin/pip install -r py/requirements-bench.txt   # trimesh 5.2.0, rtree, scipy (bench only)
    .venv/bin/python scripts/bench_mesh.py [--runs 3] [--no-trimesh]

Needs node_modules/bunny (`npm install`). Prints, for each figure, the three runs and their
spread (min … max; wall-clock seconds, and the process's CPU seconds, which a busy shared
machine disturbs less), then one JSON line with everything. Targets are reported, not
asserted: crossings on the bunny ≤ 2 ms; contains on 20,000 points and voxelize at 128³
≤ 0.2 s each; a 1,000,000-triangle STL opens and voxelizes at 64³.
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "py"))

from raytri import mesh, shapes


def timed(call, repeat: int = 1):
    """Return (result, wall seconds, CPU seconds) per call, the best of ``repeat``."""
    best_wall = best_cpu = float("inf")
    for _ in range(repeat):
        wall, cpu = time.perf_counter(), time.process_time()
        result = call()
        best_wall = min(best_wall, time.perf_counter() - wall)
        best_cpu = min(best_cpu, time.process_time() - cpu)
    return result, best_wall, best_cpu


def per_call(call, n: int):
    """Return (wall, CPU) seconds per call, averaged over n calls."""
    wall, cpu = time.perf_counter(), time.process_time()
    for _ in range(n):
        call()
    return (time.perf_counter() - wall) / n, (time.process_time() - cpu) / n


def main() -> None:
    """Run the benchmark and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--no-trimesh", action="store_true")
    args = parser.parse_args()

    bunny = ROOT / "node_modules" / "bunny" / "index.js"
    if not bunny.exists():
        sys.exit("bench_mesh: node_modules/bunny is missing; run `npm install` first")
    V, F = shapes.parse_js_mesh(bunny.read_text())
    lo, hi = V.min(axis=0), V.max(axis=0)
    rng = np.random.default_rng(20000)
    points = lo + rng.random((20000, 3)) * (hi - lo)
    P, r = (lo + hi) / 2 + np.array([0.01, -0.02, 0.03]), np.array([0.3, 0.2, 1.0])
    big_V, big_F = shapes.torus(n_major=1000, n_minor=500)  # 1,000,000 triangles
    big_stl = mesh.save_stl(big_V, big_F)

    trimesh = None
    if not args.no_trimesh:
        try:
            import trimesh
        except ImportError:
            print(
                "trimesh is not installed (pip install -r py/requirements-bench.txt): skipped"
            )

    figures: dict[str, list] = {}

    def record(name: str, wall: float, cpu: float) -> None:
        figures.setdefault(name, []).append((wall, cpu))

    agreement: dict[str, object] = {}
    for run in range(args.runs):
        print(f"run {run + 1} of {args.runs} …", file=sys.stderr)
        record("crossings_bunny", *per_call(lambda: mesh.crossings(P, r, V, F), 300))
        kept = mesh.Mesh(V, F)
        record("crossings_bunny_kept", *per_call(lambda k=kept: k.crossings(P, r), 300))
        record("closest_bunny_kept", *per_call(lambda k=kept: k.closest_point(P), 300))
        inside, wall, cpu = timed(lambda: mesh.contains(points, V, F))
        record("contains_bunny_20000", wall, cpu)
        _, wall, cpu = timed(lambda: mesh.voxelize(V, F, (128, 128, 128)))
        record("voxelize_bunny_128", wall, cpu)
        _, wall, cpu = timed(lambda: mesh.voxelize(V, F, (256, 256, 256)))
        record("voxelize_bunny_256", wall, cpu)
        (big_V2, big_F2), wall, cpu = timed(lambda: mesh.load_stl(big_stl))
        record("load_stl_1M", wall, cpu)
        _, wall, cpu = timed(
            lambda a=big_V2, b=big_F2: mesh.voxelize(a, b, (64, 64, 64))
        )
        record("voxelize_1M_64", wall, cpu)
        if trimesh is not None:
            tm = trimesh.Trimesh(vertices=V, faces=F, process=False)
            tm_inside, wall, cpu = timed(lambda t=tm: t.contains(points))
            record("trimesh_contains_20000", wall, cpu)
            pitch = float((hi - lo).max()) / 128
            vox, wall, cpu = timed(lambda t=tm, p=pitch: t.voxelized(p).fill())
            record("trimesh_voxelized_fill_128", wall, cpu)
            agreement = compare(
                trimesh, tm, vox, pitch, V, F, points, inside, tm_inside
            )

    rows = {}
    for name, values in figures.items():
        walls = [w for w, _ in values]
        cpus = [c for _, c in values]
        rows[name] = {"wall_s": walls, "cpu_s": cpus}
        unit, scale = (
            ("ms", 1e3) if name.startswith(("crossings", "closest")) else ("s", 1.0)
        )
        print(
            f"{name:28s} wall {fmt(walls, scale)} {unit}   cpu {fmt(cpus, scale)} {unit}"
        )
    if "trimesh_contains_20000" in rows:
        for ours, theirs in (
            ("contains_bunny_20000", "trimesh_contains_20000"),
            ("voxelize_bunny_128", "trimesh_voxelized_fill_128"),
        ):
            ratio = np.median(rows[theirs]["wall_s"]) / np.median(rows[ours]["wall_s"])
            rows[f"ratio_{theirs}_over_ours"] = float(ratio)
            print(f"{theirs} / {ours}: {ratio:.0f}× (median wall)")
        for key, value in agreement.items():
            print(f"{key}: {value}")
    print(
        json.dumps({"figures": rows, "agreement": agreement, "triangles_bunny": len(F)})
    )


def compare(
    trimesh, tm, vox, pitch, V, F, points, inside, tm_inside
) -> dict[str, object]:
    """How far raytri and trimesh agree, on the same points and on the same grid."""
    out: dict[str, object] = {
        "contains_disagree": int(np.sum(inside != tm_inside)),
        "contains_points": len(points),
    }
    # trimesh's cell (i, j, k) has its centre at origin + (i, j, k)·pitch: the same grid.
    matrix = vox.matrix
    origin = vox.transform[:3, 3]
    lo = origin - pitch / 2
    hi = lo + np.array(matrix.shape) * pitch
    ours = mesh.voxelize(V, F, matrix.shape, (lo, hi))
    differ = ours != matrix
    surface = tm.voxelized(pitch)
    shell = np.zeros(matrix.shape, dtype=bool)
    idx = np.round((surface.points - origin) / pitch).astype(int)
    keep = np.all((idx >= 0) & (idx < matrix.shape), axis=1)
    shell[tuple(idx[keep].T)] = True
    out["voxel_cells"] = int(matrix.size)
    out["voxel_disagree"] = int(differ.sum())
    # trimesh's fill marks every cell the surface passes through; the centre of such a
    # cell may be outside. Differences off those cells would be real disagreements.
    out["voxel_disagree_off_surface_cells"] = int(np.sum(differ & ~shell))
    return out


def fmt(values: list[float], scale: float) -> str:
    """Format the runs and their spread: 'a, b, c (min … max)'."""
    shown = ", ".join(f"{v * scale:.3g}" for v in values)
    return f"{shown} ({min(values) * scale:.3g} … {max(values) * scale:.3g})"


if __name__ == "__main__":
    main()

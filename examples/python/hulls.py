#!/usr/bin/env python3
"""Obstacle hulls from a real point cloud: voxels, clusters, inner-voxel deletion and convex hulls.

    PYTHONPATH=build/release/python python3 examples/python/hulls.py [CLOUD.pcd|CLOUD.ply]

Without an argument it reads table_scene_mug_stereo_textured.pcd from the shared data directory
(VEER_SHARED_DATA, else ../shared/data beside the repository).
"""
import os
import pathlib
import sys

import numpy as np

import veer


def default_cloud():
    repo = pathlib.Path(__file__).resolve().parents[2]
    data = pathlib.Path(os.environ.get("VEER_SHARED_DATA") or repo.parent / "shared" / "data")
    return data / "clouds" / "table_scene_mug_stereo_textured.pcd"


def main():
    path = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else default_cloud()
    try:
        cloud = veer.read_point_cloud(path)
    except ValueError as e:
        sys.exit(f"hulls.py: {e}")
    points = cloud.points  # (N, 3) float32, a view of the reader's storage
    valid = np.isfinite(points).all(axis=1)
    print(f"{path.name}: {len(cloud)} points ({cloud.width} x {cloud.height}), {valid.sum()} valid")

    params = veer.PipelineParams()  # 2 cm voxels, fast inner-voxel deletion, exact hulls
    obstacles = veer.ObstaclePipeline(params).process_cloud(cloud)
    counts, times = obstacles.counts, obstacles.timings
    print(f"status {obstacles.status}: {counts['voxels']} voxels, {len(obstacles)} clusters "
          f"({counts['noise_clusters']} dropped as noise)")
    print("cluster  voxels  after_deletion  hull_vertices  volume_m3  centroid_m")
    for i, o in enumerate(obstacles.obstacles):
        print(f"{i:7d}  {o.voxel_count:6d}  {o.voxels_after_deletion:14d}  {len(o.vertices):13d}  "
              f"{o.hull.volume:9.5f}  {np.round(o.centroid, 3)}")
    print("stage times (ms): " + ", ".join(f"{k[:-2]} {1e3 * v:.2f}" for k, v in times.items()))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Writes the Open3D reference clouds of tests/data/clouds with Open3D itself
(Debian's python3-open3d; not a dependency of unpile): the known points of
make_pcl_clouds.cpp with colours and normals, as PCD ascii, binary and
binary_compressed and PLY ascii and binary. See tests/data/clouds/README.md."""
import sys

import numpy as np
import open3d as o3d

COLS, ROWS = 4, 3


def known_points():
    """knownPoint(i) of make_pcl_clouds.cpp, in float32 arithmetic."""
    i = np.arange(COLS * ROWS, dtype=np.int32)
    f = np.float32
    x = f(-0.5) + f(0.25) * (i % COLS).astype(f) + f(1e-3) * i.astype(f)
    y = f(0.125) * (i // COLS).astype(f) - f(0.0625) * i.astype(f)
    z = f(1.0) + f(0.1) * i.astype(f)
    return np.stack([x, y, z], axis=1)


def main(folder):
    cloud = o3d.geometry.PointCloud()
    cloud.points = o3d.utility.Vector3dVector(known_points().astype(np.float64))
    n = COLS * ROWS
    cloud.colors = o3d.utility.Vector3dVector(np.tile([0.2, 0.4, 1.0], (n, 1)))
    cloud.normals = o3d.utility.Vector3dVector(np.tile([0.0, 0.6, 0.8], (n, 1)))
    for name, kwargs in [("open3d_ascii.pcd", dict(write_ascii=True)),
                         ("open3d_binary.pcd", dict()),
                         ("open3d_binary_compressed.pcd", dict(compressed=True)),
                         ("open3d_ascii.ply", dict(write_ascii=True)),
                         ("open3d_binary.ply", dict())]:
        if not o3d.io.write_point_cloud(f"{folder}/{name}", cloud, **kwargs):
            sys.exit(f"open3d could not write {name}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")

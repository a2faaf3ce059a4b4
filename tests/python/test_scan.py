"""scan: simulated range scans as numpy arrays, the same points the CLI writes."""
import json

import numpy as np
import pytest

import unpile
from conftest import EXAMPLES, run_cli

PILE = EXAMPLES / "boxes20_truth.json"


def read_binary_pcd(path):
    data = path.read_bytes()
    end = data.index(b"DATA binary\n") + len(b"DATA binary\n")
    cloud = np.frombuffer(data[end:], dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("label", "<u4")])
    return np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=1), cloud["label"]


def test_points_and_labels_equal_the_clis_cloud(tmp_path):
    scene = unpile.load_scene(PILE)
    result = unpile.scan(scene, sensor="kinect", resolution_scale=0.2, seed=5)
    cloud = tmp_path / "scan.pcd"
    done = run_cli("scan", PILE, "--sensor", "kinect", "--resolution-scale", "0.2", "--seed", 5, "--out", cloud)
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)

    points, labels = read_binary_pcd(cloud)
    assert result.points.dtype == np.float64 and result.points.shape == (len(labels), 3)
    assert result.labels.shape == (len(labels),)
    assert np.array_equal(result.points.astype(np.float32), points)
    assert np.array_equal(result.labels, labels)
    assert result.label_ids == [o["id"] for o in report["objects"]] == scene.ids
    assert (result.rays, result.hits, result.dropped) == (report["rays"], report["hits"], report["dropped"])
    assert result.seen == report["seen"] and result.visible_layer == report["visible_layer"]
    assert result.visible_fraction == {o["id"]: o["visible_fraction"] for o in report["objects"]}
    assert result.sensor_position == pytest.approx(report["pose"]["position"])

    # The same report as the CLI's, but for the cloud file and the wall-clock times.
    mine = result.to_json()
    assert mine["cloud"] is None and report["cloud"] == str(cloud)
    for timing in ("seconds", "visibility_seconds", "cloud"):
        del mine[timing], report[timing]
    assert mine == report


def test_a_named_container_position_moves_the_station():
    scene_json = json.loads(PILE.read_text())
    scene_json["container"]["position"] = {"x": 1.0, "y": 0.0, "z": 0.5}
    moved = unpile.scan(unpile.scene_from_json(scene_json), resolution_scale=0.05)
    at_origin = unpile.scan(unpile.load_scene(PILE), resolution_scale=0.05)
    assert np.subtract(moved.sensor_position, at_origin.sensor_position) == pytest.approx([1.0, 0.0, 0.5])


def test_noiseless_points_lie_on_the_objects_they_name():
    scene = unpile.load_scene(PILE)
    result = unpile.scan(scene, resolution_scale=0.25, noise=False, dropout=False, visibility=False)
    assert len(result) > 1000
    assert set(result.labels) <= set(range(len(result.label_ids)))
    assert len(result.seen) > 0 and set(result.seen) <= set(scene.movable_ids)
    for label in np.unique(result.labels):
        o = scene.object(result.label_ids[label])
        # Every box of this pile is upright (yaw only): its points lie within its vertical extent.
        z = result.points[result.labels == label, 2]
        half = o.shape["size"][2] / 2 if o.id in scene.movable_ids else np.inf
        assert np.all(np.abs(z - o.position[2]) <= half + 1e-6), o.id
    assert all(v is None for v in result.visible_fraction.values())


def test_scan_is_the_same_on_any_number_of_threads():
    scene = unpile.load_scene(PILE)
    one = unpile.scan(scene, sensor="sr4000", resolution_scale=0.5, threads=1)
    two = unpile.scan(scene, sensor="sr4000", resolution_scale=0.5, threads=2)
    assert np.array_equal(one.points, two.points) and np.array_equal(one.labels, two.labels)
    assert one.visible_fraction == two.visible_fraction


def test_bad_scan_options():
    scene = unpile.load_scene(PILE)
    with pytest.raises(ValueError, match=r"scan: sensor: unknown sensor 'lidar' \(ideal, "):
        unpile.scan(scene, sensor="lidar")
    with pytest.raises(ValueError, match="scan: look_at: coincides with the sensor position"):
        unpile.scan(scene, position=[1, 0, 1], look_at=[1, 0, 1])

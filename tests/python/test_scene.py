"""Scenes: reading, writing, building in code, and bad input."""
import json
import math

import numpy as np
import pytest

import unpile
from conftest import DATA, EXAMPLES, run_cli


def read_json(path):
    with open(path) as f:
        return json.load(f)


def test_save_keeps_unknown_fields_and_notation(tmp_path):
    source = DATA / "io" / "all_shapes.json"
    scene = unpile.load_scene(source)
    out = tmp_path / "copy.json"
    scene.save(out)
    assert read_json(out) == read_json(source)
    assert scene.to_json() == read_json(source)
    assert scene.to_json()["objects"][1]["pose"]["frame_id"] == "map"


def test_ids_and_objects_follow_the_file():
    source = DATA / "io" / "all_shapes.json"
    scene = unpile.load_scene(source)
    file_ids = [o["id"] for o in read_json(source)["objects"]]
    assert scene.ids == file_ids
    assert len(scene) == len(file_ids)
    assert scene.movable_ids == file_ids[1:]
    assert "ell" in scene and "nothing" not in scene

    box = scene.object("box")
    assert box.shape == {"type": "box", "size": [0.6, 0.4, 0.2], "material": "cardboard"}
    assert box.mass == (12.5, 12.5) and box.friction == pytest.approx(0.3)
    assert box.volume == pytest.approx(0.6 * 0.4 * 0.2)
    assert np.allclose(box.orientation, [0, 0, math.sqrt(0.5), math.sqrt(0.5)])  # normalised on read
    assert np.allclose(box.centre_of_mass, [0, 0, 0.1])
    assert scene.object("cyl8").mass == (3, 9)
    assert scene.object("cyl").mass == (2, 40) and scene.object("cyl").friction == pytest.approx(0.7)  # defaults
    assert np.allclose(scene.object("cyl8").orientation, [0, 0, math.sin(0.25), math.cos(0.25)])  # rpy
    assert scene.object("floor").static and not box.static
    with pytest.raises(KeyError, match="nothing"):
        scene.object("nothing")


def test_container_objects_are_listed_with_box_shapes():
    scene = unpile.load_scene(EXAMPLES / "boxes20_truth.json")
    walls = ["floor", "wall_left", "wall_right", "wall_back", "ceiling"]
    assert scene.ids[-5:] == walls
    assert len(scene.movable_ids) == 20
    floor = scene.object("floor")
    assert floor.static and floor.from_container and floor.shape["type"] == "box"
    assert floor.shape["size"][0] > 5.898  # the inside length, walls outside it


def test_poses_are_in_the_files_frame():
    source = DATA / "io" / "yup_scene.json"
    scene = unpile.load_scene(source)
    entry = read_json(source)["objects"][1]
    b1 = scene.object("B1")
    assert np.allclose(b1.position, entry["pose"]["position"])
    assert np.allclose(b1.orientation, entry["pose"]["orientation"])


SHAPES_JSON = {
    "up": [0, 0, 1],
    "objects": [
        {"id": "floor", "shape": {"type": "box", "size": [4, 4, 0.1]}, "pose": {"position": [0, 0, -0.05]},
         "static": True},
        {"id": "A", "shape": {"type": "box", "size": [0.4, 0.4, 0.2]}, "pose": {"position": [0, 0, 0.1]},
         "mass": [1, 50], "friction": 0.6},
        {"id": "C", "shape": {"type": "cylinder", "radius": 0.1, "height": 0.3, "segments": 12},
         "pose": {"position": [0, 0, 0.35], "orientation": [0, 0, 0.3826834, 0.9238795]}, "mass": 4},
        {"id": "R", "shape": {"type": "barrel", "radius": 0.2, "radius_mid": 0.25, "height": 0.6},
         "pose": {"position": [1, 0, 0.3]}},
        {"id": "T", "shape": {"type": "convex", "vertices": [[0, 0, 0], [0.3, 0, 0], [0, 0.3, 0], [0, 0, 0.3]]},
         "pose": {"position": [-1, 0, 0]}},
        {"id": "L", "shape": {"type": "compound", "parts": [
            {"type": "box", "size": [0.6, 0.2, 0.2]},
            {"type": "box", "size": [0.2, 0.2, 0.4], "pose": {"position": [0.2, 0, 0.3]}}]},
         "pose": {"position": [0, 1, 0.1]}},
    ],
}


def build_shapes_in_code():
    scene = unpile.Scene()
    scene.add_box("floor", [4, 4, 0.1], position=[0, 0, -0.05], static=True)
    scene.add_box("A", (0.4, 0.4, 0.2), position=np.array([0, 0, 0.1]), mass=[1, 50], friction=0.6)
    scene.add_cylinder("C", radius=0.1, height=0.3, segments=12, position=[0, 0, 0.35],
                       orientation=[0, 0, 0.3826834, 0.9238795], mass=4)
    scene.add_barrel("R", radius=0.2, radius_mid=0.25, height=0.6, position=[1, 0, 0.3])
    scene.add_convex("T", np.array([[0, 0, 0], [0.3, 0, 0], [0, 0.3, 0], [0, 0, 0.3]]), position=[-1, 0, 0])
    scene.add_compound("L", [{"type": "box", "size": [0.6, 0.2, 0.2]},
                             {"type": "box", "size": [0.2, 0.2, 0.4], "pose": {"position": [0.2, 0, 0.3]}}],
                       position=[0, 1, 0.1])
    return scene


def test_building_in_code_equals_loading_the_same_json(tmp_path):
    built = build_shapes_in_code()
    path = tmp_path / "shapes.json"
    path.write_text(json.dumps(SHAPES_JSON))
    loaded = unpile.load_scene(path)
    assert built.to_json() == loaded.to_json()
    for id in loaded.ids:
        a, b = built.object(id), loaded.object(id)
        assert (a.position, a.orientation, a.mass, a.friction, a.volume, a.centre_of_mass) == \
               (b.position, b.orientation, b.mass, b.friction, b.volume, b.centre_of_mass)
    # The model is the same, not only the JSON: the CLI's analysis of the file is the built scene's.
    assert unpile.analyze(built).to_json() == unpile.analyze(loaded).to_json()


def test_built_scene_saves_a_file_the_cli_reads(tmp_path):
    scene = unpile.Scene()
    scene.add_container("iso20", position=[-3, 0, -0.2])
    scene.add_box("low", [0.5, 0.5, 0.4], position=[-2, 0, 0.0])
    scene.add_box("high", [0.5, 0.5, 0.4], position=[-2, 0, 0.4], mass=[5, 30])
    path = tmp_path / "built.json"
    scene.save(path)
    assert read_json(path)["container"] == {"type": "iso20", "position": [-3, 0, -0.2]}
    done = run_cli("validate", path)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["objects"] == len(scene) == 7
    assert unpile.analyze(scene).to_json() == json.loads(run_cli("analyze", path).stdout)
    assert unpile.analyze(scene).safest == ["high"]


def test_scene_from_json_text_and_dict_agree():
    text = json.dumps(SHAPES_JSON)
    assert unpile.scene_from_json(text).to_json() == unpile.scene_from_json(SHAPES_JSON).to_json() == SHAPES_JSON


BAD_FILES = ["bad_coplanar.json", "bad_duplicate.json", "bad_infinite.json", "bad_json.json",
             "bad_quaternion.json", "bad_size.json"]


@pytest.mark.parametrize("name", BAD_FILES)
def test_bad_files_raise_the_clis_message(name):
    path = DATA / "cli" / name
    done = run_cli("validate", path)
    assert done.returncode == 2
    with pytest.raises(ValueError) as error:
        unpile.load_scene(path)
    assert str(error.value) == done.stderr.strip()


def test_bad_field_names_file_object_and_field():
    scene = unpile.Scene()
    with pytest.raises(ValueError, match=r"^<scene>: object 'B1': field 'shape.size': extents must be positive$"):
        scene.add_box("B1", [1, -1, 1], position=[0, 0, 0])
    with pytest.raises(ValueError, match=r"object 'B2': field 'pose.position'"):
        scene.add_box("B2", [1, 1, 1], position=[0, 0])
    with pytest.raises(ValueError, match=r"^pile.json: object 'N': field 'shape.size\[1\]': not a finite number$"):
        unpile.scene_from_json({"objects": [{"id": "N", "shape": {"type": "box", "size": [1, math.nan, 1]},
                                             "pose": {"position": [0, 0, 0]}}]}, name="pile.json")
    with pytest.raises(ValueError, match=r"^<json>: unreadable JSON"):
        unpile.scene_from_json("{ not json")
    with pytest.raises(ValueError, match="cannot open the file"):
        unpile.load_scene("/nonexistent/scene.json")


def test_failed_edit_leaves_the_scene_as_it_was():
    scene = build_shapes_in_code()
    before = scene.to_json()
    with pytest.raises(ValueError, match=r"object 'A': field 'id': duplicate id"):
        scene.add_box("A", [1, 1, 1], position=[5, 5, 5])
    with pytest.raises(ValueError, match="container"):
        scene.add_container("iso40")
    assert scene.to_json() == before and len(scene) == len(SHAPES_JSON["objects"])

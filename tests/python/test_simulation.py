"""generate and oracle: physics-settled piles and removal ground truth, as the CLI makes them."""
import pytest

import unpile
from conftest import DATA, cli_json


def test_generate_is_deterministic_per_seed_and_equals_the_cli():
    first = unpile.generate(kind="box", objects=4, seed=3)
    assert first.to_json() == unpile.generate(kind="box", objects=4, seed=3).to_json()
    assert first.to_json() == cli_json("generate", "--kind", "box", "--objects", 4, "--seed", 3)
    assert first.to_json() != unpile.generate(kind="box", objects=4, seed=4).to_json()
    assert len(first.movable_ids) + len(first.to_json()["generation"]["settling"]["lost"]) == 4


def test_generate_options_reach_the_pile():
    pile = unpile.generate(kind="cylinder", objects=3, seed=2, container="floor", mass=7.5, friction=(0.6, 0.6),
                           segments=12)
    assert pile.to_json() == cli_json("generate", "--kind", "cylinder", "--objects", 3, "--seed", 2,
                                      "--container", "floor", "--mass", "7.5", "--friction", "0.6", "--segments", 12)
    for id in pile.movable_ids:
        o = pile.object(id)
        assert o.mass == (7.5, 7.5) and o.friction == pytest.approx(0.6)
        assert o.shape["type"] == "cylinder" and o.shape["segments"] == 12


@pytest.mark.parametrize("kwargs, message", [
    ({"kind": "sphere"}, "sphere"),
    ({"container": "ship"}, "ship"),
    ({"mass": (1, 2, 3)}, "generate: mass: expected a number or"),
    ({"objects": 0}, "objects"),
])
def test_generate_rejects_bad_options(kwargs, message):
    with pytest.raises(ValueError, match=message):
        unpile.generate(**kwargs)


def test_oracle_equals_the_cli_and_names_what_moved():
    path = DATA / "analysis" / "stack3.json"
    oracle = unpile.oracle(unpile.load_scene(path))
    assert oracle.to_json() == cli_json("oracle", path)
    # Physics, not statics: taking out the bottom of a stack drops the two above it.
    moved = {r.removed: r.moved for r in oracle.removals}
    assert moved == {"A": ["B", "C"], "B": ["C"], "C": []}
    assert oracle.control_moved == []


def test_oracle_of_chosen_removals():
    scene = unpile.load_scene(DATA / "analysis" / "stack3.json")
    oracle = unpile.oracle(scene, removals=["B"], threads=1)
    assert [(r.removed, r.moved) for r in oracle.removals] == [("B", ["C"])]
    with pytest.raises(ValueError, match="'floor' is static"):
        unpile.oracle(scene, removals=["floor"])
    with pytest.raises(KeyError, match="Z"):
        unpile.oracle(scene, removals=["Z"])

"""refine, analyze and plan: the same reports as the CLI, with ids."""
import threading
import time

import numpy as np
import pytest

import unpile
from conftest import DATA, EXAMPLES, cli_json, run_cli, without

ANALYSIS = DATA / "analysis"


@pytest.mark.parametrize("path", sorted(ANALYSIS.glob("*.json")) + [EXAMPLES / "boxes20_truth.json",
                                                                    DATA / "io" / "yup_scene.json"],
                         ids=lambda p: p.stem)
def test_analyze_equals_the_cli(path):
    assert unpile.analyze(unpile.load_scene(path)).to_json() == cli_json("analyze", path)


@pytest.mark.parametrize("kwargs, flags", [
    ({"analysis": "local"}, ["--analysis", "local"]),
    ({"friction_model": "thesis", "failure_scope": "component"},
     ["--friction-model", "thesis", "--failure-scope", "component"]),
    ({"contact_tolerance": 0.01, "friction_edges": 4, "vertical_tolerance_deg": 5},
     ["--contact-tolerance", "0.01", "--friction-edges", "4", "--vertical-tolerance-deg", "5"]),
])
def test_analysis_options_mean_what_the_cli_flags_mean(kwargs, flags):
    path = EXAMPLES / "boxes20_truth.json"
    assert unpile.analyze(unpile.load_scene(path), **kwargs).to_json() == cli_json("analyze", path, *flags)


def test_stack_of_three_by_id():
    # Analytic: in a stack A < B < C on the floor, A supports B and C, B supports C, C is the only safe one.
    analysis = unpile.analyze(unpile.load_scene(ANALYSIS / "stack3.json"))
    assert analysis.equilibrium and analysis.unstable == [] and analysis.marginal == []
    assert analysis.friction_model == "thesis" and analysis.friction_scale == 1.0
    assert analysis.safest == ["C"]
    costs = {o.id: (o.cost, o.supports, o.safe, o.determined) for o in analysis.objects}
    assert costs == {"A": (2, ["B", "C"], False, True), "B": (1, ["C"], False, True), "C": (0, [], True, True)}
    assert analysis.object("B").supports == ["C"]
    with pytest.raises(KeyError):
        analysis.object("floor")  # static: never removed
    direct = {(s.supporter, s.supported) for s in analysis.support if s.direct}
    assert direct == {("floor", "A"), ("A", "B"), ("B", "C")}
    assert ("B", "A") in analysis.act and ("C", "B") in analysis.act
    contact = next(c for c in analysis.contacts if {c.a, c.b} == {"A", "B"})
    assert contact.type == "face-face"
    assert contact.points.shape == (4, 3) and contact.points.dtype == np.float64
    assert np.allclose(contact.points[:, 2], 0.2)  # the plane between A and B
    assert np.allclose(np.abs(contact.normal), [0, 0, 1])


def test_results_keep_the_scene_they_were_computed_on():
    scene = unpile.load_scene(ANALYSIS / "stack3.json")
    analysis = unpile.analyze(scene)
    scene.add_box("D", [0.4, 0.4, 0.2], position=[0, 0, 0.7])
    assert analysis.safest == ["C"]
    assert unpile.analyze(scene).safest == ["D"]


def test_same_answer_on_any_number_of_threads():
    scene = unpile.load_scene(EXAMPLES / "boxes20_truth.json")
    assert unpile.analyze(scene, threads=1).to_json() == unpile.analyze(scene, threads=2).to_json()
    assert unpile.plan(scene, threads=1).to_json() == unpile.plan(scene, threads=2).to_json()


@pytest.mark.parametrize("path", [EXAMPLES / "boxes20_truth.json", ANALYSIS / "staircase.json"],
                         ids=lambda p: p.stem)
def test_plan_equals_the_cli(path):
    plan = unpile.plan(unpile.load_scene(path))
    report = cli_json("plan", path)
    assert plan.to_json() == report
    assert [(s.remove, s.cost) for s in plan.steps] == [(s["remove"], s["cost"]) for s in report["steps"]]
    assert plan.outcome == report["outcome"] and plan.complete == report["complete"]


def test_plan_removes_every_box_of_a_stack_top_first():
    plan = unpile.plan(unpile.load_scene(ANALYSIS / "stack3.json"))
    assert [s.remove for s in plan.steps] == ["C", "B", "A"]
    assert plan.complete and plan.outcome == "complete" and len(plan) == 3


@pytest.mark.parametrize("kwargs, flags", [({}, []), ({"method": "dls", "settle": False}, ["--method", "dls",
                                                                                            "--no-settle"])])
def test_refine_equals_the_cli(kwargs, flags):
    path = EXAMPLES / "boxes20_detected.json"
    result = unpile.refine(unpile.load_scene(path), **kwargs)
    report = cli_json("refine", path, *flags)
    mine = result.to_json()
    assert without(mine, "refinement") == without(report, "refinement")
    assert without(mine["refinement"], "seconds") == without(report["refinement"], "seconds")
    assert result.success == report["refinement"]["success"] and result.method == report["refinement"]["method"]
    assert result.nodes == report["refinement"]["nodes"]
    assert set(result.translations) == set(unpile.load_scene(path).movable_ids)


def test_refine_then_analyze_equals_the_cli_chain(tmp_path):
    path = EXAMPLES / "boxes20_detected.json"
    refined_file = tmp_path / "refined.json"
    assert run_cli("refine", path, "--out", refined_file).returncode == 0
    refined = unpile.refine(unpile.load_scene(path)).scene
    assert "refinement" in refined.to_json()
    assert unpile.analyze(refined).to_json() == cli_json("analyze", refined_file)
    assert unpile.plan(refined).to_json() == cli_json("plan", refined_file)


def test_refine_resolves_an_overlap():
    scene = unpile.load_scene(DATA / "cli" / "overlap.json")
    result = unpile.refine(scene, settle=False)
    assert result.initial_overlaps > 0 and result.success and result.remaining_overlaps == 0
    assert result.total_translation == pytest.approx(sum(np.linalg.norm(t) for t in result.translations.values()))


@pytest.mark.parametrize("call, message", [
    (lambda s: unpile.analyze(s, analysis="global"), r"analyze: analysis: unknown value 'global' \(cascade, local\)"),
    (lambda s: unpile.analyze(s, friction_edges=2), "analyze: friction_edges: must be between 3 and 64"),
    (lambda s: unpile.analyze(s, contact_tolerance=0), "analyze: contact_tolerance: must be positive"),
    (lambda s: unpile.plan(s, friction_model="coulomb"), "plan: friction_model: unknown value 'coulomb'"),
    (lambda s: unpile.refine(s, method="bfs"), "refine: method: unknown value 'bfs'"),
    (lambda s: unpile.refine(s, max_nodes=0), "refine: max_nodes: must be positive"),
])
def test_bad_options_raise_value_error_naming_the_option(call, message):
    with pytest.raises(ValueError, match=message):
        call(unpile.load_scene(ANALYSIS / "stack3.json"))


def test_long_calls_release_the_gil():
    # A plan of a settled 50-object pile takes about half a second: long enough to
    # see the other thread run in its middle, whatever the machine's load.
    scene = unpile.load_scene(DATA / "settled" / "mix50.json")
    span = []

    def work():
        start = time.monotonic()
        unpile.plan(scene, threads=1)
        span.extend([start, time.monotonic()])

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.monotonic())
    worker.join()
    start, end = span
    # With the GIL held for the whole plan, this thread could not have run in its middle.
    middle = [t for t in ticks if start + 0.2 * (end - start) < t < end - 0.2 * (end - start)]
    assert end - start > 0.05 and len(middle) > 100

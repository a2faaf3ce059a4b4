"""docs/schema against what unpile really reads and writes (docs/format.md).

Every bundled scene is validated against scene.schema.json, and every report the
CLI writes, on the bundled examples, against its schema, with python3-jsonschema
as the independent judge. Deliberately wrong documents must be rejected, so that
the schemas are not vacuous.
"""
import copy
import json
import os
import subprocess

import jsonschema
import pytest

from schemas import REPO, SCHEMAS, errors

BINARY = os.environ.get("UNPILE_BINARY", str(REPO / "build" / "bin" / "unpile"))
EXAMPLES = REPO / "examples"
DATA = REPO / "tests" / "data"


def unpile(*args, cwd=None):
    """Runs the CLI; returns stdout. Any exit status but 0 fails the test."""
    r = subprocess.run([BINARY, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, f"unpile {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}"
    return r.stdout


def assert_valid(schema, document):
    problems = errors(schema, document)
    assert not problems, f"{schema}:\n" + "\n".join(problems[:10])


def assert_invalid(schema, document):
    assert errors(schema, document), f"{schema} accepts a document it must reject"


# --- the schemas themselves ---------------------------------------------------

@pytest.mark.parametrize("name", sorted(SCHEMAS))
def test_schema_is_valid_draft_2020_12(name):
    jsonschema.Draft202012Validator.check_schema(SCHEMAS[name])
    assert SCHEMAS[name]["$schema"] == "https://json-schema.org/draft/2020-12/schema"


# --- bundled scenes -----------------------------------------------------------

# Files under tests/data that unpile must reject, and whether the fault is one a
# schema can express (a structural one) or one only unpile checks.
REJECTED = {
    "bad_json.json": None,  # not JSON: nothing to validate
    "bad_size.json": "structural",  # a negative box extent
    "bad_infinite.json": "semantic",  # 1e999: Python reads it as infinity, a number to a schema
    "bad_duplicate.json": "semantic",  # ids unique within a scene
    "bad_coplanar.json": "semantic",  # 4 coplanar vertices span no volume
    "bad_quaternion.json": "semantic",  # a zero quaternion
}


def bundled_json():
    return sorted(EXAMPLES.glob("*.json")) + sorted(DATA.rglob("*.json"))


def load_scene(path):
    """The document, when the file is a scene (a JSON object with an objects array); else None."""
    try:
        document = json.loads(path.read_text())
    except json.JSONDecodeError:
        return None
    return document if isinstance(document, dict) and isinstance(document.get("objects"), list) else None


@pytest.mark.parametrize("path", bundled_json(), ids=lambda p: str(p.relative_to(REPO)))
def test_bundled_scene_matches_scene_schema(path):
    scene = load_scene(path)
    fault = REJECTED.get(path.name, "none")
    if scene is None:
        assert fault is None, f"{path}: not a scene, yet not listed as one to skip"
        pytest.skip("not a scene: unreadable JSON")
    if fault == "structural":
        assert_invalid("scene.schema.json", scene)
    else:
        assert_valid("scene.schema.json", scene)
    if "generation" in scene:  # a pile made by unpile generate
        assert_valid("generate.schema.json", scene)


@pytest.mark.parametrize("name", sorted(REJECTED))
def test_deliberately_bad_scene_is_rejected_by_unpile(name):
    r = subprocess.run([BINARY, "validate", DATA / "cli" / name], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    assert r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1


# --- every report the CLI writes ----------------------------------------------

class Outputs:
    """The CLI's outputs on the bundled examples, each made once (some feed others)."""

    def __init__(self, folder):
        self.dir = folder
        self.made = {}

    def once(self, key, make):
        if key not in self.made:
            self.made[key] = make()
        return self.made[key]

    def report(self, what):
        """The output REPORTS names `what` (shared by the tests; copy before changing it)."""
        return self.once(("report", what), lambda: MAKERS[what](self))

    def stdout(self, *args):
        return json.loads(unpile(*args, cwd=self.dir))

    def file(self, name, *args):
        """Runs the command with --out NAME; the file it wrote."""
        unpile(*args, "--out", name, cwd=self.dir)
        return json.loads((self.dir / name).read_text())

    def refined(self):
        return self.once("refined", lambda: self.file("refined.json", "refine", DETECTED))

    def named_detected(self):
        """boxes20_detected.json with every pose in the geometry_msgs/Pose named form."""
        def make():
            scene = json.loads(DETECTED.read_text())
            for entry in scene["objects"]:
                pose = entry["pose"]
                pose["position"] = dict(zip("xyz", pose["position"]))
                if "orientation" in pose:
                    pose["orientation"] = dict(zip("xyzw", pose["orientation"]))
            path = self.dir / "named.json"
            path.write_text(json.dumps(scene))
            return path
        return self.once("named", make)

    def pile(self):
        return self.once("pile", lambda: self.file("pile.json", "generate", "--objects", 6, "--seed", 3))

    def index(self):
        def make():
            unpile("generate", "--count", 2, "--objects", 6, "--out-dir", "dataset", cwd=self.dir)
            return json.loads((self.dir / "dataset" / "index.json").read_text())
        return self.once("index", make)

    def agreement(self):
        """agree on the dataset, keeping the oracle reports in oracles/."""
        def make():
            self.index()
            return self.file("agree.json", "agree", "dataset/index.json", "--oracle-dir", "oracles", *SHORT)
        return self.once("agreement", make)

    def learning_csv(self):
        """A synthetic dataset CSV (unpile dataset's columns) of 12 piles, label h_x < h_y."""
        def make():
            header = ("pile,kind,set,x,y,sigma,d,h_x,h_y,bb_xmin,bb_ymin,bb_zmin,bb_xmax,bb_ymax,bb_zmax,"
                      "dbaf_x_xm,dbaf_x_xp,dbaf_x_ym,dbaf_x_yp,dbaf_x_zm,dbaf_x_zp,"
                      "dbaf_y_xm,dbaf_y_xp,dbaf_y_ym,dbaf_y_yp,dbaf_y_zm,dbaf_y_zp,label")
            rows = [header]
            for k in range(240):
                f = [((k * 7919 + j * 104729) % 1000) / 1000 for j in range(20)]
                rows.append(f"p{k % 12},box,0,A,B,0.1,0.25," + ",".join(map(str, f)) + f",{int(f[0] < f[1])}")
            (self.dir / "learn.csv").write_text("\n".join(rows) + "\n")
        return self.once("learning_csv", make)

    def learned(self, *extra):
        self.learning_csv()
        unpile("learn", "learn.csv", "--model", "gbdt", "--out", "learned.model", "--report", "learn.json",
               "--folds", 2, *extra, cwd=self.dir)
        return json.loads((self.dir / "learn.json").read_text())

    def evaluated(self):
        """evaluate on 12 sets of three objects (every ordered pair, label h_x < h_y), with a learning curve."""
        def make():
            self.learned()
            header = (self.dir / "learn.csv").read_text().splitlines()[0]
            rows = [header]
            for k in range(12):
                heights = {"A": (k % 5) / 5, "B": (k % 3) / 3, "C": (k % 7) / 7}
                for x in "ABC":
                    for y in "ABC":
                        if x != y:
                            f = [heights[x], heights[y]] + [((k * 31 + j * 17) % 100) / 100 for j in range(18)]
                            rows.append(f"q{k},{'box' if k % 2 else 'mix'},0,{x},{y},0.1,0.25," +
                                        ",".join(map(str, f)) + f",{int(f[0] < f[1])}")
            (self.dir / "eval.csv").write_text("\n".join(rows) + "\n")
            unpile("evaluate", "--data", "eval.csv", "--model", "learned.model", "--out-dir", "evaluated",
                   "--curve-data", "learn.csv", "--curve-fractions", 0.75, 1, "--curve-folds", 2, cwd=self.dir)
            return json.loads((self.dir / "evaluated" / "evaluate.json").read_text())
        return self.once("evaluated", make)

    def probabilities(self):
        """P(SUPP) for every ordered pair of STACK's objects, as decide --probabilities reads them."""
        def make():
            ids = ["A", "B", "C"]
            pairs = [{"from": a, "to": b, "p": 0.9 if ids.index(a) < ids.index(b) else 0.2}
                     for a in ids for b in ids if a != b]
            path = self.dir / "probabilities.json"
            path.write_text(json.dumps({"pairs": pairs}))
            return path
        return self.once("probabilities", make)

    def scan(self):
        def make():
            unpile("scan", EXAMPLES / "boxes20_truth.json", "--sensor", "kinect", "--resolution-scale", 0.1,
                   "--out", "cloud.pcd", "--report", "scan.json", "--scene-out", "scanned.json", cwd=self.dir)
            return json.loads((self.dir / "scan.json").read_text())
        return self.once("scan", make)


TRUTH, DETECTED, NOISY = (EXAMPLES / f"boxes20_{k}.json" for k in ("truth", "detected", "noisy"))
STACK = DATA / "analysis" / "stack3.json"  # A under B under C
SHORT = ("--duration", 0.5)  # short simulations: the reports' form is under test, not their answers

# (what, schema, how to get it from Outputs)
REPORTS = [
    ("analyze truth", "analyze.schema.json", lambda o: o.stdout("analyze", TRUTH)),
    ("analyze noisy: cannot stand", "analyze.schema.json", lambda o: o.stdout("analyze", NOISY)),
    ("analyze --verify 1", "analyze.schema.json", lambda o: o.stdout("analyze", TRUTH, "--verify", 1)),
    ("analyze --analysis local", "analyze.schema.json", lambda o: o.stdout("analyze", TRUTH, "--analysis", "local")),
    ("analyze tent: edge contacts", "analyze.schema.json", lambda o: o.stdout("analyze", DATA / "analysis/tent.json")),
    ("analyze y up", "analyze.schema.json", lambda o: o.stdout("analyze", DATA / "io/yup_scene.json")),
    ("analyze mixed shapes", "analyze.schema.json", lambda o: o.stdout("analyze", DATA / "io/all_shapes.json")),
    ("analyze mesh shapes", "analyze.schema.json", lambda o: o.stdout("analyze", DATA / "io/mesh_shapes.json")),
    ("analyze contact band", "analyze.schema.json",
     lambda o: o.stdout("analyze", DATA / "settled/box49_band.json", "--threads", 1)),
    ("plan truth", "plan.schema.json", lambda o: o.stdout("plan", TRUTH)),
    ("plan noisy: stops", "plan.schema.json", lambda o: o.stdout("plan", NOISY)),
    ("plan lever: held", "plan.schema.json", lambda o: o.stdout("plan", DATA / "analysis/lever.json")),
    ("refine detected", "refine.schema.json", lambda o: o.refined()),
    ("refine --method astar", "refine.schema.json", lambda o: o.stdout("refine", DETECTED, "--method", "astar")),
    ("refine --method dls", "refine.schema.json", lambda o: o.stdout("refine", DETECTED, "--method", "dls")),
    ("refine --method slp --no-settle", "refine.schema.json",
     lambda o: o.stdout("refine", NOISY, "--method", "slp", "--no-settle")),
    ("refine named poses", "refine.schema.json", lambda o: o.stdout("refine", o.named_detected())),
    ("refine floorless", "refine.schema.json", lambda o: o.stdout("refine", DATA / "refine" / "floorless_yup.json")),
    ("run --out", "run.schema.json", lambda o: o.file("run.json", "run", DETECTED)),
    ("validate overlapping", "validate.schema.json", lambda o: o.stdout("validate", DATA / "cli/overlap.json")),
    ("validate container", "validate.schema.json", lambda o: o.stdout("validate", TRUTH)),
    ("compare", "compare.schema.json",
     lambda o: (o.refined(), o.stdout("compare", "refined.json", TRUTH, "--initial", DETECTED))[1]),
    ("perturb", "scene.schema.json", lambda o: o.stdout("perturb", TRUTH, "--sigma-t", 0.05, "--sigma-r", 5, "--seed", 1)),
    ("generate", "generate.schema.json", lambda o: o.pile()),
    ("generate --kind mix --container pallet", "generate.schema.json",
     lambda o: o.stdout("generate", "--kind", "mix", "--objects", 6, "--seed", 2, "--container", "pallet")),
    ("generate --count 2 index.json", "index.schema.json", lambda o: o.index()),
    ("generate --count 2 pile", "generate.schema.json",
     lambda o: json.loads((o.dir / "dataset" / o.index()["piles"][0]["file"]).read_text())),
    ("oracle", "oracle.schema.json", lambda o: (o.pile(), o.stdout("oracle", "pile.json", *SHORT))[1]),
    ("oracle --agree", "agree.schema.json",
     lambda o: (o.pile(), o.stdout("oracle", "pile.json", "--agree", *SHORT))[1]),
    ("agree index.json", "agree.schema.json", lambda o: o.agreement()),
    ("agree --oracle-dir: a stored oracle report", "oracle.schema.json",
     lambda o: (o.agreement(), json.loads((o.dir / "oracles" / "box-000001.oracle.json").read_text()))[1]),
    ("agree --merge", "agree.schema.json",
     lambda o: (o.agreement(), o.stdout("agree", "--merge", "agree.json", "agree.json"))[1]),
    ("scan --report", "scan.schema.json", lambda o: o.scan()),
    ("scan --no-noise --no-visibility", "scan.schema.json",
     lambda o: o.stdout("scan", TRUTH, "--resolution-scale", 0.1, "--no-noise", "--no-visibility")),
    ("scan --scene-out", "scene.schema.json", lambda o: (o.scan(), json.loads((o.dir / "scanned.json").read_text()))[1]),
    ("learn", "learn.schema.json", lambda o: o.learned()),
    ("learn --test", "learn.schema.json", lambda o: o.learned("--test", "learn.csv")),
    ("evaluate --curve-data", "evaluate.schema.json", lambda o: o.evaluated()),
    ("worlds --objects 5", "worlds.schema.json", lambda o: o.stdout("worlds", "--objects", 5)),
    ("decide --complete", "decide.schema.json", lambda o: o.stdout("decide", TRUTH, "--complete")),
    ("decide --complete: cannot stand", "decide.schema.json", lambda o: o.stdout("decide", NOISY, "--complete")),
    ("decide --probabilities", "decide.schema.json", lambda o: o.stdout("decide", STACK, "--probabilities", o.probabilities())),
    ("decide --method sampled", "decide.schema.json",
     lambda o: o.stdout("decide", STACK, "--probabilities", o.probabilities(), "--method", "sampled", "--samples", 200)),
    ("decide --method drop-lowest", "decide.schema.json",
     lambda o: o.stdout("decide", STACK, "--probabilities", o.probabilities(), "--method", "drop-lowest", "--keep", 2)),
]
MAKERS = {what: make for what, _, make in REPORTS}


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    return Outputs(tmp_path_factory.mktemp("cli"))


@pytest.mark.parametrize("what,schema", [r[:2] for r in REPORTS], ids=[r[0] for r in REPORTS])
def test_cli_output_matches_its_schema(outputs, what, schema):
    assert_valid(schema, outputs.report(what))


def test_reports_exercise_the_optional_fields(outputs):
    """The reports above reach the schemas' optional branches, so those are checked too."""
    made = {what: outputs.report(what) for what in MAKERS}
    text = {what: json.dumps(doc) for what, doc in made.items()}
    for key in ("verified_moved", "undetermined_because", "hold", "note", "settle_lps", "displaced", "pairs",
                "standard_error", "marginal", "determined", "sampling"):
        assert any(f'"{key}"' in t for t in text.values()), key
    analyses = [doc for what, doc in made.items() if what.startswith("analyze")]
    assert {c["type"] for a in analyses for c in a["contacts"]} == {"face-face", "edge-face", "vertex-face", "edge-edge"}
    assert {a["equilibrium"] for a in analyses} == {True, False}
    assert {doc["outcome"] for what, doc in made.items() if what.startswith("plan")} >= {"complete", "cannot_stand"}
    assert made["refine named poses"]["objects"][0]["pose"]["position"].keys() == {"x", "y", "z"}
    assert made["refine floorless"]["refinement"]["unsupported"]
    assert not made["refine detected"]["refinement"]["unsupported"]
    assert made["scan --no-noise --no-visibility"]["objects"][0]["visible_fraction"] is None
    assert made["decide --method drop-lowest"]["objects"][0]["expected_cost"] is None
    assert {doc["case"] for what, doc in made.items() if what.startswith("decide")} == {"complete", "incomplete"}


# --- the schemas reject what is wrong -------------------------------------------

def _set(path, value):
    def mutate(doc):
        *parents, last = path
        for key in parents:
            doc = doc[key]
        doc[last] = value
    return mutate


def _delete(path):
    def mutate(doc):
        *parents, last = path
        for key in parents:
            doc = doc[key]
        del doc[last]
    return mutate


COMPOUND = {"type": "compound", "parts": [{"type": "box", "size": [1, 1, 1]}]}
WRONG = [
    ("learn: unknown learner", "learn.schema.json", "learn", _set(["learner"], "knn")),
    ("learn: accuracy above 1", "learn.schema.json", "learn", _set(["test", "accuracy"], 1.5)),
    ("learn: no held_out", "learn.schema.json", "learn", _delete(["held_out"])),
    ("object without id", "scene.schema.json", "perturb", _delete(["objects", 0, "id"])),
    ("empty id", "scene.schema.json", "perturb", _set(["objects", 0, "id"], "")),
    ("orientation of 3 numbers", "scene.schema.json", "perturb", _set(["objects", 0, "pose", "orientation"], [0, 0, 1])),
    ("named orientation without w", "scene.schema.json", "perturb",
     _set(["objects", 0, "pose", "orientation"], {"x": 0, "y": 0, "z": 0})),
    ("orientation and rpy", "scene.schema.json", "perturb", _set(["objects", 0, "pose", "rpy"], [0, 0, 0])),
    ("pose without position", "scene.schema.json", "perturb", _delete(["objects", 0, "pose", "position"])),
    ("unknown shape type", "scene.schema.json", "perturb", _set(["objects", 0, "shape", "type"], "sphere")),
    ("box without size", "scene.schema.json", "perturb", _delete(["objects", 0, "shape", "size"])),
    ("compound in a compound", "scene.schema.json", "perturb",
     _set(["objects", 0, "shape"], {"type": "compound", "parts": [COMPOUND]})),
    ("compound without parts", "scene.schema.json", "perturb",
     _set(["objects", 0, "shape"], {"type": "compound", "parts": []})),
    ("2 segments", "scene.schema.json", "perturb",
     _set(["objects", 0, "shape"], {"type": "cylinder", "radius": 0.1, "height": 0.2, "segments": 2})),
    ("zero mass", "scene.schema.json", "perturb", _set(["objects", 0, "mass"], 0)),
    ("mass of 3 numbers", "scene.schema.json", "perturb", _set(["objects", 0, "mass"], [1, 2, 3])),
    ("negative friction", "scene.schema.json", "perturb", _set(["objects", 0, "friction"], -0.1)),
    ("static as a string", "scene.schema.json", "perturb", _set(["objects", 0, "static"], "yes")),
    ("unknown material", "scene.schema.json", "perturb", _set(["objects", 0, "material"], "plastic")),
    ("reflectivity above 1", "scene.schema.json", "perturb", _set(["objects", 0, "material"], {"reflectivity": 1.5})),
    ("zero up", "scene.schema.json", "perturb", _set(["up"], [0, 0, 0])),
    ("unknown container", "scene.schema.json", "perturb", _set(["container", "type"], "iso40")),
    ("no objects", "scene.schema.json", "perturb", _delete(["objects"])),
    ("contact of unknown type", "analyze.schema.json", "analyze truth", _set(["contacts", 0, "type"], "face-edge")),
    ("contact normal of 2 numbers", "analyze.schema.json", "analyze truth", _set(["contacts", 0, "normal"], [0, 1])),
    ("negative cost", "analyze.schema.json", "analyze truth", _set(["objects", 0, "cost"], -1)),
    ("unknown friction model", "analyze.schema.json", "analyze truth", _set(["friction_model"], "coulomb")),
    ("undetermined without a reason", "analyze.schema.json", "analyze truth", _set(["objects", 0, "determined"], False)),
    ("unknown plan outcome", "plan.schema.json", "plan truth", _set(["outcome"], "done")),
    ("refined scene without refinement", "refine.schema.json", "refine detected", _delete(["refinement"])),
    ("unknown refine method", "refine.schema.json", "refine detected", _set(["refinement", "method"], "auto")),
    ("settling without its reach", "refine.schema.json", "refine detected", _delete(["refinement", "settle_reach"])),
    ("unsupported not a list of ids", "refine.schema.json", "refine floorless",
     _set(["refinement", "unsupported"], [1])),
    ("run analysis without safest", "run.schema.json", "run --out", _delete(["analysis", "safest"])),
    ("run scene object without shape", "run.schema.json", "run --out", _delete(["scene", "objects", 0, "shape"])),
    ("negative overlap depth", "validate.schema.json", "validate overlapping", _set(["overlaps", 0, "depth"], -0.1)),
    ("negative ipe", "compare.schema.json", "compare", _set(["ipe"], -1.0)),
    ("rpe in degrees", "compare.schema.json", "compare", _set(["units", "rpe"], "deg")),
    ("negative oracle translation", "oracle.schema.json", "oracle", _set(["removals", 0, "max_translation"], -1.0)),
    ("unknown contact normal", "oracle.schema.json", "oracle", _set(["oracle", "contact_normal"], "gjk")),
    ("precision as a string", "agree.schema.json", "agree index.json",
     _set(["total", "local", "removal", "precision"], "1.0")),
    ("unknown disagreement cause", "agree.schema.json", "agree index.json",
     _set(["total", "local", "pair_disagreements_by_cause", "fell"], 1)),
    ("visible fraction above 1", "scan.schema.json", "scan --report", _set(["objects", 0, "visible_fraction"], 1.5)),
    ("index pile of unknown kind", "index.schema.json", "generate --count 2 index.json", _set(["piles", 0, "kind"], "cube")),
    ("worlds: all as a string", "worlds.schema.json", "worlds --objects 5", _set(["all"], "1048576")),
    ("decide: unknown method", "decide.schema.json", "decide --probabilities", _set(["method"], "auto")),
    ("decide: probability above 1", "decide.schema.json", "decide --probabilities", _set(["pairs", 0, "p"], 1.5)),
    ("decide: sampled without sampling", "decide.schema.json", "decide --method sampled", _delete(["sampling"])),
    ("decide: complete of two worlds", "decide.schema.json", "decide --complete", _set(["worlds"], 2)),
    ("decide: negative expected cost", "decide.schema.json", "decide --probabilities",
     _set(["objects", 0, "expected_cost"], -0.5)),
    ("generated pile without settling", "generate.schema.json", "generate", _delete(["generation", "settling"])),
]

# Extensions the schemas must allow: fields kept by unpile, and planned report fields.
RIGHT = [
    ("unknown fields everywhere", "scene.schema.json", "perturb",
     lambda d: (d["objects"][0].update(sku=42), d["objects"][0]["pose"].update(frame_id="map"))),
    ("named pose", "scene.schema.json", "perturb",
     _set(["objects", 0, "pose"], {"position": {"x": 1, "y": 2, "z": 0.5}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}})),
    ("named container position", "scene.schema.json", "perturb", _set(["container", "position"], {"x": 0, "y": 0, "z": 0})),
    ("undefined precision as null", "agree.schema.json", "agree index.json",
     _set(["total", "local", "removal", "precision"], None)),
    ("undefined recall as null", "agree.schema.json", "agree index.json", _set(["piles", 0, "local", "pair", "recall"], None)),
]


def _mutated(outputs, base, mutate):
    original = outputs.report(base)
    doc = copy.deepcopy(original)
    mutate(doc)
    assert doc != original
    return original, doc


@pytest.mark.parametrize("what,schema,base,mutate", WRONG, ids=[w[0] for w in WRONG])
def test_schema_rejects_a_wrong_document(outputs, what, schema, base, mutate):
    original, wrong = _mutated(outputs, base, mutate)
    assert_valid(schema, original)
    assert_invalid(schema, wrong)


@pytest.mark.parametrize("what,schema,base,mutate", RIGHT, ids=[r[0] for r in RIGHT])
def test_schema_accepts_an_extension(outputs, what, schema, base, mutate):
    _, extended = _mutated(outputs, base, mutate)
    assert_valid(schema, extended)

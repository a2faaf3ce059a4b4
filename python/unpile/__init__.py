"""unpile: which object a robot can take out of a pile without moving the others.

Support analysis by static equilibrium (Mojtahedzadeh, Örebro 2016) with the
same options and the same JSON reports as the `unpile` command line:

    import unpile
    scene = unpile.load_scene("examples/boxes20_detected.json")
    refined = unpile.refine(scene).scene
    print(unpile.analyze(refined).safest)
    for step in unpile.plan(refined).steps:
        print(step.remove, step.cost)

Results name objects by id. Every result has to_json(), the dict the CLI
writes. Bad input raises ValueError naming the file, the object and the field.
SI units, z up (or the scene's "up"), quaternions [x, y, z, w].
"""

from ._unpile import (
    Analysis,
    Contact,
    ObjectResult,
    Oracle,
    Plan,
    PlanStep,
    Refinement,
    Removal,
    Scan,
    Scene,
    SceneObject,
    Support,
    __version__,
    analyze,
    generate,
    load_scene,
    oracle,
    plan,
    refine,
    scan,
    scene_from_json,
)

# Shown as unpile.Scene etc. in help() and reprs, not as the private extension's.
for _cls in (Analysis, Contact, ObjectResult, Oracle, Plan, PlanStep, Refinement, Removal, Scan, Scene, SceneObject,
             Support):
    _cls.__module__ = __name__
del _cls

__all__ = [
    "Analysis", "Contact", "ObjectResult", "Oracle", "Plan", "PlanStep", "Refinement", "Removal", "Scan",
    "Scene", "SceneObject", "Support", "__version__", "analyze", "generate", "load_scene", "oracle", "plan",
    "refine", "scan", "scene_from_json",
]

#!/usr/bin/env python3
"""Refine a detected pile, analyse it and print an unloading plan (what `unpile run` does).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_pile.py examples/boxes20_detected.json
"""
import argparse

import unpile


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", help="scene file of detected objects")
    args = parser.parse_args()

    detected = unpile.load_scene(args.scene)
    refined = unpile.refine(detected)  # overlaps removed, floating objects lowered onto their supports
    print(f"refine ({refined.method}): {refined.initial_overlaps} overlapping pairs, "
          f"total translation {refined.total_translation:.3f} m, success {refined.success}")

    analysis = unpile.analyze(refined.scene)
    print(f"equilibrium {analysis.equilibrium}; safest now: {' '.join(analysis.safest) or '-'}")

    plan = unpile.plan(refined.scene)
    for number, step in enumerate(plan.steps, 1):
        held = f", holding {step.hold}" if step.hold else ""
        print(f"{number:3d}. remove {step.remove} (cost {step.cost}{held})")
    print(f"outcome: {plan.outcome}" + (f" ({plan.note})" if plan.note else ""))


if __name__ == "__main__":
    main()

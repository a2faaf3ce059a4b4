#!/usr/bin/python3
"""The decision makers of an `unpile evaluate` run as a Markdown table, per
model and kind, over all sets and over the sets where a DM can pay:

  scripts/evaluation_table.py EVALUATE_DIR DATA_CSV

DATA_CSV is the held-out dataset evaluate read. With the cost of eq. 5.23 the
topmost detected object of a set supports no other one unless SUPP has a
cycle, so MPC is 0 almost always; a set where some pair is labelled 1 is one
where a DM can choose an object of cost > 0. Columns: sets, sets with MPC > 0,
success rate and BER (summary.csv), MSE(cost) (eq. 5.28) of the model's, the
random and the highest-centre-of-mass DM over all sets, then the sets with a
support and the three MSE(cost) over those alone (from sets.csv).
"""
import collections
import csv
import sys

DMS = ("model_cost", "random_cost", "highest_cost")


def main(folder, data):
    with open(data, newline="") as f:
        supported = {(r["pile"], r["set"]) for r in csv.DictReader(f) if r["label"] == "1"}
    with open(f"{folder}/summary.csv", newline="") as f:
        summary = {(r["model"], r["kind"]): r for r in csv.DictReader(f)}
    # per (model, kind): sets, sets with MPC > 0, sets with a support, squared errors of the DMs on those
    counts = collections.defaultdict(lambda: [0, 0, 0] + [0.0] * len(DMS))
    with open(f"{folder}/sets.csv", newline="") as f:
        for r in csv.DictReader(f):
            least = float(r["least_cost"])
            for kind in (r["kind"], "all"):
                c = counts[(r["model"], kind)]
                c[0] += 1
                c[1] += least > 0
                if (r["pile"], r["set"]) in supported:
                    c[2] += 1
                    for i, dm in enumerate(DMS):
                        c[3 + i] += (float(r[dm]) - least) ** 2
    print("| model | kind | sets | MPC > 0 | success | BER | model DM | random DM | highest-COM DM "
          "| sets with a support | model DM | random DM | highest-COM DM |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (model, kind), r in summary.items():
        c = counts[(model, kind)]
        on_supported = " | ".join(f"{e / c[2]:.3f}" if c[2] else "-" for e in c[3:])
        name = model.rsplit("/", 1)[-1].removesuffix(".model")
        print(f"| {name} | {kind} | {r['sets']} | {c[1]} | {float(r['success_rate']):.3f} "
              f"| {float(r['balanced_error_rate']):.3f} | {float(r['mse_cost_model']):.3f} "
              f"| {float(r['mse_cost_random']):.3f} | {float(r['mse_cost_highest']):.3f} | {c[2]} | {on_supported} |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])

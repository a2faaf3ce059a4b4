#!/usr/bin/python3
"""Figures of an `unpile evaluate` run (thesis §5.5.4), from the CSV tables it
wrote, as SVG and PNG (matplotlib, Debian's python3-matplotlib):

  scripts/plot_evaluation.py EVALUATE_DIR [OUT_DIR]     (default docs/figures)

  evaluation_roc            each model's ROC point per kind (Fig. 5.13)
  evaluation_mse            MSE(cost) of each model's DM, the random and the
                            highest-centre-of-mass DM, per kind
  evaluation_bins_MODEL     MSE(cost) in bins of the model's entropy, BER and
                            success rate, one row per kind (Figs. 5.17-5.19)
  evaluation_learning_curve success rate and BER against training rows (Fig. 5.10),
                            when the run had --curve-data
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402

# Same input, same bytes: no date, fixed ids in the SVG.
plt.rcParams.update({"svg.hashsalt": "unpile", "svg.fonttype": "none", "font.size": 9})
SVG_METADATA = {"Date": None, "Creator": "unpile scripts/plot_evaluation.py"}
DMS = (("model", "model DM"), ("random", "random DM"), ("highest", "highest-COM DM"))


def table(folder, name):
    path = os.path.join(folder, name)
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(f))


def label(model):
    return os.path.splitext(os.path.basename(model))[0]


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".svg"), metadata=SVG_METADATA)
    fig.savefig(os.path.join(out, name + ".png"), dpi=120, metadata={"Software": None})
    plt.close(fig)
    print(os.path.join(out, name + ".svg"))


def roc(summary, out):
    fig, ax = plt.subplots(figsize=(4.5, 4))
    for model in dict.fromkeys(r["model"] for r in summary):
        rows = [r for r in summary if r["model"] == model and r["kind"] != "all"]
        xs = [float(r["false_positive_rate"]) for r in rows]
        ys = [float(r["true_positive_rate"]) for r in rows]
        ax.scatter(xs, ys, label=label(model))
        for r, x, y in zip(rows, xs, ys):
            ax.annotate(r["kind"], (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.plot([0, 1], [0, 1], color="grey", linewidth=0.5)
    ax.set(xlim=(0, 1), ylim=(0, 1), xlabel="false positive rate", ylabel="true positive rate",
           title="ROC points per kind (thesis Fig. 5.13)")
    ax.legend(fontsize=7)
    save(fig, out, "evaluation_roc")


def mse(summary, out):
    models = list(dict.fromkeys(r["model"] for r in summary))
    kinds = list(dict.fromkeys(r["kind"] for r in summary))
    bars = [(label(m) + " DM", m, "mse_cost_model") for m in models]
    bars += [("random DM", models[0], "mse_cost_random"), ("highest-COM DM", models[0], "mse_cost_highest")]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    width = 0.8 / len(bars)
    for b, (name, model, column) in enumerate(bars):
        values = [float(next(r for r in summary if r["model"] == model and r["kind"] == k)[column]) for k in kinds]
        ax.bar([k + b * width for k in range(len(kinds))], values, width, label=name)
    ax.set_xticks([k + 0.4 - width / 2 for k in range(len(kinds))], kinds)
    ax.set(ylabel="MSE(cost), eq. 5.28", title="Decision makers on held-out sets")
    ax.legend(fontsize=7)
    save(fig, out, "evaluation_mse")


def binned(bins, out):
    criteria = (("entropy", "average entropy (bits)"), ("balanced_error_rate", "balanced error rate"),
                ("success_rate", "success rate"))
    for model in dict.fromkeys(r["model"] for r in bins):
        rows = [r for r in bins if r["model"] == model]
        kinds = list(dict.fromkeys(r["kind"] for r in rows))
        fig, axes = plt.subplots(len(kinds), 3, figsize=(9, 2.2 * len(kinds)), squeeze=False)
        for i, kind in enumerate(kinds):
            for j, (criterion, name) in enumerate(criteria):
                ax = axes[i][j]
                cells = [r for r in rows if r["kind"] == kind and r["criterion"] == criterion]
                centres = [(float(r["low"]) + float(r["high"])) / 2 for r in cells]
                for column, dm in DMS:
                    ax.plot(centres, [float(r["mse_cost_" + column]) for r in cells], marker="o", markersize=3,
                            label=dm if column != "model" else label(model) + " DM")
                ax.set_xlim(0, 1)
                if i == len(kinds) - 1:
                    ax.set_xlabel(name)
                if j == 0:
                    ax.set_ylabel(kind + ": MSE(cost)")
        axes[0][0].legend(fontsize=6)
        fig.suptitle(label(model) + ": MSE(cost) in bins (thesis Figs. 5.17-5.19)")
        save(fig, out, "evaluation_bins_" + label(model))


def learning_curve(points, out):
    if not points:
        return
    fig, ax = plt.subplots(figsize=(4.5, 3.2))
    rows = [int(p["rows"]) for p in points]
    ax.plot(rows, [float(p["success_rate"]) for p in points], marker="o", label="success rate")
    ax.plot(rows, [float(p["balanced_error_rate"]) for p in points], marker="s", label="balanced error rate")
    ax.set(xlabel="training rows (pairs)", ylim=(0, 1), title="Learning curve (thesis Fig. 5.10)")
    ax.legend(fontsize=7)
    save(fig, out, "evaluation_learning_curve")


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    folder = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) == 3 else os.path.join(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))), "docs", "figures")
    os.makedirs(out, exist_ok=True)
    summary = table(folder, "summary.csv")
    if not summary:
        sys.exit(f"{folder}: no summary.csv (the folder of unpile evaluate --out-dir)")
    roc(summary, out)
    mse(summary, out)
    binned(table(folder, "bins.csv"), out)
    learning_curve(table(folder, "learning_curve.csv"), out)


if __name__ == "__main__":
    main()

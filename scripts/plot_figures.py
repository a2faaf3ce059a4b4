#!/usr/bin/python3
"""Regenerates the evaluation and benchmark figures of docs/ from the tables
stored there, each as SVG and PNG with its CSV beside it (matplotlib, Debian's
python3-matplotlib). No study is run: the tables are those the studies wrote.

  scripts/plot-figures.sh [OUT_DIR]     (default docs/figures)

Figures:
  agreement_by_size   removal accuracy and pair recall by kind and pile size
                      (docs/evaluation.md, `unpile agree --merge ... --format table`)
  refine_table41      success, PER and time by N and method: thesis Table 4.1,
                      Figs. 4.6a and 4.7a (docs/benchmarks.md, refine_bench)
  analysis_fig512     contact types, ACT/SUPP and times by N: thesis Table 5.4,
                      Fig. 5.12 (docs/benchmarks.md, analysis_bench)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Same input, same bytes: no date, fixed ids in the SVG.
plt.rcParams.update({"svg.hashsalt": "unpile", "svg.fonttype": "none", "font.size": 9})
SVG_METADATA = {"Date": None, "Creator": "unpile scripts/plot_figures.py"}


def read(name):
    with open(os.path.join(ROOT, "docs", name), encoding="utf-8") as f:
        return f.read().splitlines()


def markdown_table(lines, header_start, source):
    """The rows (lists of cells) of the first markdown table whose header begins with header_start."""
    for k, line in enumerate(lines):
        if line.startswith(header_start):
            header = [c.strip() for c in line.strip().strip("|").split("|")]
            rows = []
            for row in lines[k + 2:]:
                if not row.startswith("|"):
                    break
                rows.append([c.strip() for c in row.strip().strip("|").split("|")])
            return header, rows
    sys.exit(f"plot-figures: no table starting '{header_start}' in docs/{source}")


def agreement_by_size():
    """The fixed-width block under 'by kind and size' in docs/evaluation.md (the default)."""
    lines = read("evaluation.md")
    start = next((k for k, l in enumerate(lines) if l.startswith("by kind and size          removal accuracy    removal recall")), None)
    if start is None:
        sys.exit("plot-figures: no 'by kind and size' table in docs/evaluation.md")
    header = ["kind", "size", "piles", "accuracy_local", "accuracy_cascade", "recall_local", "recall_cascade",
              "pair_precision_local", "pair_precision_cascade", "pair_recall_local", "pair_recall_cascade"]
    rows = []
    for line in lines[start + 2:]:
        if line.startswith("```"):
            break
        rows.append(line.split())
    return header, rows


def write_csv(out, name, header, rows):
    with open(os.path.join(out, name + ".csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".svg"), metadata=SVG_METADATA)
    fig.savefig(os.path.join(out, name + ".png"), dpi=90, metadata={"Software": None})
    plt.close(fig)


def by(rows, key):
    groups = {}
    for r in rows:
        groups.setdefault(r[key], []).append(r)
    return groups


def plot_agreement(out):
    header, rows = agreement_by_size()
    write_csv(out, "agreement_by_size", header, rows)
    col = {h: i for i, h in enumerate(header)}
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.2))
    for kind, group in by(rows, 0).items():
        sizes = [int(r[1].split("-")[0]) + 5 for r in group]  # the middle of a 10-wide size class
        for ax, field in zip(axes, ["accuracy", "pair_recall"]):
            line, = ax.plot(sizes, [float(r[col[field + "_cascade"]]) for r in group], marker="o", label=kind)
            ax.plot(sizes, [float(r[col[field + "_local"]]) for r in group], ls="--", color=line.get_color())
    for ax, title in zip(axes, ["removal accuracy", "pair recall (SUPP against moved)"]):
        ax.set_xlabel("objects in the pile")
        ax.set_title(title + "\n(solid cascade, dashed local)")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
    axes[0].legend()
    save(fig, out, "agreement_by_size")


def plot_refine(out):
    header, rows = markdown_table(read("benchmarks.md"), "| method | N | success |", "benchmarks.md")
    write_csv(out, "refine_table41", header, rows)
    col = {h: i for i, h in enumerate(header)}
    fig, axes = plt.subplots(1, 3, figsize=(10, 3.2))
    for method, group in by(rows, 0).items():
        n = [int(r[1]) for r in group]
        axes[0].plot(n, [float(r[col["success"]].rstrip("%")) for r in group], marker="o", label=method)
        axes[1].plot(n, [float(r[col["mean PER (%)"]]) for r in group], marker="o", label=method)
        axes[2].plot(n, [float(r[col["mean time (s)"]]) for r in group], marker="o", label=method)
    axes[0].set_ylabel("success (%)")
    axes[1].set_ylabel("mean PER (%) (Fig. 4.6a)")
    axes[2].set_ylabel("mean time (s) (Fig. 4.7a)")
    axes[2].set_yscale("log")
    for ax in axes:
        ax.set_xlabel("objects N")
        ax.grid(alpha=0.3)
    axes[0].legend()
    save(fig, out, "refine_table41")


def plot_analysis(out):
    header, rows = markdown_table(read("benchmarks.md"), "| pile | N | CON | SGL |", "benchmarks.md")
    write_csv(out, "analysis_fig512", header, rows)
    col = {h: i for i, h in enumerate(header)}
    fig, axes = plt.subplots(2, 2, figsize=(8, 6))
    (get, set_), (types, relations) = axes
    for pile, group in by(rows, 0).items():
        n = [int(r[1]) for r in group]
        line, = get.plot(n, [float(r[col["contacts (ms)"]]) for r in group], marker=".", label=pile)
        set_.plot(n, [float(r[col["cascade CPU (ms)"]]) for r in group], marker=".", color=line.get_color())
        relations.plot(n, [int(r[col["SUPP"]]) for r in group], marker=".", color=line.get_color())
        relations.plot(n, [int(r[col["ACT"]]) for r in group], ls=":", color=line.get_color())
    mix = by(rows, 0).get("mix_packed", [])  # Fig. 5.12c is of the MIX piles
    n = [int(r[1]) for r in mix]
    for field, label in [("SGL", "single point"), ("LSG", "line segment"), ("PLY", "polygon")]:
        types.plot(n, [int(r[col[field]]) for r in mix], marker="o", label=label)
    get.set_title("(a) contact extraction (GET)")
    get.set_ylabel("ms")
    set_.set_title("(b) cascade analysis, CPU (SET)")
    set_.set_ylabel("ms")
    types.set_title("(c) contact types, mix_packed")
    relations.set_title("(d) SUPP (solid) and ACT (dotted)")
    for ax in (get, set_):
        ax.set_yscale("log")
    for ax in axes.flat:
        ax.set_xlabel("objects N")
        ax.grid(alpha=0.3)
    get.legend(fontsize=7, ncol=2)
    types.legend(fontsize=7)
    save(fig, out, "analysis_fig512")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "docs", "figures")
    os.makedirs(out, exist_ok=True)
    plot_agreement(out)
    plot_refine(out)
    plot_analysis(out)
    print(f"plot-figures: agreement_by_size, refine_table41, analysis_fig512 (.svg, .png, .csv) in {out}")


if __name__ == "__main__":
    main()

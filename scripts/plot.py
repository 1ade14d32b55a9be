#!/usr/bin/python3
"""Renders bioaware's report plots: reads a JSON list of line plots, writes one PNG each.

Run by `bioaware reproduce` with Debian's /usr/bin/python3 and python3-matplotlib; installed as
share/bioaware/scripts/plot.py. Exits with MISSING_PACKAGE, naming the package, when a Python
package it needs cannot be imported (report.cpp turns that into its message).
"""
import json
import sys
import textwrap

MISSING_PACKAGE = 3

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    missing = getattr(e, "name", None) or "matplotlib"
    print(f"plot.py: the Python package '{missing}' cannot be imported by {sys.executable} ({e})",
          file=sys.stderr)
    sys.exit(MISSING_PACKAGE)


def nan_for_none(values):
    return [float("nan") if v is None else v for v in values]


def main(spec_file, out_dir):
    with open(spec_file) as f:
        plots = json.load(f)
    for p in plots:
        fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
        for s in p["series"]:
            ax.plot(nan_for_none(s["x"]), nan_for_none(s["y"]), s.get("style", "-"),
                    label=s["label"], markersize=3)
        if p.get("logy"):
            ax.set_yscale("log")
        # Wrapped so that a long title is never clipped by the figure's edge.
        ax.set_title("\n".join(textwrap.wrap(p["title"], 58)), fontsize=10)
        ax.set_xlabel(p["xlabel"])
        ax.set_ylabel(p["ylabel"])
        ax.grid(True, alpha=0.3)
        labelled = [s for s in p["series"] if s["label"]]
        if labelled:
            # A legend inside the axes may sit on data points (markers cannot be avoided the way
            # 'best' avoids lines): below the axes for a plot with point series, else inside.
            if any("-" not in s.get("style", "-") and ":" not in s.get("style", "-") for s in labelled):
                ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.2),
                          ncol=min(3, len(labelled)), frameon=False)
            else:
                ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(f"{out_dir}/{p['file']}")
        plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

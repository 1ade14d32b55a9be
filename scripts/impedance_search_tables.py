#!/usr/bin/env python3
"""Markdown tables of a `bioaware impedance search-regime --out CELLS.csv` grid (docs/impedance.md).
Usage: impedance_search_tables.py CELLS.csv [TOP]: per factor, how many cells reproduce; then the TOP closest cells."""
import csv
import math
import sys

FACTORS = ["sample_time_s", "duration_s", "motion_scale", "stiffness_mean_scale", "stiffness_variation_scale",
           "frequency_scale", "sensors", "discrete_model", "angle_unit"]


def main(path, top):
    rows = list(csv.DictReader(open(path, encoding="utf-8")))
    for r in rows:
        r["sensors"] = f"{r['encoder_bits']} bit, {float(r['torque_noise_fraction']):g} FS"
        r["diverged"] = any(not math.isfinite(float(r[f"baseline_{q}_mre"])) or float(r[f"baseline_{q}_mre"]) > 1.0
                            for q in ("stiffness", "damping", "inertia"))
    print(f"{len(rows)} cells, {sum(r['reproduced'] == '1' for r in rows)} reproduce (thesis's observer within "
          f"the factor on all three), {sum(r['reproduced'] == '1' and r['improved_half'] == '1' for r in rows)} "
          f"of them with ours at most half; {sum(r['diverged'] for r in rows)} with an estimate diverged (MRE > 1).\n")
    print("| factor | value | cells | reproduced | thesis's diverged | best distance |")
    print("|---|---|---|---|---|---|")
    for f in FACTORS:
        values = sorted({r[f] for r in rows}, key=lambda v: (len(v), v))
        if len(values) < 2:
            continue
        for v in values:
            sel = [r for r in rows if r[f] == v]
            best = min(float(r["distance"]) for r in sel)
            print(f"| {f} | {v} | {len(sel)} | {sum(r['reproduced'] == '1' for r in sel)} | "
                  f"{sum(r['diverged'] for r in sel)} | {best:.3g} |")
    print("\nThe closest cells (distance = max over the three quantities of |ln(ours / thesis)|; "
          "ln 2.5 = 0.916):\n")
    cols = [f for f in FACTORS if len({r[f] for r in rows}) > 1]
    print("| " + " | ".join(cols) + " | stiffness | damping | inertia | ours (s / d / i) | distance |")
    print("|" + "---|" * (len(cols) + 5))
    for r in sorted(rows, key=lambda r: float(r["distance"]))[:top]:
        ours = " / ".join(f"{100 * float(r[f'improved_{q}_mre']):.2g} %" for q in ("stiffness", "damping", "inertia"))
        print("| " + " | ".join(r[c] for c in cols) + " | " +
              " | ".join(f"{100 * float(r[f'baseline_{q}_mre']):.3g} %" for q in ("stiffness", "damping", "inertia")) +
              f" | {ours} | {float(r['distance']):.3f} |")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 12)

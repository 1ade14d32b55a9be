"""Psychophysics statistics from Python (thesis ch. 4.2-4.3): intervals (4.7), pairwise, ranking tables.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/psychophysics_example.py
"""
import numpy as np

import bioaware.psychophysics as psy

# %% 17 correct answers out of 30: the thesis's Wald interval (4.7) and Wilson's.
print(psy.estimate_proportion(17, 30))

# %% Pairwise answers per comparison specimen (0-based; SS3 is the standard).
rng = np.random.default_rng(1)
comparison = np.repeat([0, 1, 3, 4], 30)
correct = rng.random(comparison.size) < 0.85
for label, est in psy.analyze_pairwise(comparison, correct).items():
    print(label, f"mean {est['mean']:.2f}, Wald {np.round(est['wald'], 3)}")

# %% Tables 4.2-4.4 recomputed from reconstructed per-trial rankings.
for t in psy.load_thesis_ranking_tables():
    rankings = psy.rankings_from_confusion(t["analysis"]["confusion"])
    again = psy.analyze_ranking(rankings)
    print(t["id"], t["condition"], f"total accuracy {again['total_accuracy']:.3f}",
          f"(printed {t['stated_total_percent']:.0f} %), Weber fraction {psy.fit_weber_fraction(again['total_accuracy']):.3f}")

"""bioaware.psychophysics against the CLI (C++), the printed tables and NumPy formulas."""
import math

import numpy as np
import pytest

import bioaware.psychophysics as psy
from conftest import model_path, run_cli


def test_intervals_match_the_formulas():
    for s, n in ((17, 30), (0, 30), (30, 30), (5, 12)):
        m = s / n
        z = psy.THESIS_Z95
        half = z * math.sqrt(m * (1 - m) / n)  # (4.7)
        lo, hi = psy.wald_interval(s, n)
        assert (lo, hi) == pytest.approx((max(0, m - half), min(1, m + half)), abs=1e-15)
        c = (m + z * z / (2 * n)) / (1 + z * z / n)
        w = z / (1 + z * z / n) * math.sqrt(m * (1 - m) / n + z * z / (4 * n * n))
        assert psy.wilson_interval(s, n) == pytest.approx((c - w, c + w), abs=1e-14)
    e = psy.estimate_proportion(17, 30)
    assert e["mean"] == pytest.approx(17 / 30) and e["wald"] == psy.wald_interval(17, 30)
    assert all(math.isnan(x) for x in psy.wald_interval(0, 0))


def test_pairwise_matches_cli(tmp_path):
    rng = np.random.default_rng(8)
    comparison = np.repeat([0, 1, 3, 4], 20)
    correct = (rng.random(comparison.size) < 0.8).astype(int)
    path = tmp_path / "pairwise.csv"
    with open(path, "w") as f:
        f.write("subject,repetition,comparison,correct\n")
        for i, (c, x) in enumerate(zip(comparison, correct)):
            f.write(f"S{i % 4},{i // 4 + 1},SS{c + 1},{x}\n")
    cli = run_cli("psychophysics", "pairwise", "--responses", str(path), "--json")
    read = psy.read_pairwise_responses(str(path))
    np.testing.assert_array_equal(read["comparison"], comparison)
    ours = psy.analyze_pairwise(read["comparison"], read["correct"])
    for label, est in ours.items():
        c = int(label[2:]) - 1
        assert est["successes"] == correct[comparison == c].sum()
        mine = cli["comparisons"][label] if "comparisons" in cli else cli[label]
        assert est["mean"] == pytest.approx(mine["mean_correct"])
        assert list(est["wald"]) == pytest.approx(mine["wald_95"])
        assert list(est["wilson"]) == pytest.approx(mine["wilson_95"])


def test_thesis_tables_and_reconstruction():
    tables = psy.load_thesis_ranking_tables()
    assert [t["id"] for t in tables] == ["tab4.2", "tab4.3", "tab4.4"]
    for t in tables:
        C = t["analysis"]["confusion"]
        assert t["analysis"]["total_accuracy"] == pytest.approx(np.trace(C) / C.sum())
        np.testing.assert_allclose(t["analysis"]["relative_accuracy"], np.diag(C) / C.sum(axis=1))
        rankings = psy.rankings_from_confusion(C)
        assert len(rankings) == t["subjects"] * t["repetitions"]
        again = psy.analyze_ranking(rankings)
        np.testing.assert_array_equal(again["confusion"], C)
        # Printed percentages are truncated (thesis_tables.hpp).
        assert psy.percent_as_printed(t["analysis"]["total_accuracy"]) == t["stated_total_percent"]


def test_ranking_matches_cli(tmp_path):
    rng = np.random.default_rng(9)
    rankings = np.array([rng.permutation(5) for _ in range(12)])
    path = tmp_path / "ranking.csv"
    with open(path, "w") as f:
        f.write("subject,repetition,specimen,ranked_as\n")
        for t, r in enumerate(rankings):
            for i in range(5):
                f.write(f"S{t % 3},{t // 3 + 1},SS{i + 1},SS{r[i] + 1}\n")
    cli = run_cli("psychophysics", "ranking", "--responses", str(path), "--json")
    np.testing.assert_array_equal(psy.read_ranking_responses(str(path)), rankings)
    ours = psy.analyze_ranking(rankings)
    confusion = cli["confusion"] if "confusion" in cli else cli["ranking"]["confusion"]
    np.testing.assert_array_equal(ours["confusion"], confusion)
    C = np.zeros((5, 5), int)
    for r in rankings:
        C[np.arange(5), r] += 1
    np.testing.assert_array_equal(ours["confusion"], C)


def test_weber_observer():
    k = psy.TABLE41_STIFFNESS_N_PER_M
    w = 0.15
    p = psy.pairwise_correct_probability(0, weber_fraction=w)
    Phi = 0.5 * (1 + math.erf(abs(math.log(k[0] / k[2])) / (math.sqrt(2) * w) / math.sqrt(2)))
    assert p == pytest.approx(Phi, abs=1e-12)
    E = psy.expected_ranking_confusion(weber_fraction=w)
    np.testing.assert_allclose(E.sum(axis=1), 1, atol=1e-9)
    acc = psy.expected_ranking_accuracy(weber_fraction=w)
    assert acc == pytest.approx(np.trace(E) / 5, abs=1e-12)
    assert psy.fit_weber_fraction(acc) == pytest.approx(w, rel=1e-4)


def test_bad_inputs(tmp_path):
    with pytest.raises(ValueError, match="successes"):
        psy.wald_interval(5, 3)
    with pytest.raises(ValueError, match="n"):
        psy.wilson_interval(0, -1)
    with pytest.raises(ValueError, match="z"):
        psy.wald_interval(1, 3, z=float("nan"))
    with pytest.raises(ValueError, match=r"correct\[1\]"):
        psy.analyze_pairwise([0, 1], [1, 2])
    with pytest.raises(ValueError, match=r"comparison\[0\]"):
        psy.analyze_pairwise([7], [1])
    with pytest.raises(ValueError, match="correct"):
        psy.analyze_pairwise([0, 1], [1])
    with pytest.raises(ValueError, match="ranked_as"):
        psy.analyze_ranking([[0, 0, 1, 2, 3]])
    with pytest.raises(ValueError, match="confusion"):
        psy.analyze_confusion(np.full((5, 5), -1))
    with pytest.raises(ValueError, match="confusion"):
        psy.rankings_from_confusion(np.eye(4))
    with pytest.raises(ValueError):
        psy.rankings_from_confusion(np.diag([1, 2, 3, 4, 5]))
    with pytest.raises(ValueError, match="total_accuracy"):
        psy.fit_weber_fraction(0.1)
    with pytest.raises(ValueError, match="missing.csv"):
        psy.read_pairwise_responses(str(tmp_path / "missing.csv"))

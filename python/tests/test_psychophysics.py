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
        z = psy.Z95  # Wilson's z: the exact quantile, wherever it is reported
        c = (m + z * z / (2 * n)) / (1 + z * z / n)
        w = z / (1 + z * z / n) * math.sqrt(m * (1 - m) / n + z * z / (4 * n * n))
        assert psy.wilson_interval(s, n) == pytest.approx((c - w, c + w), abs=1e-14)
    e = psy.estimate_proportion(17, 30)
    assert e["mean"] == pytest.approx(17 / 30) and e["wald"] == psy.wald_interval(17, 30)
    assert all(math.isnan(x) for x in psy.wald_interval(0, 0))


def write_pairwise(path, comparison, correct, subjects):
    """The answers as the pairwise response CSV the CLI reads (subjects S0.. in turn)."""
    with open(path, "w") as f:
        f.write("subject,repetition,comparison,correct\n")
        for i, (c, x) in enumerate(zip(comparison, correct)):
            f.write(f"S{i % subjects},{i // subjects + 1},SS{c + 1},{x}\n")
    return path


def test_pairwise_matches_cli(tmp_path):
    rng = np.random.default_rng(8)
    comparison = np.repeat([0, 1, 3, 4], 20)
    correct = (rng.random(comparison.size) < 0.8).astype(int)
    path = write_pairwise(tmp_path / "pairwise.csv", comparison, correct, 4)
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


def write_rankings(path, rankings, subjects):
    """The rankings as the ranking response CSV the CLI reads (subjects S0.. in turn)."""
    with open(path, "w") as f:
        f.write("subject,repetition,specimen,ranked_as\n")
        for t, r in enumerate(rankings):
            for i in range(5):
                f.write(f"S{t % subjects},{t // subjects + 1},SS{i + 1},SS{r[i] + 1}\n")
    return path


def test_ranking_matches_cli(tmp_path):
    rng = np.random.default_rng(9)
    rankings = np.array([rng.permutation(5) for _ in range(12)])
    path = write_rankings(tmp_path / "ranking.csv", rankings, 3)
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


# ---- the typed API against the CLI on the same input (`bioaware psychophysics ... --json`) ----

METHODS = ("wald", "wald-cc", "wilson", "wilson-cc", "agresti-coull", "clopper-pearson", "jeffreys")


def test_binomial_interval_matches_cli_for_every_method():
    for k, n, level in ((0, 12, 0.95), (17, 30, 0.9)):
        for method in METHODS:
            cli = run_cli("psychophysics", "ci", "--successes", k, "--trials", n, "--level", level,
                          "--method", method, "--json")
            assert psy.binomial_interval(k, n, level=level, method=method) == (cli["lower"], cli["upper"])
    # Wilson at 95 % is one interval everywhere: the default, the estimate's, wilson_interval's.
    assert psy.binomial_interval(17, 30) == psy.wilson_interval(17, 30) == psy.estimate_proportion(17, 30)["wilson"]
    assert psy.Z95 == pytest.approx(1.959963984540054, abs=0) and psy.THESIS_Z95 == 1.96


def write_levels(path, rows):
    with open(path, "w") as f:
        f.write("stimulus,n_correct,n_total\n" + "".join(f"{x!r},{k},{n}\n" for x, k, n in rows))
    return str(path)


def test_fit_psychometric_matches_cli(tmp_path):
    rng = np.random.default_rng(4)
    x = 20 * np.exp(1.2 * np.linspace(-0.8, 0.9, 8))
    p = 0.5 + 0.47 * (1 - np.exp(-((x / 20) ** 2)))
    k = rng.binomial(40, p)
    path = write_levels(tmp_path / "d.csv", zip(x, k, [40] * 8))
    for sigmoid, experiment, extra in (("weibull", "2afc", {}), ("logistic", "yesno", {"reference": 20.0}),
                                       ("norm", "nafc:4", {"intervals": "bootstrap"})):
        args = ["psychophysics", "fit", "--data", path, "--sigmoid", sigmoid, "--experiment", experiment,
                "--bootstrap", 199, "--seed", 3]
        if "reference" in extra:
            args += ["--reference", extra["reference"]]
        if "intervals" in extra:
            args += ["--intervals", extra["intervals"]]
        cli = run_cli(*args, "--json")
        ours = psy.fit_psychometric(x, k, np.full(8, 40), sigmoid=sigmoid, experiment=experiment,
                                    bootstrap_samples=199, seed=3, **extra)
        assert ours == cli, sigmoid
    # Threshold and width in ln(stimulus) for weibull, the same threshold as a stimulus beside it.
    w = psy.fit_psychometric(x, k, np.full(8, 40), bootstrap_samples=0)
    assert w["parameter_unit"] == "ln_stimulus"
    assert w["threshold_stimulus"] == pytest.approx(math.exp(w["threshold"]), rel=1e-15)
    assert w["jnd_stimulus"] == w["jnd"] and w["gof_p"] is None
    # Trial-level rows are pooled as the file's are; the file reader gives the same levels.
    levels = psy.read_stimulus_levels(path)
    np.testing.assert_array_equal(levels["n_correct"], k)
    rows = np.repeat(np.arange(8), 40)
    correct = np.concatenate([[1] * kk + [0] * (40 - kk) for kk in k])
    trial = psy.fit_psychometric(x[rows], correct, np.ones(rows.size), bootstrap_samples=0)
    assert [l["n_correct"] for l in trial["levels"]] == list(k)
    assert trial["threshold"] == pytest.approx(w["threshold"], abs=1e-9)


def test_pairwise_and_ranking_analyses_match_cli(tmp_path):
    rng = np.random.default_rng(12)
    comparison = np.repeat([0, 1, 3, 4], 15)
    correct = (rng.random(comparison.size) < 0.75).astype(int)
    path = write_pairwise(tmp_path / "p.csv", comparison, correct, 5)
    rankings = np.array([rng.permutation(5) for _ in range(9)])
    rpath = write_rankings(tmp_path / "r.csv", rankings, 3)
    for ci in ("wilson", "clopper-pearson", "jeffreys"):
        cli = run_cli("psychophysics", "pairwise", "--responses", path, "--ci", ci, "--json")
        assert psy.pairwise_analysis(comparison, correct, ci=ci) == cli
        cli = run_cli("psychophysics", "ranking", "--responses", rpath, "--ci", ci, "--json")
        assert psy.ranking_analysis(rankings, ci=ci) == cli
        C = np.zeros((5, 5), int)
        for r in rankings:
            C[np.arange(5), r] += 1
        direct = psy.confusion_analysis(C, ci=ci)
        assert {k: v for k, v in direct.items() if k != "rankings"} == {k: v for k, v in cli.items() if k != "rankings"}
    # wilson_95 and ci95 (Wilson) are the same interval, to the last bit.
    for c in psy.pairwise_analysis(comparison, correct)["comparisons"].values():
        assert c["wilson_95"] == c["ci95"]


def test_simulate_session_matches_cli(tmp_path):
    for protocol in ("pairwise", "ranking", "staircase-1u3d", "quest"):
        ours_path, cli_path = tmp_path / f"{protocol}-py.csv", tmp_path / f"{protocol}-cli.csv"
        ours = psy.simulate_session(str(ours_path), protocol=protocol, subjects=3, repetitions=2, seed=7,
                                    weber_fraction=0.12)
        cli = run_cli("psychophysics", "simulate", "--protocol", protocol, "--out", cli_path, "--subjects", 3,
                      "--repetitions", 2, "--seed", 7, "--weber-fraction", 0.12, "--json")
        assert ours["file"] == str(ours_path)
        assert {k: v for k, v in ours.items() if k != "file"} == {k: v for k, v in cli.items() if k != "file"}
        assert ours_path.read_bytes() == cli_path.read_bytes()
    # Interrupted and resumed from Python: the same file as uninterrupted.
    parts = tmp_path / "parts.csv"
    first = psy.simulate_session(str(parts), protocol="ranking", subjects=3, repetitions=2, seed=7,
                                 weber_fraction=0.12, stop_after=2)
    assert (first["new_trials"], first["complete"]) == (2, False)
    rest = psy.simulate_session(str(parts), protocol="ranking", subjects=3, repetitions=2, seed=7, weber_fraction=0.12)
    assert rest["resumed_trials"] == 2 and parts.read_bytes() == (tmp_path / "ranking-cli.csv").read_bytes()


def test_procedures_replay_the_cli_session(tmp_path):
    # The CLI's adaptive session file replayed into a fresh Python procedure: every stimulus it
    # asked for is the procedure's next(), and its final state is the CLI's `procedure` object.
    for name in ("staircase-1u2d", "staircase-1u3d", "quest"):
        path = tmp_path / f"{name}.csv"
        cli = run_cli("psychophysics", "simulate", "--protocol", name, "--out", path, "--seed", 11, "--json")
        proc = psy.make_procedure(name)
        assert isinstance(proc, psy.Quest if name == "quest" else psy.Staircase) and proc.name == name
        lines = path.read_text().splitlines()[1:]
        for line in lines:
            cells = line.split(",")
            stimulus, correct = float(cells[5]), cells[7] == "1"
            assert float(f"{proc.next():.6g}") == stimulus
            proc.update(stimulus, correct)
        assert proc.finished
        assert proc.summary() == cli["procedure"]


def test_staircase_rule_by_hand():
    # 1-up-2-down with a fixed additive step of 2: down after two correct, up after one error;
    # reversals where the direction turns; the threshold their mean.
    s = psy.Staircase(down=2, start=10, min=0, max=100, steps=[2.0], log_steps=False, stop_reversals=3)
    seq = [(10, True), (10, True), (8, True), (8, True), (6, False), (8, True), (8, True), (6, False)]
    for x, correct in seq:
        assert s.next() == x
        s.update(x, correct)
    np.testing.assert_array_equal(s.reversals, [6, 8, 6])
    assert s.finished and s.threshold == pytest.approx(20 / 3)
    assert s.target_probability == pytest.approx(math.sqrt(0.5))
    q = psy.Quest(trials=5)
    assert q.probability_correct(1.0, 1.0) == pytest.approx(0.82, abs=1e-12) and q.mean == pytest.approx(1.3)


def test_typed_api_bad_inputs():
    with pytest.raises(ValueError, match="method"):
        psy.binomial_interval(1, 10, method="exact")
    with pytest.raises(ValueError, match="trials"):
        psy.binomial_interval(1, 2 ** 64)
    with pytest.raises(ValueError, match="successes"):
        psy.binomial_interval(11, 10)
    with pytest.raises(ValueError, match="level"):
        psy.binomial_interval(1, 10, level=1.0)
    with pytest.raises(ValueError, match="successes"):
        psy.binomial_interval(1.5, 10)
    x, k, n = [1.0, 2.0, 3.0], [1, 2, 3], [4, 4, 4]
    with pytest.raises(ValueError, match=r"stimulus\[0\]"):
        psy.fit_psychometric([-1.0, 2.0, 3.0], k, n)  # weibull needs x > 0
    with pytest.raises(ValueError, match=r"n_correct\[2\]"):
        psy.fit_psychometric(x, [1, 2, 5], n)
    with pytest.raises(ValueError, match="levels"):
        psy.fit_psychometric([1.0, 1.0, 2.0], k, n)
    with pytest.raises(ValueError, match="threshold_pc"):
        psy.fit_psychometric(x, k, n, threshold_pc=1.0)
    with pytest.raises(ValueError, match="bootstrap_samples"):
        psy.fit_psychometric(x, k, n, bootstrap_samples=-1)
    with pytest.raises(ValueError, match="reference"):
        psy.fit_psychometric(x, k, n, reference=float("nan"))
    with pytest.raises(ValueError, match="sigmoid"):
        psy.fit_psychometric(x, k, n, sigmoid="probit")
    with pytest.raises(ValueError, match="ci"):
        psy.pairwise_analysis([0], [1], ci="exact")
    with pytest.raises(ValueError, match="down"):
        psy.Staircase(down=0)
    with pytest.raises(ValueError, match=r"steps\[1\]"):
        psy.Staircase(steps=[0.2, float("nan")])
    with pytest.raises(ValueError, match="p_threshold"):
        psy.Quest(p_threshold=0.3)
    with pytest.raises(ValueError, match="stimulus"):
        psy.make_procedure("quest").update(-2.0, True)
    with pytest.raises(ValueError, match="name"):
        psy.make_procedure("staircase-2u1d")
    with pytest.raises(ValueError, match="subjects"):
        psy.simulate_session("/nonexistent/x.csv", subjects=0)
    with pytest.raises(ValueError, match="subjects"):
        psy.simulate_session("/nonexistent/x.csv", subjects=2 ** 40)
    with pytest.raises(ValueError, match="repetitions"):
        psy.simulate_session("/nonexistent/x.csv", repetitions=10 ** 6)
    with pytest.raises(ValueError, match="weber_fraction"):
        psy.simulate_session("/nonexistent/x.csv", weber_fraction=float("inf"))
    with pytest.raises(ValueError, match="protocol"):
        psy.simulate_session("/nonexistent/x.csv", protocol="staircase")
    with pytest.raises(ValueError, match="x.csv"):
        psy.simulate_session("/nonexistent/x.csv")

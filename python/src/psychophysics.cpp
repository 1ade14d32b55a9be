// bioaware.psychophysics: the confidence intervals of (4.7) (Wald) and Wilson's, the pairwise and
// ranking analyses of ch. 4.3 (tables 4.2-4.4), and the simulated Weber observer.
#include "bioaware/psychophysics/observer.hpp"
#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/ranking.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "bioaware/psychophysics/thesis_tables.hpp"
#include "common.hpp"

namespace bioaware::python {

using namespace bioaware::psychophysics;

namespace {

std::size_t count(long long v, const char* field) {
  if (v < 0) throw InputError(field, "must be >= 0, got " + std::to_string(v));
  return static_cast<std::size_t>(v);
}

void checkCounts(long long successes, long long n) {
  count(successes, "successes");
  count(n, "n");
  if (successes > n) throw InputError("successes", "must be <= n = " + std::to_string(n) + ", got " + std::to_string(successes));
}

double checkedZ(double z) { return positive(z, "z"); }

int specimen(int s, const char* field) {
  if (s < 0 || s >= kSpecimenCount) throw InputError(field, "must be a specimen index 0..4, got " + std::to_string(s));
  return s;
}

py::dict estimateDict(const ProportionEstimate& e) {
  py::dict d;
  d["n"] = e.n;
  d["successes"] = e.successes;
  d["mean"] = e.mean;
  d["wald"] = py::make_tuple(e.wald.lo, e.wald.hi);
  d["wilson"] = py::make_tuple(e.wilson.lo, e.wilson.hi);
  return d;
}

ConfusionMatrix confusionFrom(const py::object& obj) {
  const Eigen::MatrixXd M = matrix(obj, "confusion", kSpecimenCount, kSpecimenCount);
  ConfusionMatrix C;
  for (int i = 0; i < kSpecimenCount; ++i)
    for (int j = 0; j < kSpecimenCount; ++j) {
      const double v = M(i, j);
      if (v < 0 || v != std::floor(v) || v > 1e9) {
        throw InputError("confusion[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                         "must be a non-negative integer count, got " + showValue(v));
      }
      C(i, j) = static_cast<int>(v);
    }
  return C;
}

py::dict rankingDict(const RankingResult& r) {
  py::dict d;
  Eigen::MatrixXd c = r.confusion.cast<double>();
  py::array_t<std::int64_t> conf({kSpecimenCount, kSpecimenCount});
  for (int i = 0; i < kSpecimenCount; ++i)
    for (int j = 0; j < kSpecimenCount; ++j) conf.mutable_at(i, j) = r.confusion(i, j);
  d["confusion"] = conf;
  d["relative_accuracy"] = fromStdVector(std::vector<double>(r.relative_accuracy.begin(), r.relative_accuracy.end()));
  d["total_accuracy"] = r.total_accuracy;
  d["rankings"] = r.rankings;
  return d;
}

Ranking rankingFrom(const Eigen::VectorXd& row, const std::string& field) {
  Ranking r{};
  for (int i = 0; i < kSpecimenCount; ++i) r[static_cast<std::size_t>(i)] = static_cast<int>(row(i));
  for (int i = 0; i < kSpecimenCount; ++i)
    if (row(i) != r[static_cast<std::size_t>(i)]) throw InputError(field, "entries must be integers");
  if (!isPermutation(r)) throw InputError(field, "must be a permutation of 0..4");
  return r;
}

WeberObserver observerFrom(const py::object& stiffness, double w) {
  WeberObserver o;
  if (!stiffness.is_none()) {
    const Eigen::VectorXd k = vector(stiffness, "stiffness_N_per_m", kSpecimenCount);
    for (int i = 0; i < kSpecimenCount; ++i) o.stiffness_N_per_m[static_cast<std::size_t>(i)] = positive(k(i), "stiffness_N_per_m");
  }
  o.weber_fraction = positive(w, "weber_fraction");
  return o;
}

}  // namespace

void bindPsychophysics(py::module_& m) {
  m.attr("THESIS_Z95") = kThesisZ95;
  m.attr("SPECIMEN_COUNT") = kSpecimenCount;
  m.attr("STANDARD") = kStandard;
  m.attr("TABLE41_STIFFNESS_N_PER_M") =
      fromStdVector(std::vector<double>(kTable41Stiffness_N_per_m.begin(), kTable41Stiffness_N_per_m.end()));

  m.def("wald_interval",
        [](long long s, long long n, double z) {
          checkCounts(s, n);
          const Interval i = waldInterval(static_cast<std::size_t>(s), static_cast<std::size_t>(n), checkedZ(z));
          return py::make_tuple(i.lo, i.hi);
        },
        py::arg("successes"), py::arg("n"), py::arg("z") = kThesisZ95,
        "(4.7): m -/+ z sqrt(m (1 - m) / N), clipped to [0, 1]; (lo, hi). n = 0 gives NaN.");
  m.def("wilson_interval",
        [](long long s, long long n, double z) {
          checkCounts(s, n);
          const Interval i = wilsonInterval(static_cast<std::size_t>(s), static_cast<std::size_t>(n), checkedZ(z));
          return py::make_tuple(i.lo, i.hi);
        },
        py::arg("successes"), py::arg("n"), py::arg("z") = kThesisZ95, "Wilson's score interval; (lo, hi).");
  m.def("estimate_proportion",
        [](long long s, long long n, double z) {
          checkCounts(s, n);
          return estimateDict(estimateProportion(static_cast<std::size_t>(s), static_cast<std::size_t>(n), checkedZ(z)));
        },
        py::arg("successes"), py::arg("n"), py::arg("z") = kThesisZ95, "Mean with the Wald (4.7) and Wilson intervals.");

  m.def("analyze_pairwise",
        [](const py::object& comparison, const py::object& correct, double z) {
          const Eigen::VectorXd c = vector(comparison, "comparison");
          const Eigen::VectorXd x = vector(correct, "correct", c.size());
          std::vector<PairwiseTrial> trials(static_cast<std::size_t>(c.size()));
          for (Eigen::Index i = 0; i < c.size(); ++i) {
            const std::string at = "[" + std::to_string(i) + "]";
            if (c(i) != std::floor(c(i))) throw InputError("comparison" + at, "must be an integer specimen index");
            auto& t = trials[static_cast<std::size_t>(i)];
            t.comparison = specimen(static_cast<int>(c(i)), ("comparison" + at).c_str());
            if (x(i) != 0.0 && x(i) != 1.0) throw InputError("correct" + at, "must be 0 or 1, got " + showValue(x(i)));
            t.correct = x(i) == 1.0;
          }
          py::dict out;
          for (const auto& r : analyzePairwise(trials, checkedZ(z))) out[py::str(specimenLabel(r.comparison))] = estimateDict(r.estimate);
          return out;
        },
        py::arg("comparison"), py::arg("correct"), py::arg("z") = kThesisZ95,
        "Per comparison specimen (0-based indices; SS3 = 2 is the standard): mean correct and intervals (4.7).\n"
        "Returns {'SS1': {n, successes, mean, wald, wilson}, ...}.");
  m.def("read_pairwise_responses",
        [](const std::string& path) {
          const auto trials = readPairwiseResponses(path);
          std::vector<std::string> subject;
          std::vector<int> rep, comp, correct;
          for (const auto& t : trials) {
            subject.push_back(t.subject);
            rep.push_back(t.repetition);
            comp.push_back(t.comparison);
            correct.push_back(t.correct ? 1 : 0);
          }
          py::dict d;
          d["subject"] = subject;
          d["repetition"] = fromStdVector(rep);
          d["comparison"] = fromStdVector(comp);
          d["correct"] = fromStdVector(correct);
          return d;
        },
        py::arg("path"), "A pairwise responses CSV as arrays (comparison: 0-based specimen index).");

  m.def("analyze_confusion", [](const py::object& c) { return rankingDict(analyzeConfusion(confusionFrom(c))); },
        py::arg("confusion"), "Relative and total accuracy of a 5 x 5 confusion matrix (rows true, columns ranked as).");
  m.def("analyze_ranking",
        [](const py::object& ranked_as) {
          const Eigen::MatrixXd R = matrix(ranked_as, "ranked_as", -1, kSpecimenCount);
          std::vector<RankingTrial> trials(static_cast<std::size_t>(R.rows()));
          for (Eigen::Index i = 0; i < R.rows(); ++i) {
            trials[static_cast<std::size_t>(i)].ranked_as = rankingFrom(R.row(i).transpose(), "ranked_as[" + std::to_string(i) + "]");
          }
          return rankingDict(analyzeRanking(trials));
        },
        py::arg("ranked_as"), "Confusion matrix and accuracies of rankings (n x 5: ranked_as[t][i] = rank of specimen i).");
  m.def("rankings_from_confusion",
        [](const py::object& c) {
          const auto rankings = rankingsFromConfusion(confusionFrom(c));
          py::array_t<std::int32_t> out({static_cast<py::ssize_t>(rankings.size()), py::ssize_t{kSpecimenCount}});
          for (std::size_t i = 0; i < rankings.size(); ++i)
            for (int j = 0; j < kSpecimenCount; ++j) out.mutable_at(i, j) = rankings[i][static_cast<std::size_t>(j)];
          return out;
        },
        py::arg("confusion"), "Rankings (R x 5) whose confusion matrix is exactly the given one (Birkhoff-von Neumann).");
  m.def("read_ranking_responses",
        [](const std::string& path) {
          const auto trials = readRankingResponses(path);
          py::array_t<std::int32_t> out({static_cast<py::ssize_t>(trials.size()), py::ssize_t{kSpecimenCount}});
          for (std::size_t i = 0; i < trials.size(); ++i)
            for (int j = 0; j < kSpecimenCount; ++j) out.mutable_at(i, j) = trials[i].ranked_as[static_cast<std::size_t>(j)];
          return out;
        },
        py::arg("path"), "A ranking responses CSV as an n x 5 ranked_as array.");
  m.def("load_thesis_ranking_tables",
        [](const py::object& path) {
          const auto tables = loadThesisRankingTables(path.is_none() ? defaultThesisRankingTablesPath() : path.cast<std::string>());
          py::list l;
          for (const auto& t : tables) {
            py::dict d;
            d["id"] = t.id;
            d["condition"] = t.condition;
            d["subjects"] = t.subjects;
            d["repetitions"] = t.repetitions;
            d["analysis"] = rankingDict(analyzeConfusion(t.confusion));
            d["stated_relative_percent"] =
                fromStdVector(std::vector<double>(t.stated_relative_percent.begin(), t.stated_relative_percent.end()));
            d["stated_total_percent"] = t.stated_total_percent;
            l.append(d);
          }
          return l;
        },
        py::arg("path") = py::none(), "Tables 4.2-4.4 (models/psychophysics/thesis_ranking_tables.yaml) with their analysis.");
  m.def("percent_as_printed", [](double f) { return percentAsPrinted(finite(f, "fraction")); }, py::arg("fraction"),
        "The thesis's truncated percentages: floor(100 x + 1e-9).");

  m.def("pairwise_correct_probability",
        [](int c, int s, double w, const py::object& k) {
          return pairwiseCorrectProbability(observerFrom(k, w), specimen(c, "comparison"), specimen(s, "standard"));
        },
        py::arg("comparison"), py::arg("standard") = kStandard, py::arg("weber_fraction") = 0.1,
        py::arg("stiffness_N_per_m") = py::none(), "Phi(|ln k_c - ln k_s| / (sqrt(2) w)) of the Weber observer.");
  m.def("expected_ranking_confusion",
        [](double w, const py::object& k) { return toArray(Eigen::MatrixXd(expectedRankingConfusion(observerFrom(k, w)))); },
        py::arg("weber_fraction") = 0.1, py::arg("stiffness_N_per_m") = py::none(),
        "Expected P(specimen i ranked as j) of the Weber observer (rows sum to 1).");
  m.def("expected_ranking_accuracy",
        [](double w, const py::object& k) { return expectedRankingAccuracy(observerFrom(k, w)); },
        py::arg("weber_fraction") = 0.1, py::arg("stiffness_N_per_m") = py::none());
  m.def("fit_weber_fraction",
        [](double total_accuracy, const py::object& k) {
          const WeberObserver o = observerFrom(k, 0.1);
          if (!(total_accuracy > 0.2 && total_accuracy < 1.0)) {
            throw InputError("total_accuracy", "must lie in (0.2, 1), got " + showValue(total_accuracy));
          }
          return fitWeberFraction(o.stiffness_N_per_m, finite(total_accuracy, "total_accuracy"));
        },
        py::arg("total_accuracy"), py::arg("stiffness_N_per_m") = py::none(),
        "The Weber fraction whose expected total ranking accuracy is the given one (0.2 < a < 1).");
}

}  // namespace bioaware::python

// bioaware.psychophysics: the confidence intervals of (4.7) (Wald), Wilson's and every binomial
// interval of `psychophysics ci`, the pairwise and ranking analyses of ch. 4.3 (tables 4.2-4.4),
// psychometric fits, staircases and QUEST, simulated sessions, and the Weber observer.
#include "bioaware/psychophysics/json.hpp"
#include "bioaware/psychophysics/observer.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "bioaware/psychophysics/thesis_tables.hpp"
#include "common.hpp"

namespace bioaware::python {

using namespace bioaware::psychophysics;

namespace {

/// A Python integer (or NumPy integer; not a bool, not a float) as a long long; ValueError
/// naming `field` for anything else, and for one beyond the 64-bit range.
long long integerArgument(const py::handle& value, const std::string& field) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr())) {
    throw InputError(field, "expected an integer, got " + showValue(std::string(py::repr(value))));
  }
  const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow != 0) {
    throw InputError(field, "beyond the 64-bit integer range, got " + std::string(py::str(value)));
  }
  return v;
}

int intArgument(const py::handle& value, const std::string& field) {
  const long long v = integerArgument(value, field);
  if (v < -2147483648LL || v > 2147483647LL) {
    throw InputError(field, "beyond the 32-bit integer range, got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

std::size_t count(const py::handle& value, const std::string& field) {
  const long long v = integerArgument(value, field);
  if (v < 0) throw InputError(field, "must be >= 0, got " + std::to_string(v));
  return static_cast<std::size_t>(v);
}

/// The z of the historical functions: None for each interval's own (1.96 for (4.7)'s Wald,
/// the exact quantile for Wilson), a positive finite number to use for both.
double zOr(const py::object& z, double standard) {
  return z.is_none() ? standard : positive(z.cast<double>(), "z");
}

int specimen(int s, const char* field) {
  if (s < 0 || s >= kSpecimenCount) throw InputError(field, "must be a specimen index 0..4, got " + std::to_string(s));
  return s;
}

/// The historical estimate dict: {n, successes, mean, wald, wilson}.
py::dict estimateDict(std::size_t k, std::size_t n, const py::object& z) {
  const ProportionEstimate e = estimateProportion(k, n);
  py::dict d;
  d["n"] = e.n;
  d["successes"] = e.correct;
  d["mean"] = e.mean_correct;
  const Interval wald = z.is_none() ? e.wald_95 : waldInterval(k, n, zOr(z, kThesisZ95));
  const Interval wilson = z.is_none() ? e.wilson_95 : wilsonInterval(k, n, zOr(z, kZ95));
  d["wald"] = py::make_tuple(wald.lower, wald.upper);
  d["wilson"] = py::make_tuple(wilson.lower, wilson.upper);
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

std::vector<RankingTrial> rankingTrials(const py::object& ranked_as) {
  const Eigen::MatrixXd R = matrix(ranked_as, "ranked_as", -1, kSpecimenCount);
  std::vector<RankingTrial> trials(static_cast<std::size_t>(R.rows()));
  for (Eigen::Index i = 0; i < R.rows(); ++i) {
    trials[static_cast<std::size_t>(i)].ranked_as = rankingFrom(R.row(i).transpose(), "ranked_as[" + std::to_string(i) + "]");
  }
  return trials;
}

std::vector<PairwiseTrial> pairwiseTrials(const py::object& comparison, const py::object& correct) {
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
  return trials;
}

/// Counts of a level array: integers in 0..kMaxLevelTrials.
std::vector<std::size_t> levelCounts(const py::object& obj, const std::string& field, Eigen::Index size) {
  const Eigen::VectorXd v = vector(obj, field, size);
  std::vector<std::size_t> out(static_cast<std::size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (v(i) < 0 || v(i) != std::floor(v(i)) || v(i) > static_cast<double>(kMaxLevelTrials)) {
      throw InputError(field + "[" + std::to_string(i) + "]", "expected a count (an integer in 0..10^12), got " +
                                                                  showValue(v(i)));
    }
    out[static_cast<std::size_t>(i)] = static_cast<std::size_t>(v(i));
  }
  return out;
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

void bindProcedures(py::module_& m) {
  const StaircaseConfig sd;  // the keyword defaults are the C++ ones
  const QuestConfig qd;
  py::class_<AdaptiveProcedure, std::shared_ptr<AdaptiveProcedure>>(
      m, "AdaptiveProcedure", "A staircase or QUEST: next() is the coming trial's stimulus, update() takes its answer.")
      .def("next", &AdaptiveProcedure::next, "The stimulus of the coming trial (the caller's stimulus unit).")
      .def("update", &AdaptiveProcedure::update, py::arg("stimulus"), py::arg("correct"),
           "Records the answer to a trial at `stimulus` (True: correct).")
      .def_property_readonly("finished", &AdaptiveProcedure::finished)
      .def_property_readonly("name", &AdaptiveProcedure::name)
      .def("summary", [](const AdaptiveProcedure& p) { return fromJsonTree(toJson(p.summary())); },
           "The procedure's state: the `procedure` object `psychophysics simulate --json` prints.");

  py::class_<Staircase, AdaptiveProcedure, std::shared_ptr<Staircase>>(
      m, "Staircase", "1-up-N-down staircase (Levitt 1971): converges to p with p^down = 1/2.")
      .def(py::init([](int down, double start, double min, double max, std::vector<double> steps, bool log_steps,
                       int stop_reversals, int max_trials, int estimate_reversals) {
             StaircaseConfig c;
             c.down = down;
             c.start = start;
             c.min = min;
             c.max = max;
             c.steps = std::move(steps);
             c.log_steps = log_steps;
             c.stop_reversals = stop_reversals;
             c.max_trials = max_trials;
             c.estimate_reversals = estimate_reversals;
             return std::make_shared<Staircase>(c);
           }),
           py::arg("down") = sd.down, py::arg("start") = sd.start, py::arg("min") = sd.min, py::arg("max") = sd.max,
           py::arg("steps") = sd.steps, py::arg("log_steps") = sd.log_steps, py::arg("stop_reversals") = sd.stop_reversals,
           py::arg("max_trials") = sd.max_trials, py::arg("estimate_reversals") = sd.estimate_reversals,
           "steps[min(reversals, len - 1)] after each reversal: log10 units with log_steps, else the stimulus unit.")
      .def_property_readonly("reversals", [](const Staircase& s) { return fromStdVector(s.reversals()); },
                             "The stimuli at the reversals so far.")
      .def_property_readonly("threshold", &Staircase::threshold,
                             "Mean of the last estimate_reversals reversals (geometric for log steps); NaN before any.")
      .def_property_readonly("target_probability", &Staircase::targetProbability, "0.5^(1/down).");

  py::class_<Quest, AdaptiveProcedure, std::shared_ptr<Quest>>(
      m, "Quest", "QUEST (Watson & Pelli 1983): a grid posterior over the log10 threshold T of a Weibull.")
      .def(py::init([](double t_guess, double t_guess_sd, double p_threshold, double beta, double delta, double gamma,
                       double grain, double range, bool place_at_mode, int trials, double min, double max) {
             QuestConfig c;
             c.t_guess = t_guess;
             c.t_guess_sd = t_guess_sd;
             c.p_threshold = p_threshold;
             c.beta = beta;
             c.delta = delta;
             c.gamma = gamma;
             c.grain = grain;
             c.range = range;
             c.place_at_mode = place_at_mode;
             c.trials = trials;
             c.min = min;
             c.max = max;
             return std::make_shared<Quest>(c);
           }),
           py::arg("t_guess") = qd.t_guess, py::arg("t_guess_sd") = qd.t_guess_sd, py::arg("p_threshold") = qd.p_threshold,
           py::arg("beta") = qd.beta, py::arg("delta") = qd.delta, py::arg("gamma") = qd.gamma, py::arg("grain") = qd.grain,
           py::arg("range") = qd.range, py::arg("place_at_mode") = qd.place_at_mode, py::arg("trials") = qd.trials,
           py::arg("min") = qd.min, py::arg("max") = qd.max,
           "Prior N(t_guess, t_guess_sd) over T (log10 stimulus); trials at the posterior mean (or mode).")
      .def_property_readonly("mean", &Quest::mean, "Posterior mean of T (log10 stimulus).")
      .def_property_readonly("sd", &Quest::sd, "Posterior standard deviation of T (log10 units).")
      .def_property_readonly("mode", &Quest::mode, "Posterior mode of T (log10 stimulus).")
      .def("probability_correct", &Quest::probabilityCorrect, py::arg("log10_x"), py::arg("t"),
           "P(correct | stimulus x, threshold t) of the procedure's Weibull (both log10).");

  m.def("make_procedure", [](const std::string& name) { return std::shared_ptr<AdaptiveProcedure>(makeProcedure(name, "name")); },
        py::arg("name"), "'staircase-1u2d' | 'staircase-1u3d' | 'quest' with the defaults `psychophysics simulate` uses.");
}

}  // namespace

void bindPsychophysics(py::module_& m) {
  m.attr("THESIS_Z95") = kThesisZ95;
  m.attr("Z95") = kZ95;
  m.attr("SPECIMEN_COUNT") = kSpecimenCount;
  m.attr("STANDARD") = kStandard;
  m.attr("TABLE41_STIFFNESS_N_PER_M") =
      fromStdVector(std::vector<double>(kTable41Stiffness_N_per_m.begin(), kTable41Stiffness_N_per_m.end()));

  m.def("wald_interval",
        [](const py::object& s, const py::object& n, double z) {
          const Interval i = waldInterval(count(s, "successes"), count(n, "n"), positive(z, "z"));
          return py::make_tuple(i.lower, i.upper);
        },
        py::arg("successes"), py::arg("n"), py::arg("z") = kThesisZ95,
        "(4.7): m -/+ z sqrt(m (1 - m) / N), clipped to [0, 1]; (lower, upper). n = 0 gives NaN.");
  m.def("wilson_interval",
        [](const py::object& s, const py::object& n, double z) {
          const Interval i = wilsonInterval(count(s, "successes"), count(n, "n"), positive(z, "z"));
          return py::make_tuple(i.lower, i.upper);
        },
        py::arg("successes"), py::arg("n"), py::arg("z") = kZ95,
        "Wilson's score interval; (lower, upper). z defaults to the exact quantile Z95, as everywhere.");
  m.def("estimate_proportion",
        [](const py::object& s, const py::object& n, const py::object& z) {
          return estimateDict(count(s, "successes"), count(n, "n"), z);
        },
        py::arg("successes"), py::arg("n"), py::arg("z") = py::none(),
        "Mean with the Wald (4.7, z = 1.96) and Wilson (z = Z95) intervals; a given z is used for both.");
  m.def("binomial_interval",
        [](const py::object& successes, const py::object& trials, double level, const std::string& method) {
          const IntervalMethod how = parseIntervalMethod(method, "method");
          const Interval i = binomialInterval(count(successes, "successes"), count(trials, "trials"), level, how);
          return py::make_tuple(i.lower, i.upper);
        },
        py::arg("successes"), py::arg("trials"), py::arg("level") = 0.95, py::arg("method") = "wilson",
        "`psychophysics ci`: (lower, upper) of K successes in N trials at `level`, by 'wald', 'wald-cc',\n"
        "'wilson', 'wilson-cc', 'agresti-coull', 'clopper-pearson' or 'jeffreys' (R's conventions).");

  m.def("analyze_pairwise",
        [](const py::object& comparison, const py::object& correct, const py::object& z) {
          const auto trials = pairwiseTrials(comparison, correct);
          py::dict out;
          for (const auto& r : analyzePairwise(trials).comparisons)
            out[py::str(specimenLabel(r.comparison))] = estimateDict(r.correct, r.n, z);
          return out;
        },
        py::arg("comparison"), py::arg("correct"), py::arg("z") = py::none(),
        "Per comparison specimen (0-based indices; SS3 = 2 is the standard): mean correct and intervals (4.7).\n"
        "Returns {'SS1': {n, successes, mean, wald, wilson}, ...}.");
  m.def("pairwise_analysis",
        [](const py::object& comparison, const py::object& correct, const std::string& ci) {
          return fromJsonTree(toJson(analyzePairwise(pairwiseTrials(comparison, correct), parseIntervalMethod(ci, "ci"))));
        },
        py::arg("comparison"), py::arg("correct"), py::arg("ci") = "wilson",
        "`psychophysics pairwise --ci CI`: {'comparisons': {'SS1': {n, correct, mean_correct, wald_95,\n"
        "wilson_95, ci95}, ...}, 'ci_method'} of the answers (0-based comparison indices, correct 0|1).");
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
  m.def("analyze_ranking", [](const py::object& ranked_as) { return rankingDict(analyzeRanking(rankingTrials(ranked_as))); },
        py::arg("ranked_as"), "Confusion matrix and accuracies of rankings (n x 5: ranked_as[t][i] = rank of specimen i).");
  m.def("ranking_analysis",
        [](const py::object& ranked_as, const std::string& ci) {
          return fromJsonTree(toJson(analyzeRanking(rankingTrials(ranked_as), parseIntervalMethod(ci, "ci"))));
        },
        py::arg("ranked_as"), py::arg("ci") = "wilson",
        "`psychophysics ranking --ci CI` of rankings (n x 5): {confusion, relative_accuracy, total_accuracy,\n"
        "rankings, relative_accuracy_wald_95, total_accuracy_wald_95, relative_accuracy_ci95,\n"
        "total_accuracy_ci95, ci_method}.");
  m.def("confusion_analysis",
        [](const py::object& c, const std::string& ci) {
          return fromJsonTree(toJson(analyzeConfusion(confusionFrom(c), parseIntervalMethod(ci, "ci"))));
        },
        py::arg("confusion"), py::arg("ci") = "wilson", "ranking_analysis's object for a 5 x 5 confusion matrix given directly.");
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

  m.def("fit_psychometric",
        [](const py::object& stimulus, const py::object& n_correct, const py::object& n_total, const std::string& sigmoid,
           const std::string& experiment, double threshold_pc, double jnd_pc, const py::object& bootstrap_samples,
           const std::string& intervals, const py::object& seed, const py::object& reference) {
          PsychometricModel model;
          model.sigmoid = parseSigmoid(sigmoid, "sigmoid");
          parseExperiment(experiment, "experiment", model);
          model.threshold_pc = threshold_pc;
          FitOptions options;
          options.jnd_pc = jnd_pc;
          options.bootstrap_samples = intArgument(bootstrap_samples, "bootstrap_samples");
          options.intervals = parseIntervalKind(intervals, "intervals");
          options.seed = static_cast<std::uint64_t>(count(seed, "seed"));
          if (!reference.is_none()) options.reference = reference.cast<double>();
          const Eigen::VectorXd x = vector(stimulus, "stimulus");
          const auto k = levelCounts(n_correct, "n_correct", x.size());
          const auto n = levelCounts(n_total, "n_total", x.size());
          std::vector<StimulusLevel> rows(static_cast<std::size_t>(x.size()));
          for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = {x(static_cast<Eigen::Index>(i)), k[i], n[i]};
          checkModel(model);
          checkFitOptions(options);
          const auto levels = pooledLevels(rows, model);  // as `--data`'s rows are pooled
          // Seconds with a bootstrap: other Python threads run meanwhile.
          return fromJsonTree(toJson(withoutGil([&] { return fitPsychometric(model, levels, options); })));
        },
        py::arg("stimulus"), py::arg("n_correct"), py::arg("n_total"), py::arg("sigmoid") = "weibull",
        py::arg("experiment") = "2afc", py::arg("threshold_pc") = 0.5, py::arg("jnd_pc") = 0.75,
        py::arg("bootstrap_samples") = 999, py::arg("intervals") = "profile", py::arg("seed") = 1, py::arg("reference") = py::none(),
        "`psychophysics fit`: the psychometric function (psignifit 4's parameterisation) fitted to the levels\n"
        "(rows of one stimulus pooled). Returns the object the CLI prints: threshold, width, lapse, guess,\n"
        "deviance, ci95, gof_p, jnd, levels, parameter_unit, threshold_stimulus(_ci95), jnd_stimulus(_ci95)\n"
        "and weber_fraction with a reference. threshold and width are in parameter_unit (ln stimulus for\n"
        "weibull and logn); the JND and threshold_stimulus are stimuli.");
  m.def("read_stimulus_levels",
        [](const std::string& path, const std::string& sigmoid) {
          PsychometricModel model;
          model.sigmoid = parseSigmoid(sigmoid, "sigmoid");
          const auto levels = readStimulusLevels(path, model);
          std::vector<double> x;
          std::vector<std::int64_t> k, n;
          for (const auto& l : levels) {
            x.push_back(l.stimulus);
            k.push_back(static_cast<std::int64_t>(l.n_correct));
            n.push_back(static_cast<std::int64_t>(l.n_total));
          }
          py::dict d;
          d["stimulus"] = fromStdVector(x);
          d["n_correct"] = fromStdVector(k);
          d["n_total"] = fromStdVector(n);
          return d;
        },
        py::arg("path"), py::arg("sigmoid") = "weibull",
        "A stimulus,n_correct,n_total CSV (`psychophysics fit --data`), pooled, as arrays.");

  bindProcedures(m);

  m.def("simulate_session",
        [](const std::string& out, const std::string& protocol, const py::object& subjects, const py::object& repetitions,
           const py::object& seed, double weber_fraction, const py::object& stop_after) {
          SimulationRequest r;
          r.protocol = parseProtocol(protocol, "protocol");
          r.out = out;
          r.subjects = intArgument(subjects, "subjects");
          r.repetitions = intArgument(repetitions, "repetitions");
          r.seed = static_cast<std::uint64_t>(count(seed, "seed"));
          r.weber_fraction = weber_fraction;
          if (!stop_after.is_none()) r.stop_after = integerArgument(stop_after, "stop_after");
          return fromJsonTree(toJson(withoutGil([&] { return simulateSession(r); })));
        },
        py::arg("out"), py::arg("protocol") = "pairwise", py::arg("subjects") = 10, py::arg("repetitions") = 3,
        py::arg("seed") = 1, py::arg("weber_fraction") = 0.1, py::arg("stop_after") = py::none(),
        "`psychophysics simulate`: runs (or resumes) the session in the CSV `out`, answered by the Weber\n"
        "observer; protocol 'pairwise' | 'ranking' | 'staircase-1u2d' | 'staircase-1u3d' | 'quest'. Returns\n"
        "{protocol, file, planned_trials, resumed_trials, new_trials, dropped_rows, complete[, procedure]}.");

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
          return fitWeberFraction(observerFrom(k, 0.1).stiffness_N_per_m, total_accuracy);
        },
        py::arg("total_accuracy"), py::arg("stiffness_N_per_m") = py::none(),
        "The Weber fraction whose expected total ranking accuracy is the given one (0.2 < a < 1).");
}

}  // namespace bioaware::python

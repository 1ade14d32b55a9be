// The Psychophysics page's session: validation of its messages, the trial schedule (or the
// adaptive procedure) and the answers recorded through psychophysics::runSession, the results
// read back from the CSV.
#include "bioaware/server/psychophysics_session.hpp"

#include <filesystem>
#include <set>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/adaptive_session.hpp"
#include "bioaware/psychophysics/intervals.hpp"
#include "bioaware/psychophysics/json.hpp"
#include "bioaware/psychophysics/psychometric_fit.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "bioaware/psychophysics/session.hpp"
#include "bioaware/psychophysics/specimens.hpp"

namespace bioaware::server {
namespace psy = psychophysics;
namespace {

void onlySessionKeys(const Json& j, const std::set<std::string>& allowed, const std::string& type) {
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!allowed.count(it.key()) && it.key() != "type" && it.key() != "id" && it.key() != "token")
      throw InputError(it.key(), "unknown field for a '" + type + "' message");
}

long long integer(const Json& j, const std::string& key, long long lo, long long hi) {
  const Json& v = j.at(key);
  if (!v.is_number_integer()) throw InputError(key, "must be an integer, got " + showValue(v.dump().substr(0, 32)));
  const long long x = v.is_number_unsigned() && v.get<unsigned long long>() > 0x7fffffffffffffffULL
                          ? hi + 1 : v.get<long long>();
  if (x < lo || x > hi)
    throw InputError(key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + showValue(v.dump()));
  return x;
}

Json proportion(const psy::ProportionEstimate& e) { return psy::toJson(e); }

}  // namespace

PsyRequest parsePsychophysics(const Json& j, const std::string& type) {
  PsyRequest r;
  if (type == "psy_start") {
    onlySessionKeys(j, {"mode", "subject", "repetitions", "seed"}, type);
    r.kind = PsyRequest::Kind::Start;
    if (!j.contains("mode") || !j["mode"].is_string()) throw InputError("mode", "missing or not a string");
    const std::string mode = j["mode"].get<std::string>();
    const bool adaptive = mode == "staircase-1u2d" || mode == "staircase-1u3d" || mode == "quest";
    if (mode != "pairwise" && mode != "ranking" && !adaptive)
      throw InputError("mode", "must be pairwise, ranking, staircase-1u2d, staircase-1u3d or quest, got " +
                                   showValue(mode.substr(0, 32)));
    r.ranking = mode == "ranking";
    if (adaptive) r.adaptive = mode;
    if (!j.contains("subject") || !j["subject"].is_string()) throw InputError("subject", "missing or not a string");
    r.subject = j["subject"].get<std::string>();
    if (r.subject.empty() || r.subject.size() > 32 ||
        r.subject.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
      throw InputError("subject", "must be 1-32 characters of A-Z a-z 0-9 _ -, got " + showValue(r.subject.substr(0, 40)));
    r.repetitions = j.contains("repetitions") ? int(integer(j, "repetitions", 1, 10)) : 1;
    if (j.contains("seed")) {
      r.seed = std::uint64_t(integer(j, "seed", 0, 0x7fffffffLL));
      r.seeded = true;
    }
  } else if (type == "psy_answer") {
    onlySessionKeys(j, {"trial", "softer_interval", "ranking"}, type);
    r.kind = PsyRequest::Kind::Answer;
    if (!j.contains("trial")) throw InputError("trial", "missing");
    r.trial = int(integer(j, "trial", 1, 100000));
    const int n = int(j.contains("softer_interval")) + int(j.contains("ranking"));
    if (n != 1) throw InputError("psy_answer", "needs exactly one of softer_interval (pairwise), ranking (ranking)");
    if (j.contains("softer_interval")) {
      r.softer_interval = int(integer(j, "softer_interval", 1, 2));
    } else {
      const Json& a = j["ranking"];
      if (!a.is_array() || a.size() != std::size_t(psy::kSpecimenCount))
        throw InputError("ranking", "must be an array of the 5 specimens from softest to stiffest");
      std::array<bool, psy::kSpecimenCount> seen{};
      for (int p = 0; p < psy::kSpecimenCount; ++p) {
        const auto s = a[p].is_string() ? psy::parseSpecimen(a[p].get<std::string>()) : std::nullopt;
        if (!s) throw InputError("ranking", "entry " + std::to_string(p) + " is not a specimen SS1..SS5: " + showValue(a[p].dump().substr(0, 32)));
        if (seen[*s]) throw InputError("ranking", "names " + psy::specimenLabel(*s) + " twice");
        seen[*s] = true;
        r.order[p] = *s;
      }
    }
  } else {
    throw InputError("type", "unknown message type " + showValue(type.substr(0, 32)));
  }
  return r;
}

std::size_t PsychophysicsSession::total() const {
  if (!adaptive_.empty()) return adaptive_key_.empty() ? answered_ : answered_ + 1;  // open-ended
  return ranking_ ? rankings_.size() : pairwise_.size();
}

Json PsychophysicsSession::start(const PsyRequest& r, const std::string& stamp) {
  ranking_ = r.ranking;
  adaptive_ = r.adaptive;
  procedure_.reset();
  adaptive_key_.clear();
  adaptive_results_ = nullptr;
  subject_ = r.subject;
  repetitions_ = r.repetitions;
  seed_ = r.seed;
  pairwise_.clear();
  rankings_.clear();
  // The module's randomized schedules (ch. 4.2.3): the order of the comparisons and of each
  // pair's presentation, or the presentation order of the five specimens.
  if (ranking_) rankings_ = psy::rankingSchedule({subject_}, repetitions_, seed_);
  else pairwise_ = psy::pairwiseSchedule({subject_}, repetitions_, seed_);
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, "cannot create the session directory: " + ec.message());
  const std::string mode = !adaptive_.empty() ? adaptive_ : ranking_ ? "ranking" : "pairwise";
  const std::string base = dir_ + "/psychophysics-" + mode + "-" + subject_ + "-" + stamp;
  csv_ = base + ".csv";
  for (int k = 2; std::filesystem::exists(csv_); ++k) csv_ = base + "-" + std::to_string(k) + ".csv";
  answered_ = 0;
  active_ = false;
  write();  // the header (throws InputError when the file cannot be written: no session then)
  active_ = true;
  return json();
}

Json PsychophysicsSession::answer(const PsyRequest& r) {
  if (!active_) throw InputError("trial", "no psychophysics session is running (psy_start first)");
  if (answered_ >= total()) throw InputError("trial", "the session is complete");
  if (std::size_t(r.trial) != answered_ + 1)
    throw InputError("trial", "the current trial is " + std::to_string(answered_ + 1) + ", got " + std::to_string(r.trial));
  std::vector<std::vector<std::string>> rows;
  if (!adaptive_.empty()) {
    if (r.softer_interval == 0) throw InputError("ranking", "this is an adaptive session: answer with softer_interval");
    // Interval 1 is the standard when standard_first; the comparison is always the stiffer.
    const bool standard_first = adaptive_key_.at(3) == "1";
    rows.push_back(psy::adaptiveAnswer((r.softer_interval == 1) == standard_first));
  } else if (ranking_) {
    if (r.softer_interval != 0) throw InputError("softer_interval", "this is a ranking session: answer with ranking");
    psy::Ranking ranked_as{};
    for (int p = 0; p < psy::kSpecimenCount; ++p) ranked_as[r.order[p]] = p;
    for (int i = 0; i < psy::kSpecimenCount; ++i) rows.push_back({psy::specimenLabel(i), psy::specimenLabel(ranked_as[i])});
  } else {
    if (r.softer_interval == 0) throw InputError("ranking", "this is a pairwise session: answer with softer_interval");
    const auto& t = pairwise_[answered_];
    // Interval 1 is the standard when standard_first; X = 1 when the one named is the softer.
    const bool named_comparison = (r.softer_interval == 1) != t.standard_first;
    const auto& k = psy::kTable41Stiffness_N_per_m;
    const bool comparison_softer = k[t.comparison] < k[psy::kStandard];
    rows.push_back({named_comparison ? "comparison" : "standard", named_comparison == comparison_softer ? "1" : "0"});
  }
  pending_ = std::move(rows);
  write();
  return json();
}

void PsychophysicsSession::write() {
  const std::size_t index = answered_;
  const auto answer = std::move(pending_);
  pending_.reset();
  auto respond = [&](std::size_t i) -> std::optional<std::vector<std::vector<std::string>>> {
    if (i == index && answer) return answer;
    return std::nullopt;  // the next trial is not answered yet
  };
  psy::SessionPlan plan;
  std::shared_ptr<psy::AdaptiveProcedure> procedure;
  if (!adaptive_.empty()) {
    // A fresh procedure replays the file's trials (runSession's record), so the state shown
    // is always the one the file implies.
    procedure = psy::makeProcedure(adaptive_, "mode");
    plan = psy::adaptivePlan(procedure, subject_, psy::kTable41Stiffness_N_per_m[psy::kStandard], seed_);
  } else {
    plan = ranking_ ? psy::rankingPlan(rankings_) : psy::pairwisePlan(pairwise_);
  }
  // Resumes after the answered trials and appends this one (fsync'ed).
  const auto status = psy::runSession(plan, csv_, respond);
  answered_ = status.resumed_trials + status.new_trials;
  if (procedure) {
    procedure_ = procedure;
    const auto key = plan.next_key(answered_);
    adaptive_key_ = key ? *key : std::vector<std::string>{};
    adaptive_results_ = adaptiveResults();
  }
}

Json PsychophysicsSession::adaptiveResults() const {
  Json res{{"procedure", psy::toJson(procedure_->summary())}};
  if (answered_ == 0) return res;
  const CsvTable table = CsvTable::read(csv_);
  std::size_t correct = 0;
  const std::size_t cc = table.column("n_correct");
  for (std::size_t row = 0; row < table.rows(); ++row) correct += table.text(row, cc) == "1";
  res["total_accuracy_estimate"] = proportion(psy::estimateProportion(correct, table.rows()));
  // The file through `psychophysics fit`'s reader: a 2AFC Weibull on the stiffness difference;
  // bootstrap intervals once the procedure has ended (the point estimate while it runs).
  psy::PsychometricModel model;
  try {
    const auto levels = psy::stimulusLevels(table, model);
    psy::FitOptions options;
    options.bootstrap_samples = adaptive_key_.empty() ? 999 : 0;
    const auto fit = psy::fitPsychometric(model, levels, options);
    Json f = psy::toJson(fit);
    const double standard = psy::kTable41Stiffness_N_per_m[psy::kStandard];
    const psy::Interval& jnd_ci = fit.jnd_stimulus_ci95;
    f["weber_fraction"] = numberOrNull(fit.jnd / standard);
    f["weber_fraction_ci95"] = Json::array({numberOrNull(jnd_ci.lower / standard), numberOrNull(jnd_ci.upper / standard)});
    f["jnd_ci95"] = psy::intervalPair(jnd_ci);
    res["fit"] = f;
  } catch (const InputError&) {
    res["fit"] = nullptr;  // fewer than 3 stimulus levels so far
  }
  return res;
}

Json PsychophysicsSession::json() const {
  Json j{{"type", "psy"}};
  if (!active_) {
    j["mode"] = nullptr;
    return j;
  }
  j["mode"] = !adaptive_.empty() ? adaptive_ : ranking_ ? "ranking" : "pairwise";
  j["subject"] = subject_;
  j["repetitions"] = repetitions_;
  j["seed"] = seed_;
  j["csv"] = csv_;
  j["trials"] = total();
  j["answered"] = answered_;
  j["complete"] = answered_ == total();
  Json trial = nullptr;
  if (answered_ < total()) {
    trial = {{"trial", answered_ + 1}};
    if (!adaptive_.empty()) {
      const std::string standard = psy::specimenLabel(psy::kStandard), comparison = adaptive_key_.at(4) + " N/m";
      const bool standard_first = adaptive_key_.at(3) == "1";
      const double ks = psy::kTable41Stiffness_N_per_m[psy::kStandard], kc = std::stod(adaptive_key_.at(4));
      trial["intervals"] = standard_first ? Json::array({standard, comparison}) : Json::array({comparison, standard});
      trial["stiffness_N_per_m"] = standard_first ? Json::array({ks, kc}) : Json::array({kc, ks});
      trial["stimulus"] = std::stod(adaptive_key_.at(5));
    } else if (ranking_) {
      Json order = Json::array();
      for (int s : rankings_[answered_].presentation) order.push_back(psy::specimenLabel(s));
      trial["presentation"] = order;
    } else {
      const auto& t = pairwise_[answered_];
      const std::string c = psy::specimenLabel(t.comparison), s = psy::specimenLabel(psy::kStandard);
      trial["intervals"] = t.standard_first ? Json::array({s, c}) : Json::array({c, s});
      trial["repetition"] = t.repetition;
    }
  }
  j["trial"] = trial;
  Json res = nullptr;
  if (!adaptive_.empty()) {
    res = adaptive_results_;
  } else if (answered_ > 0) {
    // The results of the file itself, through the readers the CLI uses.
    if (ranking_) {
      const psy::RankingResult rr = psy::analyzeRanking(psy::readRankingResponses(csv_));
      res = psy::toJson(rr);
      Json rel = Json::array();
      for (int i = 0; i < psy::kSpecimenCount; ++i)
        rel.push_back(proportion(psy::estimateProportion(std::size_t(rr.confusion(i, i)), std::size_t(rr.confusion.row(i).sum()))));
      res["relative_accuracy_estimate"] = rel;
      res["total_accuracy_estimate"] = proportion(
          psy::estimateProportion(std::size_t(rr.confusion.trace()), std::size_t(rr.confusion.sum())));
      res["labels"] = Json::array({"SS1", "SS2", "SS3", "SS4", "SS5"});
    } else {
      const auto trials = psy::readPairwiseResponses(csv_);
      Json comps = Json::array();
      for (const auto& c : psy::analyzePairwise(trials).comparisons)
        if (c.n > 0) {
          Json e = proportion(c);
          e["comparison"] = psy::specimenLabel(c.comparison);
          comps.push_back(e);
        }
      res = Json{{"comparisons", comps}};
      // Confusion matrix: rows the comparison, columns the specimen judged softer (it or SS3).
      const CsvTable table = CsvTable::read(csv_);
      const std::size_t cc = table.column("comparison"), rc = table.column("response");
      Json rows = Json::array(), labels = Json::array();
      for (int c = 0; c < psy::kSpecimenCount; ++c) {
        if (c == psy::kStandard) continue;
        int named_c = 0, named_s = 0;
        for (std::size_t row = 0; row < table.rows(); ++row)
          if (psy::parseSpecimen(table.text(row, cc)) == c) (table.text(row, rc) == "comparison" ? named_c : named_s)++;
        rows.push_back(Json::array({named_c, named_s}));
        labels.push_back(psy::specimenLabel(c));
      }
      res["confusion"] = {{"rows", labels}, {"columns", Json::array({"comparison judged softer", "SS3 judged softer"})},
                          {"counts", rows}};
      res["total_accuracy_estimate"] = proportion(psy::estimateProportion(
          std::size_t(std::count_if(trials.begin(), trials.end(), [](const auto& t) { return t.correct; })), trials.size()));
    }
  }
  j["results"] = res;
  return j;
}

}  // namespace bioaware::server

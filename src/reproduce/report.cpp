// Runs reproduction sections and writes results.json, index.html and the PNG plots.
#include "bioaware/reproduce/report.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "docs_html.hpp"
#include "report_html.hpp"

namespace bioaware::reproduce {
namespace fs = std::filesystem;

namespace {

bool withinTolerance(const Figure& f) {
  const double t = *f.thesis, o = f.ours;
  if (!std::isfinite(o)) return false;
  if (f.within_abs) return std::abs(o - t) <= *f.within_abs;
  if (t == 0.0) return o == 0.0;
  const double ratio = o / t;
  return ratio > 0.0 && ratio >= 1.0 / f.within_factor && ratio <= f.within_factor;
}

/// Writes whole lines to one stream from many threads: the sections' progress lines stay whole.
class LineSerializer {
 public:
  explicit LineSerializer(std::ostream& out) : out_(out) {}
  void write(const std::string& line) {
    const std::lock_guard lock(mutex_);
    out_ << line << std::flush;
  }

 private:
  std::ostream& out_;
  std::mutex mutex_;
};

/// A section's own progress stream: it collects characters and hands each complete line (and
/// what remains at a flush or at its end) to the serializer.
class LineBuffer : public std::stringbuf {
 public:
  explicit LineBuffer(LineSerializer& lines) : lines_(lines) {}
  ~LineBuffer() override { pass(true); }
  int sync() override {  // std::endl, std::flush: the complete lines so far
    pass(false);
    return 0;
  }

 private:
  void pass(bool all) {
    std::string text = str();
    const std::size_t end = all ? text.size() : text.rfind('\n') + 1;
    if (end == 0 || end > text.size()) return;
    lines_.write(text.substr(0, end));
    str(text.substr(end));
  }
  LineSerializer& lines_;
};

class LineStream : public std::ostream {
 public:
  explicit LineStream(LineSerializer& lines) : std::ostream(nullptr), buffer_(lines) { rdbuf(&buffer_); }

 private:
  LineBuffer buffer_;
};

std::string formatNumber(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

Json plotToJson(const Plot& p) {
  Json j{{"file", p.file}, {"title", p.title}, {"xlabel", p.xlabel}, {"ylabel", p.ylabel},
         {"logy", p.logy}};
  j["series"] = Json::array();
  for (const auto& s : p.series) {
    Json xs = Json::array(), ys = Json::array();
    for (double x : s.x) xs.push_back(numberOrNull(x));
    for (double y : s.y) ys.push_back(numberOrNull(y));
    j["series"].push_back({{"label", s.label}, {"x", xs}, {"y", ys}, {"style", s.style}});
  }
  return j;
}

/// Renders every plot with Debian's matplotlib (share/bioaware/scripts/plot.py). Without it the
/// report keeps its results and tables and says why it has no images: not fatal.
bool renderPlots(const std::vector<Plot>& plots, const fs::path& dir, std::ostream& progress) {
  Json spec = Json::array();
  for (const auto& p : plots) {
    if (!p.prerendered) spec.push_back(plotToJson(p));
  }
  if (spec.empty()) return true;
  const fs::path spec_file = dir / "plots.json";
  std::ofstream(spec_file) << spec.dump();
  const std::string script = findShareFile("scripts/plot.py", "reproduce: plot script").string();
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + spec_file.string() + "' '" +
                          dir.string() + "' 1>&2";
  const int status = std::system(cmd.c_str());
  if (status == 0) return true;
  constexpr int kMissingPackage = 3;  // plot.py's MISSING_PACKAGE
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == kMissingPackage) {
    progress << "reproduce: error: the plots need the Python package matplotlib, which "
                "/usr/bin/python3 cannot import (Debian package python3-matplotlib, installed by "
                "scripts/install-deps); the report in " << dir.string() << " has no images\n";
  } else if (code == 127) {
    progress << "reproduce: error: the plots need /usr/bin/python3 (Debian package python3), "
                "not found; the report in " << dir.string() << " has no images\n";
  } else {
    progress << "reproduce: plotting failed (" << cmd << "), report has no images\n";
  }
  return false;
}

}  // namespace

const std::vector<std::string>& figureKinds() {
  static const std::vector<std::string> kinds = {"reproduction", "improvement", "consistency", "fitted", "prediction"};
  return kinds;
}

std::string verdict(const Figure& f) {
  if (f.kind == "fitted") return "fitted";  // a model parameter was chosen to match it
  if (f.kind == "prediction") return "prediction";
  if (f.kind != "reproduction" && f.kind != "improvement" && f.kind != "consistency") return "invalid kind";
  if (!f.thesis) return "no thesis value";
  if (f.kind == "reproduction") return withinTolerance(f) ? "reproduced" : "not reproduced";
  if (f.kind == "consistency") return withinTolerance(f) ? "consistent" : "inconsistent";
  const bool ours_better = f.better == "higher" ? f.ours > *f.thesis : f.ours < *f.thesis;
  return ours_better ? "better" : "worse";
}

Json figureToJson(const Figure& f, const std::string& section) {
  return Json{{"id", f.id},
              {"section", section},
              {"description", f.description},
              {"thesis", f.thesis ? numberOrNull(*f.thesis) : Json(nullptr)},
              {"ours", numberOrNull(f.ours)},
              {"unit", f.unit},
              {"better", f.better},
              {"kind", f.kind},
              {"regime", f.regime},
              {"tolerance", f.kind == "reproduction" || f.kind == "consistency"
                                ? (f.within_abs ? Json{{"abs", *f.within_abs}} : Json{{"factor", f.within_factor}})
                                : Json(nullptr)},
              {"explanation", f.explanation.empty() ? Json(nullptr) : Json(f.explanation)},
              {"verdict", verdict(f)}};
}

void Context::addRegime(const Regime& regime) {
  for (auto& r : regimes_) {
    if (r.name == regime.name) {
      if (r.description.empty()) r.description = regime.description;
      for (auto it = regime.parameters.begin(); it != regime.parameters.end(); ++it) r.parameters[it.key()] = it.value();
      return;
    }
  }
  regimes_.push_back(regime);
}

Json run(const RunOptions& options, std::ostream& progress) {
  const auto& all = sections();
  for (const auto& name : options.only) {
    bool known = false;
    for (const auto& s : all) known = known || s.name == name;
    if (!known) {
      std::string names;
      for (const auto& s : all) names += (names.empty() ? "" : ", ") + s.name;
      throw InputError("only", "unknown section '" + name + "' (known: " + names + ")");
    }
  }
  const fs::path dir(options.out_dir);
  if (options.write_files) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError("out_dir", "cannot create '" + dir.string() + "': " + ec.message());
  }

  // The sections asked for, in report order; they run on `threads` workers (each its own
  // Context) and are merged in this order, so the report does not depend on which ends first.
  std::vector<const Section*> chosen;
  const auto asked = [&](const std::string& name) {
    return !name.empty() && std::find(options.only.begin(), options.only.end(), name) != options.only.end();
  };
  for (const auto& section : all) {
    if (options.only.empty() || asked(section.name) || asked(section.part_of)) chosen.push_back(&section);
  }
  struct Outcome {
    Json own;
    std::vector<Figure> figures;
    std::vector<Plot> plots;
    std::vector<Regime> regimes;
    double seconds = 0;
    std::exception_ptr error;
  };
  std::vector<Outcome> outcomes(chosen.size());
  LineSerializer lines(progress);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < chosen.size(); i = next++) {
      const Section& section = *chosen[i];
      LineStream out(lines);
      out << "reproduce: " << section.name << " ..." << std::endl;
      const auto start = std::chrono::steady_clock::now();
      Context ctx(dir.string(), options.quick, out);
      Outcome& o = outcomes[i];
      try {
        o.own = section.run(ctx);
      } catch (...) {
        o.error = std::current_exception();
        continue;
      }
      o.figures = ctx.figures();
      o.plots = ctx.plots();
      o.regimes = ctx.regimes();
      o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      out << "reproduce: " << section.name << " done in " << formatNumber(o.seconds) << " s" << std::endl;
    }
  };
  const unsigned threads = std::min<std::size_t>(
      chosen.size(), options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency()));
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
  }

  Json results = Json::object();
  results["figures"] = Json::array();
  results["sections"] = Json::array();
  results["regimes"] = Json::array();
  std::vector<std::pair<std::string, Plot>> plots;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const Section& section = *chosen[i];
    Outcome& o = outcomes[i];
    if (o.error) std::rethrow_exception(o.error);  // the first failing section in report order
    for (auto it = o.own.begin(); it != o.own.end(); ++it) {
      if (results.contains(it.key())) {
        throw std::logic_error("reproduce: section '" + section.name + "' reuses key '" + it.key() + "'");
      }
      results[it.key()] = it.value();
    }
    for (const auto& f : o.figures) results["figures"].push_back(figureToJson(f, section.name));
    for (const auto& p : o.plots) plots.emplace_back(section.name, p);
    for (const auto& r : o.regimes) {
      results["regimes"].push_back(
          {{"name", r.name}, {"section", section.name}, {"description", r.description}, {"parameters", r.parameters}});
    }
    results["sections"].push_back({{"name", section.name}, {"seconds", o.seconds}});
  }

  results["summary"] = summarizeFigures(results["figures"]);
  if (options.write_files) {
    std::ofstream(dir / "results.json") << results.dump(2) << '\n';
    std::vector<Plot> only_plots;
    for (const auto& sp : plots) only_plots.push_back(sp.second);
    renderPlots(only_plots, dir, progress);
    // The pages the rows' "why" links open, rendered beside the report (docs/ of the build or
    // the installation; a report without them still opens, its links then dead).
    try {
      renderDocs(findShareFile("docs/architecture.md", "docs").parent_path(), dir / "docs");
    } catch (const InputError& e) {
      progress << "reproduce: the explanations are not in the report: " << e.what() << '\n';
    }
    writeReportHtml(results, plots, dir);
  }
  return results;
}

}  // namespace bioaware::reproduce

// Runs reproduction sections and writes results.json, index.html and the PNG plots.
#include "bioaware/reproduce/report.hpp"

#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"

namespace bioaware::reproduce {
namespace fs = std::filesystem;

namespace {

std::string verdict(const Figure& f) {
  if (!f.thesis) return "no thesis value";
  if (f.better == "fitted") return "fitted to the thesis";  // a model parameter was chosen to match it
  const bool lower = f.better == "lower";
  if (f.ours == *f.thesis) return "equal";
  return (lower ? f.ours < *f.thesis : f.ours > *f.thesis) ? "ours better" : "thesis better";
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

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

void writeHtml(const Json& results, const std::vector<std::pair<std::string, Plot>>& plots,
               const fs::path& dir) {
  std::ofstream h(dir / "index.html");
  h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<title>bioaware: the thesis reproduced</title><style>"
       "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;width:100%}td,th{border:1px solid #ccc;padding:4px 8px;"
       "text-align:left}th{background:#f0f0f0}.better{color:#070}.worse{color:#a00}"
       "figure{display:inline-block;margin:1em;max-width:520px}img{max-width:100%}"
       "</style></head><body>\n";
  h << "<h1>bioaware: Serio's thesis reproduced in simulation</h1>\n";
  h << "<p>Each row is a figure the thesis reports beside the value this toolkit reaches in "
       "simulation. Regenerate with <code>make demo</code> or <code>build/bin/bioaware "
       "reproduce</code>.</p>\n";
  h << "<table><tr><th>id</th><th>section</th><th>what</th><th>thesis</th><th>ours</th>"
       "<th>unit</th><th>better</th><th>verdict</th></tr>\n";
  for (const auto& f : results["figures"]) {
    const std::string v = f["verdict"].get<std::string>();
    const std::string cls = v == "ours better" ? "better" : (v == "thesis better" ? "worse" : "");
    h << "<tr><td>" << htmlEscape(f["id"].get<std::string>()) << "</td><td>"
      << htmlEscape(f["section"].get<std::string>()) << "</td><td>"
      << htmlEscape(f["description"].get<std::string>()) << "</td><td>"
      << (f["thesis"].is_null() ? std::string("(plot only)") : formatNumber(f["thesis"].get<double>()))
      << "</td><td>" << (f["ours"].is_null() ? std::string("n/a") : formatNumber(f["ours"].get<double>()))
      << "</td><td>" << htmlEscape(f["unit"].get<std::string>()) << "</td><td>"
      << htmlEscape(f["better"].get<std::string>()) << "</td><td class=\"" << cls << "\">"
      << htmlEscape(v) << "</td></tr>\n";
  }
  h << "</table>\n";
  std::string current;
  for (const auto& [section, p] : plots) {
    if (section != current) {
      h << "<h2>" << htmlEscape(section) << "</h2>\n";
      current = section;
    }
    h << "<figure><img src=\"" << htmlEscape(p.file) << "\" alt=\"" << htmlEscape(p.title)
      << "\"><figcaption>" << htmlEscape(p.caption.empty() ? p.title : p.caption)
      << "</figcaption></figure>\n";
  }
  h << "</body></html>\n";
}

}  // namespace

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
              {"verdict", verdict(f)}};
}

Json run(const RunOptions& options, std::ostream& progress) {
  const auto& all = sections();
  for (const auto& name : options.only) {
    bool known = false;
    for (const auto& s : all) known = known || s.name == name;
    if (!known) {
      std::string names;
      for (const auto& s : all) names += (names.empty() ? "" : ", ") + s.name;
      throw InputError("SECTION", "unknown section '" + name + "' (known: " + names + ")");
    }
  }
  const fs::path dir(options.out_dir);
  if (options.write_files) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError("--out", "cannot create '" + dir.string() + "': " + ec.message());
  }

  Json results = Json::object();
  results["figures"] = Json::array();
  results["sections"] = Json::array();
  std::vector<std::pair<std::string, Plot>> plots;
  for (const auto& section : all) {
    const auto asked = [&](const std::string& name) {
      return !name.empty() && std::find(options.only.begin(), options.only.end(), name) != options.only.end();
    };
    if (!options.only.empty() && !asked(section.name) && !asked(section.part_of)) continue;
    progress << "reproduce: " << section.name << " ..." << std::endl;
    const auto start = std::chrono::steady_clock::now();
    Context ctx(dir.string(), options.quick, progress);
    Json own = section.run(ctx);
    for (auto it = own.begin(); it != own.end(); ++it) {
      if (results.contains(it.key())) {
        throw std::logic_error("reproduce: section '" + section.name + "' reuses key '" + it.key() + "'");
      }
      results[it.key()] = it.value();
    }
    for (const auto& f : ctx.figures()) results["figures"].push_back(figureToJson(f, section.name));
    for (const auto& p : ctx.plots()) plots.emplace_back(section.name, p);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    results["sections"].push_back({{"name", section.name}, {"seconds", seconds}});
    progress << "reproduce: " << section.name << " done in " << formatNumber(seconds) << " s"
             << std::endl;
  }

  if (options.write_files) {
    std::ofstream(dir / "results.json") << results.dump(2) << '\n';
    std::vector<Plot> only_plots;
    for (const auto& sp : plots) only_plots.push_back(sp.second);
    renderPlots(only_plots, dir, progress);
    writeHtml(results, plots, dir);
  }
  return results;
}

}  // namespace bioaware::reproduce

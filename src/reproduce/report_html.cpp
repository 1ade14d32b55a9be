// index.html of `bioaware reproduce`: a summary first (what the thesis's methods reproduced,
// what ours beat, what was not reproduced and why), then one section per chapter with its
// regimes and its rows, each plot beside the rows it illustrates; fits a 1280 px window.
#include "report_html.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/markup.hpp"
#include "bioaware/core/model_path.hpp"

namespace bioaware::reproduce {
namespace fs = std::filesystem;
namespace {

std::string number(const Json& v) {
  if (v.is_null()) return "n/a";
  std::ostringstream o;
  o.precision(4);
  o << v.get<double>();
  return o.str();
}

std::string anchorOf(const std::string& id) {
  std::string a = "row-";
  for (char c : id) a += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return a;
}

/// "docs/impedance.md#the-thesis-regime" as a link from the report to its own rendering of that page
/// (docs/impedance.html#the-thesis-regime, written by renderDocs beside index.html).
std::string docsHref(const std::string& explanation) {
  const auto hash = explanation.find('#');
  std::string file = explanation.substr(0, hash);
  const std::string anchor = hash == std::string::npos ? "" : explanation.substr(hash);
  if (file.size() > 3 && file.compare(file.size() - 3, 3, ".md") == 0) file.replace(file.size() - 3, 3, ".html");
  return file + anchor;
}

/// The tolerance a reproduction or consistency row is judged by: "×2.5" (a factor either way)
/// or "±0.01" (absolute, in the row's unit); "—" for the kinds that have none.
std::string tolerance(const Json& f) {
  const Json& t = f["tolerance"];
  if (!t.is_object()) return "&mdash;";
  if (t.contains("abs")) return "&plusmn;" + number(t["abs"]);
  if (t.contains("factor")) return "&times;" + number(t["factor"]);
  return "&mdash;";
}

const char* verdictClass(const std::string& v) {
  if (v == "reproduced" || v == "better") return "good";
  if (v == "not reproduced" || v == "worse" || v == "inconsistent") return "bad";
  return "neutral";
}

void row(std::ostream& h, const Json& f) {
  const std::string v = f["verdict"].get<std::string>();
  // Cells of short words and numbers ("w") are never broken inside a word; the id and the
  // description wrap where they must.
  h << "<tr id=\"" << anchorOf(f["id"].get<std::string>()) << "\"><td class=\"id\">" << escapeMarkup(f["id"].get<std::string>())
    << "</td><td>" << escapeMarkup(f["description"].get<std::string>()) << "</td><td class=\"num w\">"
    << (f["thesis"].is_null() ? std::string("&mdash;") : number(f["thesis"])) << "</td><td class=\"num w\">"
    << number(f["ours"]) << "</td><td class=\"num w\">" << tolerance(f) << "</td><td class=\"w\">"
    << escapeMarkup(f["unit"].get<std::string>()) << "</td><td class=\"w\">" << escapeMarkup(f["kind"].get<std::string>())
    << "</td><td class=\"w\">" << escapeMarkup(f["regime"].get<std::string>()) << "</td><td class=\"w " << verdictClass(v)
    << "\">" << escapeMarkup(v);
  if (f.contains("explanation") && f["explanation"].is_string()) {
    h << "<br><a href=\"" << escapeMarkup(docsHref(f["explanation"].get<std::string>())) << "\">why</a>";
  }
  h << "</td></tr>\n";
}

void tableHead(std::ostream& h) {
  h << "<table><colgroup><col class=\"c-id\"><col><col class=\"c-num\"><col class=\"c-num\"><col class=\"c-tol\">"
       "<col class=\"c-unit\"><col class=\"c-kind\"><col class=\"c-regime\"><col class=\"c-verdict\"></colgroup>"
       "<tr><th>id</th><th>what</th><th>thesis</th><th>ours</th><th title=\"a reproduction or consistency row "
       "holds when ours is within this of the thesis: a factor either way, or an absolute difference\">tolerance</th>"
       "<th>unit</th><th>kind</th><th>regime</th><th>verdict</th></tr>\n";
}

std::string scalar(const Json& v) {
  if (v.is_string()) return escapeMarkup(v.get<std::string>());
  if (v.is_number_float()) return number(v);
  return escapeMarkup(v.dump());
}

/// A regime's parameters: a map of scalars on one line ("name value; ..."), a map of maps (one
/// per model) as a list of such lines.
void parameters(std::ostream& h, const Json& p) {
  if (!p.is_object()) {
    h << scalar(p);
    return;
  }
  bool flat = true;
  for (auto it = p.begin(); it != p.end(); ++it) flat = flat && !it.value().is_object();
  if (flat) {
    bool first = true;
    for (auto it = p.begin(); it != p.end(); ++it) {
      h << (first ? "" : "; ") << "<b>" << escapeMarkup(it.key()) << "</b> " << scalar(it.value());
      first = false;
    }
    return;
  }
  h << "<ul>";
  for (auto it = p.begin(); it != p.end(); ++it) {
    h << "<li><b>" << escapeMarkup(it.key()) << "</b>: ";
    parameters(h, it.value());
    h << "</li>";
  }
  h << "</ul>";
}

int count(const Json& s, const std::string& kind, const std::string& verdict) {
  return s.contains(kind) && s[kind].contains(verdict) ? s[kind][verdict].get<int>() : 0;
}

void summaryTable(std::ostream& h, const Json& summary, const Json& section_list) {
  h << "<table class=\"counts\"><tr><th>section</th><th>reproduced</th><th>not reproduced</th><th>ours better</th>"
       "<th>ours worse</th><th>consistency (circular)</th><th>fitted</th><th>prediction</th></tr>\n";
  for (const auto& entry : section_list) {  // in report order (JSON objects are sorted by key)
    const std::string name = entry["name"].get<std::string>();
    if (!summary["sections"].contains(name)) continue;
    const Json& s = summary["sections"][name];
    h << "<tr><td><a href=\"#sec-" << escapeMarkup(name) << "\">" << escapeMarkup(name) << "</a></td><td>"
      << count(s, "reproduction", "reproduced") << "</td><td>" << count(s, "reproduction", "not reproduced")
      << "</td><td>" << count(s, "improvement", "better") << "</td><td>" << count(s, "improvement", "worse")
      << "</td><td>" << count(s, "consistency", "consistent") + count(s, "consistency", "inconsistent")
      << "</td><td>" << count(s, "fitted", "fitted") << "</td><td>" << count(s, "prediction", "prediction")
      << "</td></tr>\n";
  }
  h << "</table>\n";
}

}  // namespace

Json summarizeFigures(const Json& figures) {
  Json total = Json::object(), sections = Json::object(), not_reproduced = Json::array();
  for (const auto& f : figures) {
    const std::string kind = f["kind"].get<std::string>(), v = f["verdict"].get<std::string>();
    const std::string section = f["section"].get<std::string>();
    for (Json* counts : {&total[kind], &sections[section][kind]}) {
      Json& n = (*counts)[v];
      n = n.is_null() ? 1 : n.get<int>() + 1;
    }
    if (v == "not reproduced") {
      not_reproduced.push_back({{"id", f["id"]}, {"section", f["section"]}, {"explanation", f["explanation"]}});
    }
  }
  return {{"total", total}, {"sections", sections}, {"not_reproduced", not_reproduced}};
}

void writeReportHtml(const Json& results, const std::vector<std::pair<std::string, Plot>>& plots, const fs::path& dir) {
  std::ofstream h(dir / "index.html");
  h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta name=\"viewport\" content=\"width=device-width\">"
       "<title>bioaware: the thesis reproduced</title><style>"
       "body{font-family:sans-serif;font-size:14px;max-width:1240px;margin:1em auto;padding:0 12px;color:#222}"
       "h1{font-size:1.6em}h2{margin-top:1.6em;border-bottom:2px solid #ccc}"
       "table{border-collapse:collapse;width:100%;table-layout:fixed;font-size:12px}"
       "td,th{border:1px solid #ccc;padding:3px 4px;text-align:left;vertical-align:top;overflow-wrap:anywhere}"
       "td.w,th{overflow-wrap:normal}"
       "th{background:#f0f0f0}td.num{text-align:right;font-variant-numeric:tabular-nums}td.id{font-family:monospace}"
       "col.c-id{width:104px}col.c-num{width:80px}col.c-tol{width:72px}col.c-unit{width:66px}col.c-kind{width:90px}"
       "col.c-regime{width:104px}col.c-verdict{width:86px}"
       ".good{color:#070}.bad{color:#a00}.neutral{color:#555}"
       ".block{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start;margin:10px 0}"
       ".block .rows{flex:1 1 760px;min-width:0}.block .plots{flex:0 1 340px}"
       "figure{margin:0 0 8px 0}img{width:100%;height:auto;border:1px solid #ddd}"
       "figcaption{font-size:12px;color:#444}"
       "table.counts{width:auto}table.counts td,table.counts th{padding:3px 10px}"
       ".regimes td{font-size:12px}.regimes ul{margin:0;padding-left:1.2em}"
       "</style></head><body>\n";
  h << "<h1>bioaware: Serio's thesis reproduced in simulation</h1>\n";

  // The summary: what a reader wants to know first.
  const Json& summary = results["summary"];
  const Json& t = summary["total"];
  const int reproduced = count(t, "reproduction", "reproduced"), failed = count(t, "reproduction", "not reproduced");
  const int better = count(t, "improvement", "better"), worse = count(t, "improvement", "worse");
  const int circular = count(t, "consistency", "consistent") + count(t, "consistency", "inconsistent");
  h << "<p><b>The thesis's own methods, run in our simulation, reproduced " << reproduced << " of "
    << reproduced + failed << " thesis figures</b> (within each row's tolerance); <b>" << failed
    << " were not reproduced</b>. <b>Ours beat the thesis's value in " << better << " of " << better + worse
    << "</b> comparisons made in the same regime. " << circular
    << " rows are consistency checks recomputed from data rebuilt out of the thesis's own tables (circular: "
       "they show our reconstruction is faithful, not that anything was reproduced), "
    << count(t, "fitted", "fitted") << " are fitted to the thesis (calibrations), "
    << count(t, "prediction", "prediction") << " are predictions with no thesis value.</p>\n";
  h << "<p>Kinds: <i>reproduction</i> = the thesis's method against the thesis's value; <i>improvement</i> = ours "
       "against the thesis's value, same regime; a <i>regime</i> is the set of simulated conditions the thesis "
       "leaves open (listed with its parameters in each section). Regenerate with <code>make demo</code> or "
       "<code>bioaware reproduce</code>.</p>\n";
  summaryTable(h, summary, results["sections"]);
  // Reproductions regime by regime: a regime chosen for the thesis's methods is not the same
  // finding as one they fail in.
  std::map<std::string, std::pair<int, int>> by_regime;  // regime -> (reproduced, total)
  for (const auto& f : results["figures"]) {
    if (f["kind"] != "reproduction") continue;
    auto& c = by_regime[f["section"].get<std::string>() + " / " + f["regime"].get<std::string>()];
    c.first += f["verdict"] == "reproduced";
    ++c.second;
  }
  if (!by_regime.empty()) {
    h << "<p><b>Reproduced, regime by regime</b> (section / regime: reproduced of tried): ";
    bool first = true;
    for (const auto& [name, c] : by_regime) {
      h << (first ? "" : "; ") << escapeMarkup(name) << " " << c.first << "/" << c.second;
      first = false;
    }
    h << ".</p>\n";
  }
  if (!summary["not_reproduced"].empty()) {
    // Grouped by their explanation, in the order they first appear.
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::string>> ids;
    for (const auto& n : summary["not_reproduced"]) {
      const std::string e = n["explanation"].is_string() ? n["explanation"].get<std::string>() : "";
      if (!ids.count(e)) order.push_back(e);
      ids[e].push_back(n["id"].get<std::string>());
    }
    h << "<p><b>Not reproduced, and why:</b></p><ul>\n";
    for (const auto& e : order) {
      h << "<li>";
      if (e.empty()) {
        h << "(no explanation given)";
      } else {
        h << "<a href=\"" << escapeMarkup(docsHref(e)) << "\">" << escapeMarkup(e) << "</a>";
      }
      h << ": ";
      bool first = true;
      for (const auto& id : ids[e]) {
        h << (first ? "" : ", ") << "<a href=\"#" << anchorOf(id) << "\">" << escapeMarkup(id) << "</a>";
        first = false;
      }
      h << "</li>\n";
    }
    h << "</ul>\n";
  }

  // One section per chapter, in report order.
  for (const auto& section : results["sections"]) {
    const std::string name = section["name"].get<std::string>();
    std::string heading = name;
    for (const auto& s : sections()) {
      if (s.name == name) heading += ": " + s.summary;
    }
    h << "<h2 id=\"sec-" << escapeMarkup(name) << "\">" << escapeMarkup(heading) << "</h2>\n";
    bool any_regime = false;
    for (const auto& r : results["regimes"]) {
      if (r["section"] != name) continue;
      if (!any_regime) {
        h << "<table class=\"regimes\"><colgroup><col style=\"width:120px\"><col style=\"width:30%\"><col></colgroup>"
             "<tr><th>regime</th><th>what</th><th>parameters</th></tr>\n";
      }
      any_regime = true;
      h << "<tr><td>" << escapeMarkup(r["name"].get<std::string>()) << "</td><td>" << escapeMarkup(r["description"].get<std::string>())
        << "</td><td>";
      parameters(h, r["parameters"]);
      h << "</td></tr>\n";
    }
    if (any_regime) h << "</table>\n";
    // Blocks: each plot with the rows it illustrates; rows no plot claims in plain blocks.
    std::vector<const Plot*> section_plots;
    for (const auto& [s, p] : plots) {
      if (s == name) section_plots.push_back(&p);
    }
    std::map<std::string, std::size_t> claimed;  // figure id -> plot index
    for (std::size_t i = 0; i < section_plots.size(); ++i) {
      for (const auto& id : section_plots[i]->figures) claimed.emplace(id, i);
    }
    std::vector<const Json*> rows;
    for (const auto& f : results["figures"]) {
      if (f["section"] == name) rows.push_back(&f);
    }
    std::set<std::size_t> emitted;
    std::vector<const Json*> plain;
    const auto flushPlain = [&] {
      if (plain.empty()) return;
      h << "<div class=\"block\"><div class=\"rows\">";
      tableHead(h);
      for (const Json* f : plain) row(h, *f);
      h << "</table></div></div>\n";
      plain.clear();
    };
    const auto block = [&](std::size_t p) {
      h << "<div class=\"block\"><div class=\"rows\">";
      tableHead(h);
      for (const Json* f : rows) {
        const auto c = claimed.find((*f)["id"].get<std::string>());
        if (c != claimed.end() && c->second == p) row(h, *f);
      }
      h << "</table></div><div class=\"plots\">";
      const Plot& plot = *section_plots[p];
      h << "<figure><img src=\"" << escapeMarkup(plot.file) << "\" alt=\"" << escapeMarkup(plot.title) << "\"><figcaption>"
        << escapeMarkup(plot.caption.empty() ? plot.title : plot.caption) << "</figcaption></figure>";
      h << "</div></div>\n";
      emitted.insert(p);
    };
    for (const Json* f : rows) {
      const auto c = claimed.find((*f)["id"].get<std::string>());
      if (c == claimed.end()) {
        plain.push_back(f);
      } else if (!emitted.count(c->second)) {
        flushPlain();
        block(c->second);
      }
    }
    flushPlain();
    // Plots that illustrate no row of the table, at the end of their section.
    bool open = false;
    for (std::size_t p = 0; p < section_plots.size(); ++p) {
      if (emitted.count(p)) continue;
      if (!open) h << "<div class=\"block\">";
      open = true;
      const Plot& plot = *section_plots[p];
      h << "<div class=\"plots\"><figure><img src=\"" << escapeMarkup(plot.file) << "\" alt=\"" << escapeMarkup(plot.title)
        << "\"><figcaption>" << escapeMarkup(plot.caption.empty() ? plot.title : plot.caption) << "</figcaption></figure></div>";
    }
    if (open) h << "</div>\n";
  }
  h << "</body></html>\n";
}

}  // namespace bioaware::reproduce

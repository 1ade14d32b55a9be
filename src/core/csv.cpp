// CSV reading with a header (columns by name) and a flushing writer.
#include "bioaware/core/csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/keys.hpp"
#include "bioaware/core/text_file.hpp"

namespace bioaware {
namespace {

std::vector<std::string> splitLine(const std::string& line, char delimiter) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cell.push_back('"');  // "" inside quotes: a literal quote (RFC 4180)
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == delimiter && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell.push_back(c);
    }
  }
  cells.push_back(cell);
  for (auto& s : cells) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return cells;
}

/// Counts of `c` outside double quotes.
std::size_t countUnquoted(const std::string& line, char c) {
  std::size_t n = 0;
  bool quoted = false;
  for (char x : line) {
    if (x == '"') quoted = !quoted;
    else if (x == c && !quoted) ++n;
  }
  return n;
}

/// The text as lines: a UTF-8 byte-order mark dropped (Excel's "CSV UTF-8" writes one),
/// CRLF (Windows) and lone CR (old Mac) line ends made LF.
std::string normalizedText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  for (; i < text.size(); ++i) {
    if (text[i] == '\r') {
      out.push_back('\n');
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    } else {
      out.push_back(text[i]);
    }
  }
  return out;
}

bool isBlankOrComment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

/// The cell delimiter, from the header and the data lines: ',' unless the header has no comma
/// and exactly one of ';' and tab, which every data line then also holds as often as the
/// header does (the file a German or French spreadsheet saves as "CSV", or a TSV). A ';'
/// beside commas (decimal commas, or a mix) is refused: which one splits would be a guess.
char detectDelimiter(const std::vector<std::pair<std::size_t, std::string>>& lines, const std::string& source) {
  if (lines.empty()) return ',';
  const std::string& header = lines.front().second;
  const std::size_t commas = countUnquoted(header, ','), semis = countUnquoted(header, ';'),
                    tabs = countUnquoted(header, '\t');
  // Tabs beside commas are white space around cells (trimmed), not a delimiter.
  if (semis == 0 && (tabs == 0 || commas > 0)) return ',';
  const std::string where = source + ":" + std::to_string(lines.front().first);
  if (semis > 0 && tabs > 0 && commas == 0) throw InputError(where, "delimiters ';' and tab both found; use ','");
  const char other = semis > 0 ? ';' : '\t';
  const std::string name = other == ';' ? "';'" : "tab";
  const std::string refusal = "delimiter " + name + " found; use ','";
  if (commas > 0) throw InputError(where, refusal + " (the header mixes ';' and ',')");
  const std::size_t per_line = other == ';' ? semis : tabs;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string& l = lines[k].second;
    const std::string at = source + ":" + std::to_string(lines[k].first);
    if (countUnquoted(l, ',') > 0) {
      throw InputError(at, refusal + " (this line also has ',': decimal commas?) " + showValue(l));
    }
    if (countUnquoted(l, other) != per_line) {
      throw InputError(at, refusal + " (this line has " + std::to_string(countUnquoted(l, other)) + ", the header " +
                                  std::to_string(per_line) + ") " + showValue(l));
    }
  }
  return other;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) { return parse(readTextFile(path), path); }

CsvTable CsvTable::readRecording(const std::string& path) { return parseRecording(readTextFile(path), path); }

CsvTable CsvTable::parseRecording(const std::string& text, const std::string& source) {
  const std::size_t end = text.rfind('\n');
  const bool partial = !text.empty() && text.back() != '\n';
  CsvTable t = parse(partial ? text.substr(0, end == std::string::npos ? 0 : end + 1) : text, source);
  t.partial_ = partial;
  return t;
}

bool CsvTable::isEmpty(std::size_t row, std::size_t col) const {
  return cells_.at(row).at(col).find_first_not_of(" \t\r") == std::string::npos;
}

CsvTable CsvTable::parse(const std::string& text, const std::string& source) {
  CsvTable t;
  t.source_ = source;
  std::istringstream in(normalizedText(text));
  std::vector<std::pair<std::size_t, std::string>> lines;  // (1-based line, text) of each row
  std::string line;
  for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
    if (!isBlankOrComment(line)) lines.emplace_back(line_no, std::move(line));
  }
  if (lines.empty()) throw InputError(source, "empty file: a header row is required");
  const char delimiter = detectDelimiter(lines, source);
  t.header_ = splitLine(lines.front().second, delimiter);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    auto cells = splitLine(lines[k].second, delimiter);
    if (cells.size() != t.header_.size()) {
      throw InputError(source + ":" + std::to_string(lines[k].first),
                       "expected " + std::to_string(t.header_.size()) + " cells as in the header, got " +
                           std::to_string(cells.size()) + ": " + showValue(lines[k].second));
    }
    t.cells_.push_back(std::move(cells));
    t.lines_.push_back(lines[k].first);
  }
  return t;
}

bool CsvTable::hasColumn(const std::string& name) const {
  for (const auto& h : header_) if (h == name) return true;
  return false;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) if (header_[i] == name) return i;
  throw InputError(source_, "missing column '" + name + "' (" +
                                [&] {
                                  const std::string near = nearMissOf(name, header_);
                                  if (!near.empty()) return "found " + showValue(near) + ": did you mean " + name + "?";
                                  std::string h;
                                  for (const auto& c : header_) h += (h.empty() ? "" : ",") + c;
                                  return "the header is " + showValue(h);
                                }() + ")");
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = cells_[row][col];
  const std::string where = source_ + ":" + std::to_string(lines_[row]);
  if (s.empty()) throw InputError(where, "column '" + header_[col] + "': empty cell");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') {
    throw InputError(where, "column '" + header_[col] + "': expected a number, got " + showValue(s));
  }
  if (!std::isfinite(v)) {
    throw InputError(where, "column '" + header_[col] + "': must be finite, got " + showValue(s));
  }
  return v;
}

const std::string& CsvTable::text(std::size_t row, std::size_t col) const { return cells_[row][col]; }

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < rows(); ++r) out[r] = number(r, c);
  return out;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header,
                     std::size_t flush_every)
    : out_(path, std::ios::trunc), columns_(header.size()),
      flush_every_(flush_every == 0 ? 1 : flush_every), path_(path) {
  if (!out_) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory, not a file");
    throw InputError(path, "cannot open the file for writing");
  }
  out_.precision(17);
  for (std::size_t i = 0; i < header.size(); ++i) out_ << (i ? "," : "") << header[i];
  out_ << '\n';
  out_.flush();
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) {
    throw std::invalid_argument(path_ + ": row of " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_) + " columns");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out_ << ',';
    if (std::isfinite(values[i])) out_ << values[i];  // empty: no value (NaN, inf)
  }
  out_ << '\n';
  if (++pending_ >= flush_every_) {
    out_.flush();
    pending_ = 0;
  }
}

}  // namespace bioaware

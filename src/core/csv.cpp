// CSV reading with a header (columns by name) and a flushing writer.
#include "bioaware/core/csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "bioaware/core/error.hpp"

namespace bioaware {
namespace {

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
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

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

CsvTable CsvTable::readRecording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseRecording(text.str(), path);
}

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
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (line[line.find_first_not_of(" \t")] == '#') continue;
    auto cells = splitLine(line);
    if (!have_header) {
      t.header_ = std::move(cells);
      have_header = true;
      continue;
    }
    if (cells.size() != t.header_.size()) {
      throw InputError(source + ":" + std::to_string(line_no),
                       "expected " + std::to_string(t.header_.size()) + " cells as in the header, got " +
                           std::to_string(cells.size()));
    }
    t.cells_.push_back(std::move(cells));
    t.lines_.push_back(line_no);
  }
  if (!have_header) throw InputError(source, "empty file: a header row is required");
  return t;
}

bool CsvTable::hasColumn(const std::string& name) const {
  for (const auto& h : header_) if (h == name) return true;
  return false;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) if (header_[i] == name) return i;
  throw InputError(source_, "missing column '" + name + "'");
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = cells_[row][col];
  const std::string where = source_ + ":" + std::to_string(lines_[row]);
  if (s.empty()) throw InputError(where, "column '" + header_[col] + "': empty cell");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') {
    throw InputError(where, "column '" + header_[col] + "': expected a number, got '" + s + "'");
  }
  if (!std::isfinite(v)) {
    throw InputError(where, "column '" + header_[col] + "': must be finite, got '" + s + "'");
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
  if (!out_) throw InputError(path, "cannot open the file for writing");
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

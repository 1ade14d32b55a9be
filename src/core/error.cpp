// Bounded error texts: one line, a few hundred characters, whatever the input held.
#include "bioaware/core/error.hpp"

namespace bioaware {
namespace {

/// Cuts at a UTF-8 character boundary at or before `n` (never inside a multi-byte sequence).
std::size_t charBoundary(const std::string& s, std::size_t n) {
  while (n > 0 && n < s.size() && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return n;
}

}  // namespace

std::string boundedText(const std::string& text, std::size_t max) {
  std::string line = text;
  bool cut = false;
  const auto eol = line.find_first_of("\r\n");
  if (eol != std::string::npos) {
    line.erase(eol);
    cut = true;
  }
  for (char& c : line) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';  // tabs and control bytes: one line, printable
  }
  static const std::string kEllipsis = "\xE2\x80\xA6";  // …
  if (line.size() > max && max > 8) {
    const std::size_t head = charBoundary(line, (max - 1) * 2 / 3);
    std::size_t tail_start = line.size() - (max - 1 - head);
    while (tail_start < line.size() && (static_cast<unsigned char>(line[tail_start]) & 0xC0) == 0x80) ++tail_start;
    line = line.substr(0, head) + kEllipsis + line.substr(tail_start);
  } else if (line.size() > max) {
    line.erase(charBoundary(line, max));
  }
  if (cut) line += " " + kEllipsis;
  return line;
}

std::string InputError::compose(const std::string& field, const std::string& problem) {
  // The field is a path (file: key[i].key), its end names the value; the problem follows.
  const std::string f = boundedText(field, 140);
  const std::size_t room = kMaxErrorMessage > f.size() + 2 ? kMaxErrorMessage - f.size() - 2 : 40;
  return f + ": " + boundedText(problem, room);
}

}  // namespace bioaware

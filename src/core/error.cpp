// Bounded error texts: one line, a few hundred characters, whatever the input held.
#include "bioaware/core/error.hpp"

namespace bioaware {
namespace {

/// Cuts at a UTF-8 character boundary at or before `n` (never inside a multi-byte sequence).
std::size_t charBoundary(const std::string& s, std::size_t n) {
  while (n > 0 && n < s.size() && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return n;
}

/// Length of the valid UTF-8 sequence starting at s[i], or 0 when it is none.
std::size_t utf8Length(const std::string& s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  const std::size_t n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  return n;
}

/// Bytes that are no UTF-8 (a binary file quoted) shown as '?': a message is text.
std::string validUtf8(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8Length(s, i);
    if (n == 0) {
      out.push_back('?');
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

}  // namespace

std::size_t firstInvalidUtf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8Length(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string::npos;
}

std::string boundedText(const std::string& text, std::size_t max) {
  const auto eol = text.find_first_of("\r\n");
  const bool cut = eol != std::string::npos;
  std::string line = validUtf8(cut ? text.substr(0, eol) : text);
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

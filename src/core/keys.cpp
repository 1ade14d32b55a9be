// Unknown and missing keys: edit distance and the closest-key suggestion.
#include "bioaware/core/keys.hpp"

#include <algorithm>
#include <cctype>

#include "bioaware/core/error.hpp"

namespace bioaware {
namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

/// The key without a trailing unit suffix: "preload_N" -> "preload", "area_mm2" -> "area".
std::string_view stem(std::string_view key) {
  const auto underscore = key.find('_');
  return underscore == std::string_view::npos || underscore == 0 ? key : key.substr(0, underscore);
}

bool likelyMisspelling(std::string_view typed, std::string_view known) {
  if (typed.empty()) return false;
  const std::size_t limit = std::max<std::size_t>(2, typed.size() / 3);
  if (editDistance(typed, known) <= limit) return true;
  // "preload" for "preload_N", "stiffness" for "stiffness_N_per_mm": the unit left off.
  const std::string_view s = stem(known);
  return s.size() >= 3 && s.size() < known.size() && editDistance(typed, s) <= (typed.size() >= 6 ? 1u : 0u);
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& k : items) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Keys are short; a key longer than this is not worth comparing letter by letter.
  constexpr std::size_t kMax = 128;
  if (a.size() > kMax || b.size() > kMax) return std::max(a.size(), b.size());
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      std::size_t v = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        v = std::min(v, at(i - 2, j - 2) + 1);
      at(i, j) = v;
    }
  }
  return at(n, m);
}

std::string closestKey(std::string_view key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& k : known) {
    if (!likelyMisspelling(key, k)) continue;
    const std::size_t dist = editDistance(key, k);
    if (dist < best_d) best = k, best_d = dist;
  }
  return best;
}

std::string unknownKeyProblem(std::string_view key, const std::vector<std::string>& known) {
  const std::string close = closestKey(key, known);
  const std::string shown = showValue(std::string(key));
  if (!close.empty()) return "unknown key " + shown + " (did you mean " + close + "?)";
  return "unknown key " + shown + " (known: " + join(known) + ")";
}

std::string nearMissOf(std::string_view wanted, const std::vector<std::string>& present) {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& p : present) {
    if (p == wanted || !likelyMisspelling(p, wanted)) continue;
    const std::size_t dist = editDistance(p, wanted);
    if (dist < best_d) best = p, best_d = dist;
  }
  return best;
}

std::string missingKeyProblem(std::string_view wanted, const std::vector<std::string>& present) {
  const std::string near = nearMissOf(wanted, present);
  if (near.empty()) return "missing";
  return "missing (found " + showValue(near) + ": did you mean " + std::string(wanted) + "?)";
}

}  // namespace bioaware

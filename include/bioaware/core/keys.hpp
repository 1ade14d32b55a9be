// The keys a request or configuration file may hold: unknown keys refused with the closest
// known key suggested ("did you mean preload_N?"), missing keys with the near miss present.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace bioaware {

/// Optimal-string-alignment edit distance (insertions, deletions, substitutions and
/// transpositions of neighbours each cost 1), ASCII case ignored.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The key of `known` closest to `key`, or "" when none is close enough to be a likely
/// misspelling: within an edit distance of max(2, |key| / 3), or `key` a prefix of it
/// without its unit suffix ("preload" for "preload_N"). Ties go to the first in `known`.
std::string closestKey(std::string_view key, const std::vector<std::string>& known);

/// "unknown key 'preload' (did you mean preload_N?)", or with no close key
/// "unknown key 'x' (known: a, b, c)".
std::string unknownKeyProblem(std::string_view key, const std::vector<std::string>& known);

/// For a required key that is absent: among the keys `present`, the one that looks like a
/// misspelling of `wanted` (closestKey in reverse), or "".
std::string nearMissOf(std::string_view wanted, const std::vector<std::string>& present);

/// "missing" or "missing (found 'preload': did you mean preload_N?)".
std::string missingKeyProblem(std::string_view wanted, const std::vector<std::string>& present);

}  // namespace bioaware

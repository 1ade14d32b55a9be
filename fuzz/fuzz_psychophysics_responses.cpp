// Fuzz target: the response CSVs of `bioaware psychophysics pairwise|ranking --responses`
// (first byte chooses), parsed and analysed as the CLI does; results must be finite.
#include "bioaware/core/csv.hpp"
#include "bioaware/psychophysics/json.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
namespace psy = bioaware::psychophysics;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text = fuzz::text(data + 1, size - 1);
  fuzz::guard("psychophysics_responses", [&] {
    const CsvTable table = CsvTable::parse(text, "fuzz.csv");
    if (data[0] % 2 == 0) {
      const auto trials = psy::pairwiseResponses(table);
      fuzz::requireFiniteJson(psy::toJson(psy::analyzePairwise(trials)), "pairwise result");
    } else {
      const auto trials = psy::rankingResponses(table);
      for (const auto& t : trials) fuzz::require(psy::isPermutation(t.ranked_as), "a ranking is a permutation");
      fuzz::requireFiniteJson(psy::toJson(psy::analyzeRanking(trials)), "ranking result");
    }
  });
  return 0;
}

// Paired benchmarks: our implementation and a peer (KDL, Octave, ...) on identical inputs
// in the same run; bioaware-bench --json prints their times and the ratio peer/ours.
#pragma once

#include <benchmark/benchmark.h>

#include <functional>
#include <string>

namespace bioaware::bench {

struct PairedBenchmark {
  std::string name;  ///< e.g. "kinematics/fk_jacobian_hand"
  std::string peer;  ///< e.g. "orocos-kdl 1.5"
  /// Times one operation of ours per iteration (Google Benchmark semantics).
  std::function<void(benchmark::State&)> ours;
  /// The peer, either as a Google Benchmark body ...
  std::function<void(benchmark::State&)> peer_benchmark;
  /// ... or, for an external peer (an Octave script over a whole log), a function that
  /// measures it and returns nanoseconds per operation. Exactly one of the two is set.
  std::function<double()> peer_external_ns;
  /// > 0: exactly this many iterations of ours and of the peer (a distribution over a fixed
  /// count of samples, e.g. 10 000 latencies) instead of Google Benchmark's choice.
  int iterations = 0;
  /// Ours and the peer report each iteration's time themselves (SetIterationTime): a time
  /// measured elsewhere, e.g. by the subscriber process.
  bool manual_time = false;
};

void add(PairedBenchmark paired);

// Each bench file registers its entries (called from main.cpp).
void registerKinematics();  ///< kinematics_bench.cpp
void registerGrasp();       ///< grasp_bench.cpp
void registerImpedance();   ///< impedance_bench.cpp
void registerSoftness();    ///< softness_bench.cpp
void registerFyd2Board();   ///< fyd2_board_bench.cpp
void registerFtsense();     ///< ftsense_bench.cpp
void registerPsychophysics();  ///< psychophysics_bench.cpp
void registerNetwork();     ///< network_bench.cpp (a no-op without BIOAWARE_NETWORK)

}  // namespace bioaware::bench

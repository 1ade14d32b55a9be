// Paired benchmarks: our implementation and a peer (KDL, Octave, ...) on identical inputs
// in the same run; bioaware-bench --json prints their times and the ratio peer/ours.
#pragma once

#include <benchmark/benchmark.h>

#include <functional>
#include <string>

#include "bioaware/core/json.hpp"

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
  /// Optional: more fields of this entry's JSON (throughputs, distributions), given the two
  /// times per operation measured.
  std::function<Json(double ours_ns, double peer_ns)> extra;
  /// > 0: exactly this many iterations of ours and of the peer (a distribution over a fixed
  /// count of samples, e.g. 10 000 latencies) instead of Google Benchmark's choice.
  int iterations = 0;
  /// Both bodies set their iteration's time themselves (state.SetIterationTime): a figure that
  /// is not a duration of the body (a loop's p99.9 period, a time measured by the subscriber
  /// process); one iteration each unless `iterations` says how many.
  bool manual_time = false;
};

void add(PairedBenchmark paired);

// Each bench file registers its entries (called from main.cpp).
void registerKinematics();  ///< kinematics_bench.cpp
void registerGrasp();       ///< grasp_bench.cpp
void registerGraspScaling();  ///< grasp_scaling_bench.cpp
void registerRuntime();       ///< runtime_bench.cpp
void registerImpedance();   ///< impedance_bench.cpp
void registerSoftness();    ///< softness_bench.cpp
void registerFyd2Board();   ///< fyd2_board_bench.cpp
void registerFtsense();     ///< ftsense_bench.cpp
void registerPsychophysics();  ///< psychophysics_bench.cpp
void registerNetwork();     ///< network_bench.cpp (a no-op without BIOAWARE_NETWORK)

}  // namespace bioaware::bench

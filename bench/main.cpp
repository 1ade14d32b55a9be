// bioaware-bench: every paired benchmark (ours vs a peer on identical inputs, same run).
// `--json` prints {"benchmarks":[{"name","ours_ns","peer","peer_ns","ratio"}]}; other
// arguments go to Google Benchmark (e.g. --benchmark_filter=kinematics).
#include <cstring>
#include <iostream>
#include <map>
#include <vector>

#include "bioaware/core/json.hpp"
#include "paired.hpp"

namespace bioaware::bench {
namespace {

std::vector<PairedBenchmark>& registry() {
  static std::vector<PairedBenchmark> r;
  return r;
}

/// Collects the mean real time per iteration of every run, by benchmark name.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  explicit CollectingReporter(bool quiet) : quiet_(quiet) {}
  bool ReportContext(const Context& context) override {
    return quiet_ ? true : ConsoleReporter::ReportContext(context);
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      // By the registered name: options such as manual time or a fixed iteration count add
      // suffixes to run_name.str().
      const std::string name = run.run_name.function_name;
      for (const auto& [counter, value] : run.counters) counters_[name][counter] = value.value;
      ns_[name] = run.GetAdjustedRealTime() *
                                 (run.time_unit == benchmark::kNanosecond ? 1.0
                                  : run.time_unit == benchmark::kMicrosecond ? 1e3
                                  : run.time_unit == benchmark::kMillisecond ? 1e6 : 1e9);
    }
    if (!quiet_) ConsoleReporter::ReportRuns(runs);
  }
  const std::map<std::string, double>& ns() const { return ns_; }
  /// The user counters of a run (e.g. latency percentiles), by benchmark name.
  const std::map<std::string, std::map<std::string, double>>& counters() const { return counters_; }

 private:
  bool quiet_;
  std::map<std::string, double> ns_;
  std::map<std::string, std::map<std::string, double>> counters_;
};

}  // namespace

void add(PairedBenchmark paired) { registry().push_back(std::move(paired)); }

}  // namespace bioaware::bench

int main(int argc, char** argv) {
  using namespace bioaware::bench;
  bool json = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) {
      json = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  registerKinematics();
  registerGrasp();
  registerGraspScaling();
  registerRuntime();
  registerImpedance();
  registerSoftness();
  registerFyd2Board();
  registerFtsense();
  registerPsychophysics();
  registerNetwork();

  for (auto& p : registry()) {
    auto shape = [&p](benchmark::internal::Benchmark* b) {
      if (p.iterations > 0) b->Iterations(p.iterations);
      else if (p.manual_time) b->Iterations(1);
      if (p.manual_time) b->UseManualTime();
    };
    shape(benchmark::RegisterBenchmark((p.name + "/ours").c_str(), p.ours));
    if (p.peer_benchmark) shape(benchmark::RegisterBenchmark((p.name + "/peer").c_str(), p.peer_benchmark));
  }
  int bargc = static_cast<int>(args.size());
  benchmark::Initialize(&bargc, args.data());
  CollectingReporter reporter(json);
  benchmark::RunSpecifiedBenchmarks(&reporter);

  bioaware::Json out{{"benchmarks", bioaware::Json::array()}};
  for (auto& p : registry()) {
    auto ours = reporter.ns().find(p.name + "/ours");
    if (ours == reporter.ns().end()) continue;  // filtered out
    double peer_ns = 0.0;
    if (p.peer_benchmark) {
      auto peer = reporter.ns().find(p.name + "/peer");
      if (peer == reporter.ns().end()) continue;
      peer_ns = peer->second;
    } else {
      std::cerr << "bench: measuring peer " << p.peer << " for " << p.name << " ...\n";
      peer_ns = p.peer_external_ns();
    }
    const double ratio = peer_ns / ours->second;
    bioaware::Json entry{{"name", p.name}, {"ours_ns", ours->second}, {"peer", p.peer},
                         {"peer_ns", peer_ns}, {"ratio", ratio}};
    if (p.extra) {
      const bioaware::Json extra = p.extra(ours->second, peer_ns);  // kept alive for items()
      for (const auto& [key, value] : extra.items()) entry[key] = value;
      if (!json) std::cout << p.name << ": " << extra.dump() << "\n";
    }
    for (const char* side : {"ours", "peer"}) {
      const auto c = reporter.counters().find(p.name + "/" + side);
      if (c != reporter.counters().end() && !c->second.empty()) entry[std::string(side) + "_counters"] = c->second;
    }
    out["benchmarks"].push_back(entry);
    if (!json) {
      std::cout << p.name << ": ours " << ours->second << " ns, " << p.peer << " " << peer_ns
                << " ns, ratio " << ratio << "\n";
    }
  }
  if (json) std::cout << out.dump() << std::endl;
  benchmark::Shutdown();
  return 0;
}

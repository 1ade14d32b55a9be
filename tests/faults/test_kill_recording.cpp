// A recording survives kill -9: a child process writes the decoupled observer's estimates of
// the simulated AwAS through CsvWriter, paced like a 1 kHz recorder, reporting each row it
// has handed to the writer on a pipe; the parent SIGKILLs it mid-run and checks the file:
// every complete row is exactly the expected one, no complete row lost with a flush per row
// (and no partial line), at most flush_every rows lost otherwise (one partial line, dropped
// by CsvTable::readRecording).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bioaware/core/csv.hpp"
#include "bioaware/impedance/evaluation.hpp"

namespace bioaware {
namespace {

using namespace impedance;

const std::vector<std::vector<double>>& expectedRows() {
  static const std::vector<std::vector<double>> rows = [] {
    const auto e = loadVsaExperiment(std::string(BIOAWARE_SOURCE_DIR) + "/models/vsa/awas.yaml");
    auto sim = e.simulation;
    sim.duration_s = 8.0;
    const auto series = runObserver(ObserverKind::Decoupled, e.improved, simulate(e.model, sim).log);
    std::vector<std::vector<double>> out;
    for (const auto& s : series.estimates) out.push_back({s.t_s, s.stiffness_Nm_per_rad, s.damping_Nms_per_rad, s.inertia_kgm2});
    return out;
  }();
  return rows;
}

struct KillResult {
  long reported = 0;        ///< rows the child said it had handed to the writer
  long complete = 0;        ///< complete rows in the file
  bool partial = false;     ///< a partial last line
  bool rows_exact = true;   ///< every complete row equals the expected one
};

KillResult writeAndKill(std::size_t flush_every, long kill_after) {
  const auto& rows = expectedRows();
  const std::string path = ::testing::TempDir() + "/bioaware_kill_" + std::to_string(flush_every) + ".csv";
  int pipefd[2];
  if (::pipe(pipefd) != 0) std::abort();
  std::cout.flush();
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(pipefd[0]);
    CsvWriter w(path, {"t_s", "stiffness_Nm_per_rad", "damping_Nms_per_rad", "inertia_kgm2"}, flush_every);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      w.row(rows[k]);
      const long n = static_cast<long>(k + 1);
      if (::write(pipefd[1], &n, sizeof n) != sizeof n) ::_exit(3);
      if (n % 20 == 0) {
        const timespec pause{0, 1000000};  // a 1 kHz recorder's pace (roughly)
        ::nanosleep(&pause, nullptr);
      }
    }
    // On a loaded machine the parent may be late: wait for the kill with the writer still
    // open (its unflushed rows unflushed), as a recorder would wait for its next sample.
    for (;;) ::pause();
  }
  ::close(pipefd[1]);
  KillResult r;
  long n = 0;
  while (r.reported < kill_after && ::read(pipefd[0], &n, sizeof n) == sizeof n) r.reported = n;
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child did not die of the kill";
  while (::read(pipefd[0], &n, sizeof n) == sizeof n) r.reported = n;  // what it said before dying
  ::close(pipefd[0]);

  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const auto table = CsvTable::parseRecording(text.str(), path);
  r.partial = table.partialLineDropped();
  r.complete = static_cast<long>(table.rows());
  for (std::size_t k = 0; k < table.rows() && k < rows.size(); ++k) {
    for (std::size_t c = 0; c < 4; ++c) {
      const double want = rows[k][c];
      const bool ok = std::isfinite(want) ? !table.isEmpty(k, c) && table.number(k, c) == want : table.isEmpty(k, c);
      if (!ok) r.rows_exact = false;
    }
  }
  std::remove(path.c_str());
  return r;
}

TEST(KillRecording, FlushPerRowLosesNoCompleteRowAndLeavesNoPartialLine) {
  ASSERT_GT(expectedRows().size(), 6000u);
  const auto r = writeAndKill(1, 2000);
  std::cout << "flush_every 1: reported " << r.reported << ", complete rows kept " << r.complete
            << ", partial line " << r.partial << "\n";
  EXPECT_TRUE(r.rows_exact);
  EXPECT_FALSE(r.partial);
  // Rows reported were flushed before they were reported; one more may have been written.
  EXPECT_GE(r.complete, r.reported);
  EXPECT_LE(r.complete, r.reported + 1);
}

TEST(KillRecording, BatchedFlushLosesAtMostTheUnflushedRows) {
  for (std::size_t F : {64u, 1000u}) {
    const auto r = writeAndKill(F, 3000);
    std::cout << "flush_every " << F << ": reported " << r.reported << ", complete rows kept " << r.complete
              << ", partial line " << r.partial << "\n";
    EXPECT_TRUE(r.rows_exact) << F;
    const long flushed = r.reported / static_cast<long>(F) * static_cast<long>(F);
    EXPECT_GE(r.complete, flushed) << F;           // everything up to the last flush is kept
    EXPECT_LE(r.complete, r.reported + 1) << F;
    EXPECT_LE(r.reported + 1 - r.complete, static_cast<long>(F)) << F;  // lost <= F rows
  }
}

}  // namespace
}  // namespace bioaware

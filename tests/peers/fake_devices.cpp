// Test peers for `bioaware serve` on real-device configurations: a simulated FYD-2 motor board
// on a pty and/or a fake ATI Net F/T on loopback, their addresses printed, alive until stdin closes.
//
//   bioaware-fake-devices [--fyd2-board] [--netft]
//   -> "fyd2_board /dev/pts/N", "netft 127.0.0.1:PORT", then "ready"
#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "bioaware/devices/fyd2_board_sim.hpp"
#include "bioaware/devices/netft_fake_server.hpp"

int main(int argc, char** argv) {
  bool board = false, netft = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--fyd2-board")) board = true;
    else if (!std::strcmp(argv[i], "--netft")) netft = true;
    else {
      std::cerr << "usage: bioaware-fake-devices [--fyd2-board] [--netft]\n";
      return 2;
    }
  }
  std::unique_ptr<bioaware::devices::SimulatedFyd2Board> sim;
  std::unique_ptr<bioaware::devices::FakeNetFtServer> ft;
  std::atomic<bool> stop{false};
  std::thread loader;
  if (board) {
    sim = std::make_unique<bioaware::devices::SimulatedFyd2Board>();
    std::cout << "fyd2_board " << sim->devicePath() << "\n";
    // A subject pressing once a second (0..150 g) with a live cell's noise, so the loop's
    // frozen-cell check sees a real sensor.
    loader = std::thread([&] {
      std::uint32_t noise = 1;
      const auto t0 = std::chrono::steady_clock::now();
      while (!stop.load()) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        noise = noise * 1664525u + 1013904223u;
        const double jitter = (double(noise >> 8) / double(1u << 24) - 0.5) * 2.0;  // +-1 g
        sim->setLoad_g(std::max(0.0, 75.0 - 75.0 * std::cos(2.0 * M_PI * t)) + 2.0 + jitter);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  }
  if (netft) {
    // 1 N with a tangential part at a fixed point of the dashboard's default patch
    // (sphere of 10 mm centred 20 mm above the sensor): polar angle 0.5 rad in the y-z plane.
    const Eigen::Vector3d c(0.0, 0.010 * std::sin(0.5), 0.020 + 0.010 * std::cos(0.5));
    const Eigen::Vector3d f(0.2, -0.3, -1.0);
    const Eigen::Vector3d m = c.cross(f);
    ft = std::make_unique<bioaware::devices::FakeNetFtServer>(
        [c, f, m](std::uint32_t) {
          Eigen::Matrix<double, 6, 1> w;
          w << f, m;
          return w;
        },
        1e6, 1e6, bioaware::devices::FakeNetFtFaults{}, 4, 0.001, 3600.0);
    std::cout << "netft 127.0.0.1:" << ft->port() << "\n";
  }
  std::cout << "ready" << std::endl;
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line == "disconnect" && sim) sim->disconnect();  // the board's cable pulled
    if (line == "silent" && sim) {
      bioaware::devices::Fyd2SimFaults f;
      f.silent = true;
      sim->setFaults(f);
    }
  }
  stop.store(true);
  if (loader.joinable()) loader.join();
  return 0;
}

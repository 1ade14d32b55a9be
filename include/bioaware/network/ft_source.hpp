// Where the bridge's force/torque samples come from: the simulated sensor under the dashboard's
// fingertip patch (ch. 6), or an ATI Net F/T over RDT; one sample per call, paced by the source.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "bioaware/core/json.hpp"
#include "bioaware/devices/netft.hpp"
#include "bioaware/ftsense/surface.hpp"
#include "bioaware/server/contact_demo.hpp"
#include "bioaware/server/netft_contact.hpp"

namespace bioaware::network {

/// One F/T sample in the sensor frame S: f [N], m [N m] at S's origin.
struct FtSample {
  double stamp = 0.0;        ///< system clock [s since the POSIX epoch] when it was measured
  Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
  std::uint32_t sequence = 0;  ///< the sensor's own counter (RDT ft_sequence; the simulation's index)
  std::uint32_t status = 0;    ///< the sensor's status word (0: healthy)
};

enum class FtRead { Ok, Timeout };

class FtSource {
 public:
  virtual ~FtSource() = default;
  /// The next sample; waits for it at most ~0.1 s (so a stop request is answered at once).
  /// Allocates nothing and never throws.
  virtual FtRead next(FtSample& out) = 0;
  /// The frame the wrench is expressed in (header.frame_id).
  virtual const std::string& frameId() const = 0;
  /// The fingertip patch the sensor carries, on which contacts are detected (6.14)-(6.16).
  virtual const ftsense::Surface& patch() const = 0;
  /// The contact threshold [N].
  virtual double minForce() const = 0;
  /// Name, kind "ft", simulated, link (as hello.devices lists sensors).
  virtual Json describe() const = 0;
};

/// The simulated sensor: server::ContactDemo's contact wandering over the 10 mm sphere at
/// `rate_hz`, pressed for `press_s` then released for `release_s` (noise only, below the threshold).
class SimulatedFtSource final : public FtSource {
 public:
  /// 500 Hz: chosen above the 100 Hz the bridge promises for the simulated sensor and far
  /// below a real Net F/T's 7 kHz, so that a shared test machine keeps up.
  static constexpr double kDefaultRateHz = 500.0;
  explicit SimulatedFtSource(double rate_hz = kDefaultRateHz, std::uint64_t seed = 1, double press_s = 2.0,
                             double release_s = 0.5);
  FtRead next(FtSample& out) override;
  const std::string& frameId() const override { return frame_; }
  const ftsense::Surface& patch() const override { return patch_; }
  double minForce() const override { return 0.05; }
  Json describe() const override;
  double rateHz() const { return rate_hz_; }

 private:
  server::ContactDemo demo_;
  ftsense::Surface patch_;
  std::string frame_ = "ft_sensor";
  double rate_hz_, press_s_, release_s_;
  std::chrono::steady_clock::time_point start_, next_;
  std::uint32_t index_ = 0;
};

/// An ATI Net F/T (the `netft:` block of serve's configuration): every RDT record as it
/// arrives, streaming restarted after 1 s of silence.
class NetFtSource final : public FtSource {
 public:
  /// Opens the socket (InputError naming netft.host on a bad host) and starts streaming.
  explicit NetFtSource(const server::NetFtContactOptions& options);
  FtRead next(FtSample& out) override;
  const std::string& frameId() const override { return frame_; }
  const ftsense::Surface& patch() const override { return patch_; }
  double minForce() const override { return options_.min_force_N; }
  Json describe() const override;
  const devices::NetFtStats& stats() const { return stream_->client().stats(); }

 private:
  server::NetFtContactOptions options_;
  std::unique_ptr<devices::NetFtStream> stream_;
  ftsense::Surface patch_;
  std::string frame_ = "ft_sensor";
};

}  // namespace bioaware::network

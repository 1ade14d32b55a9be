// The qbmove's model file and its simulation: (3.36) with sinh springs under the firmware's
// position servos, RK4 on the motors' held torques, ticks and mA as the firmware reports them.
#include "bioaware/runtime/qbmove_plant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"
#include "bioaware/devices/qb_device.hpp"
#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/model_text.hpp"

namespace bioaware::runtime {

std::array<double, 2> QbmoveExcitation::at(double t) const {
  const double w = 2.0 * std::numbers::pi;
  const double m = motion_amplitude_rad * std::sin(w * motion_frequency_Hz * t);
  const double c = cocontraction_mean_rad + cocontraction_amplitude_rad * std::sin(w * cocontraction_frequency_Hz * t);
  return {m + c, m - c};
}

namespace {

QbmoveDeviceModel qbmoveFrom(const impedance::VsaExperiment& e, const yaml::Field& root) {
  if (e.model.kind != impedance::VsaKind::Qbmove)
    throw InputError(root.path + "model.kind", std::string("must be qbmove for a qbmove device, got ") + showValue(toString(e.model.kind)));
  QbmoveDeviceModel m;
  m.vsa = e.model;
  m.improved = e.improved;
  m.sample_time_s = e.simulation.sample_time_s;
  const yaml::Field d = root["device"];
  d.onlyKeys({"servo_kp_Nm_per_rad", "servo_kd_Nms_per_rad", "torque_constant_Nm_per_A", "current_limit_A",
              "max_stiffness_rad", "position_limit_rad", "step_s", "read_rate_hz", "current_filter_s", "excitation"});
  m.servo_kp_Nm_per_rad = d["servo_kp_Nm_per_rad"].asPositive();
  m.servo_kd_Nms_per_rad = d["servo_kd_Nms_per_rad"].asNonNegative();
  m.torque_constant_Nm_per_A = d["torque_constant_Nm_per_A"].asPositive();
  m.current_limit_A = d["current_limit_A"].asPositive();
  m.max_stiffness_rad = d["max_stiffness_rad"].asPositive();
  m.position_limit_rad = d["position_limit_rad"].asPositive();
  // References travel as int16 ticks (2^16 a turn): +-pi is all they can say.
  if (m.position_limit_rad + m.max_stiffness_rad > 0.99 * std::numbers::pi)
    throw InputError(d["position_limit_rad"].path, "with max_stiffness_rad must stay below pi (int16 ticks of 2^16 a turn), got " +
                                                      showValue(m.position_limit_rad));
  m.step_s = d["step_s"].asPositive();
  if (m.step_s > 1e-3) throw InputError(d["step_s"].path, "must be at most 1e-3 s, got " + showValue(m.step_s));
  m.read_rate_hz = d["read_rate_hz"].asPositive();
  m.current_filter_s = d["current_filter_s"].asPositive();
  if (m.current_filter_s < m.step_s || m.current_filter_s > 0.1)
    throw InputError(d["current_filter_s"].path, "must be in step_s..0.1 s, got " + showValue(m.current_filter_s));
  if (m.read_rate_hz > 2000.0) throw InputError(d["read_rate_hz"].path, "must be at most 2000 Hz, got " + showValue(m.read_rate_hz));
  const yaml::Field x = d["excitation"];
  x.onlyKeys({"motion_amplitude_rad", "motion_frequency_Hz", "cocontraction_mean_rad", "cocontraction_amplitude_rad",
              "cocontraction_frequency_Hz"});
  m.excitation.motion_amplitude_rad = x["motion_amplitude_rad"].asNonNegative();
  m.excitation.motion_frequency_Hz = x["motion_frequency_Hz"].asNonNegative();
  m.excitation.cocontraction_mean_rad = x["cocontraction_mean_rad"].asNonNegative();
  m.excitation.cocontraction_amplitude_rad = x["cocontraction_amplitude_rad"].asNonNegative();
  m.excitation.cocontraction_frequency_Hz = x["cocontraction_frequency_Hz"].asNonNegative();
  return m;
}

}  // namespace

QbmoveDeviceModel loadQbmoveDeviceModel(const std::string& path) {
  return qbmoveFrom(impedance::loadVsaExperiment(path), yaml::loadFile(path));
}

QbmoveDeviceModel parseQbmoveDeviceModel(const std::string& yaml_text, const std::string& source) {
  return qbmoveFrom(impedance::parseVsaExperiment(yaml_text, source), yaml::loadString(yaml_text, source));
}

QbmovePlant::QbmovePlant(const QbmoveDeviceModel& model)
    : m_(model), tau_history_(std::size_t(std::max(1L, std::lround(model.current_filter_s / model.step_s))), {0.0, 0.0}) {}

std::string QbmovePlant::describe() const {
  std::ostringstream s;
  s << "Model: " << m_.vsa.name << " (agonist-antagonist VSA, springs k sinh(a (q - theta)))\r\n"
    << "Sensors: 3 (motor 1, motor 2, shaft), 65536 ticks a turn\r\n"
    << "Currents: 2 (motor 1, motor 2), mA\r\n"
    << "Max stiffness: " << std::lround(m_.max_stiffness_rad * 65536.0 / (2.0 * std::numbers::pi)) << " ticks\r\n"
    << "Current limit: " << std::lround(m_.current_limit_A * 1e3) << " mA\r\n";
  return s.str();
}

void QbmovePlant::step(std::uint8_t activation, const std::array<std::int32_t, 2>& ref) {
  const double tau_max = m_.torque_constant_Nm_per_A * m_.current_limit_A;
  for (int i = 0; i < 2; ++i) {
    const double th = x_[2 + 2 * i], dth = x_[3 + 2 * i];
    const double target = devices::qbTicksToRad(ref[std::size_t(i)], 0);
    tau_Nm_[std::size_t(i)] = (activation >> i) & 1
                                  ? std::clamp(m_.servo_kp_Nm_per_rad * (target - th) - m_.servo_kd_Nms_per_rad * dth, -tau_max, tau_max)
                                  : 0.0;  // motor off: free
  }
  for (std::size_t i = 0; i < 2; ++i) tau_sum_[i] += tau_Nm_[i] - tau_history_[tau_at_][i];  // the moving average
  tau_history_[tau_at_] = tau_Nm_;
  tau_at_ = (tau_at_ + 1) % tau_history_.size();
  const double h = m_.step_s;
  const auto f = [&](const impedance::VsaState& x) { return impedance::vsaDynamics(m_.vsa, x, tau_Nm_[0], tau_Nm_[1], tau_ext_Nm_); };
  const impedance::VsaState k1 = f(x_);
  const impedance::VsaState k2 = f(x_ + 0.5 * h * k1);
  const impedance::VsaState k3 = f(x_ + 0.5 * h * k2);
  const impedance::VsaState k4 = f(x_ + h * k3);
  x_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  t_s_ += h;
}

namespace {
std::int16_t qbmoveTicksOf(double rad) {
  std::int16_t t = rad > 0 ? 32767 : -32768;  // held at int16 beyond +-pi
  devices::qbRadToTicks(rad, 0, t);
  return t;
}
}  // namespace

std::array<std::int32_t, 2> QbmovePlant::motorTicks() const { return {qbmoveTicksOf(x_[2]), qbmoveTicksOf(x_[4])}; }

void QbmovePlant::measurements(std::int16_t* ticks) const {
  ticks[0] = qbmoveTicksOf(x_[2]);
  ticks[1] = qbmoveTicksOf(x_[4]);
  ticks[2] = qbmoveTicksOf(x_[0]);
}

std::array<std::int16_t, 2> QbmovePlant::currents_mA() const {
  std::array<std::int16_t, 2> c{};
  const double n = double(tau_history_.size());
  for (std::size_t i = 0; i < 2; ++i) c[i] = static_cast<std::int16_t>(std::lround(tau_sum_[i] / n / m_.torque_constant_Nm_per_A * 1e3));
  return c;
}

bool QbmovePlant::positionAndStiffness(std::int16_t position, std::int16_t stiffness, std::array<std::int32_t, 2>& ref) const {
  // The firmware's rule: the stiffness, -32768..32767, scaled to +-max_stiffness; references
  // position +- stiffness, the equilibrium kept within the limits minus the co-contraction.
  const double max_ticks = m_.max_stiffness_rad * 65536.0 / (2.0 * std::numbers::pi);
  const double lim = m_.position_limit_rad * 65536.0 / (2.0 * std::numbers::pi);
  const double pos = std::clamp(double(position), -(lim - max_ticks), lim - max_ticks);
  const double stiff = max_ticks / 32768.0 * stiffness;
  ref = {static_cast<std::int32_t>(std::lround(pos + stiff)), static_cast<std::int32_t>(std::lround(pos - stiff))};
  return true;
}

std::array<std::int32_t, 2> QbmovePlant::referenceLimits() const {
  const auto lim = static_cast<std::int32_t>(std::lround(m_.position_limit_rad * 65536.0 / (2.0 * std::numbers::pi)));
  return {lim, lim};
}

double QbmovePlant::stiffness_Nm_per_rad() const { return impedance::linkStiffness(m_.vsa, x_[0], x_[2], x_[4]); }

}  // namespace bioaware::runtime

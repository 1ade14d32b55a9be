// The FYD-2 controller factory: family x mode -> controller, everything from the model.
#include "bioaware/runtime/fyd2_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bioaware/core/error.hpp"

namespace bioaware::runtime {

using namespace bioaware::softness;

const char* toString(Fyd2ControllerFamily f) { return f == Fyd2ControllerFamily::Thesis ? "thesis" : "improved"; }

double controllerRate_hz(const Fyd2Model& m, Fyd2ControllerFamily f, ControlMode mode) {
  if (f == Fyd2ControllerFamily::Improved) return m.improved.rate_hz;
  return mode == ControlMode::Fa ? m.thesis_fa.rate_hz : m.thesis_stiffness.rate_hz;
}

int controllerTicks(const Fyd2Model& m, Fyd2ControllerFamily f, ControlMode mode, double plant_dt_s) {
  return std::max(1, int(std::lround(1.0 / controllerRate_hz(m, f, mode) / plant_dt_s)));
}

std::string describeController(const Fyd2Model& m, Fyd2ControllerFamily f, double plant_dt_s) {
  const double rate = 1.0 / (controllerTicks(m, f, ControlMode::Stiffness, plant_dt_s) * plant_dt_s);
  return std::string(f == Fyd2ControllerFamily::Thesis ? "thesis PI" : "improved") + " (" +
         std::to_string(int(std::lround(rate))) + " Hz)";
}

std::unique_ptr<Fyd2Controller> makeFyd2Controller(const Fyd2Model& m, Fyd2ControllerFamily family, ControlMode mode,
                                                   double reference, double sample_time_s) {
  if (mode == ControlMode::Manual) throw InputError("mode", "manual has no controller: the stretch is held as asked");
  if (!(reference > 0.0)) throw InputError("reference", "must be > 0, got " + showValue(reference));
  if (!(sample_time_s > 0.0)) throw InputError("sample_time_s", "must be > 0, got " + showValue(sample_time_s));
  const bool stiffness = mode == ControlMode::Stiffness;
  if (family == Fyd2ControllerFamily::Thesis) {
    if (stiffness) return std::make_unique<ThesisStiffnessController>(m, reference, sample_time_s);
    return std::make_unique<ThesisFaController>(m, reference, sample_time_s);
  }
  if (stiffness) return std::make_unique<ImprovedStiffnessController>(m, reference, sample_time_s);
  return std::make_unique<ImprovedFaController>(m, reference, sample_time_s);
}

void Fyd2ControllerSlot::configure(Fyd2ControllerFamily family, ControlMode mode, double reference,
                                   double sample_time_s) noexcept {
  // emplace constructs in place: no allocation, so this may run inside the loop.
  if (mode == ControlMode::Manual || !(reference > 0.0) || !(sample_time_s > 0.0)) {
    controller_.emplace<std::monostate>();
    return;
  }
  const bool stiffness = mode == ControlMode::Stiffness;
  if (family == Fyd2ControllerFamily::Thesis) {
    if (stiffness) controller_.emplace<ThesisStiffnessController>(m_, reference, sample_time_s);
    else controller_.emplace<ThesisFaController>(m_, reference, sample_time_s);
  } else {
    if (stiffness) controller_.emplace<ImprovedStiffnessController>(m_, reference, sample_time_s);
    else controller_.emplace<ImprovedFaController>(m_, reference, sample_time_s);
  }
}

Fyd2Controller* Fyd2ControllerSlot::get() noexcept {
  return std::visit(
      [](auto& c) -> Fyd2Controller* {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, std::monostate>) return nullptr;
        else return &c;
      },
      controller_);
}

double Fyd2ControllerSlot::step(const Fyd2Reading& r) noexcept {
  Fyd2Controller* c = get();
  return c ? c->step(r) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace bioaware::runtime

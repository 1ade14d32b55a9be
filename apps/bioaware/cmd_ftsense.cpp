// `bioaware ftsense contact|calibrate|evaluate|stream`: contact points from wrenches (6.14)-(6.16),
// calibration of the 36-axis sensorized object (6.1)-(6.13), live contact points from a sensor.
#include <iostream>
#include <iterator>

#include "bioaware/ftsense/contact_request.hpp"
#include "cmd_ftsense.hpp"
#include "commands.hpp"

namespace bioaware::cli {

void addFtsense(CLI::App& app) {
  auto* ft = app.add_subcommand("ftsense", "Force/torque sensing: contact points, calibration, streaming (thesis ch. 6)");
  ft->require_subcommand(1);

  auto json = std::make_shared<bool>(false);
  auto* contact = ft->add_subcommand(
      "contact", "Contact centroid from wrenches on a known surface: request JSON on stdin\n"
                 "{\"surface\":SPEC,\"wrenches\":[[fx,fy,fz,mx,my,mz],...]} (N, N·m, sensor frame)");
  contact->add_flag("--json", *json, "Print one JSON object");
  contact->callback([json] {
    const std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    emit(ftsense::contactRequest(json::parse(text, "stdin")), *json);
  });

  addFtsenseCalibration(*ft);
  addFtsenseStream(*ft);
}

}  // namespace bioaware::cli

// `bioaware ftsense contact|calibrate|evaluate|rig|stream`: contact points from wrenches
// (6.14)-(6.16), calibration of the 36-axis sensorized object (6.1)-(6.13), live contact points.
#include <iostream>
#include <iterator>

#include "bioaware/ftsense/json.hpp"
#include "cmd_ftsense.hpp"
#include "commands.hpp"

namespace bioaware::cli {

void addFtsense(CLI::App& app) {
  auto* ft = app.add_subcommand("ftsense", "Force/torque sensing: contact points, calibration, streaming (thesis ch. 6)");
  ft->require_subcommand(1);

  auto json = std::make_shared<bool>(false);
  auto* contact = ft->add_subcommand(
      "contact",
      "Contact centroid from wrenches on a known surface (thesis 6.14-6.16). Request JSON on stdin:\n"
      "  {\"surface\": SPEC, \"wrenches\": [[fx,fy,fz,mx,my,mz], ...], \"min_force_N\"?: 0.01,\n"
      "   \"friction_coefficient\"?: mu}\n"
      "Wrenches in N and N·m at the sensor origin, sensor frame, with the sign convention\n"
      "  m = c x f + q,  q = K n: f is the force pressing INTO the surface at the contact c.\n"
      "Surfaces (SPEC \"type\"; every type takes \"center_m\" [3], \"rotation\" [[3x3]], \"pad\"):\n"
      "  ellipsoid     \"A\" [[3x3]], \"R\" (r^T A^T A r = R^2), or \"semi_axes_m\" [3]\n"
      "  sphere        \"radius_m\"\n"
      "  cylinder      \"radius_m\", \"axis\" [3]\n"
      "  plane         \"normal\" [3] (outward), \"offset_m\" (n.x = offset)\n"
      "  superquadric  \"semi_axes_m\" [3], \"e1\", \"e2\" in (0, 2)\n"
      "Pad models (\"pad\": {\"model\": ..., \"thickness_m\": ..., law parameters}, f_n(d)):\n"
      "  hooke         f_n = k d              \"stiffness_N_per_m\"\n"
      "  quadratic     f_n = k d + k2 d^2     \"stiffness_N_per_m\", \"stiffness_N_per_m2\"\n"
      "  power         f_n = F_t (d/t)^p      \"force_at_thickness_N\", \"exponent\"\n"
      "Each result: contact, status (ok, force_below_threshold, axis_misses_surface, not_pressing,\n"
      "no_convergence, invalid_surface), reason, point_m, force_N, normal, normal_torque_Nm,\n"
      "normal_force_N, tangential_force_N, torsion_Nm, friction_ratio, inside_friction_cone,\n"
      "indentation_m, residual, iterations (docs/ftsense.md)");
  contact->add_flag("--json", *json, "Print one JSON object");
  contact->callback([json] {
    const std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    const ftsense::ContactRequest request = ftsense::contactRequestFromJson(json::parse(text, "stdin"));
    emit(ftsense::contactResultsToJson(ftsense::contact(request)), *json);
  });

  addFtsenseCalibration(*ft);
  addFtsenseStream(*ft);
}

}  // namespace bioaware::cli

// The JSON form of ftsense's types (the CLI's and the dashboard's contract, docs/ftsense.md): each
// key is the name of the C++ field it holds; reading checks every field and names it on error.
#pragma once

#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/ftsense/ati_calibration.hpp"
#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/contact.hpp"

namespace bioaware::ftsense {

/// Reads a surface SPEC (metres, sensor frame). Every type also takes "center_m" [3] and
/// "rotation" [[3x3]] (orthonormal, det +1) placing the shape's own frame in the sensor frame,
/// and "pad" {"model": "hooke"|"quadratic"|"power", "thickness_m", law parameters}.
///   ellipsoid:    "A" [[3x3]] invertible, "R" (or "R_m") > 0    r^T A^T A r = R^2
///                 or "semi_axes_m" [3] > 0 (principal axes along the surface frame's)
///   sphere:       "radius_m" > 0
///   cylinder:     "radius_m" > 0, "axis" [3] non-zero (normalised)
///   plane:        "normal" [3] non-zero (normalised, outward), "offset_m" d: n.x = d
///   superquadric: "semi_axes_m" [3] > 0, "e1", "e2" in (0, 2)
/// Unknown keys are refused with the closest known one suggested. Throws InputError naming the
/// field (path + ".radius_m", ...) and the value.
Surface surfaceFromJson(const Json& spec, const std::string& path);
/// The SPEC of a surface (for reports and round trips); "pad" only for a soft surface.
Json surfaceToJson(const Surface& surface);

Pad padFromJson(const Json& pad, const std::string& path);
Json padToJson(const Pad& pad);

/// `ftsense contact`'s request: {"surface": SPEC, "min_force_N"?: F, "friction_coefficient"?: mu,
/// "wrenches": [[fx, fy, fz, mx, my, mz], ...]} (N, N·m, sensor frame, sensor origin).
ContactRequest contactRequestFromJson(const Json& request);
/// A contact: {"contact": true, "status": "ok", "reason", "point_m", "force_N", "normal",
/// "normal_torque_Nm", "normal_force_N", "tangential_force_N", "torsion_Nm", "friction_ratio",
/// "inside_friction_cone"? (given mu), "indentation_m", "residual", "iterations"}; none:
/// {"contact": false, "status", "reason", the force split as 0, "residual", "iterations"}.
Json contactResultToJson(const ContactResult& result);
/// {"results": [...]} in the order of the wrenches.
Json contactResultsToJson(const std::vector<ContactResult>& results);
/// The whole request, read, solved and written: contactResultsToJson(contact(contactRequestFromJson(j))).
Json contactRequest(const Json& request);

/// {"method", "matrix", "bias", "fit_rms_percent_fs", "diagnostics": {...}} (`ftsense calibrate`).
Json calibrationToJson(const Calibration& calibration);
/// {"method", "faces": [{"face", "rms_percent_fs": {"fx".."tz"}}], "overall_rms_percent_fs"}.
Json evaluationToJson(const Calibration& calibration, const Evaluation& evaluation);
/// An ATI calibration file's header, units, tool transform, rated loads and matrix.
Json atiCalibrationToJson(const AtiCalibration& calibration);
/// {"samples", "bias_samples", "bias_V", "columns", "wrenches", "over_range"}.
Json atiEvaluationToJson(const AtiEvaluation& evaluation);

}  // namespace bioaware::ftsense

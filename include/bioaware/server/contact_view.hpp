// The dashboard's Contact page (ch. 6): the latest wrench of the session's F/T sensor, the
// contact on its fingertip patch detected by ftsense::contact (6.14)-(6.16), with the
// truth and its error when the sensor is simulated.
#pragma once

#include <Eigen/Core>
#include <string>

#include "bioaware/core/json.hpp"
#include "bioaware/runtime/ft_stream.hpp"

namespace bioaware::server {

/// A sample older than this is shown as stale (the sensor stopped sending), s.
inline constexpr double kContactStale_s = 0.5;

/// The "contact" message at time t [s] for a wrench w (N, N m) `age_s` old (< 0: no sample
/// yet, `status` then says `no_data`) on `patch` above `min_force_N`: sphere (radius_mm,
/// centre_mm), force_N, status, contact, point_mm and normal when found, stale,
/// true_point_mm (null: unknown) and error_mm when `true_point` is given. Lengths mm, forces N.
Json contactJson(double t_s, const Eigen::Matrix<double, 6, 1>& w, double age_s, const ftsense::Surface& patch,
                 double min_force_N, const std::string& no_data, const Eigen::Vector3d* true_point);

/// contactJson of the stream's latest sample, with samples, source (sim | netft | dds), the
/// Net F/T's ft_sequence and sensor_status, and the source's own annotations.
Json contactJson(double t_s, const runtime::FtStream& stream);

}  // namespace bioaware::server

// FYD-2 model (thesis ch. 5): fabric characterization F = lambda delta^2 (5.1), the contact
// area model (5.3)-(5.11), and the device parameters of models/softness/fyd2.yaml (SI units).
#pragma once

#include <string>
#include <vector>

namespace bioaware::softness {

/// A monotone piecewise-linear table y(x) (x strictly increasing, y strictly increasing).
struct MonotoneTable {
  std::vector<double> x, y;
  double at(double x) const;       ///< linear interpolation, linear extrapolation at the ends
  double inverse(double y) const;  ///< x with at(x) = y, clamped to the table's x range
  double slope(double x) const;    ///< dy/dx of the segment holding x
};

/// Everything the FYD-2 simulator and controllers need, SI units.
struct Fyd2Model {
  MonotoneTable lambda;         ///< lambda [N/m^2] vs stretch angle theta_s [rad], (5.1)
  double plant_mismatch = 0.0;  ///< real lambda = (1 + mismatch) * characterization
  double finger_radius = 7e-3;  ///< R_f [m]
  double half_length = 20e-3;   ///< l [m]
  double area_correction = 1.0; ///< the device's real area / model area (5.5)
  // (5.2) motors, output side
  double inertia = 6e-3, damping = 0.05, stall_torque = 1.0, no_load_speed = 4.0;
  double pulley_radius = 10e-3, spring_K = 25000.0;
  double board_rate = 1000.0, position_kp = 90.0, position_kd = 1.2;
  int encoder_bits = 12;
  double stretch_min = 0.1745, stretch_max = 1.396, max_stretch_rate = 3.49;  // rad, rad/s
  // load cell
  double load_cell_range = 7.65, load_cell_noise = 0.01, load_cell_rate = 1000.0, silent_timeout = 0.05;
  double contact_force = 0.05;  ///< N: below it the load cell reads noise, no contact (shown indentation 0)
  // camera
  double frame_rate = 30.0, camera_latency = 0.1, frame_area = 1.6e-3, camera_noise = 3.0;  // frame area m^2
  int sim_width = 320, sim_height = 240;
  // finger
  double finger_speed = 0.03, finger_max_force = 4.5, finger_max_depth = 25e-3, hold = 0.2, pause = 0.3;
  // specimens (F = xi A^2), N/m^4
  double xi_specimen1 = 7.3e7, xi_specimen2 = 5.0e7;
  // control
  double thesis_rate = 100.0, improved_rate = 1000.0, sigma_ref = 1000.0;  // sigma in N/m
  double stiffness_P = 1.0, stiffness_I = 0.01, fa_P = 5.0, fa_I = 0.3;
  double stiffness_eval_min_depth = 3e-3, settle = 0.5, fa_force_lo = 0.5, fa_force_hi = 4.5;
  double improved_lead = 0.0175, improved_trim_gain = 1.0, improved_kappa_gain = 0.3;
};

/// Loads models/softness/fyd2.yaml-style files; every error names the field.
Fyd2Model loadFyd2Model(const std::string& path);
/// The default model shipped in models/softness/fyd2.yaml.
Fyd2Model defaultFyd2Model();

/// (5.3) delta = sqrt(F / lambda); 0 for F <= 0.
double indentationFromForce(double force_N, double lambda_N_per_m2);
/// (5.1) sigma = d F / d delta = rho delta with rho = 2 lambda.
double stiffnessAt(double lambda_N_per_m2, double delta_m);
/// (5.4) alpha = atan(delta / l).
double fabricAngle(double delta_m, double half_length_m);
/// phi of fig. 5.4 in closed form: the angle at O between the vertical and the tangent point
/// A of the line from the fabric's edge H to the sphere (0 at delta = 0, -> pi/2 when deep).
double contactAngle(double delta_m, double finger_radius_m, double half_length_m);
/// phi from the tangent half-angle formula (5.11) as corrected here:
/// phi = 2 atan((l - HA) / (2 R_f - delta)); the thesis prints -2 HA +- l in the numerator.
/// Singular at delta = 2 R_f (use contactAngle there).
double contactAngleTangentFormula(double delta_m, double finger_radius_m, double half_length_m);
/// The thesis's (5.11) exactly as printed, root "+": 2 atan((-2 HA + l) / (2 R_f - delta)).
double contactAngleAsPrinted(double delta_m, double finger_radius_m, double half_length_m);
/// (5.5) A_mo = pi (R_f sin phi)^2 [m^2].
double modelContactArea(double delta_m, double finger_radius_m, double half_length_m);

}  // namespace bioaware::softness

#pragma once
// Internal to the general solver: its input validated and flattened into scalar measurement rows.
//
// C_n^b(K, theta, psi) = C_n^b(0, theta, psi) * C_n^b(K, 0, 0) (yaw first, eq. 9), so the reading
// of axis a at position i is  r_ia * w(K, lat) + b_a  with the constant row
// r_ia = u_a(eta_i)^T C_n^b(0, theta_i, psi_i) and w(K, lat) = C_n^b(K, 0, 0) [0, wN, wU]^T
// = [-wN sin K, wN cos K, wU]: the Earth rate in the level frame that turns with the heading.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dsp/common/expected.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "dsp/northfinding/measurement.hpp"

namespace nf::dsp::detail {

// Largest |latitude| the solver accepts, given or estimated. At 89 deg the horizontal Earth rate is
// already 1/57 of the equator's (0.26 deg/h), so the heading sigma is 57 times worse; closer to
// the pole the meridians converge so fast that 1 km of position error turns "north" by more than
// half a degree, and a heading loses its meaning before the mathematics fails.
inline constexpr double kMaxLatitudeRad = deg_to_rad(89.0);

struct Row {
  Eigen::RowVector3d r = Eigen::RowVector3d::Zero();  // the reading is r * w(K, lat) + bias
  double value = 0.0;                                 // measured mean rate, rad/s (0 when only the geometry matters)
  double weight = 0.0;                                // 1 / sigma^2
  int bias = 0;                                       // index among the bias parameters
  double t_begin_s = 0.0, t_end_s = 0.0;              // the mean's time span (mid_time_s +- duration_s / 2)
  double t_mid_s = 0.0;                               // mid_time_s
};

struct Problem {
  std::vector<Row> rows;
  bool estimate_latitude = false;
  bool latitude_given = false;
  double latitude_rad = 0.0;                    // the known latitude, or (when given) the hemisphere hint
  std::array<int, 3> bias_of_axis{-1, -1, -1};  // bias index per axis_index(), -1 when unused
  int n_bias = 0;
  int positions_used = 0;
  // With estimate_drift each axis' bias drifts linearly: bias + drift * (t - t_ref[bias]), t the
  // mean's mid time and t_ref the axis' weighted mean time (so bias and drift decouple).
  bool estimate_drift = false;
  std::vector<double> t_ref;

  int n_params() const { return 1 + (estimate_latitude ? 1 : 0) + n_bias * (estimate_drift ? 2 : 1); }
  int bias_param(int bias) const { return 1 + (estimate_latitude ? 1 : 0) + bias; }
  int drift_param(int bias) const { return bias_param(n_bias) + bias; }
  double u(const Row& row) const {
    return estimate_drift ? row.t_mid_s - t_ref[static_cast<std::size_t>(row.bias)] : 0.0;
  }
  std::vector<std::string> parameter_names() const;
};

enum class RatesUse { Fit, GeometryOnly };

// Validates the options and positions (naming the field at fault) and builds the rows. With
// GeometryOnly the rate values are neither checked nor used (their presence still selects axes).
Expected<Problem> build_problem(const std::vector<PositionMeasurement>& positions, const SolverOptions& options,
                                RatesUse use);

// Refuses a latitude that is not finite, beyond +-90 deg, or beyond the +-89 deg limit.
std::optional<Error> check_latitude(double latitude_rad, const std::string& field);

}  // namespace nf::dsp::detail

#pragma once
// The installation calibration (docs/calibration.md): what one unit's firmware adds to every dial
// angle and takes out of every FOG rate, and its estimate from runs at known headings.
//
// The firmware counts the dial from the encoder's index mark. The heading is that of the case's
// reference mark, an unknown angle away (the boresight offset); the FOG's sensitive axis sits a
// little off g_y in the dial plane (which adds to that angle: the two are one dial offset here),
// a little out of it (toward g_z: the rate about b_z, the same at every dial angle of a run, is
// then part of the run's bias; it moves no heading and no run can observe it, so it has no term),
// and its scale factor is off by some ppm (it moves a two-position heading by about that many
// micro-radians times cot of the axis' angle to east-west).
//
// Estimate, from runs r at reference headings H_r (a turntable, a theodolite), positions j:
//   m_rj = (1 + k) * model_rate(g_y, H_r, lat_r, eta_rj + offset, pitch_rj, roll_rj) + b_r + noise
// with eta and m taken back to the raw frame (the calibration each run applied removed first),
// by weighted least squares over offset, k and one bias per run (the FOG's turn-on bias differs
// from run to run). The model is linear in (1 + k) and the biases for a given offset, so the
// offset is searched over the whole circle first (no start value needed, whatever the mounting)
// and refined; the covariance is that of the full linearized model, scaled up by chi2/dof when
// the scatter exceeds the stated sigmas (drift the dwell's sigma does not count).

#include <string>
#include <string_view>
#include <vector>

#include "dsp/common/calibration_limits.hpp"
#include "dsp/common/expected.hpp"
#include "dsp/northfinding/measurement.hpp"

namespace nf::dsp {

struct InstallationCalibration {
  std::string id = "NONE";        // what the firmware reports it uses: 1..16 of [A-Za-z0-9._-]
  double index_offset_rad = 0.0;  // dial angle of the index mark from the reference, [0, 2 pi)
  double scale_factor_ppm = 0.0;  // the FOG reads (1 + ppm * 1e-6) times the true rate
  // Their 1-sigma (0: unknown or exact): a bias of every heading of this unit, which the
  // firmware adds to each heading's sigma.
  double sigma_index_offset_rad = 0.0;
  double sigma_scale_factor_ppm = 0.0;
};

// The rate the FOG's reading stands for.
inline double corrected_rate(const InstallationCalibration& c, double reading_radps) {
  return reading_radps / (1.0 + c.scale_factor_ppm * 1e-6);
}

struct CalibrationRun {
  double reference_heading_rad = 0.0;
  double latitude_rad = 0.0;
  std::vector<PositionMeasurement> positions;  // as the firmware reported them (g_y rates with sigmas)
  InstallationCalibration applied;             // what the firmware applied during the run
};

struct CalibrationEstimate {
  InstallationCalibration calibration;  // id left as "NONE": the caller names it
  double sigma_index_offset_rad = 0.0;
  double sigma_scale_factor_ppm = 0.0;
  double correlation = 0.0;        // of offset and scale factor
  std::vector<double> bias_radps;  // per run
  double residual_rms_radps = 0.0;
  double chi2 = 0.0;
  int dof = 0;
  double sigma_scale = 1.0;  // the factor the sigmas were scaled by: max(1, sqrt(chi2 / dof))
  int runs = 0;
  int positions = 0;
};

// Refuses (field and reason) fewer than 2 runs, a run without positions, a position without a g_y
// rate and its sigma, non-finite numbers, too few positions for the parameters (runs + 2), and a
// geometry that does not observe the scale factor.
Expected<CalibrationEstimate> estimate_installation_calibration(const std::vector<CalibrationRun>& runs);

}  // namespace nf::dsp

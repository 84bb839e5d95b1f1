#pragma once
// The paper's closed-form solutions, as written, for reference and regression. They assume what
// the paper assumes (exact 180 or 90 deg steps, a level base or pitch along the axis only) and are
// the baseline the general solver is compared against.
//
// Mapping to DESIGN.md conventions: at dial eta on a level base, g_y reads wN*cos(K - eta) + bias.
// The paper's eq. (1) reads wN*cos(k) with k the azimuth of the sensitive axis, so k = K - eta_1.
// Each function documents its own mapping; all return the body heading K in [0, 2*pi).

#include <optional>
#include <vector>

#include "dsp/common/expected.hpp"
#include "dsp/northfinding/measurement.hpp"

namespace nf::dsp::paper {

// Eq. (2): two positions eta_1 and eta_1 + 180 deg, level. arccos gives |K - eta_1|; the sign comes
// from the coarse heading (the paper's coarse step). w1, w2 in rad/s.
double two_position_eq2(double w1, double w2, double latitude_rad, double dial1_rad, double coarse_heading_rad);

// Eqs. (13)-(15): as eq. (2) with the sensitive axis at position 1 raised by `pitch_rad` above the
// horizontal (the "pitch along the sensitive axis"; for dial 0 it is the base pitch, in general
// sensitive_axis_elevation()), cross tilt ignored as in the paper, compensating the Up-rate term
// 2*wU*sin(pitch).
double two_position_tilted_eq15(double w1, double w2, double latitude_rad, double pitch_rad, double dial1_rad,
                                double coarse_heading_rad);

// Elevation of the sensitive axis g_y above the horizontal at dial `dial_rad` on a base with this
// pitch and roll: asin(cos(eta) sin(theta) + sin(eta) sin(psi) cos(theta)); the pitch at dial 0.
double sensitive_axis_elevation(double dial_rad, double pitch_rad, double roll_rad);

// Eq. (8): four positions eta_1 + 0, 90, 180, 270 deg (counter-clockwise), level; no latitude.
double four_position_eq8(double w1, double w2, double w3, double w4, double dial1_rad);

// The paper's method for a measured set: eq. (2) or (15) for two positions, eq. (8) for four,
// on the g_y means, taking dial 1 from the first position. Refuses other position counts, a
// missing g_y mean, non-finite numbers, an unusable latitude (two positions) and a missing coarse
// heading (two positions). `tilt_compensated` selects eq. (15) over eq. (2), with the elevation
// of g_y computed from the first position's dial, pitch and roll; the paper gives no tilted form
// of eq. (8), so four positions ignore it.
//
// Eq. (15) is exact only when the tilt lies in the vertical plane of the sensitive axis (the
// paper's derivation: roll = 0, axis along b_y; here: dial 0/180 for any pitch and roll, or a tilt
// along or across the axis). Elsewhere the axis turns in the tilted table plane, and its horizontal
// azimuth is not K - eta_1 but K - eta_1 + delta with
//   delta = atan2(-sin(eta) cos(roll), cos(eta) cos(pitch) - sin(eta) sin(roll) sin(pitch)) + eta
//         ~ -sin(2 eta) (pitch^2 - roll^2) / 4 - sin(eta)^2 pitch roll,
// which eq. (15) returns as a heading error (independent of heading, latitude and noise): +266.6
// arcsec at dials 45/225 with pitch 4 and roll -3 deg, the paper's coarse-step geometry. The
// general solver models this and has no such error.
Expected<double> paper_heading(const std::vector<PositionMeasurement>& positions, double latitude_rad,
                               std::optional<double> coarse_heading_rad, bool tilt_compensated);

}  // namespace nf::dsp::paper

#pragma once
// Preprocessing of a sample log into position measurements: find the dwells (the dial at rest),
// discard the settling interval after each turn, and reduce each dwell to robust means.

#include <cstddef>
#include <optional>
#include <vector>

#include "dsp/common/expected.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/measurement.hpp"
#include "dsp/northfinding/sample_log.hpp"

namespace nf::dsp {

struct DwellOptions {
  double settle_s = 2.0;                          // discarded after the dial comes to rest
  double dial_tolerance_rad = deg_to_rad(0.002);  // dial movement that still counts as at rest
  double min_dwell_s = 5.0;                       // shorter rests (after settling) are not dwells
  double outlier_k = 5.0;  // samples beyond k robust sigmas (1.4826 * MAD) of the median are rejected
};

struct DwellSpan {
  std::size_t begin = 0;  // first sample used (settling already excluded)
  std::size_t end = 0;    // one past the last sample used
  double dial_rad = 0.0;  // mean measured dial angle over the span
};

struct RobustMean {
  double mean = 0.0;           // mean of the samples kept
  double sigma_of_mean = 0.0;  // sample standard deviation of those kept / sqrt(kept)
  std::size_t kept = 0;
  std::size_t rejected = 0;
};

// Median/MAD outlier rejection, then the mean of what is left. Refuses an empty input, a
// non-finite sample ("samples[i]") and outlier_k <= 0. When more than half the samples equal the
// median (MAD = 0, e.g. a quantized gyro), the robust sigma falls back to 1.2533 * the mean absolute
// deviation from the median; all-equal samples are all kept. With one sample kept, sigma_of_mean is 0.
Expected<RobustMean> robust_mean(const double* x, std::size_t n, double outlier_k);

// Refuses a log whose arrays differ in length, that has no sample or no gyro axis, holds a
// non-finite number (field "t_s[12]", "dial_rad[12]", "pitch_rad[12]", "roll_rad[12]",
// "rate_radps.y[12]") or a time that does not increase ("t_s[12]").
std::optional<Error> check_sample_log(const SampleLog& log);

// Refuses settle_s < 0, dial_tolerance_rad <= 0, min_dwell_s < 0, outlier_k <= 0 (or non-finite).
std::optional<Error> check_dwell_options(const DwellOptions& options);

// The dwells of a log, in time order. Turn samples and settling samples belong to no dwell.
// A rest is a maximal run of samples whose dial stays within a range of dial_tolerance_rad (and,
// when the log numbers its positions, whose position number stays the same); after dropping its
// first settle_s seconds (none when the rest before it was at the same dial and only the position
// number changed) it is a dwell when it still lasts min_dwell_s. Durations are
// sample counts times the mean sample interval. Expects a log that check_sample_log accepts (it
// returns no dwell for arrays of different lengths).
std::vector<DwellSpan> segment_dwells(const SampleLog& log, const DwellOptions& options);

// One dwell reduced to a PositionMeasurement (robust mean rate per axis present, with its sigma
// when at least two samples are kept; mean dial, pitch and roll; duration = samples times the mean
// sample interval; mid time = the time centroid). The sigma assumes white noise over the dwell.
// Refuses a span outside the log and non-finite samples in it.
Expected<PositionMeasurement> summarize_dwell(const SampleLog& log, const DwellSpan& span, const DwellOptions& options);

// segment_dwells + summarize_dwell over a whole log; refuses a log with no dwell.
Expected<std::vector<PositionMeasurement>> reduce_log(const SampleLog& log, const DwellOptions& options);

}  // namespace nf::dsp

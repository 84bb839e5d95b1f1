#pragma once
// Preprocessing of a sample log into position measurements: find the dwells (the dial at rest),
// discard the settling interval after each turn, and reduce each dwell to robust means.

#include <cstddef>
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

// Median/MAD outlier rejection, then the mean of what is left. Refuses an empty input.
Expected<RobustMean> robust_mean(const double* x, std::size_t n, double outlier_k);

// The dwells of a log, in time order. Turn samples and settling samples belong to no dwell.
std::vector<DwellSpan> segment_dwells(const SampleLog& log, const DwellOptions& options);

// One dwell reduced to a PositionMeasurement (robust mean rate per axis present, with its sigma;
// mean dial, pitch and roll; duration; mid time).
Expected<PositionMeasurement> summarize_dwell(const SampleLog& log, const DwellSpan& span,
                                              const DwellOptions& options);

// segment_dwells + summarize_dwell over a whole log; refuses a log with no dwell.
Expected<std::vector<PositionMeasurement>> reduce_log(const SampleLog& log, const DwellOptions& options);

}  // namespace nf::dsp

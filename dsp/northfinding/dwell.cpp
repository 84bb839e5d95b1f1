// Dwell segmentation and reduction of a sample log (see dwell.hpp).
#include "dsp/northfinding/dwell.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dsp/northfinding/detail/finite_check.hpp"
#include "dsp/northfinding/detail/text.hpp"

namespace nf::dsp {
namespace {

bool consistent_lengths(const SampleLog& log) {
  const std::size_t n = log.size();
  if (log.dial_rad.size() != n || log.pitch_rad.size() != n || log.roll_rad.size() != n) return false;
  if (!log.position.empty() && log.position.size() != n) return false;
  return std::all_of(log.rate_radps.begin(), log.rate_radps.end(),
                     [n](const std::vector<double>& r) { return r.empty() || r.size() == n; });
}

// Gyro time of samples [begin, end): their count times the mean sample interval.
double span_duration(const std::vector<double>& t, std::size_t begin, std::size_t end) {
  const std::size_t n = end - begin;
  if (n < 2) return 0.0;
  return (t[end - 1] - t[begin]) * static_cast<double>(n) / static_cast<double>(n - 1);
}

double mean_of(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += v[i];
  return sum / static_cast<double>(end - begin);
}

// Mean dial angle, taken as offsets from the first sample so that a rest at the 0/360 deg seam of
// a wrapped encoder averages correctly; the result stays in the log's own angle range.
double mean_dial(const std::vector<double>& dial, std::size_t begin, std::size_t end) {
  const double ref = dial[begin];
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += wrap_pi(dial[i] - ref);
  return ref + sum / static_cast<double>(end - begin);
}

struct RestEnd {
  std::size_t end = 0;      // one past the last sample of the rest
  bool next_moved = false;  // the rest ended because the dial moved (not at a new position number)
};

// End of the rest that starts at `begin`: the dial stays within a range of `tolerance` and, when
// the log numbers its positions, the position number stays the same.
RestEnd rest_end(const SampleLog& log, std::size_t begin, double tolerance) {
  const std::vector<double>& dial = log.dial_rad;
  const bool numbered = !log.position.empty();
  double lo = 0.0, hi = 0.0;
  std::size_t j = begin + 1;
  for (; j < dial.size(); ++j) {
    const double d = wrap_pi(dial[j] - dial[begin]);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    if (hi - lo > tolerance) return {j, true};
    if (numbered && log.position[j] != log.position[begin]) return {j, false};
  }
  return {j, true};
}

PositionMeasurement summarize_span(const SampleLog& log, const DwellSpan& span, double outlier_k) {
  PositionMeasurement m;
  for (GyroAxis a : kAllGyroAxes) {
    if (!log.has(a)) continue;
    const std::vector<double>& rate = log.rate_radps[axis_index(a)];
    // Inputs were checked finite and outlier_k positive, so robust_mean cannot refuse here.
    const RobustMean rm = *robust_mean(rate.data() + span.begin, span.end - span.begin, outlier_k);
    m.rate_radps[axis_index(a)] = rm.mean;
    if (rm.kept >= 2 && rm.sigma_of_mean > 0.0) m.sigma_radps[axis_index(a)] = rm.sigma_of_mean;
  }
  m.dial_rad = mean_dial(log.dial_rad, span.begin, span.end);
  m.pitch_rad = mean_of(log.pitch_rad, span.begin, span.end);
  m.roll_rad = mean_of(log.roll_rad, span.begin, span.end);
  m.duration_s = span_duration(log.t_s, span.begin, span.end);
  m.mid_time_s = mean_of(log.t_s, span.begin, span.end);
  return m;
}

}  // namespace

std::vector<DwellSpan> segment_dwells(const SampleLog& log, const DwellOptions& options) {
  std::vector<DwellSpan> dwells;
  if (!consistent_lengths(log)) return dwells;
  const std::vector<double>& t = log.t_s;
  // A rest that follows another at the same dial (only the position number changed) has nothing to
  // settle: the dial never moved.
  bool after_move = true;
  for (std::size_t begin = 0; begin < log.size();) {
    const RestEnd rest = rest_end(log, begin, options.dial_tolerance_rad);
    const std::size_t end = rest.end;
    const double settle_s = after_move ? options.settle_s : 0.0;
    const auto settled =
        static_cast<std::size_t>(std::lower_bound(t.begin() + static_cast<std::ptrdiff_t>(begin),
                                                  t.begin() + static_cast<std::ptrdiff_t>(end), t[begin] + settle_s) -
                                 t.begin());
    if (settled < end && span_duration(t, settled, end) >= options.min_dwell_s)
      dwells.push_back({settled, end, mean_dial(log.dial_rad, settled, end)});
    after_move = rest.next_moved;
    begin = end;
  }
  return dwells;
}

Expected<PositionMeasurement> summarize_dwell(const SampleLog& log, const DwellSpan& span,
                                              const DwellOptions& options) {
  if (auto e = check_dwell_options(options)) return *e;
  if (!consistent_lengths(log)) return make_error("log", "arrays of different lengths");
  if (!(span.begin < span.end && span.end <= log.size()))
    return make_error("span", "[" + std::to_string(span.begin) + ", " + std::to_string(span.end) +
                                  ") is not a non-empty range inside the log of " + std::to_string(log.size()) +
                                  " samples");
  bool any_axis = false;
  for (GyroAxis a : kAllGyroAxes) any_axis = any_axis || log.has(a);
  if (!any_axis) return make_error("rate_radps", "the log has no gyro axis");
  const auto check = [&](const std::string& name, const std::vector<double>& v) {
    return detail::check_finite(name, v, span.begin, span.end);
  };
  for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>&>{"t_s", log.t_s},
                                {"dial_rad", log.dial_rad},
                                {"pitch_rad", log.pitch_rad},
                                {"roll_rad", log.roll_rad}})
    if (auto e = check(name, v)) return *e;
  for (GyroAxis a : kAllGyroAxes)
    if (log.has(a))
      if (auto e = check(std::string("rate_radps.") + axis_name(a), log.rate_radps[axis_index(a)])) return *e;
  return summarize_span(log, span, options.outlier_k);
}

Expected<std::vector<PositionMeasurement>> reduce_log(const SampleLog& log, const DwellOptions& options) {
  if (auto e = check_dwell_options(options)) return *e;
  if (auto e = check_sample_log(log)) return *e;
  const std::vector<DwellSpan> spans = segment_dwells(log, options);
  if (spans.empty())
    return make_error("dial_rad", "no dwell: the dial never rested for settle_s + min_dwell_s (" +
                                      detail::number(options.settle_s + options.min_dwell_s) + " s)");
  std::vector<PositionMeasurement> out;
  out.reserve(spans.size());
  for (const DwellSpan& span : spans) out.push_back(summarize_span(log, span, options.outlier_k));
  return out;
}

}  // namespace nf::dsp

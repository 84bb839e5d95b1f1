// Validation of a sample log and of the dwell options (see dwell.hpp).
#include <cmath>
#include <string>

#include "dsp/northfinding/detail/finite_check.hpp"
#include "dsp/northfinding/detail/text.hpp"
#include "dsp/northfinding/dwell.hpp"

namespace nf::dsp {
namespace {

std::string indexed(const std::string& name, std::size_t i) { return name + "[" + std::to_string(i) + "]"; }

std::optional<Error> check_values(const std::string& name, const std::vector<double>& v) {
  return detail::check_finite(name, v, 0, v.size());
}

template <class T>
std::optional<Error> check_length(const std::string& name, const std::vector<T>& v, std::size_t n) {
  if (v.size() == n) return std::nullopt;
  return make_error(name, "has " + std::to_string(v.size()) + " samples but t_s has " + std::to_string(n));
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

std::optional<Error> check_sample_log(const SampleLog& log) {
  const std::size_t n = log.size();
  if (n == 0) return make_error("t_s", "the log has no samples");
  bool any_axis = false;
  for (GyroAxis a : kAllGyroAxes) {
    const std::vector<double>& rate = log.rate_radps[axis_index(a)];
    if (rate.empty()) continue;
    any_axis = true;
    if (auto e = check_length(std::string("rate_radps.") + axis_name(a), rate, n)) return e;
  }
  if (!any_axis) return make_error("rate_radps", "the log has no gyro axis");
  if (auto e = check_length("dial_rad", log.dial_rad, n)) return e;
  if (auto e = check_length("pitch_rad", log.pitch_rad, n)) return e;
  if (auto e = check_length("roll_rad", log.roll_rad, n)) return e;
  if (!log.position.empty())
    if (auto e = check_length("position", log.position, n)) return e;

  if (auto e = check_values("t_s", log.t_s)) return e;
  for (std::size_t i = 1; i < n; ++i)
    if (!(log.t_s[i] > log.t_s[i - 1]))
      return make_error(indexed("t_s", i), "time does not increase (" + detail::number(log.t_s[i]) + " s after " +
                                               detail::number(log.t_s[i - 1]) + " s)");
  if (auto e = check_values("dial_rad", log.dial_rad)) return e;
  if (auto e = check_values("pitch_rad", log.pitch_rad)) return e;
  if (auto e = check_values("roll_rad", log.roll_rad)) return e;
  for (GyroAxis a : kAllGyroAxes)
    if (auto e = check_values(std::string("rate_radps.") + axis_name(a), log.rate_radps[axis_index(a)])) return e;
  return std::nullopt;
}

std::optional<Error> check_dwell_options(const DwellOptions& o) {
  if (!non_negative(o.settle_s)) return make_error("settle_s", "must be zero or positive");
  if (!positive(o.dial_tolerance_rad)) return make_error("dial_tolerance_rad", "must be positive");
  if (!non_negative(o.min_dwell_s)) return make_error("min_dwell_s", "must be zero or positive");
  if (!positive(o.outlier_k)) return make_error("outlier_k", "must be positive");
  return std::nullopt;
}

}  // namespace nf::dsp

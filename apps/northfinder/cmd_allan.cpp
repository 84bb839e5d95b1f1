// northfinder allan: overlapping Allan deviation of a rate log, ARW and bias instability.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/northfinder/commands.hpp"
#include "apps/northfinder/csv_log.hpp"
#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/plot.hpp"
#include "apps/northfinder/report.hpp"
#include "dsp/northfinding/allan.hpp"
#include "dsp/northfinding/dwell.hpp"

namespace nf::app {
namespace {

struct AllanFlags {
  std::string input;
  std::string column = "gy_dph";
  std::optional<double> rate_hz;
  int points_per_decade = 10;
  std::string plot_path;
  bool json = false;
};

// The sample interval: from --rate-hz, else from t_s (which must be evenly spaced, within 1 %).
double sample_interval(const AllanFlags& f, const RateColumn& data) {
  if (f.rate_hz) {
    if (!(*f.rate_hz > 0.0)) throw InputError("", 0, "--rate-hz", "expected a rate > 0 Hz");
    return 1.0 / *f.rate_hz;
  }
  if (data.t_s.size() < 2) throw InputError(f.input, 0, "t_s", "missing column (or give --rate-hz)");
  const double tau0 = (data.t_s.back() - data.t_s.front()) / static_cast<double>(data.t_s.size() - 1);
  for (std::size_t i = 1; i < data.t_s.size(); ++i) {
    const double dt = data.t_s[i] - data.t_s[i - 1];
    if (std::abs(dt - tau0) > 0.01 * tau0)
      throw InputError(f.input, 0, "t_s",
                       fmt::format("samples are not evenly spaced (row {} is {:g} s after the previous, the mean "
                                   "interval is {:g} s); the Allan deviation needs a gap-free record",
                                   i + 1, dt, tau0));
  }
  return tau0;
}

// A log that turns (a north-finding run's --log) is not a static record: when its dial_deg moves,
// analyse the longest dwell (settling excluded) and say so, rather than mix turn rates into the curve.
RateColumn static_part(const AllanFlags& f, RateColumn data) {
  if (data.dial_rad.empty() || data.t_s.empty()) return data;
  const auto [lo, hi] = std::minmax_element(data.dial_rad.begin(), data.dial_rad.end());
  const dsp::DwellOptions options;
  if (*hi - *lo <= options.dial_tolerance_rad) return data;
  dsp::SampleLog log;
  log.t_s = data.t_s;
  log.dial_rad = data.dial_rad;
  log.pitch_rad.assign(data.t_s.size(), 0.0);  // segmentation looks at the dial only
  log.roll_rad.assign(data.t_s.size(), 0.0);
  log.rate_radps[dsp::axis_index(dsp::GyroAxis::Y)] = data.value;
  const std::vector<dsp::DwellSpan> dwells = dsp::segment_dwells(log, options);
  if (dwells.empty())
    throw InputError(f.input, 0, "dial_deg",
                     "the dial never rests long enough for an Allan deviation "
                     "(expected a static record or a run with dwells)");
  const dsp::DwellSpan longest = *std::max_element(
      dwells.begin(), dwells.end(), [](const auto& a, const auto& b) { return a.end - a.begin < b.end - b.begin; });
  std::cerr << fmt::format(
      "northfinder: {} turns (dial_deg moves); using its longest dwell, t_s {:.3f}..{:.3f} s "
      "({} samples at dial {:.4f} deg, settling excluded)\n",
      f.input, data.t_s[longest.begin], data.t_s[longest.end - 1], longest.end - longest.begin,
      dsp::rad_to_deg(longest.dial_rad));
  const auto b = static_cast<std::ptrdiff_t>(longest.begin), e = static_cast<std::ptrdiff_t>(longest.end);
  RateColumn out;
  out.t_s.assign(data.t_s.begin() + b, data.t_s.begin() + e);
  out.value.assign(data.value.begin() + b, data.value.begin() + e);
  out.dial_rad.assign(data.dial_rad.begin() + b, data.dial_rad.begin() + e);
  return out;
}

void run(const AllanFlags& f) {
  const RateColumn data = static_part(f, read_rate_column(f.input, f.column));
  const double tau0 = sample_interval(f, data);
  auto curve = dsp::overlapping_allan_deviation(data.value, tau0, f.points_per_decade);
  if (!curve) throw InputError(f.input, 0, f.column, curve.error().message);
  auto figures = dsp::read_noise_figures(*curve);
  if (!figures) throw InputError(f.input, 0, f.column, figures.error().message);
  if (f.json)
    std::cout << allan_json(*curve, *figures).dump(2) << "\n";
  else
    std::cout << fmt::format("northfinder allan: {} column {}, {} samples at {:g} Hz\n", f.input, f.column,
                             data.value.size(), 1.0 / tau0)
              << allan_text(*curve, *figures);
  if (!f.plot_path.empty()) {
    PlotSeries adev{"overlapping Allan deviation", {}, {}, {}, ""};
    for (const dsp::AllanPoint& p : *curve) {
      adev.x.push_back(p.tau_s);
      adev.y.push_back(p.adev);
      adev.y_error.push_back(p.adev_error);
    }
    // The ARW line (slope -1/2) and the bias-instability floor, as read off the curve.
    PlotSeries arw{fmt::format("ARW {:.3g} deg/sqrt(h)", figures->arw / 60.0), {}, {}, {}, "lines dashtype 2"};
    PlotSeries floor{
        fmt::format("0.664 x BI = {:.3g} deg/h", 0.664 * figures->bias_instability), {}, {}, {}, "lines dashtype 3"};
    for (const dsp::AllanPoint& p : *curve) {
      arw.x.push_back(p.tau_s);
      arw.y.push_back(figures->arw / std::sqrt(p.tau_s));
      floor.x.push_back(p.tau_s);
      floor.y.push_back(0.664 * figures->bias_instability);
    }
    PlotSpec spec{"Allan deviation of " + f.input + " (" + f.column + ")",
                  "tau (s)",
                  "Allan deviation (deg/h)",
                  true,
                  true,
                  {adev, arw, floor}};
    write_png(spec, f.plot_path);
    std::cerr << "northfinder: wrote " << f.plot_path << "\n";
  }
}

}  // namespace

void add_allan_command(CLI::App& app) {
  auto flags = std::make_shared<AllanFlags>();
  CLI::App* cmd =
      app.add_subcommand("allan", "Allan deviation of a rate log (CSV with t_s and a rate column in deg/h)");
  cmd->add_option("--input", flags->input, "FILE.csv")->required();
  cmd->add_option("--column", flags->column, "rate column, deg/h")->capture_default_str();
  cmd->add_option("--rate-hz", flags->rate_hz, "sample rate when the file has no t_s column");
  cmd->add_option("--points-per-decade", flags->points_per_decade, "tau values per decade")->capture_default_str();
  cmd->add_option("--plot", flags->plot_path, "write a PNG plot (gnuplot)");
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->callback([flags] { run(*flags); });
}

}  // namespace nf::app

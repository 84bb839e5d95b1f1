#include "apps/northfinder/plot.hpp"

#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>

namespace nf::app {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string gnuplot_script(const PlotSpec& spec, const std::string& png_path) {
  std::string s = "set terminal pngcairo size 900,600 enhanced font \"sans,11\"\n";
  s += "set output " + quoted(png_path) + "\n";
  s += "set title " + quoted(spec.title) + "\n";
  s += "set xlabel " + quoted(spec.x_label) + "\nset ylabel " + quoted(spec.y_label) + "\n";
  s += "set grid xtics ytics mxtics mytics\nset key top right\n";
  if (spec.log_x) s += "set logscale x\n";
  if (spec.log_y) s += "set logscale y\n";
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& p = spec.series[i];
    s += fmt::format("$d{} << EOD\n", i);
    for (std::size_t k = 0; k < p.x.size(); ++k) {
      s += fmt::format("{:.10g} {:.10g}", p.x[k], p.y[k]);
      if (!p.y_error.empty()) s += fmt::format(" {:.10g}", p.y_error[k]);
      s += "\n";
    }
    s += "EOD\n";
  }
  s += "plot ";
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& p = spec.series[i];
    if (i) s += ", \\\n     ";
    if (!p.y_error.empty())
      s += fmt::format("$d{} using 1:2:3 with yerrorlines title {}", i, quoted(p.title));
    else
      s += fmt::format("$d{} using 1:2 with {} title {}", i, p.style, quoted(p.title));
  }
  return s + "\n";
}

void write_png(const PlotSpec& spec, const std::string& png_path) {
  FILE* pipe = popen("gnuplot 2>&1", "w");
  if (!pipe) throw std::runtime_error("cannot start gnuplot (install gnuplot-nox: scripts/bootstrap)");
  const std::string script = gnuplot_script(spec, png_path);
  const bool written = std::fwrite(script.data(), 1, script.size(), pipe) == script.size();
  const int status = pclose(pipe);
  if (!written || status != 0)
    throw std::runtime_error(fmt::format("gnuplot failed writing {} (exit status {})", png_path, status));
}

}  // namespace nf::app

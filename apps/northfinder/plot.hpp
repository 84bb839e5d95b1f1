#pragma once
// PNG plots through gnuplot (Debian's gnuplot-nox): the data travel inline in the script, so
// nothing but the PNG is left behind.

#include <string>
#include <vector>

namespace nf::app {

struct PlotSeries {
  std::string title;
  std::vector<double> x, y;
  std::vector<double> y_error;  // error bars when not empty
  std::string style = "linespoints";
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_x = true, log_y = true;
  std::vector<PlotSeries> series;
};

// The gnuplot script for `spec` writing to `png_path`.
std::string gnuplot_script(const PlotSpec& spec, const std::string& png_path);

// Runs gnuplot; throws std::runtime_error when it is missing or fails.
void write_png(const PlotSpec& spec, const std::string& png_path);

}  // namespace nf::app

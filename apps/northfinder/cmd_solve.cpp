// northfinder solve: offline solution of recorded data (position summaries or a sample log).

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>

#include <fmt/format.h>

#include "apps/northfinder/commands.hpp"
#include "apps/northfinder/csv_log.hpp"
#include "apps/northfinder/gyro_spec_file.hpp"
#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/report.hpp"
#include "apps/northfinder/simulated_run.hpp"
#include "apps/northfinder/summary_file.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/dwell.hpp"
#include "dsp/northfinding/general_solver.hpp"

namespace nf::app {
namespace {

struct SolveFlags {
  std::string input;
  std::optional<double> latitude_deg;
  bool estimate_latitude = false;
  std::optional<double> coarse_heading_deg;
  std::string gyro = "f120h-m";
  std::optional<double> arw_dprh;
  double settle_s = 2.0;
  bool json = false;
};

bool looks_like_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the file");
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '{';
  return false;
}

// A solver refusal names its field the solver's way ("positions[2].pitch", "positions[1].rate.y");
// name it the file's way, with its line, for a position-summary input.
[[noreturn]] void fail_on_summary(const JsonFile& file, const dsp::Error& e) {
  static const std::regex position_field(R"(positions\[(\d+)\]\.(\w+)(?:\.([xyz]))?)");
  std::smatch m;
  if (std::regex_match(e.field, m, position_field)) {
    std::string key = m[2].str();
    if (key == "dial" || key == "pitch" || key == "roll") key += "_deg";
    if (key == "rate" || key == "sigma") key += "_dph";
    std::string pointer = "/positions/" + m[1].str() + "/" + key;
    if (m[3].matched) pointer += "/" + m[3].str();
    file.fail(pointer, e.message);
  }
  if (e.field == "latitude") file.fail("/latitude_deg", e.message);
  throw InputError(file.name(), 0, e.field, e.message);
}

void run(const SolveFlags& f) {
  if (f.input.empty()) throw InputError("", 0, "--input", "required");
  dsp::SolverOptions options;
  std::vector<dsp::PositionMeasurement> positions;
  std::optional<JsonFile> json_file;
  std::string assumption;

  if (looks_like_json(f.input)) {
    json_file = JsonFile::load(f.input);
    PositionSummary summary = read_position_summary(*json_file);
    positions = std::move(summary.positions);
    options.latitude_rad = summary.latitude_rad;
    options.coarse_heading_rad = summary.coarse_heading_rad;
    // Means without their own sigma get the gyro's white noise over their duration.
    const double arw_dprh = f.arw_dprh ? *f.arw_dprh : resolve_gyro(f.gyro).arw_dprh;
    if (!(arw_dprh > 0.0)) throw InputError("", 0, "--arw-dprh", "expected an ARW > 0 deg/sqrt(h)");
    options.default_arw_radprs = dsp::arw_dprh_to_radprs(arw_dprh);
    assumption = fmt::format("means without sigma_dph weighted by ARW {:g} deg/sqrt(h) ({})", arw_dprh,
                             f.arw_dprh ? "--arw-dprh" : "gyro " + f.gyro);
  } else {
    const CsvLog csv = read_csv_log(f.input);
    for (const std::string& c : csv.ignored_columns)
      std::cerr << "northfinder: " << f.input << ": column '" << c << "' ignored\n";
    dsp::DwellOptions dwell;
    dwell.settle_s = f.settle_s;
    auto reduced = dsp::reduce_log(csv.log, dwell);
    if (!reduced) {
      // The preprocessing names a sample as "column[index]": give the file line of that sample.
      // ("t_s[12]", "pitch_rad[12]", "rate_radps.y[12]"): give the file line and the CSV column.
      static const std::regex sample_field(R"(([\w.]+)\[(\d+)\])");
      std::smatch m;
      const dsp::Error& e = reduced.error();
      if (std::regex_match(e.field, m, sample_field)) {
        const std::size_t index = std::stoul(m[2].str());
        const int line = index < csv.lines.size() ? csv.lines[index] : 0;
        std::string column = m[1].str();
        if (column.rfind("rate_radps.", 0) == 0)
          column = "g" + column.substr(11) + "_dph";
        else if (column.size() > 4 && column.compare(column.size() - 4, 4, "_rad") == 0)
          column = column.substr(0, column.size() - 4) + "_deg";
        throw InputError(f.input, line, column, e.message);
      }
      throw InputError(f.input, 0, e.field, e.message);
    }
    positions = std::move(*reduced);
    assumption = "means weighted by their own sample scatter";
  }
  if (f.latitude_deg) {
    if (!(std::abs(*f.latitude_deg) <= 90.0))
      throw InputError("", 0, "--latitude-deg",
                       fmt::format("{} deg is not a latitude (expected -90..90)", *f.latitude_deg));
    options.latitude_rad = dsp::deg_to_rad(*f.latitude_deg);
  }
  if (f.coarse_heading_deg) options.coarse_heading_rad = dsp::deg_to_rad(*f.coarse_heading_deg);
  options.estimate_latitude = f.estimate_latitude;

  auto solution = dsp::solve_heading(positions, options);
  if (!solution) {
    if (json_file) fail_on_summary(*json_file, solution.error());
    throw InputError(f.input, 0, solution.error().field, solution.error().message);
  }
  if (f.json) {
    nlohmann::json j = solution_json(*solution);
    j["input"] = f.input;
    j["positions"] = positions_json(positions);
    j["weighting"] = assumption;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "northfinder solve: " << f.input << " (" << positions.size() << " positions; " << assumption << ")\n"
              << positions_text(positions) << solution_text(*solution);
  }
}

}  // namespace

void add_solve_command(CLI::App& app) {
  auto flags = std::make_shared<SolveFlags>();
  CLI::App* cmd = app.add_subcommand("solve", "solve recorded data: position-summary JSON or sample-level CSV");
  cmd->add_option("--input", flags->input, "FILE.json (position summaries) or FILE.csv (sample log)")->required();
  cmd->add_option("--latitude-deg", flags->latitude_deg, "site latitude (overrides the file's)")
      ->check(CLI::Range(-90.0, 90.0));  // checked before the file is read
  cmd->add_flag("--estimate-latitude", flags->estimate_latitude, "solve for the latitude too");
  cmd->add_option("--coarse-heading-deg", flags->coarse_heading_deg,
                  "coarse heading, resolves the two-position ambiguity (overrides the file's)");
  cmd->add_option("--gyro", flags->gyro, "gyro whose ARW weights means without sigma (preset or FILE.json)")
      ->capture_default_str();
  cmd->add_option("--arw-dprh", flags->arw_dprh, "ARW for means without sigma, deg/sqrt(h) (overrides --gyro)");
  cmd->add_option("--settle-s", flags->settle_s, "CSV input: discarded after each turn, s")->capture_default_str();
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->callback([flags] { run(*flags); });
}

}  // namespace nf::app

#pragma once
// What the commands print: a short human-readable report, or (--json) one JSON object with
// at least heading_deg and sigma_deg (DESIGN.md "Command-line output").

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/northfinder/montecarlo.hpp"
#include "apps/northfinder/scenario.hpp"
#include "apps/northfinder/simulated_run.hpp"
#include "dsp/northfinding/allan.hpp"
#include "dsp/northfinding/general_solver.hpp"

namespace nf::app {

nlohmann::json solution_json(const dsp::Solution& solution);
nlohmann::json positions_json(const std::vector<dsp::PositionMeasurement>& positions);
std::string solution_text(const dsp::Solution& solution);
std::string positions_text(const std::vector<dsp::PositionMeasurement>& positions);

nlohmann::json run_json(const Scenario& scenario, const RunResult& run);
std::string run_text(const Scenario& scenario, const RunResult& run);

nlohmann::json montecarlo_json(const CampaignLabel& campaign, const MonteCarloResult& result);
std::string montecarlo_text(const CampaignLabel& campaign, const MonteCarloResult& result);

// Allan deviation table; `unit` names the rate unit of the curve (e.g. "deg/h").
nlohmann::json allan_json(const std::vector<dsp::AllanPoint>& curve, const dsp::NoiseFigures& figures);
std::string allan_text(const std::vector<dsp::AllanPoint>& curve, const dsp::NoiseFigures& figures);

std::string scenario_line(const Scenario& scenario);

}  // namespace nf::app

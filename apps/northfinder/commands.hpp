#pragma once
// The northfinder subcommands. Each registers its flags and a callback; the callback throws
// InputError for bad input (exit status 2) and RunFailure when a run gives no heading (status 1).

#include <CLI/CLI.hpp>

namespace nf::app {

void add_simulate_command(CLI::App& app);
void add_solve_command(CLI::App& app);
void add_montecarlo_command(CLI::App& app);
void add_allan_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);

}  // namespace nf::app

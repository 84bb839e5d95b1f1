// northfinder: simulated north-finding runs, offline solutions of recorded data, Monte Carlo
// campaigns and Allan deviation (README "Programs").

#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/northfinder/commands.hpp"
#include "apps/northfinder/firmware_sim.hpp"
#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/simulated_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"northfinder: tilted-base single-axis rotating FOG north seeker (simulation and solver)"};
  app.require_subcommand(1, 1);
  nf::app::add_simulate_command(app);
  nf::app::add_solve_command(app);
  nf::app::add_montecarlo_command(app);
  nf::app::add_allan_command(app);
  nf::app::add_calibrate_command(app);
  try {
    // CLI11 would only say that a subcommand is required; name the word it did not know.
    if (argc > 1 && argv[1][0] != '-') {
      const auto known = app.get_subcommands([&](CLI::App* c) { return c->check_name(argv[1]); });
      if (known.empty())
        throw CLI::ExtrasError(std::string("'") + argv[1] +
                                   "' is not a command (expected simulate, solve, montecarlo, allan or calibrate)",
                               CLI::ExitCodes::ExtrasError);
    }
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help and friends
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "northfinder: " << e.what() << " (see --help)\n";
    return nf::app::kExitBadInput;
  } catch (const nf::app::InputError& e) {
    std::cerr << "northfinder: " << e.one_line() << "\n";
    return nf::app::kExitBadInput;
  } catch (const nf::app::ScenarioMismatch& e) {
    std::cerr << "northfinder: not as the scenario expects: " << e.what() << "\n";
    return 1;
  } catch (const nf::app::RunFailure& e) {
    std::cerr << "northfinder: no heading: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "northfinder: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

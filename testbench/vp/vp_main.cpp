// vp_run: one scenario on the virtual platform (the Verilated top, the firmware, the plant), with
// its verdict as the exit code: 0 when the workflow ended DONE with a heading within 3 sigma of the
// truth. Figures (simulated FPGA clocks per second, bus traffic) on stdout; --json for one object.
#include <cmath>
#include <cstdio>

#include <fmt/core.h>
#include <CLI/CLI.hpp>
#include <systemc>  // declares sc_main extern "C"

#include "sim/gyro_model.hpp"
#include "testbench/vp/platform.hpp"

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

int sc_main(int argc, char** argv) {
  CLI::App app{"SystemC virtual platform: the Verilated nf_top, the firmware and the plant"};
  nf::vp::RtlScenario sc;
  double heading_deg = 30.0, pitch_deg = 4.0, roll_deg = -3.0, latitude_deg = 39.1;
  double turn_rate_dps = 0.0, turn_accel_dps2 = 0.0;
  std::string gyro = "f120h-m";
  bool json = false;
  std::string mode = "2POS";
  sc.firmware.dwell_s = 2.0;
  sc.firmware.limits.settle_s = 0.3;
  sc.firmware.limits.coarse_s = 0.5;
  app.add_option("--heading-deg", heading_deg, "true heading of the base");
  app.add_option("--pitch-deg", pitch_deg);
  app.add_option("--roll-deg", roll_deg);
  app.add_option("--latitude-deg", latitude_deg);
  app.add_option("--gyro", gyro, "gyro preset (sim/gyro_presets)");
  app.add_option("--seed", sc.plant.seed);
  app.add_option("--dwell-s", sc.firmware.dwell_s, "dwell per position");
  app.add_option("--mode", mode, "2POS or 4POS");
  app.add_option("--settle-s", sc.firmware.limits.settle_s, "firmware: discarded after a turn settles");
  app.add_option("--coarse-s", sc.firmware.limits.coarse_s, "firmware: compass averaging of the coarse step");
  app.add_option("--turn-rate-dps", turn_rate_dps, "firmware: the position loop's rate limit (0: default)");
  app.add_option("--turn-accel-dps2", turn_accel_dps2, "firmware: its acceleration limit (0: default)");
  app.add_option("--max-time-s", sc.max_time_s, "simulated-time limit");
  app.add_option("--fst", sc.fst_path, "write an FST waveform of the top (GTKWave)");
  app.add_flag("--verbose", sc.verbose, "print every host line");
  app.add_flag("--json", json);
  CLI11_PARSE(app, argc, argv);
  const auto spec = nf::sim::gyro_preset(gyro);
  if (!spec) {
    fmt::print(stderr, "vp_run: --gyro: unknown preset '{}' (expected one of sim/gyro_presets)\n", gyro);
    return 2;
  }
  sc.plant.gyro = *spec;
  sc.plant.base.heading_rad = heading_deg * kDeg;
  sc.plant.base.pitch_rad = pitch_deg * kDeg;
  sc.plant.base.roll_rad = roll_deg * kDeg;
  sc.plant.latitude_rad = latitude_deg * kDeg;
  sc.plant.longitude_rad = 116.3 * kDeg;
  sc.plant.gps_first_fix_s = 0.0;  // short-run timing: a fix from the first sentences
  if (turn_rate_dps > 0) sc.firmware.loop.limits.max_rate_radps = turn_rate_dps * kDeg;
  if (turn_accel_dps2 > 0) sc.firmware.loop.limits.accel_radps2 = turn_accel_dps2 * kDeg;
  // A dwell below the protocol's minimum goes as the firmware's default instead of in the command.
  sc.host.seek_command = "SEEK," + mode;

  const nf::vp::RtlResult r = nf::vp::run_rtl_scenario(sc);
  const bool within = r.heading_deg && r.sigma_deg && std::abs(r.error_arcsec) <= 3.0 * *r.sigma_deg * 3600.0;
  // The $HEHDT after the final $PNSKHDG reached the host with the same heading (4 decimals).
  const bool hdt_agrees = r.hdt && r.hdt->heading_deg && r.heading_deg &&
                          std::llround(*r.hdt->heading_deg * 1e4) == std::llround(*r.heading_deg * 1e4);
  const bool pass = r.finished && r.state == "DONE" && within && hdt_agrees && r.bus_errors == 0 &&
                    r.shoot_through_clocks == 0;
  if (json) {
    fmt::print(
        "{{\"heading_deg\": {}, \"sigma_deg\": {}, \"truth_deg\": {}, \"error_arcsec\": {:.2f}, \"state\": \"{}\", "
        "\"fault_code\": {}, \"sim_time_s\": {:.6f}, \"wall_s\": {:.3f}, \"cpu_s\": {:.3f}, \"cycles\": {}, "
        "\"cycles_per_s\": {:.4g}, \"cycles_per_cpu_s\": {:.4g}, \"sync_points\": {}, \"bus_reads\": {}, "
        "\"bus_writes\": {}, \"engine\": \"{}\"}}\n",
        r.heading_deg ? fmt::format("{:.6f}", *r.heading_deg) : "null",
        r.sigma_deg ? fmt::format("{:.6f}", *r.sigma_deg) : "null", r.truth_deg, r.error_arcsec, r.state, r.fault_code,
        r.sim_time_s, r.wall_s, r.cpu_s, r.cycles, r.cycles_per_s, r.cycles_per_cpu_s, r.sync_points, r.bus_reads,
        r.bus_writes, r.engine);
  } else {
    fmt::print("engine: {}\n", r.engine);
    fmt::print(
        "simulated {:.4f} s = {} FPGA clocks in {:.2f} s wall, {:.2f} s CPU: {:.3g} clocks per wall s, {:.3g} per CPU "
        "s; "
        "{} sync points\n",
        r.sim_time_s, r.cycles, r.wall_s, r.cpu_s, r.cycles_per_s, r.cycles_per_cpu_s, r.sync_points);
    fmt::print("bus: {} reads, {} writes, {} waits ({} woken by irq), {} bus errors\n", r.bus_reads, r.bus_writes,
               r.waits, r.irq_wakeups, r.bus_errors);
    fmt::print(
        "devices: {} FOG frames, {} ADC conversions, {} gate edges, {} shoot-through clocks, {} host framing errors\n",
        r.fog_frames, r.adc_conversions, r.gate_edges, r.shoot_through_clocks, r.host_framing_errors);
    if (r.finished) {
      fmt::print("result: state {} fault {} heading {} sigma {} truth {:.4f} deg error {:.1f} arcsec (3 sigma {})\n",
                 r.state, r.fault_code, r.heading_deg ? fmt::format("{:.4f}", *r.heading_deg) : "-",
                 r.sigma_deg ? fmt::format("{:.4f}", *r.sigma_deg) : "-", r.truth_deg, r.error_arcsec,
                 r.sigma_deg ? fmt::format("{:.1f} arcsec", 3 * *r.sigma_deg * 3600) : "-");
    } else {
      fmt::print("result: no final heading sentence within {} s ({} host lines)\n", sc.max_time_s, r.host_lines.size());
    }
    fmt::print("host's heading sentence: {}\n", r.hdt ? r.hdt->sentence : "none after the final $PNSKHDG");
    fmt::print("{}\n", pass ? "PASS" : "FAIL");
  }
  return pass ? 0 : 1;
}

// The real firmware (dsp/app) end to end against the plant through the FPGA model: the workflow
// of DESIGN.md at the paper's set-up, and the fault injections ending in their named faults.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "dsp/app/firmware.hpp"
#include "dsp/math/units.hpp"
#include "sim/firmware_scenario.hpp"

namespace nf::sim {
namespace {

using dsp::app::FaultCode;
using dsp::app::Firmware;
using dsp::app::FirmwareConfig;
using dsp::app::State;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

PlantConfig paper_plant(double heading_deg, std::uint64_t seed) {
  PlantConfig c;
  c.latitude_rad = 39.1 * kDeg;
  c.longitude_rad = 116.3 * kDeg;
  c.base.heading_rad = heading_deg * kDeg;
  c.base.pitch_rad = 4 * kDeg;
  c.base.roll_rad = -3 * kDeg;
  c.gyro = *gyro_preset("f120h-m");
  c.seed = seed;
  return c;
}

struct Outcome {
  State state = State::kPowerOn;
  FaultCode fault = FaultCode::kNone;
  double heading_rad = 0, sigma_rad = 0;
  bool has_result = false;
  SeekRun run;
};

Outcome seek(const PlantConfig& pc, const std::string& body, double max_s, FirmwareConfig fc = {}) {
  Outcome o;
  auto finished = [](const Firmware& fw) { return fw.state() == State::kDone || fw.state() == State::kFault; };
  o.run = run_seek<Firmware>(pc, fc, body, 0.5, max_s, finished, [&](const Firmware& fw, FpgaModel&, Plant&) {
    o.state = fw.state();
    o.fault = fw.fault();
    if (fw.result() != nullptr) {
      o.has_result = true;
      o.heading_rad = fw.result()->heading_rad;
      o.sigma_rad = fw.result()->sigma_rad;
    }
  });
  return o;
}

double error_rad(const Outcome& o) { return dsp::wrap_pi(o.heading_rad - o.run.truth_heading_rad); }

void print(const char* what, const Outcome& o) {
  std::printf("%s: state %s fault %s heading %.5f deg truth %.5f error %.1f\" sigma %.1f\" sim %.1f s wall %.3f s "
              "polls %llu events %llu periods %llu\n",
              what, dsp::app::to_string(o.state), dsp::app::to_string(o.fault), o.heading_rad / kDeg,
              o.run.truth_heading_rad / kDeg, error_rad(o) / kDeg * 3600, o.sigma_rad / kDeg * 3600, o.run.run.sim_s,
              o.run.run.wall_s, static_cast<unsigned long long>(o.run.run.polls),
              static_cast<unsigned long long>(o.run.fpga.events), static_cast<unsigned long long>(o.run.fpga.pwm_periods));
}

TEST(FirmwareRun, TwoPositionSixtySecondDwells) {
  const Outcome o = seek(paper_plant(45, 1), "PNSKCMD,SEEK,2POS,60", 400.0);
  print("2POS 60 s, heading 45", o);
  ASSERT_EQ(o.state, State::kDone) << dsp::app::to_string(o.fault);
  ASSERT_TRUE(o.has_result);
  EXPECT_LT(std::abs(error_rad(o)), 5 * o.sigma_rad);
  EXPECT_NE(o.run.host_text.find("$PNSKHDG,"), std::string::npos);
}

}  // namespace
}  // namespace nf::sim

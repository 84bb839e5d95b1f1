// The real firmware (dsp/app) end to end against the plant through the FPGA model: the workflow
// of DESIGN.md at the paper's set-up, and the fault injections ending in their named faults.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dsp/app/firmware.hpp"
#include "dsp/math/units.hpp"
#include "sim/model_run.hpp"
#include "sim/fpga_regs.hpp"
#include "sim/sensor_frames.hpp"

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
  ModelRun run;
};

// The host asks for `seek` (after $PNSKCMD,) once the firmware reports READY.
Outcome seek(const PlantConfig& pc, const std::string& seek, double max_s, FirmwareConfig fc = {}) {
  Outcome o;
  RunSetup setup;
  setup.plant = pc;
  setup.host.seek_command = seek;
  setup.max_time_s = max_s;
  o.run = run_on_model<Firmware>(setup, fc, [&](const Firmware& fw, FpgaModel&, Plant&) {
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

// The last two lines the host received: the answer's $PNSKHDG and the $HEHDT sent after it, with
// the same heading field (empty at FAULT). The run ends when the output has drained, so the
// $HEHDT is in, and nothing after it.
void expect_answer_last(const Outcome& o) {
  EXPECT_TRUE(o.run.run.done);  // ended by the answer with the output drained, not the limit
  std::vector<std::string> lines;
  std::size_t at = 0;
  for (std::size_t nl; (nl = o.run.host_text.find("\r\n", at)) != std::string::npos; at = nl + 2)
    lines.push_back(o.run.host_text.substr(at, nl - at));
  EXPECT_EQ(at, o.run.host_text.size()) << "a line not finished";
  ASSERT_GE(lines.size(), 2u);
  const auto hdg = dsp::protocol::split_nmea(lines[lines.size() - 2]);
  const auto hdt = dsp::protocol::split_nmea(lines.back());
  ASSERT_TRUE(hdg && hdt) << lines[lines.size() - 2] << " / " << lines.back();
  EXPECT_EQ(hdg->address, "PNSKHDG");
  EXPECT_EQ(hdt->address, "HEHDT");
  EXPECT_EQ(hdt->fields.at(0), hdg->fields.at(0));
}

double error_rad(const Outcome& o) { return dsp::wrap_pi(o.heading_rad - o.run.truth_heading_rad); }

void print(const char* what, const Outcome& o) {
  if (!o.has_result) {
    std::printf("%s: state %s fault %s, sim %.1f s wall %.3f s\n", what, dsp::app::to_string(o.state),
                dsp::app::to_string(o.fault), o.run.run.sim_s, o.run.run.wall_s);
    return;
  }
  std::printf(
      "%s: state %s fault %s heading %.5f deg truth %.5f error %.1f\" sigma %.1f\" sim %.1f s wall %.3f s "
      "polls %llu events %llu periods %llu\n",
      what, dsp::app::to_string(o.state), dsp::app::to_string(o.fault), o.heading_rad / kDeg,
      o.run.truth_heading_rad / kDeg, error_rad(o) / kDeg * 3600, o.sigma_rad / kDeg * 3600, o.run.run.sim_s,
      o.run.run.wall_s, static_cast<unsigned long long>(o.run.run.polls),
      static_cast<unsigned long long>(o.run.fpga.events), static_cast<unsigned long long>(o.run.fpga.pwm_periods));
}

TEST(FirmwareRun, TwoPositionSixtySecondDwells) {
  const Outcome o = seek(paper_plant(45, 1), "SEEK,2POS,60", 400.0);
  print("2POS 60 s, heading 45", o);
  ASSERT_EQ(o.state, State::kDone) << dsp::app::to_string(o.fault);
  ASSERT_TRUE(o.has_result);
  EXPECT_LT(std::abs(error_rad(o)), 5 * o.sigma_rad);
  EXPECT_NE(o.run.host_text.find("$PNSKHDG,"), std::string::npos);
  expect_answer_last(o);
}

TEST(FirmwareRun, FourPositionSixtySecondDwellsAtHeading90) {
  const Outcome o = seek(paper_plant(90, 2), "SEEK,4POS,60", 500.0);
  print("4POS 60 s, heading 90", o);
  ASSERT_EQ(o.state, State::kDone) << dsp::app::to_string(o.fault);
  EXPECT_LT(std::abs(error_rad(o)), 5 * o.sigma_rad);
}

// The GPS port end to end (plant, FPGA model's 16-byte FIFO at 9600 baud, the firmware's interrupt
// and line buffer, the decoder): a GGA-only receiver whose every sentence has the longest length the
// decoder takes gives the position; one character more and there is none.
TEST(FirmwareRun, PositionFromTheLongestGgaAndNoneFromALongerOne) {
  for (std::size_t length : {dsp::protocol::kNmeaMaxLength, dsp::protocol::kNmeaMaxLength + 1}) {
    PlantConfig pc = paper_plant(30, 4);
    pc.initial_dial_rad = -0.2;  // 11 deg before the index mark: home and BIT within the first 2 s
    pc.gps_receiver = *gps_receiver_preset("high_precision");
    const std::size_t base =
        encode_gga(pc.gps_receiver, pc.latitude_rad, pc.longitude_rad, 0.0, 4, pc.altitude_m).size();
    pc.gps_receiver.dgps += "," + std::string(length - base - 1, '9');  // digits after the station id
    ASSERT_EQ(encode_gga(pc.gps_receiver, pc.latitude_rad, pc.longitude_rad, 0.0, 4, pc.altitude_m).size(), length);
    State state = State::kPowerOn;
    dsp::app::FirmwareCounters counters;
    std::uint16_t overruns = 1;
    RunSetup setup;  // no seek: a status request at 0.5 s, then 5.5 s of listening
    setup.plant = pc;
    setup.host.seek_command.clear();
    setup.host.script = {{0.5, "PNSKCMD,STATUS"}};
    setup.max_time_s = 5.5;
    run_on_model<Firmware>(setup, FirmwareConfig{}, [&](Firmware& fw, FpgaModel& bus, Plant&) {
      state = fw.state();
      counters = fw.counters();
      overruns = bus.read(fpga_regs::uart::addr(fpga_regs::uart::kGps, fpga_regs::uart::kOverrunCount));
    });
    EXPECT_EQ(overruns, 0u) << length;
    // GGA at 0.1, 1.1, ... 5.1 s (no fix before 1 s): 6 lines, none of them lost.
    if (length == dsp::protocol::kNmeaMaxLength) {
      EXPECT_EQ(state, State::kReady) << length << ": " << dsp::app::to_string(state);
      EXPECT_EQ(counters.gps_lines, 6u);
      EXPECT_EQ(counters.long_lines, 0u);
      EXPECT_EQ(counters.bad_lines, 0u);
    } else {
      EXPECT_EQ(state, State::kWaitPosition) << length << ": " << dsp::app::to_string(state);
      EXPECT_EQ(counters.gps_lines, 1u);  // the one without a fix (empty fields) is short
      EXPECT_EQ(counters.long_lines, 5u);
    }
  }
}

// Each fault injection of the plant ends the seek in its named fault (20-s dwells at heading 30:
// no 45-deg step, so the first dwell begins a few seconds after power-on (BIT, the coarse step)
// and the jammed dial is found in the half turn after it, at 24.4 s).
struct FaultCase {
  const char* name;
  FaultCode expected;
  void (*inject)(PlantConfig&);
};

class FirmwareFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FirmwareFault, EndsInItsNamedFault) {
  PlantConfig pc = paper_plant(30, 3);
  GetParam().inject(pc);
  const Outcome o = seek(pc, "SEEK,2POS,20", 120.0);
  print(GetParam().name, o);
  EXPECT_EQ(o.state, State::kFault);
  EXPECT_EQ(o.fault, GetParam().expected) << dsp::app::to_string(o.fault);
  EXPECT_FALSE(o.has_result);
  const std::string code = ",FAULT," + std::to_string(dsp::app::code(GetParam().expected)) + "*";
  EXPECT_NE(o.run.host_text.find(code), std::string::npos)
      << o.run.host_text.substr(o.run.host_text.size() > 400 ? o.run.host_text.size() - 400 : 0);
  expect_answer_last(o);
}

INSTANTIATE_TEST_SUITE_P(
    Plant, FirmwareFault,
    ::testing::Values(
        FaultCase{"gyro_frames_stop", FaultCode::kNoGyroFrames,
                  [](PlantConfig& c) { c.faults.gyro_frames_stop_s = 15.0; }},
        FaultCase{"gyro_status_bad", FaultCode::kGyroStatus, [](PlantConfig& c) { c.faults.gyro_status_bad_s = 15.0; }},
        FaultCase{"fog_frames_dropped", FaultCode::kGyroFramesLost,
                  [](PlantConfig& c) { c.faults.fog_drop_probability = 0.05; }},
        FaultCase{"inclinometer_silent", FaultCode::kInclinometerMissing,
                  [](PlantConfig& c) { c.faults.inclinometer_silent_s = 15.0; }},
        FaultCase{"encoder_open", FaultCode::kEncoderSignal, [](PlantConfig& c) { c.faults.encoder_open_s = 15.0; }},
        FaultCase{"dial_jammed", FaultCode::kMotorStall, [](PlantConfig& c) { c.faults.dial_jammed_s = 5.0; }},
        FaultCase{"gps_never_fixes", FaultCode::kPositionUnknown,
                  [](PlantConfig& c) { c.faults.gps_never_fixes = true; }},
        FaultCase{"base_bump", FaultCode::kBaseDisturbed,
                  [](PlantConfig& c) { c.faults.bump = BaseBump{15.0, 0.0, 0.1 * kDeg, 0.0, 0.05, 0.0}; }},
        FaultCase{"tilt_range", FaultCode::kTiltRange, [](PlantConfig& c) { c.base.pitch_rad = 20 * kDeg; }}),
    [](const ::testing::TestParamInfo<FaultCase>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace nf::sim

// The scenario file: the shipped scenarios read, bad files are refused with file, line and field.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "apps/northfinder/firmware_sim.hpp"
#include "apps/northfinder/scenario_file.hpp"

namespace nf::app {
namespace {

std::string error_of(const std::string& text) {
  try {
    read_scenario_file(JsonFile::parse("s.json", text));
  } catch (const InputError& e) {
    return e.one_line();
  }
  return "(accepted)";
}

TEST(ScenarioFile, EveryShippedScenarioReads) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(NF_SCENARIO_DIR)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const ScenarioFile s = load_scenario_file(entry.path().string());
    EXPECT_FALSE(s.description.empty());
    const bool is_fault = entry.path().filename().string().rfind("fault_", 0) == 0;
    // A fault scenario names the fault it must end in after its file name; the others end done.
    if (is_fault) {
      EXPECT_EQ(entry.path().filename().string().rfind("fault_" + s.expect_fault, 0), 0u);
      EXPECT_EQ(s.expect_state, "fault");
    } else {
      EXPECT_TRUE(s.expect_fault.empty());
      EXPECT_EQ(s.expect_state, "done");
    }
    ++n;
  }
  EXPECT_GE(n, 16);  // 6 paper set-ups, 2 other modes, one per fault
}

TEST(ScenarioFile, ReadsEveryGroup) {
  const ScenarioFile s = read_scenario_file(JsonFile::parse("s.json", R"({
    "description": "d",
    "site": {"latitude_deg": -33.5, "longitude_deg": 151.2, "position_from": "host"},
    "base": {"heading_deg": 270, "pitch_deg": 20, "roll_deg": -3, "sway_deg": 0.01, "sway_hz": 1},
    "sensors": {"gyro": "tactical", "white_noise": true, "inclinometer_noise_deg": 0.002,
                "gps_receiver": "nmea41"},
    "workflow": {"mode": "npos", "positions": 6, "dwell_s": 30, "rtl_dwell_s": 1.5},
    "faults": [{"kind": "gyro_frames_dropped", "at_s": 3, "rtl_at_s": 0.7, "probability": 0.25},
               {"kind": "base_bump", "at_s": 40, "roll_deg": 0.5}],
    "expect": {"fault": "tilt_range"},
    "seed": 77
  })"));
  EXPECT_DOUBLE_EQ(s.flags.latitude_deg, -33.5);
  EXPECT_DOUBLE_EQ(s.longitude_deg, 151.2);
  EXPECT_FALSE(s.position_from_gps);
  EXPECT_DOUBLE_EQ(s.flags.heading_deg, 270.0);
  EXPECT_DOUBLE_EQ(s.flags.pitch_deg, 20.0);  // beyond the compensable range: the firmware's to refuse
  EXPECT_EQ(s.flags.gyro, "tactical");
  EXPECT_TRUE(s.flags.white_noise);
  EXPECT_EQ(s.gps_receiver, "nmea41");
  EXPECT_EQ(plant_config(s).gps_receiver.talker, "GN");  // the preset reaches the plant
  EXPECT_EQ(plant_config(read_scenario_file(JsonFile::parse("s.json", "{}"))).gps_receiver.talker, "GP");
  EXPECT_EQ(s.flags.mode, "npos");
  EXPECT_EQ(s.flags.positions, 6);
  ASSERT_TRUE(s.rtl_dwell_s.has_value());
  EXPECT_DOUBLE_EQ(*s.rtl_dwell_s, 1.5);
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kGyroFramesDropped);
  EXPECT_DOUBLE_EQ(s.faults[0].probability, 0.25);
  ASSERT_TRUE(s.faults[0].rtl_at_s.has_value());
  EXPECT_DOUBLE_EQ(*s.faults[0].rtl_at_s, 0.7);
  EXPECT_EQ(s.faults[1].kind, FaultKind::kBaseBump);
  EXPECT_FALSE(s.faults[1].rtl_at_s.has_value());
  EXPECT_DOUBLE_EQ(s.faults[1].roll_deg, 0.5);
  EXPECT_EQ(s.expect_state, "fault");
  EXPECT_EQ(s.expect_fault, "tilt_range");
  EXPECT_EQ(s.flags.seed, 77u);
}

TEST(ScenarioFile, RefusalsNameFileLineAndField) {
  EXPECT_EQ(error_of("{\n \"base\": {\"pitch_dg\": 4}\n}"),
            "s.json:2: base.pitch_dg: unknown field (expected one of: heading_deg, pitch_deg, roll_deg, sway_deg, sway_hz)");
  EXPECT_EQ(error_of("{\n \"base\": {\n  \"pitch_deg\": 40}\n}"), "s.json:3: base.pitch_deg: expected a tilt within +-30 deg");
  EXPECT_EQ(error_of("{\n \"workflow\": {\n  \"mode\": \"3pos\"}\n}"),
            "s.json:3: workflow.mode: '3pos': expected one of 2pos, 4pos, npos");
  EXPECT_EQ(error_of("{\"faults\": [\n {\"kind\": \"gremlins\"}]}"),
            "s.json:2: faults[0].kind: unknown fault 'gremlins' (expected one of: gyro_frames_stop, gyro_status_bad, "
            "gyro_frames_dropped, inclinometer_silent, encoder_open, dial_jammed, dial_drag, gps_no_fix, base_bump)");
  EXPECT_EQ(error_of("{\"faults\": [\n {\"kind\": \"gyro_frames_dropped\"}]}"),
            "s.json:2: faults[0].probability: missing (required)");
  EXPECT_EQ(error_of("{\"faults\": [{\"kind\": \"encoder_open\",\n \"probability\": 0.5}]}"),
            "s.json:2: faults[0].probability: only gyro_frames_dropped takes a probability");
  // A check the command line makes, reported at the file's key rather than as a flag.
  const std::string dwell = error_of("{\n \"workflow\": {\n  \"dwell_s\": 1}\n}");
  EXPECT_EQ(dwell.rfind("s.json:3: workflow.dwell_s: 1 s is too short", 0), 0u) << dwell;
  EXPECT_EQ(error_of("{\"seed\": -1}"), "s.json:1: seed: expected a whole number >= 0");
  EXPECT_EQ(error_of("{\"sensors\": {\n \"gps_receiver\": \"nmea3\"}}"),
            "s.json:2: sensors.gps_receiver: 'nmea3': expected one of nmea2, nmea41, high_precision");
  EXPECT_EQ(error_of("{\"faults\": [{\"kind\": \"encoder_open\",\n \"rtl_at_s\": -1}]}"),
            "s.json:2: faults[0].rtl_at_s: expected a time >= 0 s");
}

// The same file at both fidelities: rtl fidelity's short-run timing moves a fault to its rtl_at_s
// (else it keeps at_s) and gives a GPS fix from the first sentences.
TEST(ScenarioFile, RtlTimingTakesTheFaultsRtlTimes) {
  const ScenarioFile s = read_scenario_file(JsonFile::parse("s.json", R"({
    "faults": [{"kind": "gyro_frames_stop", "at_s": 30, "rtl_at_s": 2.5},
               {"kind": "inclinometer_silent", "at_s": 12}]
  })"));
  const sim::PlantConfig model = plant_config(s), rtl = plant_config(s, Fidelity::kRtl);
  ASSERT_TRUE(model.faults.gyro_frames_stop_s && rtl.faults.gyro_frames_stop_s);
  EXPECT_DOUBLE_EQ(*model.faults.gyro_frames_stop_s, 30.0);
  EXPECT_DOUBLE_EQ(*rtl.faults.gyro_frames_stop_s, 2.5);
  ASSERT_TRUE(model.faults.inclinometer_silent_s && rtl.faults.inclinometer_silent_s);
  EXPECT_DOUBLE_EQ(*model.faults.inclinometer_silent_s, 12.0);
  EXPECT_DOUBLE_EQ(*rtl.faults.inclinometer_silent_s, 12.0);
  EXPECT_DOUBLE_EQ(model.gps_first_fix_s, sim::PlantConfig{}.gps_first_fix_s);
  EXPECT_DOUBLE_EQ(rtl.gps_first_fix_s, 0.0);
}

}  // namespace
}  // namespace nf::app

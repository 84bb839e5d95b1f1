// The scenario file: the shipped scenarios read, bad files are refused with file, line and field.

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "apps/northfinder/firmware_sim.hpp"
#include "apps/northfinder/scenario_file.hpp"
#include "dsp/protocol/nmea.hpp"
#include "dsp/math/units.hpp"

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
    "output": {"heading_talker": "IN"},
    "expect": {"fault": "tilt_range"},
    "seed": 77
  })"));
  EXPECT_EQ(s.flags.heading_talker, "IN");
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
  EXPECT_EQ(
      error_of("{\n \"base\": {\"pitch_dg\": 4}\n}"),
      "s.json:2: base.pitch_dg: unknown field (expected one of: heading_deg, pitch_deg, roll_deg, sway_deg, sway_hz, "
      "initial_dial_deg)");
  EXPECT_EQ(error_of("{\n \"base\": {\n  \"pitch_deg\": 40}\n}"),
            "s.json:3: base.pitch_deg: expected a tilt within +-30 deg");
  EXPECT_EQ(error_of("{\n \"workflow\": {\n  \"mode\": \"3pos\"}\n}"),
            "s.json:3: workflow.mode: '3pos': expected one of 2pos, 4pos, npos");
  EXPECT_EQ(error_of("{\"faults\": [\n {\"kind\": \"gremlins\"}]}"),
            "s.json:2: faults[0].kind: unknown fault 'gremlins' (expected one of: gyro_frames_stop, gyro_status_bad, "
            "gyro_frames_dropped, inclinometer_silent, encoder_open, dial_jammed, dial_drag, gps_no_fix, base_bump, "
            "index_missing, encoder_glitch)");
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
  EXPECT_EQ(error_of("{\n \"output\": {\n  \"heading_talker\": \"he\"}\n}"),
            "s.json:3: output.heading_talker: 'he': expected two upper-case letters, not P... (HE, HC, GP, IN, GN)");
  EXPECT_EQ(error_of("{\"output\": {\"talker\": \"HC\"}}"),
            "s.json:1: output.talker: unknown field (expected one of: heading_talker)");
  EXPECT_EQ(error_of("{\"faults\": [{\"kind\": \"encoder_open\",\n \"rtl_at_s\": -1}]}"),
            "s.json:2: faults[0].rtl_at_s: expected a time >= 0 s");
  EXPECT_EQ(error_of("{\"faults\": [{\"kind\": \"index_missing\",\n \"at_s\": 3}]}"),
            "s.json:1: faults[0]: the index mark is missing from power-on: no at_s");
  EXPECT_EQ(error_of("{\"faults\": [{\"kind\": \"encoder_glitch\", \"at_s\": 3,\n \"periods\": 0}]}"),
            "s.json:2: faults[0].periods: expected a whole number of signal periods, -8..8, not 0");
  EXPECT_EQ(error_of("{\"faults\": [{\"kind\": \"encoder_open\",\n \"wire\": \"cos\"}]}"),
            "s.json:2: faults[0].wire: 'cos': expected one of sin, both");
  EXPECT_EQ(error_of("{\"instrument\": {\n \"index_offset_deg\": 360}}"),
            "s.json:2: instrument.index_offset_deg: expected 0 <= offset < 360 deg");
  EXPECT_EQ(error_of("{\"instrument\": {\n \"fog_scale_factor_ppm\": 6000}}"),
            "s.json:2: instrument.fog_scale_factor_ppm: expected -5000..5000 ppm");
  const std::string cal = error_of("{\n \"calibration\": \"no_such_file.json\"}");
  EXPECT_EQ(cal.rfind("s.json:2: calibration: ", 0), 0u) << cal;
  EXPECT_NE(cal.find("no_such_file.json"), std::string::npos) << cal;
}

// The unit and its calibration: the default unit and the factory calibration unless the file says.
TEST(ScenarioFile, TheUnitAndItsCalibration) {
  const ScenarioFile d = read_scenario_file(JsonFile::parse("s.json", "{}"));
  const sim::UnitMounting unit = sim::UnitMounting::default_unit();
  EXPECT_EQ(d.mounting.index_offset_rad, unit.index_offset_rad);
  EXPECT_EQ(d.mounting.fog.in_plane_rad, unit.fog.in_plane_rad);
  EXPECT_EQ(d.mounting.fog_scale_factor_ppm, unit.fog_scale_factor_ppm);
  EXPECT_EQ(d.calibration_source, "factory");
  EXPECT_EQ(d.calibration.id, "factory");
  EXPECT_TRUE(std::isnan(d.flags.initial_dial_deg));
  const ScenarioFile s = read_scenario_file(JsonFile::parse("s.json", R"({
    "base": {"initial_dial_deg": 200},
    "instrument": {"index_offset_deg": 10, "fog_in_plane_arcsec": 0, "fog_out_of_plane_arcsec": 0,
                   "fog_scale_factor_ppm": -20},
    "calibration": "none",
    "faults": [{"kind": "encoder_glitch", "at_s": 5, "periods": 2}, {"kind": "index_missing"}]
  })"));
  EXPECT_DOUBLE_EQ(s.flags.initial_dial_deg, 200.0);
  EXPECT_NEAR(s.mounting.index_offset_rad, dsp::deg_to_rad(10.0), 1e-15);
  EXPECT_EQ(s.mounting.fog.in_plane_rad, 0.0);
  EXPECT_EQ(s.mounting.fog_scale_factor_ppm, -20.0);
  EXPECT_EQ(s.calibration.id, "NONE");
  const sim::PlantConfig p = plant_config(s);
  EXPECT_NEAR(p.initial_dial_rad, dsp::deg_to_rad(200.0), 1e-12);
  EXPECT_NEAR(p.encoder.index_dial_rad, dsp::deg_to_rad(10.0), 1e-15);
  EXPECT_EQ(p.gyro.scale_factor_ppm, -20.0);
  ASSERT_TRUE(p.faults.encoder_glitch_s);
  EXPECT_EQ(*p.faults.encoder_glitch_s, 5.0);
  EXPECT_EQ(p.faults.encoder_glitch_periods, 2);
  EXPECT_TRUE(p.faults.encoder_no_index);
  // Without initial_dial_deg the seed draws the resting angle: another seed, another angle.
  ScenarioFile a = d, b = d;
  b.flags.seed = a.flags.seed + 1;
  EXPECT_NE(plant_config(a).initial_dial_rad, plant_config(b).initial_dial_rad);
  EXPECT_EQ(plant_config(a).initial_dial_rad, plant_config(a).initial_dial_rad);
}

// judge(): the heading sentence after the answer's $PNSKHDG is part of the verdict, at both
// fidelities (both runners fill FirmwareRun the same way).
TEST(Judge, TheHeadingSentenceIsPartOfTheVerdict) {
  ScenarioFile s;
  s.flags.heading_talker = "HC";
  auto done_run = [](std::optional<sim::HostHdt> hdt) {
    FirmwareRun r;
    r.answered = true;
    r.state = "DONE";
    r.heading_rad = dsp::deg_to_rad(45.0123);
    r.sigma_rad = dsp::deg_to_rad(0.01);
    r.truth_rad = dsp::deg_to_rad(45.0);
    r.hdt = std::move(hdt);
    r.sentences = {dsp::protocol::finish_nmea("PNSKPRG,DONE,2,2,0,NONE")};  // the calibration it used
    return r;
  };
  auto hdt = [](const char* talker, std::optional<double> deg) {
    sim::HostHdt d;
    d.talker = talker;
    d.heading_deg = deg;
    return d;
  };
  FirmwareRun good = done_run(hdt("HC", 45.0123));
  judge(s, good);
  EXPECT_TRUE(good.as_expected) << good.verdict;
  EXPECT_TRUE(good.hdt_agrees);
  EXPECT_NE(good.verdict.find("$HCHDT agrees"), std::string::npos) << good.verdict;
  const std::pair<std::optional<sim::HostHdt>, const char*> bad[] = {
      {std::nullopt, "no $HCHDT reached the host"},
      {hdt("HE", 45.0123), "came as $HEHDT, not $HCHDT"},
      {hdt("HC", 45.0124), "$HCHDT heading 45.0124 differs from $PNSKHDG's 45.0123"},
      {hdt("HC", std::nullopt), "$HCHDT has no heading but $PNSKHDG has 45.0123"},
  };
  for (const auto& [d, why] : bad) {
    FirmwareRun r = done_run(d);
    judge(s, r);
    EXPECT_FALSE(r.as_expected) << why;
    EXPECT_FALSE(r.hdt_agrees) << why;
    EXPECT_NE(r.verdict.find(why), std::string::npos) << r.verdict;
  }
  // At FAULT the heading sentence must have no heading either.
  s.expect_fault = "tilt_range";
  FirmwareRun fault;
  fault.answered = true;
  fault.state = "FAULT";
  fault.fault_code = 5;
  fault.hdt = hdt("HC", std::nullopt);
  judge(s, fault);
  EXPECT_TRUE(fault.as_expected) << fault.verdict;
  fault.hdt = hdt("HC", 12.5);
  judge(s, fault);
  EXPECT_FALSE(fault.as_expected);
  EXPECT_NE(fault.verdict.find("$HCHDT has heading 12.5000 but $PNSKHDG has none"), std::string::npos) << fault.verdict;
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

// The northfinder command as a user meets it: results a program can parse, and bad input of any
// kind answered by one line naming file, line and field, with exit status 2 (DESIGN.md).

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp_path(const std::string& name) {
  return testing::TempDir() + "northfinder_cli_" + std::to_string(::getpid()) + "_" + name;
}

Outcome northfinder(const std::string& args) {
  const std::string out = temp_path("stdout"), err = temp_path("stderr");
  const std::string cmd = std::string(NF_NORTHFINDER) + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(cmd.c_str());
  Outcome o;
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  o.out = read_file(out);
  o.err = read_file(err);
  return o;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

int lines_in(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Exit status 2 and exactly one line on stderr that contains `expected`.
void expect_bad_input(const std::string& args, const std::string& expected) {
  const Outcome o = northfinder(args);
  EXPECT_EQ(o.status, 2) << args << "\nstderr: " << o.err;
  EXPECT_EQ(lines_in(o.err), 1) << o.err;
  EXPECT_NE(o.err.find(expected), std::string::npos) << "stderr: " << o.err << "\nexpected to contain: " << expected;
  EXPECT_EQ(o.out.find("heading"), std::string::npos) << "a heading was printed for bad input: " << o.out;
}

TEST(NorthfinderCli, SimulateRunsTheFirmwareAndReportsWhatTheHostReceived) {
  const Outcome o = northfinder("simulate --json --dwell-s 20 --seed 7");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  for (const char* key : {"heading_deg", "sigma_deg", "truth_deg", "error_arcsec", "state", "fault", "fault_code",
                          "fidelity", "instrument_s", "positions", "sentences", "as_expected"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["fidelity"], "model");
  EXPECT_EQ(j["state"], "DONE");
  EXPECT_EQ(j["fault"], "none");
  EXPECT_TRUE(j["as_expected"].get<bool>());
  EXPECT_EQ(j["positions"].size(), 2u);
  // The host received progress sentences, the heading report, and last the $HEHDT sent after it
  // (the run ends when the output has drained), with the same heading.
  const auto& sentences = j["sentences"];
  ASSERT_GE(sentences.size(), 20u);
  const std::string hdg = sentences[sentences.size() - 2].get<std::string>();
  const std::string hdt = sentences.back().get<std::string>();
  EXPECT_EQ(hdg.rfind("$PNSKHDG,", 0), 0u) << hdg;
  EXPECT_EQ(hdt.rfind("$HEHDT,", 0), 0u) << hdt;
  EXPECT_EQ(hdt.substr(7, hdt.find(',', 7) - 7), hdg.substr(9, hdg.find(',', 9) - 9));
  EXPECT_EQ(j["heading_talker"], "HE");
  ASSERT_TRUE(j["hdt"].is_object());
  EXPECT_EQ(j["hdt"]["talker"], "HE");
  EXPECT_EQ(j["hdt"]["sentence"], hdt);
  EXPECT_NEAR(j["hdt"]["heading_deg"].get<double>(), j["heading_deg"].get<double>(), 0.5e-4);
  EXPECT_TRUE(j["hdt_agrees"].get<bool>());
  EXPECT_GE(j["heading_deg"].get<double>(), 0.0);
  EXPECT_LT(j["heading_deg"].get<double>(), 360.0);
  const double sigma_arcsec = j["sigma_deg"].get<double>() * 3600.0;
  EXPECT_GT(sigma_arcsec, 0.0);
  EXPECT_LT(std::abs(j["error_arcsec"].get<double>()), 5.0 * sigma_arcsec);
}

TEST(NorthfinderCli, SimulateAFaultScenarioEndsInItsFault) {
  const Outcome o =
      northfinder(std::string("simulate --json --scenario ") + NF_SCENARIO_DIR + "/fault_tilt_range.json");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["state"], "FAULT");
  EXPECT_EQ(j["fault"], "tilt_range");
  EXPECT_EQ(j["fault_code"], 5);
  EXPECT_TRUE(j["heading_deg"].is_null());  // never a heading without its validity
  ASSERT_TRUE(j["hdt"].is_object());
  EXPECT_TRUE(j["hdt"]["heading_deg"].is_null());
  EXPECT_EQ(j["hdt"]["sentence"].get<std::string>().rfind("$HEHDT,,T*", 0), 0u);
  EXPECT_TRUE(j["hdt_agrees"].get<bool>());
}

// --heading-talker: the simulated host asks for it ($PNSKCMD,TALKER before its seek), the firmware
// answers under it at once and sends the heading under it; --host-log has every line, CR LF ended.
TEST(NorthfinderCli, SimulateWithAnotherHeadingTalker) {
  const std::string log = temp_path("host.log");
  const Outcome o = northfinder("simulate --json --dwell-s 20 --seed 7 --heading-talker HC --host-log " + log);
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["heading_talker"], "HC");
  EXPECT_EQ(j["hdt"]["talker"], "HC");
  EXPECT_TRUE(j["hdt_agrees"].get<bool>());
  std::string expected;
  int hc = 0, he = 0;
  for (const auto& line : j["sentences"]) {
    const std::string l = line.get<std::string>();
    expected += l + "\r\n";
    hc += l.rfind("$HCHDT,", 0) == 0;
    he += l.rfind("$HEHDT,", 0) == 0;
  }
  EXPECT_EQ(read_file(log), expected);
  EXPECT_EQ(hc, 2);  // the answer to TALKER (no heading yet), the heading at DONE
  EXPECT_EQ(he, 0);
}

// A scenario file's output.heading_talker does what --heading-talker does; the verdict says the
// heading sentence agrees with $PNSKHDG.
TEST(NorthfinderCli, AScenarioFileChoosesTheTalker) {
  const std::string path =
      write_temp("talker.json", "{\"workflow\": {\"dwell_s\": 20}, \"output\": {\"heading_talker\": \"GP\"}}\n");
  const Outcome o = northfinder("simulate --json --scenario " + path);
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["hdt"]["talker"], "GP");
  EXPECT_NE(j["verdict"].get<std::string>().find("$GPHDT agrees"), std::string::npos) << j["verdict"];
}

TEST(NorthfinderCli, RtlTimingRunsTheShortTimelineAtModelFidelity) {
  // The CI's rtl-fidelity scenario's twin: 0.5 s dwells, so it answers within a few seconds of
  // instrument time (the same scenario at model timing takes over two minutes of it).
  const std::string scenario = std::string(NF_SCENARIO_DIR) + "/paper_table2_heading45_1min.json";
  const Outcome o = northfinder("simulate --json --rtl-timing --scenario " + scenario);
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["fidelity"], "model");
  EXPECT_EQ(j["state"], "DONE");
  EXPECT_LT(j["instrument_s"].get<double>(), 6.0);
  ASSERT_EQ(j["positions"].size(), 2u);
  EXPECT_NEAR(j["positions"][0]["duration_s"].get<double>(), 0.5, 0.01);
}

TEST(NorthfinderCli, SimulateWithoutFirmwareJsonHasTheDocumentedFields) {
  const Outcome o = northfinder("simulate --no-firmware --json --dwell-s 20 --seed 7");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  for (const char* key : {"heading_deg", "sigma_deg", "truth_deg", "error_arcsec", "duration_s", "positions_used"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GE(j["heading_deg"].get<double>(), 0.0);
  EXPECT_LT(j["heading_deg"].get<double>(), 360.0);
  const double sigma_arcsec = j["sigma_deg"].get<double>() * 3600.0;
  EXPECT_GT(sigma_arcsec, 0.0);
  EXPECT_LT(std::abs(j["error_arcsec"].get<double>()), 5.0 * sigma_arcsec);
  EXPECT_EQ(j["positions_used"].get<int>(), 2);
}

TEST(NorthfinderCli, SimulateIsDeterministicForASeed) {
  for (const char* firmware : {"", " --no-firmware"}) {
    const std::string cmd = std::string("simulate --json --mode 4pos --dwell-s 10 --seed 11") + firmware;
    const Outcome a = northfinder(cmd), b = northfinder(cmd);
    ASSERT_EQ(a.status, 0) << a.err;
    nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
    ja.erase("wall_s");  // host time
    jb.erase("wall_s");
    EXPECT_EQ(ja, jb) << cmd;
  }
}

TEST(NorthfinderCli, SolveReproducesSimulateFromItsSummaryAndItsLog) {
  const std::string summary = temp_path("summary.json"), log = temp_path("log.csv");
  const Outcome sim =
      northfinder("simulate --no-firmware --json --mode npos --positions 6 --dwell-s 12 --seed 3 --summary " + summary +
                  " --log " + log);
  ASSERT_EQ(sim.status, 0) << sim.err;
  const double heading = nlohmann::json::parse(sim.out)["heading_deg"].get<double>();

  const Outcome from_summary = northfinder("solve --json --input " + summary);
  ASSERT_EQ(from_summary.status, 0) << from_summary.err;
  EXPECT_NEAR(nlohmann::json::parse(from_summary.out)["heading_deg"].get<double>(), heading, 1e-6);
  EXPECT_EQ(nlohmann::json::parse(from_summary.out)["positions_used"].get<int>(), 6);

  // The CSV holds the same samples at printed precision: the same heading to well within sigma.
  const Outcome from_log = northfinder("solve --json --latitude-deg 39.1 --input " + log);
  ASSERT_EQ(from_log.status, 0) << from_log.err;
  const nlohmann::json j = nlohmann::json::parse(from_log.out);
  EXPECT_NEAR(j["heading_deg"].get<double>(), heading, 0.01 * j["sigma_deg"].get<double>() + 1e-6);
}

// 0-180-180-0: the dial does not move between the middle two dwells, which stay two positions (the
// second without a settling interval: nothing moved), in the run and in its log given to `solve`.
TEST(NorthfinderCli, DriftCancellingOrderKeepsConsecutiveDwellsAtOneDialApart) {
  const std::string log = temp_path("drift_cancelling.csv");
  const Outcome o = northfinder(
      "simulate --no-firmware --json --mode 2pos --drift-cancelling --heading-deg 30 --dwell-s 10 --seed 5 --log " +
      log);
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["positions"].size(), 4U);
  EXPECT_EQ(j["positions_used"].get<int>(), 4);
  const auto dial = [&j](int i) { return j["positions"][i]["dial_deg"].get<double>(); };
  EXPECT_NEAR(dial(0), 0.0, 0.01);  // heading 30: no 45 deg turn
  EXPECT_NEAR(dial(1), 180.0, 0.01);
  EXPECT_NEAR(dial(2), 180.0, 0.01);
  EXPECT_NEAR(dial(3), 0.0, 0.01);
  const auto duration = [&j](int i) { return j["positions"][i]["duration_s"].get<double>(); };
  EXPECT_NEAR(duration(0), 8.0, 0.01);   // 10 s less the 2 s settling
  EXPECT_NEAR(duration(2), 10.0, 0.01);  // the dial did not move: nothing settles
  for (int i : {1, 3}) {                 // after a turn: the end of its ring-down, less the settling
    EXPECT_GT(duration(i), 8.0) << i;
    EXPECT_LT(duration(i), 11.0) << i;
  }
  const Outcome solved = northfinder("solve --json --latitude-deg 39.1 --coarse-heading-deg 31 --input " + log);
  ASSERT_EQ(solved.status, 0) << solved.err;
  const nlohmann::json js = nlohmann::json::parse(solved.out);
  EXPECT_EQ(js["positions_used"].get<int>(), 4);
  EXPECT_NEAR(js["heading_deg"].get<double>(), j["heading_deg"].get<double>(), 0.01 * j["sigma_deg"].get<double>());
}

TEST(NorthfinderCli, MontecarloDriftCancellingRunsGiveHeadings) {
  for (const char* mode : {"2pos", "4pos"}) {
    const Outcome o = northfinder(std::string("montecarlo --json --runs 4 --threads 2 --dwell-s 8 --seed 2 --mode ") +
                                  mode + " --drift-cancelling");
    ASSERT_EQ(o.status, 0) << mode << ": " << o.err;
    const nlohmann::json j = nlohmann::json::parse(o.out);
    EXPECT_EQ(j["failures"].get<int>(), 0) << mode;
    EXPECT_EQ(j["general"]["runs"].get<int>(), 4) << mode;
    EXPECT_GT(j["rms_arcsec"].get<double>(), 0.0) << mode;
  }
}

// Two positions cannot observe the latitude: the solver refuses every run. The campaign says so in
// its exit status and on stderr, and has no statistics to print.
TEST(NorthfinderCli, MontecarloInWhichEveryRunFailsFailsAndPrintsNoStatistics) {
  const std::string args = "montecarlo --runs 3 --threads 1 --dwell-s 8 --mode 2pos --estimate-latitude";
  const Outcome text = northfinder(args);
  EXPECT_EQ(text.status, 1) << text.err;
  EXPECT_NE(text.err.find("montecarlo: 3 of 3 runs failed; the first: solver: "), std::string::npos) << text.err;
  EXPECT_NE(text.out.find("no run gave a heading: no statistics"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("RMS"), std::string::npos) << text.out;
  const Outcome json = northfinder(args + " --json");
  EXPECT_EQ(json.status, 1) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["failures"].get<int>(), 3);
  EXPECT_EQ(j["runs"].get<int>(), 3);
  for (const char* key : {"general", "rms_arcsec", "crb_arcsec", "normalized_error_rms", "reported_sigma_arcsec"})
    EXPECT_FALSE(j.contains(key)) << key;
}

// The paper's two positions on the drifting f120h-m: the white-noise sigma (the bound) falls short
// of the error as the dwells grow (the flicker floor), the reported sigma does not. 1000 runs at
// 10 Hz (the dwell means are what matter; about 3 s a cell): error/sigma RMS has a 95 % interval of
// +-4.4 % there.
TEST(NorthfinderCli, MontecarloSigmaIsHonestOnTheDriftingGyro) {
  for (const char* dwell : {"120", "480"}) {
    const Outcome o =
        northfinder(std::string("montecarlo --json --runs 1000 --rate-hz 10 --threads 2 --seed 1 --dwell-s ") + dwell);
    ASSERT_EQ(o.status, 0) << o.err;
    const nlohmann::json j = nlohmann::json::parse(o.out);
    EXPECT_GE(j["normalized_error_rms"].get<double>(), 0.9) << dwell;
    EXPECT_LE(j["normalized_error_rms"].get<double>(), 1.1) << dwell;
    if (std::string(dwell) == "480") {
      EXPECT_GT(j["ratio_to_crb"].get<double>(), 1.12);  // a white-noise sigma would be this far off
    }
  }
  // A white-noise gyro: the sigma is the bound's, and both are honest.
  const Outcome w = northfinder("montecarlo --json --runs 1000 --rate-hz 10 --threads 2 --dwell-s 480 --white-noise");
  ASSERT_EQ(w.status, 0) << w.err;
  const nlohmann::json j = nlohmann::json::parse(w.out);
  EXPECT_NEAR(j["reported_sigma_arcsec"].get<double>() / j["crb_arcsec"].get<double>(), 1.0, 0.01);
  EXPECT_NEAR(j["normalized_error_rms"].get<double>(), 1.0, 0.1);
}

// From a cold start (the warm-up's trend), four minutes as 0-180-180-0 with the drift estimated
// against the paper's 2 x 120 s: under half its error, with an honest sigma (10 Hz, 1000 runs each).
TEST(NorthfinderCli, DriftCancellingOrderWithTheDriftEstimatedBeatsTheWarmUp) {
  const std::string common = "montecarlo --json --runs 1000 --rate-hz 10 --threads 2 --gyro-on-s 0";
  const Outcome dc = northfinder(common + " --dwell-s 60 --drift-cancelling --estimate-drift");
  const Outcome paper = northfinder(common + " --dwell-s 120");
  ASSERT_EQ(dc.status, 0) << dc.err;
  ASSERT_EQ(paper.status, 0) << paper.err;
  const nlohmann::json a = nlohmann::json::parse(dc.out), b = nlohmann::json::parse(paper.out);
  EXPECT_LT(a["rms_arcsec"].get<double>(), 0.5 * b["rms_arcsec"].get<double>());  // measured 34.7" / 82.8"
  EXPECT_GE(a["normalized_error_rms"].get<double>(), 0.9);
  EXPECT_LE(a["normalized_error_rms"].get<double>(), 1.1);
  EXPECT_NE(a["scenario"].get<std::string>().find("drift estimated"), std::string::npos);
}

// A campaign split in shards (as GNU parallel or a Slurm array runs it) and merged prints the
// statistics of the whole campaign, bit for bit: the same JSON but for the wall time.
TEST(NorthfinderCli, MontecarloShardsMergeToTheUnshardedStatistics) {
  const std::string campaign = "montecarlo --runs 11 --dwell-s 10 --seed 4 --mode 4pos --threads 2";
  const Outcome whole = northfinder(campaign + " --json");
  ASSERT_EQ(whole.status, 0) << whole.err;
  std::string files;
  for (int k : {3, 1, 2}) {  // any order
    const std::string path = temp_path("shard" + std::to_string(k) + ".json");
    const Outcome shard = northfinder(campaign + " --shard " + std::to_string(k) + "/3 --output " + path);
    ASSERT_EQ(shard.status, 0) << shard.err;
    EXPECT_EQ(shard.out, "");  // a shard has no statistics of its own
    files += " " + path;
  }
  const Outcome merged = northfinder("montecarlo merge --json" + files);
  ASSERT_EQ(merged.status, 0) << merged.err;
  nlohmann::json a = nlohmann::json::parse(whole.out), b = nlohmann::json::parse(merged.out);
  a.erase("wall_s");
  b.erase("wall_s");
  EXPECT_EQ(a.dump(), b.dump());  // the text of every double: bit for bit
  EXPECT_EQ(b["runs"].get<int>(), 11);
  // Every shard once: a missing or repeated one is refused.
  const std::string one = temp_path("shard1.json"), two = temp_path("shard2.json");
  expect_bad_input("montecarlo merge " + one + " " + two, "FILES: shard 3/3 is missing");
  expect_bad_input("montecarlo merge " + one + " " + one, "shard: shard 1/3 is also " + one);
  expect_bad_input(campaign + " --shard 4/3 --output x.json", "--shard: '4/3': expected K/N with 1 <= K <= N");
  expect_bad_input(campaign + " --shard 1/3", "--output: --shard writes its runs to --output FILE");
}

// Merged, a campaign whose runs all fail fails as the unsharded one does.
TEST(NorthfinderCli, MontecarloMergeOfFailedRunsFails) {
  const std::string campaign = "montecarlo --runs 4 --dwell-s 8 --mode 2pos --estimate-latitude --threads 1";
  const std::string a = temp_path("failed1.json"), b = temp_path("failed2.json");
  ASSERT_EQ(northfinder(campaign + " --shard 1/2 --output " + a).status, 0);
  ASSERT_EQ(northfinder(campaign + " --shard 2/2 --output " + b).status, 0);
  const Outcome merged = northfinder("montecarlo merge " + a + " " + b);
  EXPECT_EQ(merged.status, 1);
  EXPECT_NE(merged.err.find("montecarlo: 4 of 4 runs failed; the first: solver: "), std::string::npos) << merged.err;
  EXPECT_NE(merged.out.find("no statistics"), std::string::npos) << merged.out;
}

TEST(NorthfinderCli, AllanOfARunLogUsesItsLongestDwell) {
  // A white-noise gyro file, so the ARW read off the curve has one true value to meet.
  const std::string gyro = write_temp("white.json",
                                      "{\"base\": \"f120h-m\", \"bias_instability_dph\": 0, "
                                      "\"rrw_dphprh\": 0, \"quantization_dph\": 0, \"temp_coeff_dph_per_c\": 0}\n");
  const std::string log = temp_path("allan_run.csv");
  ASSERT_EQ(northfinder("simulate --no-firmware --seed 11 --dwell-s 120 --rate-hz 200 --gyro " + gyro + " --log " + log)
                .status,
            0);
  const Outcome o = northfinder("allan --json --input " + log);
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.err.find("using its longest dwell"), std::string::npos) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  // f120h-m ARW is 0.00035 deg/sqrt(h); read off a 2-minute record it is good to a few per cent.
  EXPECT_NEAR(j["arw_dprh"].get<double>(), 0.00035, 0.00035 * 0.15);
}

TEST(NorthfinderCli, BadCommandLineValues) {
  expect_bad_input("simulate --latitude-deg 95", "--latitude-deg: 95 deg is not a latitude");
  expect_bad_input("simulate --pitch-deg 20", "--pitch-deg: 20 deg is beyond the compensable tilt range");
  expect_bad_input("simulate --roll-deg -16", "--roll-deg");
  expect_bad_input("simulate --dwell-s abc", "--dwell-s");
  expect_bad_input("simulate --dwell-s 3", "--dwell-s: 3 s is too short");
  expect_bad_input("simulate --mode 3pos", "--mode");
  expect_bad_input("simulate --mode npos --positions 1", "--positions: 1 positions");
  expect_bad_input("simulate --gyro nosuch", "--gyro: 'nosuch' is neither a preset");
  expect_bad_input("simulate --axes yq", "--axes");
  expect_bad_input(std::string("simulate --pitch-deg 3 --scenario ") + NF_SCENARIO_DIR + "/fault_tilt_range.json",
                   "--pitch-deg: give the scenario either as flags or as --scenario FILE, not both");
  expect_bad_input("simulate --log x.csv", "--log: the sample log comes from --no-firmware runs");
  expect_bad_input("simulate --scenario /nonexistent.json", "/nonexistent.json: cannot open the file");
  expect_bad_input("simulate --rtl-timing --no-firmware", "--rtl-timing: needs the firmware");
  expect_bad_input("simulate --rtl-timing --fidelity rtl", "--rtl-timing: is model fidelity's preview");
  expect_bad_input("simulate --heading-talker hc", "--heading-talker: 'hc': expected two upper-case letters");
  expect_bad_input("simulate --heading-talker PN", "--heading-talker: 'PN'");
  expect_bad_input("simulate --heading-talker HCX", "--heading-talker");
  expect_bad_input("simulate --no-firmware --host-log x.log",
                   "--host-log: the host's lines come from runs of the firmware");
  expect_bad_input("frobnicate", "frobnicate");
}

// A unit with the default mounting on a turntable, four positions of 30 s per reference heading.
std::string calibration_scenario() {
  return write_temp("cal_scenario.json", R"({
    "base": {"heading_deg": 0, "pitch_deg": 4, "roll_deg": -3},
    "calibration": "none",
    "workflow": {"mode": "4pos", "dwell_s": 30},
    "seed": 31
  })");
}

TEST(NorthfinderCli, CalibrateFromAScenarioThenSimulateWithIt) {
  const std::string scenario = calibration_scenario(), cal = temp_path("cal.json");
  const Outcome o = northfinder("calibrate --scenario " + scenario +
                                " --headings-deg 0,120,240 --id bench-1 --output " + cal + " --json --quiet");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["calibration"], "bench-1");
  EXPECT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["estimated_from"]["positions"], 12);
  // The default unit: index mark 41.7 deg, the FOG's in-plane axis 95" (sim/unit_mounting.hpp).
  const double sigma_deg = j["sigma"]["index_offset_arcsec"].get<double>() / 3600.0;
  EXPECT_NEAR(j["index_offset_deg"].get<double>(), 41.7 + 95.0 / 3600.0, 5.0 * sigma_deg);
  // Each run without a calibration was off by about the offset.
  for (const auto& r : j["runs"]) EXPECT_GT(std::abs(r["uncalibrated_error_arcsec"].get<double>()), 30000.0);
  // The file it wrote is what simulate loads, and the firmware reports its name.
  const Outcome s = northfinder("simulate --scenario " + scenario + " --calibration " + cal + " --json");
  ASSERT_EQ(s.status, 0) << s.err;
  const nlohmann::json r = nlohmann::json::parse(s.out);
  EXPECT_TRUE(r["as_expected"].get<bool>()) << r["verdict"];
  EXPECT_EQ(r["calibration"]["reported"], "bench-1");
  EXPECT_EQ(r["calibration"]["source"], cal);
}

TEST(NorthfinderCli, CalibrateFromRecordedSummaries) {
  const std::string scenario = calibration_scenario();
  std::string summaries;
  for (int h : {30, 150, 270}) {
    const std::string file = write_temp("cal_run_" + std::to_string(h) + ".json", R"({
      "base": {"heading_deg": )" + std::to_string(h) + R"(, "pitch_deg": 4, "roll_deg": -3},
      "calibration": "none", "workflow": {"mode": "4pos", "dwell_s": 30}, "seed": )" + std::to_string(40 + h) +
                                                                                      "}");
    const std::string summary = temp_path("summary_" + std::to_string(h) + ".json");
    const Outcome s = northfinder("simulate --scenario " + file + " --summary " + summary + " --quiet");
    EXPECT_EQ(s.status, 1) << s.err;  // no calibration: off by the offset, not as expected
    const nlohmann::json sj = nlohmann::json::parse(read_file(summary));
    EXPECT_DOUBLE_EQ(sj["reference_heading_deg"].get<double>(), h);
    EXPECT_EQ(sj["calibration"]["calibration"], "NONE");
    summaries += " " + summary;
  }
  const Outcome o = northfinder("calibrate --summaries" + summaries + " --json");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  const double sigma_deg = j["sigma"]["index_offset_arcsec"].get<double>() / 3600.0;
  EXPECT_NEAR(j["index_offset_deg"].get<double>(), 41.7 + 95.0 / 3600.0, 5.0 * sigma_deg);
}

TEST(NorthfinderCli, BadCalibrationInput) {
  expect_bad_input("calibrate --output x.json", "--scenario: give either --scenario FILE.json");
  expect_bad_input("calibrate --scenario " + calibration_scenario() + " --headings-deg 0 --json",
                   "--headings-deg: expected at least 2 reference headings");
  expect_bad_input("calibrate --scenario " + calibration_scenario() + " --id 'a b' --json", "--id: 'a b'");
  const std::string no_ref = write_temp("noref.json", R"({"latitude_deg": 39.1, "positions": [
    {"dial_deg": 0, "pitch_deg": 0, "roll_deg": 0, "duration_s": 60, "rate_dph": {"y": 11.6}, "sigma_dph": {"y": 0.003}}]})");
  expect_bad_input("calibrate --summaries " + no_ref + " " + no_ref + " --json",
                   no_ref + ":1: reference_heading_deg: a calibration run needs the reference heading");
  expect_bad_input("simulate --calibration /nonexistent/cal.json",
                   "/nonexistent/cal.json: --calibration: cannot open the file");
  expect_bad_input("simulate --no-firmware --calibration none", "--calibration: needs the firmware");
  const std::string bad =
      write_temp("badcal.json", "{\"calibration\": \"x\",\n \"index_offset_deg\": -3, \"scale_factor_ppm\": 0}");
  expect_bad_input("simulate --calibration " + bad, bad + ":2: index_offset_deg: expected 0 <= offset < 360 deg");
}

TEST(NorthfinderCli, BadGyroFile) {
  const std::string path = write_temp("gyro.json", "{\n  \"base\": \"f120h-m\",\n  \"arw_dprh\": -1\n}\n");
  expect_bad_input("simulate --gyro " + path, path + ":3: arw_dprh: expected a value >= 0");
  const std::string typo = write_temp("gyro2.json", "{\"arw\": 0.001}");
  expect_bad_input("simulate --gyro " + typo, typo + ":1: arw: unknown field");
  const std::string warm = write_temp("gyro3.json", "{\"base\": \"f120h-m\",\n \"warmup_tau_s\": 0}");
  expect_bad_input("simulate --gyro " + warm,
                   warm + ":2: warmup_tau_s: a warm-up needs a time constant warmup_tau_s > 0");
  expect_bad_input("simulate --gyro-on-s -1", "--gyro-on-s: expected a time >= 0 s");
}

TEST(NorthfinderCli, BadSummaryFiles) {
  expect_bad_input("solve --input /nonexistent/x.json", "/nonexistent/x.json: cannot open the file");
  const std::string syntax = write_temp("syntax.json", "{\n \"positions\": [\n  {\"dial_deg\": 0,}\n ]\n}\n");
  expect_bad_input("solve --input " + syntax, syntax + ":3: not valid JSON");
  const std::string nan_field = write_temp(
      "field.json",
      "{\"latitude_deg\": 39.1, \"positions\": [\n"
      " {\"dial_deg\": 0, \"pitch_deg\": 4, \"roll_deg\": -3, \"duration_s\": 60, \"rate_dph\": {\"y\": 12.28}},\n"
      " {\"dial_deg\": 180, \"pitch_deg\": \"four\", \"roll_deg\": -3, \"duration_s\": 60, \"rate_dph\": {\"y\": "
      "-12.29}}\n"
      "]}\n");
  expect_bad_input("solve --input " + nan_field, nan_field + ":3: positions[1].pitch_deg: expected a number");
  const std::string one = write_temp(
      "one.json",
      "{\"latitude_deg\": 39.1, \"coarse_heading_deg\": 1, \"positions\": [\n"
      " {\"dial_deg\": 0, \"pitch_deg\": 4, \"roll_deg\": -3, \"duration_s\": 60, \"rate_dph\": {\"y\": 12.28}}\n"
      "]}\n");
  expect_bad_input("solve --input " + one, one);
  const std::string tilted = write_temp(
      "tilted.json",
      "{\"latitude_deg\": 39.1, \"coarse_heading_deg\": 1, \"positions\": [\n"
      " {\"dial_deg\": 0, \"pitch_deg\": 4, \"roll_deg\": -3, \"duration_s\": 60, \"rate_dph\": {\"y\": 12.28}},\n"
      " {\"dial_deg\": 180, \"pitch_deg\": 25, \"roll_deg\": -3, \"duration_s\": 60, \"rate_dph\": {\"y\": -12.29}}\n"
      "]}\n");
  expect_bad_input("solve --input " + tilted, tilted + ":3: positions[1].pitch_deg");
  const std::string pole =
      write_temp("pole.json",
                 "{\"latitude_deg\": 91, \"positions\": [\n"
                 " {\"dial_deg\": 0, \"pitch_deg\": 0, \"roll_deg\": 0, \"duration_s\": 60, \"rate_dph\": {\"y\": 1}}\n"
                 "]}\n");
  expect_bad_input("solve --input " + pole, pole + ":1: latitude_deg");
  expect_bad_input("solve --latitude-deg -91 --input " + nan_field, "--latitude-deg");
}

TEST(NorthfinderCli, BadCsvLogs) {
  const std::string bad =
      write_temp("bad.csv", "t_s,dial_deg,pitch_deg,roll_deg,gy_dph\n0,0,4,-3,12.3\n0.001,0,4,x,12.3\n");
  expect_bad_input("solve --input " + bad, bad + ":3: roll_deg: expected a finite number, got 'x'");
  const std::string short_log = write_temp("short.csv", "t_s,dial_deg,pitch_deg,roll_deg,gy_dph\n0,0,4,-3,12.3\n");
  expect_bad_input("solve --latitude-deg 39 --input " + short_log, short_log);
  const std::string bad_rate = write_temp("bad_rate.csv", "t_s,gy_dph\n0,12.3\n0.001,1e999\n");
  expect_bad_input("allan --input " + bad_rate, bad_rate + ":3: gy_dph: expected a finite number");
  expect_bad_input("allan --column gz_dph --input " + bad_rate, bad_rate + ":1: gz_dph: missing column");
}

TEST(NorthfinderCli, HelpIsNotAnError) {
  const Outcome o = northfinder("simulate --help");
  EXPECT_EQ(o.status, 0);
  EXPECT_NE(o.out.find("--heading-deg"), std::string::npos);
}

}  // namespace

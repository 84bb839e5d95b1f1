#include "apps/northfinder/scenario_file.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "apps/northfinder/calibration_file.hpp"
#include "dsp/math/units.hpp"
#include "sim/sensor_frames.hpp"

namespace nf::app {
namespace {

constexpr double kMaxPhysicalTiltDeg = 30.0;

// The keys that mirror a command-line flag: the file's value goes where the flag's would, and a
// refusal by build_scenario() (which names the flag) is reported at the file's line instead.
struct NumberKey {
  const char* pointer;
  const char* flag;
  double ScenarioFlags::*member;
};
constexpr NumberKey kNumbers[] = {
    {"/site/latitude_deg", "--latitude-deg", &ScenarioFlags::latitude_deg},
    {"/base/heading_deg", "--heading-deg", &ScenarioFlags::heading_deg},
    {"/base/pitch_deg", "--pitch-deg", &ScenarioFlags::pitch_deg},
    {"/base/roll_deg", "--roll-deg", &ScenarioFlags::roll_deg},
    {"/base/initial_dial_deg", "--initial-dial-deg", &ScenarioFlags::initial_dial_deg},
    {"/base/sway_deg", "--sway-deg", &ScenarioFlags::sway_deg},
    {"/base/sway_hz", "--sway-hz", &ScenarioFlags::sway_hz},
    {"/sensors/rate_hz", "--rate-hz", &ScenarioFlags::rate_hz},
    {"/sensors/gyro_on_s", "--gyro-on-s", &ScenarioFlags::gyro_on_s},
    {"/sensors/inclinometer_noise_deg", "--inclinometer-noise-deg", &ScenarioFlags::inclinometer_noise_deg},
    {"/sensors/inclinometer_bias_deg", "--inclinometer-bias-deg", &ScenarioFlags::inclinometer_bias_deg},
    {"/sensors/compass_noise_deg", "--compass-noise-deg", &ScenarioFlags::compass_noise_deg},
    {"/workflow/dwell_s", "--dwell-s", &ScenarioFlags::dwell_s},
    {"/workflow/settle_s", "--settle-s", &ScenarioFlags::settle_s},
};
struct StringKey {
  const char* pointer;
  const char* flag;
  std::string ScenarioFlags::*member;
};
constexpr StringKey kStrings[] = {
    {"/sensors/gyro", "--gyro", &ScenarioFlags::gyro},
    {"/sensors/axes", "--axes", &ScenarioFlags::axes},
    {"/workflow/mode", "--mode", &ScenarioFlags::mode},
    {"/workflow/first_position", "--first-position", &ScenarioFlags::first_position},
    {"/output/heading_talker", "--heading-talker", &ScenarioFlags::heading_talker},
};
struct BoolKey {
  const char* pointer;
  const char* flag;
  bool ScenarioFlags::*member;
};
constexpr BoolKey kBools[] = {
    {"/sensors/white_noise", "--white-noise", &ScenarioFlags::white_noise},
    {"/workflow/drift_cancelling", "--drift-cancelling", &ScenarioFlags::drift_cancelling},
    {"/workflow/estimate_latitude", "--estimate-latitude", &ScenarioFlags::estimate_latitude},
    {"/workflow/estimate_drift", "--estimate-drift", &ScenarioFlags::estimate_drift},
};

struct KindName {
  FaultKind kind;
  const char* name;
};
constexpr KindName kKinds[] = {
    {FaultKind::kGyroFramesStop, "gyro_frames_stop"},
    {FaultKind::kGyroStatusBad, "gyro_status_bad"},
    {FaultKind::kGyroFramesDropped, "gyro_frames_dropped"},
    {FaultKind::kInclinometerSilent, "inclinometer_silent"},
    {FaultKind::kEncoderOpen, "encoder_open"},
    {FaultKind::kDialJammed, "dial_jammed"},
    {FaultKind::kDialDrag, "dial_drag"},
    {FaultKind::kGpsNoFix, "gps_no_fix"},
    {FaultKind::kBaseBump, "base_bump"},
    {FaultKind::kIndexMissing, "index_missing"},
    {FaultKind::kEncoderGlitch, "encoder_glitch"},
};

std::string kind_list() {
  std::string s;
  for (const KindName& k : kKinds) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}

bool boolean(const JsonFile& f, const std::string& pointer) {
  const nlohmann::json& v = f.at(pointer);
  if (!v.is_boolean()) f.fail(pointer, "expected true or false");
  return v.get<bool>();
}

void one_of(const JsonFile& f, const std::string& pointer, const std::string& value,
            std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) {
    if (value == a) return;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  f.fail(pointer, "'" + value + "': expected one of " + list);
}

FaultInjection read_fault(const JsonFile& f, const std::string& at) {
  f.only_keys(
      at, {"kind", "at_s", "rtl_at_s", "probability", "drag_nm_per_radps", "pitch_deg", "roll_deg", "periods", "wire"});
  FaultInjection fi;
  const std::string kind = f.string(at + "/kind");
  bool known = false;
  for (const KindName& k : kKinds)
    if (kind == k.name) {
      fi.kind = k.kind;
      known = true;
    }
  if (!known) f.fail(at + "/kind", "unknown fault '" + kind + "' (expected one of: " + kind_list() + ")");
  fi.at_s = f.optional_number(at + "/at_s").value_or(0.0);
  if (fi.at_s < 0.0) f.fail(at + "/at_s", "expected a time >= 0 s");
  fi.rtl_at_s = f.optional_number(at + "/rtl_at_s");
  if (fi.rtl_at_s && *fi.rtl_at_s < 0.0) f.fail(at + "/rtl_at_s", "expected a time >= 0 s");
  if (fi.kind == FaultKind::kGyroFramesDropped) {
    fi.probability = f.number(at + "/probability");
    if (!(fi.probability > 0.0 && fi.probability <= 1.0)) f.fail(at + "/probability", "expected 0 < p <= 1");
  } else if (f.has(at + "/probability")) {
    f.fail(at + "/probability", "only gyro_frames_dropped takes a probability");
  }
  if (fi.kind == FaultKind::kDialDrag) {
    fi.drag_nm_per_radps = f.number(at + "/drag_nm_per_radps");
    if (!(fi.drag_nm_per_radps > 0.0 && fi.drag_nm_per_radps <= 100.0))
      f.fail(at + "/drag_nm_per_radps", "expected 0 < drag <= 100 N m s/rad");
  } else if (f.has(at + "/drag_nm_per_radps")) {
    f.fail(at + "/drag_nm_per_radps", "only dial_drag takes a drag");
  }
  if (fi.kind == FaultKind::kBaseBump) {
    fi.pitch_deg = f.optional_number(at + "/pitch_deg").value_or(0.0);
    fi.roll_deg = f.optional_number(at + "/roll_deg").value_or(0.0);
    if (std::abs(fi.pitch_deg) > 10.0) f.fail(at + "/pitch_deg", "expected a step within +-10 deg");
    if (std::abs(fi.roll_deg) > 10.0) f.fail(at + "/roll_deg", "expected a step within +-10 deg");
    if (fi.pitch_deg == 0.0 && fi.roll_deg == 0.0) f.fail(at, "a base_bump needs pitch_deg or roll_deg");
  } else if (f.has(at + "/pitch_deg") || f.has(at + "/roll_deg")) {
    f.fail(at, "only base_bump takes pitch_deg and roll_deg");
  }
  if (fi.kind == FaultKind::kEncoderOpen && f.has(at + "/wire")) {
    const std::string w = f.string(at + "/wire");
    one_of(f, at + "/wire", w, {"sin", "both"});
    fi.both_wires = w == "both";
  } else if (f.has(at + "/wire")) {
    f.fail(at + "/wire", "only encoder_open takes a wire");
  }
  if (fi.kind == FaultKind::kIndexMissing && (f.has(at + "/at_s") || f.has(at + "/rtl_at_s")))
    f.fail(at, "the index mark is missing from power-on: no at_s");
  if (fi.kind == FaultKind::kEncoderGlitch) {
    if (auto p = f.optional_number(at + "/periods")) {
      if (*p != std::floor(*p) || *p == 0.0 || std::abs(*p) > 8.0)
        f.fail(at + "/periods", "expected a whole number of signal periods, -8..8, not 0");
      fi.periods = static_cast<int>(*p);
    }
  } else if (f.has(at + "/periods")) {
    f.fail(at + "/periods", "only encoder_glitch takes periods");
  }
  return fi;
}

// The unit: every key optional, the default unit's value otherwise.
void read_instrument(const JsonFile& f, ScenarioFile& s) {
  sim::UnitMounting& m = s.mounting;
  if (auto v = f.optional_number("/instrument/index_offset_deg")) {
    if (!dsp::valid_index_offset_deg(*v)) f.fail("/instrument/index_offset_deg", "expected 0 <= offset < 360 deg");
    m.index_offset_rad = dsp::deg_to_rad(*v);
  }
  constexpr double kMaxMisalignmentArcsec = 3600.0;
  if (auto v = f.optional_number("/instrument/fog_in_plane_arcsec")) {
    if (!(std::abs(*v) <= kMaxMisalignmentArcsec)) f.fail("/instrument/fog_in_plane_arcsec", "expected -3600..3600\"");
    m.fog.in_plane_rad = dsp::arcsec_to_rad(*v);
  }
  if (auto v = f.optional_number("/instrument/fog_out_of_plane_arcsec")) {
    if (!(std::abs(*v) <= kMaxMisalignmentArcsec))
      f.fail("/instrument/fog_out_of_plane_arcsec", "expected -3600..3600\"");
    m.fog.out_of_plane_rad = dsp::arcsec_to_rad(*v);
  }
  if (auto v = f.optional_number("/instrument/fog_scale_factor_ppm")) {
    if (!dsp::valid_scale_factor_ppm(*v)) f.fail("/instrument/fog_scale_factor_ppm", "expected -5000..5000 ppm");
    m.fog_scale_factor_ppm = *v;
  }
}

}  // namespace

const char* fault_kind_name(FaultKind kind) {
  for (const KindName& k : kKinds)
    if (k.kind == kind) return k.name;
  return "?";
}

ScenarioFile read_scenario_file(const JsonFile& f) {
  f.only_keys("", {"description", "site", "base", "instrument", "calibration", "sensors", "workflow", "output",
                   "faults", "expect", "seed"});
  if (f.has("/output")) f.only_keys("/output", {"heading_talker"});
  if (f.has("/site")) f.only_keys("/site", {"latitude_deg", "longitude_deg", "position_from"});
  if (f.has("/base"))
    f.only_keys("/base", {"heading_deg", "pitch_deg", "roll_deg", "sway_deg", "sway_hz", "initial_dial_deg"});
  if (f.has("/instrument"))
    f.only_keys("/instrument",
                {"index_offset_deg", "fog_in_plane_arcsec", "fog_out_of_plane_arcsec", "fog_scale_factor_ppm"});
  if (f.has("/sensors"))
    f.only_keys("/sensors", {"gyro", "gyro_on_s", "white_noise", "axes", "rate_hz", "inclinometer_noise_deg",
                             "inclinometer_bias_deg", "compass_noise_deg", "gps_receiver"});
  if (f.has("/workflow"))
    f.only_keys("/workflow", {"mode", "positions", "first_position", "drift_cancelling", "estimate_latitude",
                              "estimate_drift", "dwell_s", "settle_s", "rtl_dwell_s"});
  if (f.has("/expect")) f.only_keys("/expect", {"state", "fault"});

  ScenarioFile s;
  s.name = f.name();
  if (f.has("/description")) s.description = f.string("/description");
  for (const NumberKey& k : kNumbers)
    if (auto v = f.optional_number(k.pointer)) s.flags.*k.member = *v;
  for (const StringKey& k : kStrings)
    if (f.has(k.pointer)) s.flags.*k.member = f.string(k.pointer);
  for (const BoolKey& k : kBools)
    if (f.has(k.pointer)) s.flags.*k.member = boolean(f, k.pointer);
  one_of(f, "/workflow/mode", s.flags.mode, {"2pos", "4pos", "npos"});
  one_of(f, "/workflow/first_position", s.flags.first_position, {"paper", "optimal"});
  if (auto n = f.optional_number("/workflow/positions")) {
    if (*n != std::floor(*n) || *n < 3 || *n > 36) f.fail("/workflow/positions", "expected a whole number 3..36");
    s.flags.positions = static_cast<int>(*n);
  }
  if (auto seed = f.optional_number("/seed")) {
    if (*seed != std::floor(*seed) || *seed < 0 || *seed > 9007199254740992.0)
      f.fail("/seed", "expected a whole number >= 0");
    s.flags.seed = static_cast<std::uint64_t>(*seed);
  }
  if (auto lon = f.optional_number("/site/longitude_deg")) {
    if (std::abs(*lon) > 180.0) f.fail("/site/longitude_deg", "expected -180..180 deg");
    s.longitude_deg = *lon;
  }
  if (f.has("/site/position_from")) {
    const std::string from = f.string("/site/position_from");
    one_of(f, "/site/position_from", from, {"gps", "host"});
    s.position_from_gps = from == "gps";
  }
  if (f.has("/sensors/gps_receiver")) {
    s.gps_receiver = f.string("/sensors/gps_receiver");
    if (!sim::gps_receiver_preset(s.gps_receiver)) {
      std::string list;
      for (const std::string& n : sim::gps_receiver_names()) list += (list.empty() ? "" : ", ") + n;
      f.fail("/sensors/gps_receiver", "'" + s.gps_receiver + "': expected one of " + list);
    }
  }
  if (auto d = f.optional_number("/workflow/rtl_dwell_s")) {
    if (!(*d > 0.0 && *d <= 60.0)) f.fail("/workflow/rtl_dwell_s", "expected 0 < dwell <= 60 s");
    s.rtl_dwell_s = *d;
  }
  if (f.has("/faults")) {
    const nlohmann::json& faults = f.array("/faults");
    for (std::size_t i = 0; i < faults.size(); ++i) s.faults.push_back(read_fault(f, "/faults/" + std::to_string(i)));
  }
  read_instrument(f, s);
  if (f.has("/calibration")) s.calibration_source = f.string("/calibration");
  {
    const std::string dir = s.name.find('/') == std::string::npos ? "." : s.name.substr(0, s.name.rfind('/'));
    try {
      s.calibration = resolve_calibration(s.calibration_source, dir);
    } catch (const InputError& e) {
      f.fail("/calibration", e.one_line());
    }
  }
  if (f.has("/expect/state")) s.expect_state = f.string("/expect/state");
  if (f.has("/expect/fault")) {
    s.expect_fault = f.string("/expect/fault");
    s.expect_state = f.has("/expect/state") ? s.expect_state : "fault";
  }

  // A tilt beyond the solver's compensable range is a valid scenario here (the firmware must refuse
  // it with its tilt fault); only a tilt no tripod stands at is refused.
  for (const char* p : {"/base/pitch_deg", "/base/roll_deg"})
    if (f.has(p) && !(std::abs(f.number(p)) <= kMaxPhysicalTiltDeg))
      f.fail(p, "expected a tilt within +-" + std::to_string(static_cast<int>(kMaxPhysicalTiltDeg)) + " deg");
  // The command line's other checks, reported at the file's line of the offending key.
  try {
    ScenarioFlags checked = s.flags;
    checked.pitch_deg = checked.roll_deg = 0.0;
    (void)build_scenario(checked);
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    for (const NumberKey& k : kNumbers)
      if (e.field() == k.flag) f.fail(k.pointer, e.what());
    for (const StringKey& k : kStrings)
      if (e.field() == k.flag) f.fail(k.pointer, e.what());
    for (const BoolKey& k : kBools)
      if (e.field() == k.flag) f.fail(k.pointer, e.what());
    if (e.field() == "--positions") f.fail("/workflow/positions", e.what());
    f.fail("", e.field() + ": " + e.what());
  }
  return s;
}

ScenarioFile load_scenario_file(const std::string& path) { return read_scenario_file(JsonFile::load(path)); }

}  // namespace nf::app

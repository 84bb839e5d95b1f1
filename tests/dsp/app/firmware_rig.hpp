#pragma once
// The firmware on the fake FPGA with the platform's main loop, for the firmware's tests
// (tests/dsp/app/*_test.cpp): the rig, its configuration and the checks every fault test shares.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "dsp/app/firmware.hpp"
#include "dsp/math/units.hpp"
#include "dsp/protocol/nmea.hpp"
#include "tests/dsp/hal/fake_fpga.hpp"

namespace nf::dsp::app::test_rig {

using nf::testing::FakeFpga;
using nf::testing::FakeScenario;

inline std::string cmd(const std::string& body) { return protocol::finish_nmea(body); }

// The fake's index mark is at its dial angle index_dial_rad: a calibration that says so makes the
// firmware's dial the fake's.
inline FirmwareConfig test_config() {
  FirmwareConfig c;
  c.dwell_s = 5.0;
  c.limits.settle_s = 0.5;
  c.calibration.id = "FAKE";
  c.calibration.index_offset_rad = FakeScenario{}.index_dial_rad;
  return c;
}

struct Rig {
  explicit Rig(const FakeScenario& sc = {}, const FirmwareConfig& cfg = test_config())
      : fake(sc, cfg.loop), fw(fake, cfg) {}

  // The platform's main loop until `done` or max_s of FPGA time; `each` runs after every poll.
  bool run(const std::function<bool()>& done, double max_s, const std::function<void()>& each = {}) {
    while (fake.time_s() < max_s) {
      fw.poll();
      if (each) each();
      if (done()) return true;
      fake.wait_for_interrupt(fw.next_timeout_us());
    }
    return false;
  }
  bool run_until_state(State s, double max_s) {
    return run([&] { return fw.state() == s; }, max_s);
  }
  bool run_until_finished(double max_s) {
    return run([&] { return fw.state() == State::kDone || fw.state() == State::kFault; }, max_s);
  }
  // Sentences of one kind that were sent (the body between $ and *).
  std::vector<std::vector<std::string>> sent(const std::string& address) const {
    std::vector<std::vector<std::string>> v;
    for (const auto& l : fake.tx_lines()) {
      auto s = protocol::split_nmea(l.text);
      if (!s || s->address != address) continue;
      std::vector<std::string> f;
      for (auto x : s->fields) f.emplace_back(x);
      v.push_back(f);
    }
    return v;
  }
  // Lets the output UART finish what is queued.
  void drain_tx() {
    for (int i = 0; i < 200; ++i) {
      fw.poll();
      fake.wait_for_interrupt(2000);
    }
  }
  FakeFpga fake;
  Firmware fw;
};

inline void expect_fault_reported(Rig& r, FaultCode f) {
  ASSERT_EQ(r.fw.state(), State::kFault) << "fault " << to_string(r.fw.fault());
  EXPECT_EQ(r.fw.fault(), f) << to_string(r.fw.fault()) << " instead of " << to_string(f);
  EXPECT_EQ(r.fw.result(), nullptr);
  r.drain_tx();
  const auto hdg = r.sent("PNSKHDG");
  ASSERT_FALSE(hdg.empty());
  const auto& last = hdg.back();  // heading, sigma, state, code
  ASSERT_EQ(last.size(), 4u);
  EXPECT_EQ(last[0], "");
  EXPECT_EQ(last[1], "");
  EXPECT_EQ(last[2], "FAULT");
  EXPECT_EQ(last[3], std::to_string(code(f)));
  const auto hdt = r.sent("HEHDT");
  ASSERT_FALSE(hdt.empty());
  EXPECT_EQ(hdt.back()[0], "");  // never a heading without its validity
  EXPECT_FALSE(r.fake.pwm_enabled());
}

// The state the progress sentences showed last before FAULT: where the fault was found.
inline std::string state_before_fault(const Rig& r) {
  std::string before;
  for (const auto& f : r.sent("PNSKPRG")) {
    if (f[0] == "FAULT") return before;
    before = f[0];
  }
  return "(no fault)";
}

// Seeks (2POS, 5 s dwells by default) with the scenario's fault, runs until the firmware stops;
// the fault must be the named one, found in state `during`.
inline void seek_into_fault(Rig& r, FaultCode f, const std::string& during,
                            const std::string& seek = "PNSKCMD,SEEK,2POS,5", double max_s = 40.0) {
  r.fake.host_line_at(0.2, cmd(seek));
  r.run_until_finished(max_s);
  expect_fault_reported(r, f);
  EXPECT_EQ(state_before_fault(r), during);
}

// DONE with a heading within 5 sigma of the truth, sent as $PNSKHDG and $HEHDT.
inline void expect_heading_found(Rig& r, const std::string& hdt_address = "HEHDT") {
  ASSERT_EQ(r.fw.state(), State::kDone) << to_string(r.fw.fault());
  ASSERT_NE(r.fw.result(), nullptr);
  const Result& res = *r.fw.result();
  const double err = wrap_pi(res.heading_rad - r.fake.scenario().heading_rad);
  EXPECT_GT(res.sigma_rad, 0.0);
  EXPECT_LT(res.sigma_rad, deg_to_rad(0.5));
  EXPECT_LT(std::abs(err), 5.0 * res.sigma_rad)
      << "error " << rad_to_deg(err) << " deg, sigma " << rad_to_deg(res.sigma_rad);
  const auto hdg = r.sent("PNSKHDG");
  ASSERT_FALSE(hdg.empty());
  EXPECT_EQ(hdg.back()[2], "DONE");
  EXPECT_EQ(hdg.back()[3], "0");
  EXPECT_NEAR(std::stod(hdg.back()[0]), rad_to_deg(res.heading_rad), 1e-4);
  EXPECT_NEAR(std::stod(hdg.back()[1]), rad_to_deg(res.sigma_rad), 1e-4);
  const auto hdt = r.sent(hdt_address);
  ASSERT_FALSE(hdt.empty());
  EXPECT_EQ(hdt.back()[0], hdg.back()[0]);
  EXPECT_FALSE(r.fake.pwm_enabled());
}

}  // namespace nf::dsp::app::test_rig

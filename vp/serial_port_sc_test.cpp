// The SystemC + Verilator integration on an existing block, before the FPGA top exists: the
// Verilated nf_serial_port in SystemC mode (sc_clock, sc_signal ports), its line driven bit by bit
// by the virtual platform's FOG module (SerialSensor on the shared plant, its dial at rest). Checks that every byte
// sent comes out of the port's byte stream, in order, without line errors, and prints the simulated clock rate of this
// pure-SystemC arrangement (one sc_clock, evaluation on both edges).
#include <chrono>
#include <cstdio>
#include <vector>

#include <systemc>

#include "Vnf_serial_port_sc.h"
#include "refmodel/serial/baud_gen.hpp"
#include "sim/plant.hpp"
#include "vp/serial_sensor.hpp"
#include "vp/top_pins.hpp"

namespace {

using namespace sc_core;

struct Collector : sc_module {
  sc_in<bool> clk{"clk"}, valid{"valid"};
  sc_in<std::uint32_t> data{"data"}, flags{"flags"};
  std::vector<std::uint8_t> bytes;
  unsigned bad_flags = 0;
  SC_HAS_PROCESS(Collector);
  explicit Collector(sc_module_name n) : sc_module(n) {
    SC_METHOD(sample);
    sensitive << clk.pos();
    dont_initialize();
  }
  void sample() {
    if (!valid.read()) return;
    bytes.push_back(static_cast<std::uint8_t>(data.read()));
    if (flags.read() != 0) ++bad_flags;
  }
};

}  // namespace

int sc_main(int /*argc*/, char** /*argv*/) {
  nf::sim::Plant plant(nf::sim::PlantConfig{});
  std::vector<std::uint8_t> sent;
  nf::vp::MessageSource fog;
  fog.next_start_s = [&plant] { return plant.next_start_s(nf::sim::SensorPort::kFog); };
  fog.take = [&] {
    plant.rest_until(sc_time_stamp().to_seconds());
    nf::sim::Transmission tr = plant.take(nf::sim::SensorPort::kFog);
    if (tr.sent) sent.insert(sent.end(), tr.bytes.begin(), tr.bytes.end());
    return tr;
  };
  nf::vp::SerialSensor sensor("fog", fog);
  sc_clock clk("clk", nf::vp::kClockPeriod);
  sc_signal<bool> rst_n{"rst_n", false}, rxd{"rxd", true}, lo{"lo", false}, hi{"hi", true};
  sc_signal<std::uint32_t> zero{"zero", 0}, baud{"baud", nf::ref::serial::baud_increment(921600, nf::vp::kClockHz)};
  sc_signal<bool> byte_valid{"byte_valid"}, byte_gap{"byte_gap"}, frame_valid{"frame_valid"};
  sc_signal<bool> frame_first{"frame_first"}, frame_last{"frame_last"}, overrun{"overrun"};
  sc_signal<std::uint32_t> byte_data{"byte_data"}, byte_flags{"byte_flags"}, byte_time{"byte_time"};
  sc_signal<std::uint32_t> frame_data{"frame_data"}, frame_time{"frame_time"}, fifo_count{"fifo_count"};
  sc_signal<std::uint32_t> overrun_count{"overrun_count"}, c_good{"c_good"}, c_sum{"c_sum"}, c_skip{"c_skip"};
  sc_signal<std::uint32_t> c_over{"c_over"}, c_line{"c_line"};

  Vnf_serial_port_sc dut("dut");
  dut.clk_i(clk);
  dut.rst_ni(rst_n);
  dut.rxd_i(rxd);
  dut.time_us_i(zero);
  dut.cfg_baud_inc_i(baud);
  dut.cfg_parity_i(zero);
  dut.cfg_stop2_i(lo);
  dut.cfg_frame_en_i(lo);
  dut.cfg_sync_i(zero);
  dut.cfg_sync_len_i(zero);
  dut.cfg_frame_len_i(zero);
  dut.cfg_checksum_i(zero);
  dut.cfg_checksum_from_i(zero);
  dut.clear_overrun_i(lo);
  dut.m_byte_valid_o(byte_valid);
  dut.m_byte_ready_i(hi);
  dut.m_byte_data_o(byte_data);
  dut.m_byte_flags_o(byte_flags);
  dut.m_byte_gap_o(byte_gap);
  dut.m_byte_time_o(byte_time);
  dut.m_frame_valid_o(frame_valid);
  dut.m_frame_data_o(frame_data);
  dut.m_frame_first_o(frame_first);
  dut.m_frame_last_o(frame_last);
  dut.m_frame_time_o(frame_time);
  dut.fifo_count_o(fifo_count);
  dut.overrun_o(overrun);
  dut.overrun_count_o(overrun_count);
  dut.cnt_good_o(c_good);
  dut.cnt_checksum_o(c_sum);
  dut.cnt_skipped_o(c_skip);
  dut.cnt_overrun_o(c_over);
  dut.cnt_line_err_o(c_line);
  sensor.txd(rxd);
  Collector col("col");
  col.clk(clk);
  col.valid(byte_valid);
  col.data(byte_data);
  col.flags(byte_flags);

  sc_start(100, SC_NS);
  rst_n.write(true);
  const auto t0 = std::chrono::steady_clock::now();
  const sc_time run(5, SC_MS);
  sc_start(run);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cycles = run / nf::vp::kClockPeriod;

  // The last frame may still be on the line: compare what has come out.
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < col.bytes.size() && i < sent.size(); ++i) mismatches += col.bytes[i] != sent[i];
  std::printf(
      "sent %zu bytes, received %zu, %zu mismatches, %u with line flags; %.3g cycles in %.2f s: %.3g cycles/s\n",
      sent.size(), col.bytes.size(), mismatches, col.bad_flags, cycles, wall, cycles / wall);
  const bool ok =
      mismatches == 0 && col.bad_flags == 0 && col.bytes.size() + 19 >= sent.size() && col.bytes.size() >= 4 * 19;
  std::printf("%s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}

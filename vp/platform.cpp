#include "vp/platform.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <ctime>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include <fmt/core.h>
#include <systemc>

#include "vp/dual_adc.hpp"
#include "vp/emif_bus.hpp"
#include "vp/hbridge_motor.hpp"
#include "vp/host_port.hpp"
#include "vp/serial_sensor.hpp"
#include "vp/top_bind.hpp"
#include "vp/top_engine.hpp"

namespace nf::vp {
namespace {

using namespace sc_core;
constexpr double kPi = 3.14159265358979323846;

// Board reset: low for the first 20 clocks, then released once.
struct ResetGen : sc_module {
  sc_out<bool> rst_n{"rst_n"};
  SC_HAS_PROCESS(ResetGen);
  explicit ResetGen(sc_module_name n) : sc_module(n) { SC_THREAD(run); }
  void run() {
    rst_n.write(false);
    wait(20 * kClockPeriod);
    rst_n.write(true);
  }
};

struct FirmwareCpu : sc_module {
  SC_HAS_PROCESS(FirmwareCpu);
  FirmwareCpu(sc_module_name n, VerilatedBus& bus, FirmwareMain main)
      : sc_module(n), bus_(bus), main_(std::move(main)) {
    SC_THREAD(run);
    // The firmware and its solver run on this coroutine's stack (SystemC's default is 64 KiB).
    set_stack_size(std::size_t{32} << 20);
  }
  void run() {
    wait(1, SC_US);  // out of the FPGA's reset
    main_(bus_);
  }
  VerilatedBus& bus_;
  FirmwareMain main_;
};

// The host session (sim/host_session.hpp) on the host port: what the host received goes to the
// session as it arrives; every millisecond the session may answer (position, seek).
struct HostDriver : sc_module {
  SC_HAS_PROCESS(HostDriver);
  HostDriver(sc_module_name n, HostPort& port, sim::HostSession& session)
      : sc_module(n), port_(port), session_(session) {
    SC_THREAD(run);
  }
  void run() {
    for (;;) {
      if (auto line = session_.pending(sc_time_stamp().to_seconds())) port_.send(*line);
      wait(1, SC_MS);
    }
  }
  HostPort& port_;
  sim::HostSession& session_;
};

// The run's end: once the host has the answer to its seek, the first moment everything the
// firmware sent is in (DESIGN.md: every sentence reaches the host, the last one included): the host
// between lines, its line idle for 1.5 bits after the last stop bit's middle (so the FPGA's
// transmit FIFO is empty and its UART idle: back to back, the next start bit would have begun half
// a bit after that middle), and nothing left in the firmware's transmit queue.
struct EndWatch : sc_module {
  SC_HAS_PROCESS(EndWatch);
  EndWatch(sc_module_name n, HostPort& port, sim::HostSession& session, std::function<std::size_t()> queued)
      : sc_module(n), port_(port), session_(session), queued_(std::move(queued)) {
    SC_THREAD(run);
  }
  void arm() { armed_.notify(SC_ZERO_TIME); }
  void run() {
    const sc_time bit(1.0 / port_.baud(), SC_SEC);
    wait(armed_);
    for (;;) {
      const std::optional<sc_time> idle = port_.idle_since();
      if (session_.finished() && idle && sc_time_stamp() - *idle >= 1.5 * bit && (!queued_ || queued_() == 0)) {
        drained = true;
        sc_stop();
        return;
      }
      wait(bit);
    }
  }
  HostPort& port_;
  sim::HostSession& session_;
  std::function<std::size_t()> queued_;
  sc_event armed_;
  bool drained = false;
};

// The caller's progress: on_tick every tick_s of simulated time.
struct ProgressTicker : sc_module {
  SC_HAS_PROCESS(ProgressTicker);
  ProgressTicker(sc_module_name n, std::function<void(double)> tick, double every_s)
      : sc_module(n), tick_(std::move(tick)), every_(every_s, SC_SEC) {
    if (tick_ && every_s > 0.0) SC_THREAD(run);
  }
  void run() {
    for (;;) {
      wait(every_);
      tick_(sc_time_stamp().to_seconds());
    }
  }
  std::function<void(double)> tick_;
  sc_time every_;
};

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

// The platform built and run: the body of this process's sc_main (below).
RtlResult run_platform(const RtlScenario& sc, const FirmwareMain& firmware) {
  // Nor the kernel's "Simulation stopped by user" info when the run ends (sc_stop).
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  RtlResult r;
  sim::Plant plant(sc.plant);
  sim::HostSession session(sc.host);
  TopPins pins;
  std::unique_ptr<TopEngine> fpga = make_top_engine(pins, sc.fst_path);

  ResetGen reset("reset");
  HBridgeMotor motor("motor", plant);
  auto catch_up = [&motor] { motor.catch_up(); };
  SerialSensor fog("fog", plant_source(plant, sim::SensorPort::kFog, catch_up));
  SerialSensor incl("inclinometer", plant_source(plant, sim::SensorPort::kInclinometer, catch_up));
  SerialSensor compass("compass", plant_source(plant, sim::SensorPort::kCompass, catch_up));
  SerialSensor gps("gps", plant_source(plant, sim::SensorPort::kGps, catch_up));
  HostPort host("host");
  DualAdc adc("adc", plant, catch_up);
  EmifMaster emif("emif");
  // Each device's ports on the pins rtl/top/pins.json gives them (vp.bind: device.port).
  struct Devices {
    ResetGen& reset;
    HBridgeMotor& motor;
    SerialSensor &fog, &incl, &compass, &gps;
    HostPort& host;
    DualAdc& adc;
    EmifMaster& emif;
  } devices{reset, motor, fog, incl, compass, gps, host, adc, emif};
  top_bind::bind_devices(pins, devices);
  VerilatedBus bus(emif);
  FirmwareCpu cpu("dsp", bus, firmware);
  HostDriver host_driver("host_driver", host, session);
  EndWatch end_watch("end_watch", host, session, sc.firmware_output_queued);
  ProgressTicker ticker("progress", sc.on_tick, sc.tick_s);

  host.on_line([&](const std::string& line) {
    const double now = sc_time_stamp().to_seconds();
    if (sc.verbose) {
      fmt::print("[{:10.6f} s] {}\n", now, line);
      std::fflush(stdout);
    }
    if (sc.on_host_line) sc.on_host_line(now, line);
    session.feed(line + "\r\n", now);
    if (session.finished()) end_watch.arm();
  });

  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  sc_start(sc_time(sc.max_time_s, SC_SEC));
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.cpu_s = cpu_seconds() - c0;

  r.sim_time_s = sc_time_stamp().to_seconds();
  const EngineStats es = fpga->stats();
  r.engine = fpga->name();
  r.cycles = es.cycles;
  r.sync_points = es.sync_points;
  r.cycles_per_s = r.wall_s > 0 ? static_cast<double>(r.cycles) / r.wall_s : 0.0;
  r.cycles_per_cpu_s = r.cpu_s > 0 ? static_cast<double>(r.cycles) / r.cpu_s : 0.0;
  r.host_lines = session.lines();
  r.finished = session.finished();
  r.drained = end_watch.drained;
  r.hdt = session.hdt_after_heading();
  if (const auto& h = session.last_heading()) {
    r.state = h->state;
    r.fault_code = h->fault_code;
    r.heading_deg = h->heading_deg;
    r.sigma_deg = h->sigma_deg;
  }
  r.truth_deg = plant.true_heading_rad(r.sim_time_s) * 180.0 / kPi;
  if (r.heading_deg) {
    const double e = std::remainder(*r.heading_deg - r.truth_deg, 360.0);
    r.error_arcsec = e * 3600.0;
  }
  const auto& bs = bus.stats();
  r.bus_reads = bs.reads;
  r.bus_writes = bs.writes;
  r.bus_errors = bs.bus_errors;
  r.irq_wakeups = bs.irq_wakeups;
  r.waits = bs.waits;
  r.adc_conversions = adc.conversions();
  r.gate_edges = motor.gate_edges();
  r.shoot_through_clocks = motor.shoot_through_clocks();
  r.host_framing_errors = host.framing_errors();
  r.fog_frames = fog.messages();
  r.fog_silent = fog.silent();
  return r;
}

// SystemC's way in for a program with a main() of its own: sc_elab_and_sim() runs sc_main, which
// runs the platform asked for here. An exception from the run (a bad input found late) leaves
// SystemC as an exception, not as a report SystemC prints and swallows.
std::function<int()> elaboration;

RtlResult run_rtl_scenario(const RtlScenario& sc, const FirmwareMain& firmware) {
  RtlResult r;
  std::exception_ptr failure;
  elaboration = [&] {
    try {
      r = run_platform(sc, firmware);
    } catch (...) {
      failure = std::current_exception();
    }
    return 0;
  };
  // No SystemC banner on stdout (a caller's --json output; sc_elab_and_sim prints it), unless the
  // caller asked for it.
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  char program[] = "northfinder";
  char* argv[] = {program, nullptr};
  sc_core::sc_elab_and_sim(1, argv);
  elaboration = nullptr;
  if (failure) std::rethrow_exception(failure);
  return r;
}

}  // namespace nf::vp

// The process's one sc_main (libsystemc references it): the platform run_rtl_scenario() asked for.
int sc_main(int /*argc*/, char** /*argv*/) { return nf::vp::elaboration ? nf::vp::elaboration() : 1; }

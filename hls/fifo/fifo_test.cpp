// C-simulation test of the fifo HLS kernel: every call (one clock) against the refmodel
// nf::ref::serial::Fifo (44-bit words, 16 deep, as nf_serial_port has it), every output (the data
// where the memory has been written), under write and read probabilities that change in phases
// (bursts, stalls, overruns, clears). Exit status 0 means the kernel matched.
// Seed: NF_SEED or --seed; clocks: --samples N (default 10^6).

#include <cstdint>
#include <cstdio>

#include "fifo.hpp"
#include "refmodel/serial/fifo.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "hls_csim_fifo");
  const std::uint64_t clocks = opt.samples != 0 ? opt.samples : 1000000;
  nf::tb::Rng rng(opt.seed);
  nf::ref::serial::Fifo model(nf::hls::serial::kFifoDepthLog2, nf::hls::serial::kFifoWidth, 16);
  std::uint64_t mismatches = 0, overruns = 0, calls = 0;
  while (calls < clocks) {
    const double pw = rng.uniform(), pr = rng.uniform() * rng.uniform();
    for (std::int64_t i = rng.range(10, 3000); i > 0; --i, ++calls) {
      const nf::ref::serial::FifoInput in{rng.chance(pw), rng.next() & ((1ULL << 44) - 1), rng.chance(pr),
                                          rng.chance(0.002)};
      nf::hls::serial::FifoOut m{};
      fifo(in.wr_valid, in.wr_data, in.rd_ready, in.clear_overrun, m);
      const auto& o = model.tick(in);
      overruns = o.overrun_count;
      const bool any = o.rd_valid;  // data meaningful while readable
      const bool same = m.rd_valid == o.rd_valid &&
                        (!any || (m.rd_data.to_uint64() == o.rd_data && m.rd_gap == o.rd_gap)) && m.full == o.full &&
                        m.count.to_uint() == o.count && m.overrun == o.overrun &&
                        m.overrun_count.to_uint() == o.overrun_count;
      if (!same && mismatches++ == 0) {
        std::printf(
            "FAIL: first mismatch at call %llu: kernel count %u data %llx overrun %d/%u; model count %u data %llx "
            "overrun %d/%u\n",
            static_cast<unsigned long long>(calls), m.count.to_uint(),
            static_cast<unsigned long long>(m.rd_data.to_uint64()), m.overrun, m.overrun_count.to_uint(), o.count,
            static_cast<unsigned long long>(o.rd_data), o.overrun, o.overrun_count);
      }
    }
  }
  std::printf("hls fifo csim: %llu calls, %llu overruns (mod 2^16), %llu mismatches\n",
              static_cast<unsigned long long>(calls), static_cast<unsigned long long>(overruns),
              static_cast<unsigned long long>(mismatches));
  if (mismatches != 0) return 1;
  std::printf("PASS\n");
  return 0;
}

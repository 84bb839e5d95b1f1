#pragma once
// What the frame assembler finds in a byte sequence, stated without clocks: candidate frame starts
// from left to right over the whole sequence (the rules of frame_asm.hpp). The cycle model
// FrameAsm must find exactly these frames and counts whatever the timing of its input; the tests
// and the testbenches use this as their yardstick (tests/refmodel/frame_asm_test.cpp checks it
// on its own against frames built by sim/).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "refmodel/serial/checksum.hpp"
#include "refmodel/serial/frame_profile.hpp"

namespace nf::ref::serial {

struct ScanByte {
  std::uint8_t data = 0;
  bool err = false;  // framing, parity or break
  bool gap = false;  // bytes were dropped before this one
};

struct ScanResult {
  std::vector<std::size_t> frames;  // index of each good frame's first byte
  std::uint32_t checksum_errors = 0;
  std::uint32_t skipped = 0;
  std::size_t held = 0;  // bytes from the last candidate start on (an incomplete frame)
};

template <class Byte>  // anything with .data, .err, .gap
ScanResult scan_frames(const std::vector<Byte>& in, const FrameProfile& p) {
  ScanResult r;
  const std::size_t n = in.size(), len = p.frame_len, cs = checksum_size(p.checksum);
  std::size_t i = 0;
  while (i < n) {
    std::size_t next = i;
    bool decided = false;
    for (std::size_t k = 0; k < len && !decided; ++k) {
      const std::size_t j = i + k;
      if (j >= n) break;  // not all here yet
      if (in[j].gap && k > 0) {
        r.skipped += static_cast<std::uint32_t>(k);
        next = j;
        decided = true;
      } else if (in[j].err) {
        r.skipped += static_cast<std::uint32_t>(k + 1);
        next = j + 1;
        decided = true;
      } else if (k < p.sync_len && in[j].data != p.sync[k]) {
        r.skipped += 1;
        next = i + 1;
        decided = true;
      } else if (k == len - 1) {
        Checksum sum(p.checksum);
        for (std::size_t m = p.checksum_from; m < len - cs; ++m) sum.add(in[i + m].data);
        std::uint32_t sent = 0;
        for (std::size_t m = len - cs; m < len; ++m) sent = (sent << 8) | in[i + m].data;
        if (sent == sum.value()) {
          r.frames.push_back(i);
          next = i + len;
        } else {
          ++r.checksum_errors;
          ++r.skipped;
          next = i + 1;
        }
        decided = true;
      }
    }
    if (!decided) break;
    i = next;
  }
  r.held = n - i;
  return r;
}

}  // namespace nf::ref::serial

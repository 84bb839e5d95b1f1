#pragma once
// Widths and constants of the sin/cos encoder interpolator. They are in
// refmodel/encoder/encoder_consts.json, from which scripts/gen_consts.py writes Consts
// (generated/encoder_consts.hpp, inherited here) and the RTL's package nf_encoder_pkg
// (rtl/encoder/generated/nf_encoder_pkg.sv); the refmodel and the HLS kernel (hls/encoder_interp)
// take them from Traits. docs/encoder.md explains where each one comes from.

#include "refmodel/encoder/generated/encoder_consts.hpp"

namespace nf::ref::encoder {

struct Traits : Consts {
  // Width of y after iteration i (Consts::kYBitsFirst says why); the model wraps y to it.
  static constexpr int y_bits(int i) { return kYBitsFirst - i > kCordicBits ? kCordicBits : kYBitsFirst - i; }
};

}  // namespace nf::ref::encoder

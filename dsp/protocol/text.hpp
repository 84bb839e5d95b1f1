#pragma once
// Small text helpers of the protocol code: hex bytes for messages, strict number fields.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace nf::dsp::protocol {

std::string hex2(std::uint8_t b);                       // "0xEB"
std::string hex_n(std::uint32_t v, std::size_t bytes);  // "0x1D0F" for bytes = 2

// A decimal number that is the whole field ("-12.5", "3"); nothing for "", "1e5x", "nan", "inf".
std::optional<double> parse_decimal(std::string_view field);
// An unsigned decimal integer that is the whole field.
std::optional<long> parse_count(std::string_view field);
// A printable rendering of a field for an error message (non-printable bytes as \xNN, at most 24 chars).
std::string printable(std::string_view field);

}  // namespace nf::dsp::protocol

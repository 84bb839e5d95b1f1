#pragma once
// Internal: refusal of the first non-finite sample of an array, named with its index ("t_s[12]").

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dsp/common/expected.hpp"

namespace nf::dsp::detail {

inline std::optional<Error> check_finite(const std::string& name, const std::vector<double>& v, std::size_t begin,
                                         std::size_t end) {
  for (std::size_t i = begin; i < end; ++i)
    if (!std::isfinite(v[i])) return make_error(name + "[" + std::to_string(i) + "]", "not a finite number");
  return std::nullopt;
}

}  // namespace nf::dsp::detail

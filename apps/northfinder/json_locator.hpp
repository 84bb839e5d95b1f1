#pragma once
// Where each value of a JSON text starts (its line), keyed by JSON pointer ("/positions/2/dial_deg").
// nlohmann::json reports lines for syntax errors only; this lets a field that is well-formed but
// wrong (a string where a number belongs, a tilt out of range) be reported with its line too.
// The text must already be valid JSON (parse it with nlohmann first).

#include <string>
#include <string_view>
#include <unordered_map>

namespace nf::app {

class JsonLocator {
 public:
  explicit JsonLocator(std::string_view text);

  // Line (1-based) where the value at `pointer` starts; the line of the nearest enclosing value
  // that is known when `pointer` itself is not (e.g. a missing key: the line of its object).
  int line_of(const std::string& pointer) const;

 private:
  std::unordered_map<std::string, int> lines_;
};

// "/positions/2/rate_dph/y" -> "positions[2].rate_dph.y" (how fields are named in messages).
std::string pointer_to_field(const std::string& pointer);

}  // namespace nf::app

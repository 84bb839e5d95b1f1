#pragma once
// A JSON input file with errors that name file, line and field. Readers (position summaries, gyro
// specs, scenarios) use it to pull typed values and to refuse keys they do not know, so a typo
// such as "pitch_dg" is an error rather than a silently ignored field.

#include <initializer_list>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/json_locator.hpp"

namespace nf::app {

class JsonFile {
 public:
  // Reads and parses `path`; throws InputError for a missing file or a syntax error.
  static JsonFile load(const std::string& path);
  // Parses `text` as if it were the file `name` (for tests and stdin).
  static JsonFile parse(const std::string& name, const std::string& text);

  const nlohmann::json& root() const { return root_; }
  const std::string& name() const { return name_; }

  // The value at `pointer`, or an InputError naming it when it is missing.
  const nlohmann::json& at(const std::string& pointer) const;
  bool has(const std::string& pointer) const;

  // Typed access: a finite number; an object; an array; a string.
  double number(const std::string& pointer) const;
  std::optional<double> optional_number(const std::string& pointer) const;
  const nlohmann::json& object(const std::string& pointer) const;
  const nlohmann::json& array(const std::string& pointer) const;
  std::string string(const std::string& pointer) const;

  // Refuses any key of the object at `pointer` that is not in `allowed`.
  void only_keys(const std::string& pointer, std::initializer_list<const char*> allowed) const;

  // An InputError located at `pointer` (line of that value, field named after it).
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;

 private:
  JsonFile(std::string name, std::string text, nlohmann::json root);

  std::string name_;
  std::string text_;
  nlohmann::json root_;
  JsonLocator locator_;
};

}  // namespace nf::app

#include "apps/northfinder/json_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace nf::app {
namespace {

std::string type_name(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

int line_at_byte(const std::string& text, std::size_t byte) {
  int line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

}  // namespace

JsonFile::JsonFile(std::string name, std::string text, nlohmann::json root)
    : name_(std::move(name)), text_(std::move(text)), root_(std::move(root)), locator_(text_) {}

JsonFile JsonFile::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse(path, buffer.str());
}

JsonFile JsonFile::parse(const std::string& name, const std::string& text) {
  try {
    nlohmann::json root = nlohmann::json::parse(text);
    return JsonFile(name, text, std::move(root));
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based, pointing just past where the parser gave up.
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    const std::size_t colon = what.rfind(": ");
    throw InputError(name, line_at_byte(text, at), "",
                     "not valid JSON (" + (colon == std::string::npos ? what : what.substr(colon + 2)) + ")");
  }
}

bool JsonFile::has(const std::string& pointer) const { return root_.contains(nlohmann::json::json_pointer(pointer)); }

void JsonFile::fail(const std::string& pointer, const std::string& message) const {
  throw InputError(name_, locator_.line_of(pointer), pointer_to_field(pointer), message);
}

const nlohmann::json& JsonFile::at(const std::string& pointer) const {
  if (!has(pointer)) fail(pointer, "missing (required)");
  return root_.at(nlohmann::json::json_pointer(pointer));
}

double JsonFile::number(const std::string& pointer) const {
  const nlohmann::json& v = at(pointer);
  if (!v.is_number()) fail(pointer, "expected a number, got " + type_name(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(pointer, "expected a finite number");
  return d;
}

std::optional<double> JsonFile::optional_number(const std::string& pointer) const {
  if (!has(pointer)) return std::nullopt;
  return number(pointer);
}

const nlohmann::json& JsonFile::object(const std::string& pointer) const {
  const nlohmann::json& v = at(pointer);
  if (!v.is_object()) fail(pointer, "expected an object, got " + type_name(v));
  return v;
}

const nlohmann::json& JsonFile::array(const std::string& pointer) const {
  const nlohmann::json& v = at(pointer);
  if (!v.is_array()) fail(pointer, "expected an array, got " + type_name(v));
  return v;
}

std::string JsonFile::string(const std::string& pointer) const {
  const nlohmann::json& v = at(pointer);
  if (!v.is_string()) fail(pointer, "expected a string, got " + type_name(v));
  return v.get<std::string>();
}

void JsonFile::only_keys(const std::string& pointer, std::initializer_list<const char*> allowed) const {
  const nlohmann::json& obj = object(pointer);
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(pointer + "/" + it.key(), "unknown field (expected one of: " + list + ")");
    }
  }
}

}  // namespace nf::app

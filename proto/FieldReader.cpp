#include "proto/FieldReader.hpp"

#include <cmath>

namespace scorpion::proto {

std::string json_type_name(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return "boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return "integer";
    case nlohmann::json::value_t::number_float:
      return "number";
    case nlohmann::json::value_t::string:
      return "string";
    case nlohmann::json::value_t::array:
      return "array";
    case nlohmann::json::value_t::object:
      return "object";
    default:
      return "unknown";
  }
}

FieldReader::FieldReader(const nlohmann::json& j, std::string prefix)
    : j_(j), prefix_(std::move(prefix)) {
  if (!j_.is_object()) {
    fail("bad_type", prefix_, "expected a JSON object, got " + json_type_name(j_));
  }
}

std::string FieldReader::path(std::string_view key) const {
  if (prefix_.empty()) return std::string(key);
  return prefix_ + "." + std::string(key);
}

void FieldReader::fail(std::string code, std::string field, std::string message) {
  if (!error_) error_ = FieldError{std::move(code), std::move(message), std::move(field)};
}

const nlohmann::json* FieldReader::find(std::string_view key, bool required) {
  if (error_) return nullptr;
  const auto it = j_.find(key);
  if (it == j_.end() || it->is_null()) {
    if (required) fail("missing_field", path(key), "field '" + path(key) + "' is required");
    return nullptr;
  }
  return &*it;
}

bool FieldReader::number(std::string_view key, double& out, bool required, double min, double max) {
  const auto* v = find(key, required);
  if (v == nullptr) return false;
  if (!v->is_number()) {
    fail("bad_type", path(key),
         "field '" + path(key) + "' must be a number, got " + json_type_name(*v));
    return false;
  }
  const double d = v->get<double>();
  if (!std::isfinite(d) || d < min || d > max) {
    fail("out_of_range", path(key),
         "field '" + path(key) + "' is " + v->dump() + ", allowed " + nlohmann::json(min).dump() +
             " to " + nlohmann::json(max).dump());
    return false;
  }
  out = d;
  return true;
}

bool FieldReader::integer(std::string_view key, long long& out, bool required, long long min,
                          long long max) {
  const auto* v = find(key, required);
  if (v == nullptr) return false;
  if (!v->is_number_integer()) {
    fail("bad_type", path(key),
         "field '" + path(key) + "' must be an integer, got " + json_type_name(*v));
    return false;
  }
  if (v->is_number_unsigned() &&
      v->get<unsigned long long>() > static_cast<unsigned long long>(max)) {
    fail("out_of_range", path(key),
         "field '" + path(key) + "' is too large, at most " + std::to_string(max));
    return false;
  }
  const long long i = v->get<long long>();
  if (i < min || i > max) {
    fail("out_of_range", path(key),
         "field '" + path(key) + "' is " + std::to_string(i) + ", allowed " + std::to_string(min) +
             " to " + std::to_string(max));
    return false;
  }
  out = i;
  return true;
}

bool FieldReader::boolean(std::string_view key, bool& out, bool required) {
  const auto* v = find(key, required);
  if (v == nullptr) return false;
  if (!v->is_boolean()) {
    fail("bad_type", path(key),
         "field '" + path(key) + "' must be true or false, got " + json_type_name(*v));
    return false;
  }
  out = v->get<bool>();
  return true;
}

bool FieldReader::string(std::string_view key, std::string& out, bool required,
                         std::size_t max_len) {
  const auto* v = find(key, required);
  if (v == nullptr) return false;
  if (!v->is_string()) {
    fail("bad_type", path(key),
         "field '" + path(key) + "' must be a string, got " + json_type_name(*v));
    return false;
  }
  const auto& s = v->get_ref<const std::string&>();
  if (s.size() > max_len) {
    fail("out_of_range", path(key),
         "field '" + path(key) + "' is " + std::to_string(s.size()) + " characters long, at most " +
             std::to_string(max_len));
    return false;
  }
  out = s;
  return true;
}

const nlohmann::json* FieldReader::array(std::string_view key, bool required, std::size_t max_len) {
  const auto* v = find(key, required);
  if (v == nullptr) return nullptr;
  if (!v->is_array()) {
    fail("bad_type", path(key),
         "field '" + path(key) + "' must be an array, got " + json_type_name(*v));
    return nullptr;
  }
  if (v->size() > max_len) {
    fail("out_of_range", path(key),
         "field '" + path(key) + "' has " + std::to_string(v->size()) + " entries, at most " +
             std::to_string(max_len));
    return nullptr;
  }
  return v;
}

const nlohmann::json* FieldReader::object(std::string_view key, bool required) {
  const auto* v = find(key, required);
  if (v == nullptr) return nullptr;
  if (!v->is_object()) {
    fail("bad_type", path(key),
         "field '" + path(key) + "' must be an object, got " + json_type_name(*v));
    return nullptr;
  }
  return v;
}

}  // namespace scorpion::proto

#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace scorpion::proto {

// Why a message was refused: which field and why, as the client is told.
struct FieldError {
  std::string code;     // machine-readable: "bad_type", "missing_field", "out_of_range", ...
  std::string message;  // names what failed and what to do
  std::string field;    // JSON pointer-ish path, e.g. "axes[2]"; empty when it is the whole message
};

// Reads fields out of a JSON object with type and range checks. The first problem is
// kept and later reads become no-ops, so a parser reads straight through and checks once.
class FieldReader {
 public:
  explicit FieldReader(const nlohmann::json& j, std::string prefix = {});

  [[nodiscard]] bool ok() const { return !error_.has_value(); }
  [[nodiscard]] const std::optional<FieldError>& error() const { return error_; }

  // Required fields fail with missing_field; optional ones leave `out` as it was.
  bool number(std::string_view key, double& out, bool required, double min, double max);
  bool integer(std::string_view key, long long& out, bool required, long long min, long long max);
  bool boolean(std::string_view key, bool& out, bool required);
  bool string(std::string_view key, std::string& out, bool required, std::size_t max_len = 256);
  // Returns the array at key (nullptr and an error if it is not an array or too long).
  const nlohmann::json* array(std::string_view key, bool required, std::size_t max_len);
  const nlohmann::json* object(std::string_view key, bool required);

  void fail(std::string code, std::string field, std::string message);
  [[nodiscard]] std::string path(std::string_view key) const;

 private:
  const nlohmann::json* find(std::string_view key, bool required);

  const nlohmann::json& j_;
  std::string prefix_;
  std::optional<FieldError> error_;
};

std::string json_type_name(const nlohmann::json& v);

}  // namespace scorpion::proto

// libFuzzer target: the /ws client-message parser (proto::parse_client_message) on any bytes.
// Whatever arrives, it answers a message or a FieldError naming a field, and never crashes.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "proto/ClientMessages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::int64_t id = 0;
  const auto msg = scorpion::proto::parse_client_message(text, &id);
  if (const auto* err = std::get_if<scorpion::proto::FieldError>(&msg)) {
    // Every refusal says why: an empty message would leave the client guessing.
    if (err->code.empty() || err->message.empty()) __builtin_trap();
  }
  return 0;
}

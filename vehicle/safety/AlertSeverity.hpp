#pragma once

#include <string_view>

namespace scorpion::vehicle::safety {

enum class AlertSeverity { kInfo, kWarning, kCritical };

inline std::string_view to_string(AlertSeverity s) {
  switch (s) {
    case AlertSeverity::kInfo:
      return "info";
    case AlertSeverity::kWarning:
      return "warning";
    case AlertSeverity::kCritical:
      return "critical";
  }
  return "info";
}

}  // namespace scorpion::vehicle::safety

#include "proto/EmbeddedDocuments.hpp"

namespace scorpion::proto {

std::string_view openapi_document() {
  for (const auto& d : embedded_documents()) {
    if (d.path == "openapi.json") return d.text;
  }
  return "{}";
}

}  // namespace scorpion::proto

#pragma once

#include <string_view>
#include <vector>

namespace scorpion::proto {

struct EmbeddedDocument {
  std::string_view path;  // relative to proto/, e.g. "schemas/telemetry.json"
  std::string_view text;
};

// The protocol documents in proto/, compiled in (see EmbedDocuments.cmake).
const std::vector<EmbeddedDocument>& embedded_documents();
// proto/openapi.json.
std::string_view openapi_document();

}  // namespace scorpion::proto

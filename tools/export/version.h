// The exporter's version, written into every blob's metadata. No build date or host name goes
// into a blob, so the same checkpoint and flags always give the same bytes.
#pragma once

namespace flipnet::tools {

constexpr const char* kExporterVersion = "flipnet-export 0.1.0";

}  // namespace flipnet::tools

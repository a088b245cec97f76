// The CAN binding as the blob will hold it (the kIo section of runtime/blob_format.h), plus the
// DBC names the records came from, for messages and --inspect-style summaries.
#pragma once

#include <string>
#include <vector>

#include "runtime/blob_format.h"

namespace flipnet::tools {

struct IoPlan {
  blob::IoHeader header{};
  std::vector<blob::MessageRecord> messages;  // receive first, then send; each by (extended, id)
  std::vector<blob::SignalRecord> signals;    // grouped by message, then by model index
  std::vector<std::string> message_names;     // parallel to messages
  std::vector<std::string> signal_names;      // parallel to signals
};

// The section's bytes: IoHeader, MessageRecord[], SignalRecord[], little-endian as written.
std::vector<uint8_t> io_section_bytes(const IoPlan& plan);

}  // namespace flipnet::tools

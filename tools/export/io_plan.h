// The CAN binding as the blob will hold it (the kIo section, runtime/can/io_section_format.h): the
// records and the DBC names that go into the section's name table.
#pragma once

#include <string>
#include <vector>

#include "runtime/can/io_section_format.h"

namespace flipnet::tools {

struct IoPlan {
  blob::IoHeader header{};
  std::vector<blob::MessageRecord> messages;  // receive first, then send; each by (extended, id)
  std::vector<blob::SignalRecord> signals;    // grouped by message, then by model index
  // The DBC names, parallel to messages and signals ("LK_Sensors", "LateralError"). Both empty
  // gives a section without a name table.
  std::vector<std::string> message_names;
  std::vector<std::string> signal_names;
};

// The section's bytes: IoHeader, MessageRecord[], SignalRecord[], then the name table (a NUL,
// the message names, the signal names, each NUL-terminated, in record order), little-endian as
// written. name_table_bytes and every name_offset are set here, whatever the plan held.
std::vector<uint8_t> io_section_bytes(const IoPlan& plan);

}  // namespace flipnet::tools

// The kIo section of a blob, the CAN binding (docs/blob-format.md, docs/can-binding.md): its
// header, message and signal records and name table. Part of the blob format (namespace blob),
// kept beside the CAN types its records embed so that runtime/ needs nothing of runtime/can/.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/can/e2e_profile05.h"
#include "runtime/can/signal_layout.h"

namespace flipnet::blob {

// Caps that keep the ECU's receive lookup and state tables fixed-size (runtime/can/).
constexpr uint32_t kMaxIoMessages = 64;
constexpr uint32_t kMaxIoSignals = 256;

// The name table that may follow the SignalRecords: NUL-terminated names of printable ASCII
// (0x21..0x7E, which holds the DBC identifier charset), for diagnostics and for naming a message
// on a command line. Its first byte is NUL, so name_offset 0 always means "no name" and a record
// left unnamed beside named ones is caught instead of aliasing the first name.
constexpr uint8_t kFirstNameChar = 0x21;
constexpr uint8_t kLastNameChar = 0x7E;

enum class IoDirection : uint8_t { kReceive = 0, kTransmit = 1 };
enum class E2eProfile : uint8_t { kNone = 0, kProfile05 = 5 };

struct IoHeader {
  uint32_t message_count;  // MessageRecords that follow, 1..kMaxIoMessages
  uint32_t signal_count;   // SignalRecords after them, 1..kMaxIoSignals
  uint32_t obs_count;      // receive signals: must equal obs_dim
  uint32_t action_count;   // transmit signals: must equal action_dim
  // Bytes of the name table after the SignalRecords; 0 = no names (every name_offset is 0).
  uint32_t name_table_bytes;
  uint32_t reserved[3];
};

struct MessageRecord {
  uint32_t id;             // offset 0: the identifier alone, as CanFrame::id
  uint8_t extended;        // offset 4: 1 = 29-bit identifier
  uint8_t fd;              // offset 5: 1 = CAN FD frame
  uint8_t length;          // offset 6: payload bytes, valid for classic/FD
  uint8_t direction;       // offset 7: IoDirection
  uint32_t cycle_time_ms;  // offset 8: DBC GenMsgCycleTime, 0 = unknown
  uint32_t timeout_ms;     // offset 12: receive: data older than this is stale (> 0); send: 0
  uint8_t e2e_profile;     // offset 16: E2eProfile
  uint8_t reserved0[3];
  can::E2eP05Config e2e;  // offset 20: with kProfile05, else all zero
  uint32_t first_signal;  // offset 28: this message's signals are [first, first + count)
  uint32_t signal_count;  // offset 32: >= 1
  uint32_t name_offset;   // offset 36: the DBC message name in the name table (0 = no names)
};

struct SignalRecord {
  can::SignalLayout layout;  // offset 0
  uint32_t message_index;    // offset 40: the MessageRecord carrying it
  uint32_t model_index;      // offset 44: observation index (receive) or action index (send)
  uint32_t name_offset;      // offset 48: the DBC signal name in the name table (0 = no names)
  uint32_t reserved;
};

static_assert(sizeof(IoHeader) == 32 && offsetof(IoHeader, name_table_bytes) == 16,
              "I/O header layout");
static_assert(sizeof(MessageRecord) == 40 && offsetof(MessageRecord, e2e) == 20 &&
                  offsetof(MessageRecord, name_offset) == 36,
              "message record layout");
static_assert(sizeof(SignalRecord) == 56 && offsetof(SignalRecord, message_index) == 40 &&
                  offsetof(SignalRecord, name_offset) == 48,
              "signal record layout");

}  // namespace flipnet::blob

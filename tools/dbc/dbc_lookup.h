// Finding what a user or a binding names: a signal as "SIGNAL" or "MESSAGE.SIGNAL", a message by
// name or CAN id. Errors say what was looked for, in which file, and what would have matched.
#pragma once

#include <string>

#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

struct DbcSignalRef {
  const DbcMessage* message = nullptr;
  const DbcSignal* signal = nullptr;
};

// "MESSAGE.SIGNAL", or "SIGNAL" if exactly one message has a signal of that name. Throws
// ToolError when nothing matches, when "SIGNAL" is in several messages (listing each as
// MESSAGE.SIGNAL) and when the signal has a defect (it does not fit its message).
DbcSignalRef find_signal(const DbcDatabase& db, const std::string& name);

// A message by its name, or by its CAN id in decimal or 0x hex ("0x1F0", "496"; the id without
// bit 31, as flipnet-dbc lists it). Throws ToolError if none, or if an id matches several (a
// standard and an extended one).
const DbcMessage& find_message(const DbcDatabase& db, const std::string& name_or_id);

}  // namespace flipnet::tools

// --obs/--act items -> the DBC signals they name, with the checks that need only the signal:
// found (find_signal: unknown, ambiguous and defective names refused), not multiplexed, not
// bound twice, physical values float32 can carry (docs/can-codec.md), and as many as the model
// has inputs (outputs). Also the DBC -> runtime layout.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "runtime/can/signal_layout.h"
#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

struct BoundSignal {
  const DbcMessage* message = nullptr;
  const DbcSignal* signal = nullptr;
  uint32_t model_index = 0;  // position in the flag's list
  std::string flag;          // "--obs item 2 'Speed'", for messages
};

// `flag` is "--obs" or "--act"; `dim` names the model dimension ("obs_dim") for the count error.
std::vector<BoundSignal> resolve_bound_signals(const DbcDatabase& db,
                                               const std::vector<std::string>& names,
                                               const char* flag, uint32_t expected,
                                               const char* dim);

can::SignalLayout runtime_layout(const DbcSignal& signal);

// First and last payload byte the signal occupies (dbc_signal_layout.h's bit rules).
std::pair<uint32_t, uint32_t> signal_byte_span(const DbcSignal& signal);

// "message 'NAME' (FILE:LINE)", how binding errors name a message.
std::string message_place(const DbcDatabase& db, const DbcMessage& message);

}  // namespace flipnet::tools

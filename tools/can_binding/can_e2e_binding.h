// --e2e on a bound message -> its E2E Profile 05 settings. The header (CRC low, CRC high,
// counter) sits at byte 0 unless the message has a 16-bit Intel signal whose name ends in CRC;
// the whole payload is protected; no bound signal may overlap the 3 header bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/can/io_section_format.h"
#include "tools/can_binding/can_binding_flags.h"
#include "tools/can_binding/can_bound_signal.h"
#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

// The header's first byte: where a 16-bit Intel, byte-aligned signal whose name ends in CRC (any
// case) starts, else 0. Throws if such a signal has another shape or there are several.
uint32_t e2e_header_byte(const DbcDatabase& db, const DbcMessage& message);

// Sets record->e2e_profile and record->e2e for `flag` (given as `item`). `bound` holds the
// binding's signals (of every message). Throws on a second --e2e for the message, a payload
// shorter than the header, or a bound signal on the header.
void apply_e2e_flag(const DbcDatabase& db, const DbcMessage& message, const E2eFlag& flag,
                    const std::string& item, const std::vector<const BoundSignal*>& bound,
                    blob::MessageRecord* record);

}  // namespace flipnet::tools

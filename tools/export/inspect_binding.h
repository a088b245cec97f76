// --inspect's view of a CAN binding: each message (DBC name, id, frame kind, direction, length,
// cycle and timeout, E2E) and each signal (model index, DBC name, layout), as the runtime's
// prepared IoBinding reads them from the blob.
#pragma once

#include <ostream>

#include "runtime/can/io_binding.h"

namespace flipnet::tools {

void describe_binding(std::ostream& out, const can::IoBinding& binding);

}  // namespace flipnet::tools

#include "tools/export/io_plan.h"

#include <cstring>

namespace flipnet::tools {

std::vector<uint8_t> io_section_bytes(const IoPlan& plan) {
  const size_t messages = plan.messages.size() * sizeof(blob::MessageRecord);
  const size_t signals = plan.signals.size() * sizeof(blob::SignalRecord);
  std::vector<uint8_t> out(sizeof(blob::IoHeader) + messages + signals, 0);
  std::memcpy(out.data(), &plan.header, sizeof plan.header);
  if (messages > 0) std::memcpy(out.data() + sizeof plan.header, plan.messages.data(), messages);
  if (signals > 0)
    std::memcpy(out.data() + sizeof plan.header + messages, plan.signals.data(), signals);
  return out;
}

}  // namespace flipnet::tools

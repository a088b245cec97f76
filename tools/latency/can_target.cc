#include "tools/latency/can_target.h"

#include <cerrno>
#include <cstdlib>
#include <utility>

#include "tools/common/tool_error.h"

namespace flipnet::tools::latency {

can::IoBinding load_binding(const linux_port::LoadedPolicy& loaded, const std::string& path) {
  can::IoBinding binding;
  const Status bound = prepare_io_binding(loaded.view(), loaded.model(), &binding);
  if (bound.code == ErrorCode::kSectionMissing)
    throw ToolError(path + ": the blob has no CAN binding, so --can has no frames to send " +
                    "(export it with --dbc, --obs and --act)");
  if (!bound.ok()) {
    char text[200];
    throw ToolError(path + ": CAN binding: " + format_status(bound, text, sizeof text));
  }
  return binding;
}

uint32_t resolve_trigger(const std::string& text, const can::IoBinding& binding) {
  uint32_t last = can::kNoMessage;
  for (uint32_t m = 0; m < binding.message_count; ++m) {
    if (binding.is_receive(m)) last = m;
  }
  if (text.empty()) return last;
  uint32_t m = binding.find_message_by_name(text.c_str());
  if (m == can::kNoMessage && text[0] >= '0' && text[0] <= '9') {
    errno = 0;
    char* end = nullptr;
    const unsigned long long id = std::strtoull(text.c_str(), &end, 0);
    if (errno == 0 && end == text.c_str() + text.size() && id <= 0x1FFFFFFF)
      m = binding.find_message(static_cast<uint32_t>(id), id > 0x7FF);
  }
  if (m == can::kNoMessage || !binding.is_receive(m)) {
    std::string known;
    for (uint32_t i = 0; i < binding.message_count; ++i) {
      if (binding.is_receive(i))
        known += (known.empty() ? "" : ", ") + std::string(binding.message_name(i));
    }
    throw ToolError("--trigger '" + text + "': not a received message of the blob's binding; " +
                    "received: " + known);
  }
  return m;
}

std::vector<BusMessage> sensor_messages(const can::IoBinding& binding, uint32_t trigger) {
  std::vector<uint32_t> order;
  for (uint32_t m = 0; m < binding.message_count; ++m) {
    if (binding.is_receive(m) && m != trigger) order.push_back(m);
  }
  order.push_back(trigger);
  std::vector<BusMessage> messages;
  for (const uint32_t m : order) {
    const blob::MessageRecord& record = binding.messages[m];
    BusMessage message;
    message.name = binding.message_name(m);
    message.id = record.id;
    message.extended = record.extended != 0;
    message.fd = record.fd != 0;
    message.length = record.length;
    for (uint32_t s = record.first_signal; s < record.first_signal + record.signal_count; ++s) {
      const blob::SignalRecord& signal = binding.signals[s];
      message.signals.push_back({binding.signal_name(s), signal.model_index, signal.layout});
    }
    if (binding.has_e2e(m)) message.e2e = record.e2e;
    messages.push_back(std::move(message));
  }
  return messages;
}

}  // namespace flipnet::tools::latency

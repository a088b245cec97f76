#include "tools/export/can_binding.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "runtime/can/can_frame.h"
#include "tools/can_binding/can_bound_signal.h"
#include "tools/can_binding/can_e2e_binding.h"
#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_lookup.h"
#include "tools/export/runtime_check.h"

namespace flipnet::tools {
namespace {

using blob::IoDirection;

const DbcMessage& named_message(const DbcDatabase& db, const std::string& name, const char* flag) {
  try {
    return find_message(db, name);
  } catch (const ToolError& e) {
    throw ToolError(std::string(flag) + " " + name + ": " + e.what());
  }
}

blob::MessageRecord message_record(const DbcDatabase& db, const DbcMessage& m, IoDirection dir) {
  if (m.pseudo_id)
    throw ToolError(message_place(db, m) + ": id " + dbc_hex(m.id) +
                    " is not a CAN identifier (a generator's pseudo id); it cannot be bound");
  if (m.fd ? !can::is_valid_fd_length(m.length) : m.length > can::kMaxClassicPayload)
    throw ToolError(
        message_place(db, m) + ": " + std::to_string(m.length) + " bytes is not a valid " +
        (m.fd ? "CAN FD length (0-8, 12, 16, 20, 24, 32, 48, 64)" : "classic CAN length (0-8)"));
  blob::MessageRecord r{};
  r.id = m.id;
  r.extended = m.extended ? 1 : 0;
  r.fd = m.fd ? 1 : 0;
  r.length = static_cast<uint8_t>(m.length);
  r.direction = static_cast<uint8_t>(dir);
  r.cycle_time_ms = m.cycle_time_ms;
  return r;
}

// The messages the bound signals use, each with its direction and the flag item that bound it.
class BoundMessages {
 public:
  BoundMessages(const DbcDatabase& db, const std::vector<BoundSignal>& obs,
                const std::vector<BoundSignal>& act)
      : db_(db) {
    for (const BoundSignal& b : obs) add(b, IoDirection::kReceive);
    for (const BoundSignal& b : act) add(b, IoDirection::kTransmit);
    if (direction_.size() > blob::kMaxIoMessages)
      throw ToolError("the binding uses " + std::to_string(direction_.size()) +
                      " messages; the runtime takes at most " +
                      std::to_string(blob::kMaxIoMessages));
    // Deterministic order: receive before send, then standard before extended, then by id.
    for (const auto& entry : direction_) order_.push_back(entry.first);
    std::sort(order_.begin(), order_.end(), [this](const DbcMessage* a, const DbcMessage* b) {
      return std::make_tuple(direction_.at(a), a->extended, a->id) <
             std::make_tuple(direction_.at(b), b->extended, b->id);
    });
    for (const DbcMessage* m : order_) {
      records_[m] = message_record(db, *m, direction_.at(m));
      for (const DbcMessage* other : order_) {
        if (other != m && other->id == m->id && other->extended == m->extended)
          throw ToolError(message_place(db, *m) + " and " + message_place(db, *other) +
                          " share id " + dbc_hex(m->id));
      }
    }
  }

  const std::vector<const DbcMessage*>& order() const { return order_; }
  bool bound(const DbcMessage& m) const { return direction_.count(&m) != 0; }
  bool receives(const DbcMessage& m) const {
    return bound(m) && direction_.at(&m) == IoDirection::kReceive;
  }
  blob::MessageRecord& record(const DbcMessage& m) { return records_.at(&m); }

  // Each receive message's timeout: its own --rx-timeout-ms MESSAGE:MS, else kCyclesPerRxTimeout
  // DBC cycle times, else the default --rx-timeout-ms MS; a message with none is refused.
  void set_timeouts(const std::vector<std::string>& items) {
    std::string default_item;
    uint32_t default_ms = 0;
    std::map<const DbcMessage*, std::string> item_of;
    for (const std::string& item : items) {
      const RxTimeoutFlag t = parse_rx_timeout_flag(item);
      if (t.message.empty()) {
        if (default_ms != 0)
          throw ToolError("--rx-timeout-ms " + item + ": a second default timeout (the first is " +
                          default_item + "); give the default form MS once");
        default_item = item;
        default_ms = t.timeout_ms;
        continue;
      }
      const DbcMessage& m = named_message(db_, t.message, "--rx-timeout-ms");
      if (!receives(m))
        throw ToolError("--rx-timeout-ms " + item + ": " + message_place(db_, m) +
                        (bound(m) ? " is sent (--act), not received" : " carries no --obs signal"));
      if (!item_of.emplace(&m, item).second)
        throw ToolError("--rx-timeout-ms " + item + ": a second timeout for message '" + m.name +
                        "' (the first is " + item_of.at(&m) + ")");
      record(m).timeout_ms = t.timeout_ms;
    }
    for (const DbcMessage* m : order_) {
      blob::MessageRecord& r = record(*m);
      if (!receives(*m) || r.timeout_ms != 0) continue;
      if (m->cycle_time_ms != 0) {
        r.timeout_ms = kCyclesPerRxTimeout * m->cycle_time_ms;
      } else if (default_ms != 0) {
        r.timeout_ms = default_ms;
      } else {
        throw ToolError(message_place(db_, *m) + " is received (" + first_flag_.at(m) +
                        ") but has no GenMsgCycleTime; give its staleness limit with "
                        "--rx-timeout-ms " +
                        m->name + ":MS, or one for every such message with --rx-timeout-ms MS");
      }
    }
  }

 private:
  void add(const BoundSignal& b, IoDirection dir) {
    const auto it = direction_.find(b.message);
    if (it != direction_.end() && it->second != dir)
      throw ToolError(message_place(db_, *b.message) + " would be both received (" +
                      first_flag_.at(b.message) + ") and sent (" + b.flag +
                      "); a bound message goes one way");
    direction_[b.message] = dir;
    first_flag_.emplace(b.message, b.flag);
  }

  const DbcDatabase& db_;
  std::map<const DbcMessage*, IoDirection> direction_;
  std::map<const DbcMessage*, std::string> first_flag_;
  std::map<const DbcMessage*, blob::MessageRecord> records_;
  std::vector<const DbcMessage*> order_;
};

blob::SignalRecord signal_record(const DbcDatabase& db, const BoundSignal& b, uint32_t message) {
  blob::SignalRecord s{};
  s.layout = runtime_layout(*b.signal);
  s.message_index = message;
  s.model_index = b.model_index;
  const Status valid = can::validate_signal_layout(s.layout, b.message->length);
  if (!valid.ok())
    throw ToolError(b.flag + ": " +
                    dbc_message(db.file, b.signal->line,
                                "the runtime cannot decode signal '" + b.message->name + "." +
                                    b.signal->name + "': " + status_text(valid)));
  return s;
}

}  // namespace

IoPlan plan_can_binding(const DbcDatabase& db, const CanBindingFlags& flags, uint32_t obs_dim,
                        uint32_t action_dim) {
  const auto obs = resolve_bound_signals(db, flags.obs, "--obs", obs_dim, "obs_dim");
  const auto act = resolve_bound_signals(db, flags.act, "--act", action_dim, "action_dim");
  if (obs.size() + act.size() > blob::kMaxIoSignals)
    throw ToolError("the binding has " + std::to_string(obs.size() + act.size()) +
                    " signals; the runtime takes at most " + std::to_string(blob::kMaxIoSignals));
  BoundMessages messages(db, obs, act);
  messages.set_timeouts(flags.rx_timeout);
  std::vector<const BoundSignal*> all;
  for (const auto* list : {&obs, &act}) {
    for (const BoundSignal& b : *list) all.push_back(&b);
  }
  for (const std::string& item : flags.e2e) {
    const E2eFlag e = parse_e2e_flag(item);
    const DbcMessage& m = named_message(db, e.message, "--e2e");
    if (!messages.bound(m))
      throw ToolError("--e2e " + item + ": " + message_place(db, m) +
                      " carries no --obs or --act signal");
    apply_e2e_flag(db, m, e, item, all, &messages.record(m));
  }

  IoPlan plan;
  for (const DbcMessage* m : messages.order()) {
    blob::MessageRecord r = messages.record(*m);
    r.first_signal = static_cast<uint32_t>(plan.signals.size());
    const uint32_t index = static_cast<uint32_t>(plan.messages.size());
    for (const BoundSignal* b : all) {  // obs then act, each in model index order
      if (b->message != m) continue;
      plan.signals.push_back(signal_record(db, *b, index));
      plan.signal_names.push_back(b->signal->name);
    }
    r.signal_count = static_cast<uint32_t>(plan.signals.size()) - r.first_signal;
    plan.messages.push_back(r);
    plan.message_names.push_back(m->name);
  }
  plan.header.message_count = static_cast<uint32_t>(plan.messages.size());
  plan.header.signal_count = static_cast<uint32_t>(plan.signals.size());
  plan.header.obs_count = obs_dim;
  plan.header.action_count = action_dim;
  return plan;
}

}  // namespace flipnet::tools

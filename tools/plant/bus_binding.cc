#include "tools/plant/bus_binding.h"

#include <cctype>
#include <map>

#include "runtime/can/io_section_format.h"
#include "tools/can_binding/can_binding_flags.h"
#include "tools/can_binding/can_bound_signal.h"
#include "tools/can_binding/can_e2e_binding.h"
#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_lookup.h"

namespace flipnet::tools::plant {
namespace {

std::string channel_list(const std::vector<sim::Channel>& channels) {
  std::string text;
  for (const sim::Channel& c : channels) text += (text.empty() ? "" : ", ") + c.name;
  return text;
}

const DbcMessage& named_message(const DbcDatabase& db, const std::string& name,
                                const std::string& flag) {
  try {
    return find_message(db, name);
  } catch (const ToolError& e) {
    throw ToolError(flag + " " + name + ": " + e.what());
  }
}

BusMessage bus_message(const DbcDatabase& db, const DbcMessage& m) {
  if (m.pseudo_id)
    throw ToolError(message_place(db, m) + ": id " + dbc_hex(m.id) +
                    " is not a CAN identifier (a generator's pseudo id)");
  if (m.fd ? !can::is_valid_fd_length(m.length) : m.length > can::kMaxClassicPayload)
    throw ToolError(message_place(db, m) + ": " + std::to_string(m.length) +
                    " bytes is not a valid " + (m.fd ? "CAN FD" : "classic CAN") + " length");
  BusMessage out;
  out.name = m.name;
  out.id = m.id;
  out.extended = m.extended;
  out.fd = m.fd;
  out.length = static_cast<uint8_t>(m.length);
  return out;
}

// The --obs or --act signals, counted against the plant, grouped by message in order of use.
std::vector<BoundSignal> bound_signals(const DbcDatabase& db, const std::vector<std::string>& names,
                                       const char* flag, const std::vector<sim::Channel>& channels,
                                       const std::string& plant, const char* verb) {
  if (names.size() != channels.size())
    throw ToolError(std::string(flag) + " names " + std::to_string(names.size()) +
                    " signals but plant " + plant + " " + verb + " " +
                    std::to_string(channels.size()) + " (" + channel_list(channels) + ")");
  return resolve_bound_signals(db, names, flag, static_cast<uint32_t>(names.size()), "");
}

class MessageGroups {
 public:
  explicit MessageGroups(const DbcDatabase& db) : db_(db) {}

  void add(const std::vector<BoundSignal>& signals, bool sent_by_plant) {
    for (const BoundSignal& b : signals) {
      const auto it = index_.find(b.message);
      if (it != index_.end() && sent_[it->second] != sent_by_plant)
        throw ToolError(b.flag + ": " + message_place(db_, *b.message) +
                        " would be both sent and received; a message goes one way");
      if (it == index_.end()) {
        index_[b.message] = messages_.size();
        messages_.push_back(bus_message(db_, *b.message));
        sent_.push_back(sent_by_plant);
        sources_.push_back(b.message);
      }
      messages_[index_[b.message]].signals.push_back(
          {b.signal->name, b.model_index, runtime_layout(*b.signal)});
      all_.push_back(&b);
    }
  }

  void apply_e2e(const std::vector<std::string>& items) {
    std::map<const DbcMessage*, blob::MessageRecord> records;
    for (const std::string& item : items) {
      const E2eFlag flag = parse_e2e_flag(item);
      const DbcMessage& m = named_message(db_, flag.message, "--e2e");
      const auto it = index_.find(&m);
      if (it == index_.end())
        throw ToolError("--e2e " + item + ": " + message_place(db_, m) +
                        " carries no --obs or --act signal");
      apply_e2e_flag(db_, m, flag, item, all_, &records[&m]);
      messages_[it->second].e2e = records[&m].e2e;
    }
  }

  void split(BusBinding& out) const {
    for (size_t i = 0; i < messages_.size(); ++i) {
      (sent_[i] ? out.sensors : out.actuators).push_back(messages_[i]);
      if (!messages_[i].e2e && has_crc_signal(*sources_[i]))
        out.warnings.push_back(message_place(db_, *sources_[i]) +
                               " has a CRC signal but no --e2e: its frames go unprotected");
    }
  }

  bool contains(const DbcMessage& m) const { return index_.count(&m) != 0; }

 private:
  // The exporter's rule for where an E2E header sits: a signal whose name ends in CRC.
  static bool has_crc_signal(const DbcMessage& m) {
    for (const DbcSignal& s : m.signals) {
      std::string tail = s.name.size() < 3 ? "" : s.name.substr(s.name.size() - 3);
      for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (tail == "crc") return true;
    }
    return false;
  }

  const DbcDatabase& db_;
  std::map<const DbcMessage*, size_t> index_;
  std::vector<BusMessage> messages_;
  std::vector<bool> sent_;
  std::vector<const DbcMessage*> sources_;
  std::vector<const BoundSignal*> all_;
};

const DbcSignal* signal_named(const DbcMessage& m, const char* name) {
  for (const DbcSignal& s : m.signals)
    if (s.name == name) return &s;
  return nullptr;
}

StatusLayout status_layout(const DbcDatabase& db, const std::string& name,
                           const MessageGroups& groups) {
  if (name.empty()) throw ToolError("--status is required (the ECU's status message)");
  const DbcMessage& m = named_message(db, name, "--status");
  if (groups.contains(m))
    throw ToolError("--status " + name + ": " + message_place(db, m) +
                    " already carries --obs or --act signals");
  StatusLayout out;
  out.message = bus_message(db, m);
  const DbcSignal* state = signal_named(m, "FLIPNET_State");
  if (state == nullptr)
    throw ToolError("--status " + name + ": " + message_place(db, m) +
                    " has no signal FLIPNET_State");
  const auto layout = [&](const char* signal) -> std::optional<can::SignalLayout> {
    const DbcSignal* s = signal_named(m, signal);
    if (s == nullptr) return std::nullopt;
    if (!s->defect.empty()) throw ToolError("--status " + name + ": " + s->defect);
    return runtime_layout(*s);
  };
  out.state = *layout("FLIPNET_State");
  out.bus_state = layout("FLIPNET_BusState");
  out.alive = layout("FLIPNET_Alive");
  out.deadline_misses = layout("FLIPNET_DeadlineMisses");
  out.stale_cycles = layout("FLIPNET_StaleCycles");
  out.e2e_rejections = layout("FLIPNET_E2eRejections");
  out.drops = layout("FLIPNET_Drops");
  return out;
}

}  // namespace

BusBinding make_bus_binding(const DbcDatabase& db, const BindingFlags& flags,
                            const sim::Plant& plant) {
  const sim::PlantInfo& info = plant.info();
  // Kept alive until the groups are built: MessageGroups points into them.
  const std::vector<BoundSignal> obs =
      bound_signals(db, flags.obs, "--obs", info.observations, info.name, "observes");
  const std::vector<BoundSignal> act =
      bound_signals(db, flags.act, "--act", info.actions, info.name, "takes");
  MessageGroups groups(db);
  groups.add(obs, true);
  groups.add(act, false);
  groups.apply_e2e(flags.e2e);
  BusBinding out;
  groups.split(out);
  out.status = status_layout(db, flags.status, groups);
  out.obs_dim = obs.size();
  out.action_dim = act.size();
  return out;
}

}  // namespace flipnet::tools::plant

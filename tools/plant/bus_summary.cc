#include "tools/plant/bus_summary.h"

#include <algorithm>

namespace flipnet::tools::plant {
namespace {

using Json = nlohmann::ordered_json;

Json optional_count(const std::optional<uint32_t>& value) {
  return value ? Json(*value) : Json(nullptr);
}

std::string optional_text(const std::optional<uint32_t>& value) {
  return value ? std::to_string(*value) : "-";
}

}  // namespace

uint64_t BusSummary::non_run_cycles() const {
  uint64_t total = 0;
  for (const RunBusCounts& r : runs) total += r.non_run_cycles;
  return total;
}

std::string bus_summary_text(const BusSummary& bus) {
  uint64_t low = 0, high = 0;
  for (size_t i = 0; i < bus.runs.size(); ++i) {
    low = i == 0 ? bus.runs[i].warmup_cycles : std::min(low, bus.runs[i].warmup_cycles);
    high = std::max(high, bus.runs[i].warmup_cycles);
  }
  std::string text = "  bus       " + bus.interface + ": " + std::to_string(bus.non_run_cycles()) +
                     " non-RUN cycles during runs, " + std::to_string(low) +
                     (low == high ? "" : "-" + std::to_string(high)) +
                     " warm-up cycles per run, actuator E2E rejections " +
                     std::to_string(bus.actuator_e2e_rejections) + ", clamped observations " +
                     std::to_string(bus.clamped_observations) + "\n";
  if (bus.last_status) {
    const EcuStatus& s = *bus.last_status;
    text += "  ECU       last status " + ecu_state_name(s.state) +
            (s.bus_state ? ", " + ecu_bus_state_name(*s.bus_state) : "") + ", deadline misses " +
            optional_text(s.deadline_misses) + ", stale cycles " + optional_text(s.stale_cycles) +
            ", E2E rejections " + optional_text(s.e2e_rejections) + ", drops " +
            optional_text(s.drops) + "\n";
  }
  return text;
}

Json bus_summary_json(const BusSummary& bus) {
  Json j;
  j["interface"] = bus.interface;
  j["dbc"] = bus.dbc;
  j["status_message"] = bus.status_message;
  j["non_run_cycles"] = bus.non_run_cycles();
  j["actuator_e2e_rejections"] = bus.actuator_e2e_rejections;
  j["clamped_observations"] = bus.clamped_observations;
  Json runs = Json::array();
  for (const RunBusCounts& r : bus.runs)
    runs.push_back({{"warmup_cycles", r.warmup_cycles},
                    {"non_run_cycles", r.non_run_cycles},
                    {"run_statuses_before_degraded", r.wait_statuses}});
  j["runs"] = runs;
  if (!bus.last_status) {
    j["last_status"] = nullptr;
    return j;
  }
  const EcuStatus& s = *bus.last_status;
  j["last_status"] = {{"state", ecu_state_name(s.state)},
                      {"bus_state", s.bus_state ? Json(ecu_bus_state_name(*s.bus_state)) : Json()},
                      {"alive", optional_count(s.alive)},
                      {"deadline_misses", optional_count(s.deadline_misses)},
                      {"stale_cycles", optional_count(s.stale_cycles)},
                      {"e2e_rejections", optional_count(s.e2e_rejections)},
                      {"drops", optional_count(s.drops)}};
  return j;
}

}  // namespace flipnet::tools::plant

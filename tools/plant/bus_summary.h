// What a run on the bus adds to flipnet-sim's figures: per run how the ECU came to RUN and how
// many cycles it answered in another state, what its last status frame said, and what the plant
// itself refused or clamped. As a line for a person and as the "bus" object of the JSON.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/plant/bus_counters.h"
#include "tools/plant/ecu_status.h"

namespace flipnet::tools::plant {

struct BusSummary {
  std::string interface, dbc, status_message;
  std::vector<RunBusCounts> runs;
  std::optional<EcuStatus> last_status;
  uint64_t actuator_e2e_rejections = 0;  // actuator frames the plant's E2E check refused
  uint64_t clamped_observations = 0;     // sensor values beyond their DBC range

  uint64_t non_run_cycles() const;  // over all runs
};

std::string bus_summary_text(const BusSummary& bus);
nlohmann::ordered_json bus_summary_json(const BusSummary& bus);

}  // namespace flipnet::tools::plant

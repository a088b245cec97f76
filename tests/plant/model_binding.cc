#include "tests/plant/model_binding.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "tools/can_binding/can_binding_flags.h"
#include "tools/dbc/dbc_lookup.h"
#include "tools/dbc/dbc_reader.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::plant::testing {

std::unique_ptr<ModelBinding> model_binding(const std::string& task, const std::string& net) {
  const std::string root = FLIPNET_SOURCE_DIR;
  std::ifstream in(root + "/models/manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in);
  auto m = std::make_unique<ModelBinding>();
  m->task = task;
  m->net = net;
  m->blob_path = std::string(FLIPNET_PLANT_BLOB_DIR) + "/" + task + "-" + net + ".flip";
  std::string dbc;
  for (const auto& entry : manifest) {
    if (entry["task"] != task || entry["net"] != net) continue;
    const std::vector<std::string> args = entry["export_args"];
    for (size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "--dbc") dbc = root + "/" + args[i + 1];
      if (args[i] == "--obs") m->flags.obs = parse_signal_list(args[i + 1], "--obs");
      if (args[i] == "--act") m->flags.act = parse_signal_list(args[i + 1], "--act");
      if (args[i] == "--e2e") m->flags.e2e.push_back(args[i + 1]);
    }
  }
  if (dbc.empty()) throw std::runtime_error("manifest: no --dbc for " + task + "/" + net);
  m->flags.status = "FLIPNET_Status";
  m->plant = sim::make_plant(task);
  m->db = read_dbc_file(dbc);
  m->binding = make_bus_binding(m->db, m->flags, *m->plant);
  m->cycle_ns = int64_t{find_message(m->db, m->binding.sensors.at(0).name).cycle_time_ms} * 1000000;
  return m;
}

}  // namespace flipnet::tools::plant::testing

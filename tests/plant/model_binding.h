// A shipped model as the tests see it: its entry of models/manifest.json (the binding flags the
// blob was exported with at build time), its plant, its DBC and the plant's BusBinding of it.
#pragma once

#include <memory>
#include <string>

#include "tools/dbc/dbc_model.h"
#include "tools/plant/bus_binding.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::plant::testing {

struct ModelBinding {
  std::string task, net;
  std::string blob_path;  // exported by tests/plant/CMakeLists.txt with the manifest's flags
  std::unique_ptr<sim::Plant> plant;
  DbcDatabase db;
  BindingFlags flags;  // --obs, --act, --e2e of the manifest; --status FLIPNET_Status
  BusBinding binding;
  int64_t cycle_ns = 0;  // GenMsgCycleTime of the sensor message
};

// Throws if the manifest has no such entry or its binding does not resolve.
std::unique_ptr<ModelBinding> model_binding(const std::string& task,
                                            const std::string& net = "flipnet");

}  // namespace flipnet::tools::plant::testing

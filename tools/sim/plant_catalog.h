// The plants --plant can name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tools/sim/plant.h"

namespace flipnet::tools::sim {

// "double-integrator", "lane-keeping".
std::vector<std::string> plant_names();

// Throws ToolError naming the flag, the value and the known plants.
std::unique_ptr<Plant> make_plant(const std::string& name);

}  // namespace flipnet::tools::sim

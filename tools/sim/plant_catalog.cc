#include "tools/sim/plant_catalog.h"

#include "tools/common/tool_error.h"
#include "tools/sim/double_integrator.h"
#include "tools/sim/lane_keeping.h"

namespace flipnet::tools::sim {

std::vector<std::string> plant_names() {
  return {"double-integrator", "lane-keeping"};
}

std::unique_ptr<Plant> make_plant(const std::string& name) {
  if (name == "double-integrator") return std::make_unique<DoubleIntegrator>();
  if (name == "lane-keeping") return std::make_unique<LaneKeeping>();
  std::string known;
  for (const std::string& n : plant_names()) known += (known.empty() ? "" : ", ") + n;
  throw ToolError("--plant: unknown plant '" + name + "' (known: " + known + ")");
}

}  // namespace flipnet::tools::sim

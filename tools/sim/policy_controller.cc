#include "tools/sim/policy_controller.h"

#include "tools/common/tool_error.h"

namespace flipnet::tools::sim {
namespace {

std::string channel_list(const std::vector<Channel>& channels) {
  std::string text;
  for (const Channel& c : channels) text += (text.empty() ? "" : ", ") + c.name;
  return text;
}

}  // namespace

PolicyController::PolicyController(const std::string& path, const Plant& plant) : path_(path) {
  char error[512];
  if (!loaded_.load(path.c_str(), true, error, sizeof error)) throw ToolError(error);
  const Model& model = loaded_.model();
  const PlantInfo& info = plant.info();
  if (model.obs_dim != plant.observation_dim())
    throw ToolError(path + ": the model takes obs_dim " + std::to_string(model.obs_dim) +
                    ", plant " + info.name + " observes " +
                    std::to_string(plant.observation_dim()) + " (" +
                    channel_list(info.observations) + ")");
  if (model.action_dim != plant.action_dim())
    throw ToolError(path + ": the model gives action_dim " + std::to_string(model.action_dim) +
                    ", plant " + info.name + " takes " + std::to_string(plant.action_dim()) + " (" +
                    channel_list(info.actions) + ")");
  action_.assign(model.action_dim, 0.0f);
}

void PolicyController::reset() {
  loaded_.policy().reset();
  step_ = 0;
}

std::vector<float> PolicyController::act(const std::vector<float>& observation) {
  const Status status = loaded_.policy().step({observation.data(), observation.size()},
                                              {action_.data(), action_.size()});
  if (!status.ok()) {
    char reason[160];
    throw ToolError(path_ + ": step " + std::to_string(step_) + ": " +
                    format_status(status, reason, sizeof reason));
  }
  ++step_;
  return action_;
}

}  // namespace flipnet::tools::sim

#include "tools/sim/sim_report.h"

#include <nlohmann/json.hpp>

#include "tools/sim/controller.h"

namespace flipnet::tools::sim {
namespace {

using Json = nlohmann::ordered_json;

Json optional_number(const std::optional<double>& value) {
  return value ? Json(*value) : Json(nullptr);
}

Json spread_json(const Spread& s) {
  return Json{{"mean", s.mean}, {"sd", s.sd}};
}

Json controller_json(const ControllerChoice& choice, const ControllerStatistics& stats,
                     const Plant& plant) {
  Json j;
  j["controller"] = choice.kind == ControllerChoice::Kind::kLqr ? "lqr" : "blob";
  j["path"] = choice.kind == ControllerChoice::Kind::kLqr ? Json(nullptr) : Json(choice.path);
  if (choice.kind == ControllerChoice::Kind::kLqr) {
    const Eigen::MatrixXd k = lqr_gain(plant.linearization());
    Json rows = Json::array();
    for (Eigen::Index i = 0; i < k.rows(); ++i) {
      Json row = Json::array();
      for (Eigen::Index c = 0; c < k.cols(); ++c) row.push_back(k(i, c));
      rows.push_back(row);
    }
    j["lqr_gain"] = rows;
  }
  j["cost"] = spread_json(stats.cost);
  j["action_fluctuation"] = spread_json(stats.action_fluctuation);
  j["action_fluctuation"]["per_dim"] = stats.action_fluctuation_per_dim;
  Json runs = Json::array();
  for (const RunMetrics& run : stats.runs)
    runs.push_back({{"seed", run.seed},
                    {"cost", run.cost},
                    {"action_fluctuation", run.action_fluctuation},
                    {"action_fluctuation_per_dim", run.action_fluctuation_per_dim}});
  j["runs"] = runs;
  return j;
}

Json ratios_json(const std::optional<Ratios>& ratios) {
  if (!ratios) return nullptr;
  return Json{
      {"action_fluctuation_baseline_over_model", optional_number(ratios->action_fluctuation)},
      {"cost_model_over_baseline", optional_number(ratios->cost)}};
}

Json noise_json(const NoiseSpec& noise) {
  return Json{{"spec", noise_spec_text(noise)},
              {"kind", noise_kind_name(noise.kind)},
              {"amplitude", noise.amplitude}};
}

// The fields a level and the top level share.
void add_level_fields(Json& j, const SimReport& r, const LevelResult& level) {
  j["model"] = controller_json(r.plan.model, level.model, r.plant);
  j["baseline"] =
      level.baseline ? controller_json(*r.plan.baseline, *level.baseline, r.plant) : Json(nullptr);
  j["ratios"] = ratios_json(level.ratios);
}

}  // namespace

std::string report_json(const SimReport& r) {
  const ExperimentSetup& setup = r.plan.setup;
  const LevelResult& first = r.result.levels.front();
  Json j;
  j["cost"] = first.model.cost.mean;
  j["action_fluctuation"] = first.model.action_fluctuation.mean;
  j["plant"] = r.plant.info().name;
  j["dt_s"] = r.plant.info().dt;
  j["noise"] = noise_json(first.noise);
  j["steps"] = setup.steps;
  j["runs"] = setup.runs;
  Json seeds = Json::array();
  for (uint64_t i = 0; i < setup.runs; ++i) seeds.push_back(setup.first_seed + i);
  j["seeds"] = seeds;
  j["initial_state"] = setup.initial_state ? Json(*setup.initial_state) : Json(nullptr);
  add_level_fields(j, r, first);
  Json levels = Json::array();
  for (const LevelResult& level : r.result.levels) {
    Json entry;
    entry["noise"] = noise_json(level.noise);
    entry["cost"] = level.model.cost.mean;
    entry["action_fluctuation"] = level.model.action_fluctuation.mean;
    add_level_fields(entry, r, level);
    levels.push_back(entry);
  }
  j["levels"] = levels;
  return j.dump(2) + "\n";
}

}  // namespace flipnet::tools::sim

#include "tools/sim/sim_plan.h"

#include <limits>

#include "tools/common/file_io.h"
#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::sim {
namespace {

// Long enough for any study, short enough that a trace (kept for run 1) fits in memory.
constexpr uint64_t kMaxSteps = 1000000;
constexpr uint64_t kMaxRuns = 100000;

std::optional<ControllerChoice> choose(const std::string& blob, const std::string& name,
                                       const std::string& blob_flag, const std::string& name_flag) {
  if (!blob.empty() && !name.empty())
    throw ToolError(blob_flag + " and " + name_flag + " exclude each other: pass one");
  if (!name.empty() && name != "lqr")
    throw ToolError(name_flag + ": unknown controller '" + name + "' (known: lqr)");
  if (!name.empty()) return ControllerChoice{ControllerChoice::Kind::kLqr, ""};
  if (!blob.empty()) return ControllerChoice{ControllerChoice::Kind::kBlob, blob};
  return std::nullopt;
}

std::vector<NoiseSpec> noise_levels(const SimArguments& a) {
  const NoiseSpec given = a.noise.empty() ? NoiseSpec{} : parse_noise_spec(a.noise);
  if (a.sweep.empty()) return {given};
  // The sweep gives the amplitudes; --noise only the kind (uniform unless it says gaussian).
  const NoiseKind kind = given.kind == NoiseKind::kNone ? NoiseKind::kUniform : given.kind;
  std::vector<NoiseSpec> levels;
  for (double amplitude : parse_number_list(a.sweep, "--sweep")) {
    if (amplitude < 0.0)
      throw ToolError("--sweep: amplitude " + shortest_text(amplitude) + " is negative");
    levels.push_back({kind, amplitude});
  }
  return levels;
}

}  // namespace

void parse_run_flags(const RunFlags& flags, const Plant& plant, const std::string& plant_name,
                     ExperimentSetup& setup) {
  setup.steps = flags.steps.empty()
                    ? plant.info().default_steps
                    : static_cast<size_t>(parse_count(flags.steps, "--steps", 2, kMaxSteps));
  setup.runs = parse_count(flags.runs, "--runs", 1, kMaxRuns);
  setup.first_seed =
      parse_count(flags.seed, "--seed", 0, std::numeric_limits<uint64_t>::max() - setup.runs + 1);
  if (!flags.initial_state.empty()) {
    const std::vector<double> state = parse_number_list(flags.initial_state, "--initial-state");
    if (state.size() != plant.state_dim())
      throw ToolError("--initial-state: " + std::to_string(state.size()) + " values given, plant " +
                      plant_name + " has " + std::to_string(plant.state_dim()) + " states");
    setup.initial_state = state;
  }
}

SimPlan plan_simulation(const SimArguments& a) {
  SimPlan plan;
  if (a.plant.empty()) throw ToolError("--plant is required (double-integrator or lane-keeping)");
  const auto plant = make_plant(a.plant);
  plan.plant = a.plant;

  auto model = choose(a.model, a.controller, "--model", "--controller");
  if (!model) throw ToolError("pass --model MODEL.flip or --controller lqr");
  plan.model = *model;
  plan.baseline = choose(a.baseline, a.baseline_controller, "--baseline", "--baseline-controller");

  ExperimentSetup& setup = plan.setup;
  setup.levels = noise_levels(a);
  plan.sweep = !a.sweep.empty();
  parse_run_flags({a.steps, a.runs, a.seed, a.initial_state}, *plant, a.plant, setup);

  plan.csv = a.csv;
  plan.svg = a.svg;
  plan.json = a.json;
  plan.force = a.force;
  plan.quiet = a.quiet;
  check_outputs_free({{"--json", plan.json}, {"--csv", plan.csv}, {"--svg", plan.svg}}, plan.force);
  return plan;
}

}  // namespace flipnet::tools::sim

// flipnet-sim: software-in-the-loop simulation. Runs a plant and the runtime (or the LQR
// baseline) in one process, closed loop, over seeded runs and noise levels, and reports each
// controller's mean stage cost and action fluctuation (docs/simulation.md).
//   flipnet-sim (--model MODEL.flip | --controller lqr) --plant PLANT [--baseline OTHER.flip |
//     --baseline-controller lqr] [--noise SPEC] [--sweep A1,A2,...] [--steps N] [--seed S]
//     [--runs R] [--initial-state a,b] [--csv FILE] [--svg FILE] [--json FILE] [--force] [--quiet]
// Every error is printed as "flipnet-sim: error: ..." with exit status 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "tools/common/file_io.h"
#include "tools/common/tool_error.h"
#include "tools/common/tool_main.h"
#include "tools/sim/experiment.h"
#include "tools/sim/plant.h"
#include "tools/sim/sim_plan.h"
#include "tools/sim/sim_report.h"

namespace {

namespace sim = flipnet::tools::sim;

void write_output(const std::string& path, const std::string& text, const sim::SimPlan& plan) {
  if (path.empty()) return;
  flipnet::tools::write_file_atomically(path, text, plan.force);
  if (!plan.quiet) std::cerr << "flipnet-sim: wrote " << path << "\n";
}

int run(const sim::SimArguments& arguments) {
  const sim::SimPlan plan = sim::plan_simulation(arguments);
  const auto plant = sim::make_plant(plan.plant);
  const auto model = sim::make_controller(plan.model, *plant);
  const auto baseline = plan.baseline ? sim::make_controller(*plan.baseline, *plant) : nullptr;
  const sim::ExperimentResult result =
      sim::run_experiment(*plant, *model, baseline.get(), plan.setup);
  const sim::SimReport report{*plant, plan, result};
  if (!plan.quiet) std::cout << (plan.sweep ? sim::sweep_table(report) : sim::summary_text(report));
  write_output(plan.csv, plan.csv.empty() ? "" : sim::trace_csv(report), plan);
  write_output(plan.svg, plan.svg.empty() ? "" : sim::trace_svg(report), plan);
  write_output(plan.json, plan.json.empty() ? "" : sim::report_json(report), plan);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "flipnet-sim: closed-loop software-in-the-loop simulation of a FlipNet blob (or "
      "LQR) on a plant, with a baseline to compare against"};
  app.footer(
      "Plants: double-integrator (state p [m], v [m/s]; dt 0.1 s) and lane-keeping (state e_y "
      "[m], e_psi [rad], observed in m and degrees; dt 0.05 s). Metrics, noise and every output "
      "format: docs/simulation.md.");
  sim::SimArguments a;
  app.add_option("--model", a.model, "FlipNet blob (.flip) to run through the runtime");
  app.add_option("--controller", a.controller, "built-in controller instead of --model: lqr");
  app.add_option("--plant", a.plant, "double-integrator | lane-keeping");
  app.add_option("--baseline", a.baseline, "blob to compare against (same seeds)");
  app.add_option("--baseline-controller", a.baseline_controller,
                 "built-in baseline instead of --baseline: lqr");
  app.add_option("--noise", a.noise,
                 "observation noise: none (default) | uniform:A | gaussian:S (A, S >= 0)");
  app.add_option("--sweep", a.sweep,
                 "A1,A2,...: noise amplitudes (kind from --noise, default uniform); prints a "
                 "markdown table");
  app.add_option("--steps", a.steps, "steps per run, >= 2 (default 200)");
  app.add_option("--seed", a.seed, "seed of the first run (default 1); run r uses seed + r - 1");
  app.add_option("--runs", a.runs, "runs per controller and level (default 1)");
  app.add_option("--initial-state", a.initial_state,
                 "a,b: initial state in state units (rad for e_psi) instead of the seeded draw");
  app.add_option("--csv", a.csv, "per-step trace of run 1 at the first level");
  app.add_option("--svg", a.svg, "plot of run 1 at the first level");
  app.add_option("--json", a.json, "every figure, per level and per run");
  app.add_flag("--force", a.force, "replace existing output files");
  app.add_flag("--quiet,-q", a.quiet, "print nothing but errors");
  return flipnet::tools::run_tool("flipnet-sim", app, argc, argv, [&] { return run(a); });
}

// The lock step against a fake ECU (the runtime on the exported blob, trigger mode, warm-up and
// DEGRADED on stale input) reproduces flipnet-sim's in-process loop: exactly, step by step, once
// the in-process controller sees the bus's quantization, and within the quantization without it.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/plant/fake_bus.h"
#include "tests/plant/fake_ecu.h"
#include "tests/plant/model_binding.h"
#include "tests/plant/quantizing_controller.h"
#include "tools/plant/bus_controller.h"
#include "tools/sim/experiment.h"
#include "tools/sim/policy_controller.h"

namespace flipnet::tools::plant::testing {
namespace {

sim::ExperimentSetup setup_of(double noise, uint64_t runs) {
  sim::ExperimentSetup setup;
  setup.first_seed = 1;
  setup.runs = runs;
  setup.levels = {{sim::NoiseKind::kUniform, noise}};
  return setup;
}

TEST_CASE(
    "against a fake ECU the bus loop equals the in-process loop with the bus's quantization") {
  for (const char* task : {"lane-keeping", "double-integrator"}) {
    for (const char* net : {"flipnet", "mlp"}) {
      SECTION(std::string(task) + " " + net) {
        const auto m = model_binding(task, net);
        FakeEcuOptions options;
        options.period_ns = m->cycle_ns;
        FakeEcu ecu(m->blob_path, options);
        FakeBus bus(ecu);
        BusController controller(m->binding, bus, BusTiming{});
        QuantizingController reference(m->blob_path, *m->plant, m->binding);
        const sim::ExperimentSetup setup = setup_of(0.1, 3);

        const sim::ExperimentResult on_bus =
            sim::run_experiment(*m->plant, controller, nullptr, setup);
        const sim::ExperimentResult in_process =
            sim::run_experiment(*m->plant, reference, nullptr, setup);
        const auto& bus_runs = on_bus.levels[0].model.runs;
        const auto& ref_runs = in_process.levels[0].model.runs;
        REQUIRE(bus_runs.size() == 3);
        for (size_t r = 0; r < 3; ++r) {
          INFO("run " << r + 1);
          CHECK(bus_runs[r].cost == ref_runs[r].cost);
          CHECK(bus_runs[r].action_fluctuation == ref_runs[r].action_fluctuation);
        }
        CHECK(on_bus.model_trace.actions == in_process.model_trace.actions);
        CHECK(on_bus.model_trace.observations == in_process.model_trace.observations);

        // Each run warmed the ECU up (K - 1 answers before RUN, one more where its E2E check
        // resynchronised after DEGRADED), and runs 2 and 3 first waited for DEGRADED.
        const auto& counts = controller.runs();
        REQUIRE(counts.size() == 3);
        CHECK(counts[0].warmup_cycles == options.good_cycles_to_run - 1);
        CHECK(counts[0].wait_statuses == 0);
        for (size_t r = 0; r < 3; ++r) {
          INFO("run " << r + 1);
          CHECK(counts[r].non_run_cycles == 0);
          CHECK(counts[r].warmup_cycles >= options.good_cycles_to_run - 1);
          CHECK(counts[r].warmup_cycles <= options.good_cycles_to_run);
          if (r > 0) CHECK(counts[r].wait_statuses > 0);
        }
        CHECK(ecu.degraded_entries() == 2);
        REQUIRE(controller.last_status());
        CHECK(controller.last_status()->running());
        CHECK(controller.actuator_e2e_rejections() == 0);
      }
    }
  }
}

TEST_CASE("against a fake ECU the bus loop's cost equals flipnet-sim's within the quantization") {
  for (const char* task : {"lane-keeping", "double-integrator"}) {
    SECTION(task) {
      const auto m = model_binding(task);
      FakeEcuOptions options;
      options.period_ns = m->cycle_ns;
      FakeEcu ecu(m->blob_path, options);
      FakeBus bus(ecu);
      BusController controller(m->binding, bus, BusTiming{});
      sim::PolicyController in_process(m->blob_path, *m->plant);
      const sim::ExperimentSetup setup = setup_of(0.1, 5);
      const auto on_bus = sim::run_experiment(*m->plant, controller, nullptr, setup);
      const auto reference = sim::run_experiment(*m->plant, in_process, nullptr, setup);
      for (size_t r = 0; r < 5; ++r) {
        const double bus_cost = on_bus.levels[0].model.runs[r].cost;
        const double sim_cost = reference.levels[0].model.runs[r].cost;
        INFO("run " << r + 1 << ": bus " << bus_cost << ", in process " << sim_cost);
        // A sensor step of 0.5 mm / 0.001 deg (0.2 mm, 0.2 mm/s) and an action step of 1e-4
        // moved a run's mean cost by at most 0.11 % here (a run of cost 0.00056); 0.5 % allowed.
        CHECK(std::fabs(bus_cost - sim_cost) <= 5e-3 * sim_cost);
      }
    }
  }
}

}  // namespace
}  // namespace flipnet::tools::plant::testing

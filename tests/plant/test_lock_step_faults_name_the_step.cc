// What the lock step does when the ECU misbehaves: a cycle answered outside RUN is applied and
// counted; a missing answer, a refused actuator frame, an ECU that never leaves RUN or never
// talks stop the run with a message naming the run, the step and what was missing.
#include <catch2/catch.hpp>
#include <string>

#include "tests/plant/fake_bus.h"
#include "tests/plant/fake_ecu.h"
#include "tests/plant/model_binding.h"
#include "tools/common/tool_error.h"
#include "tools/plant/bus_controller.h"
#include "tools/sim/experiment.h"

namespace flipnet::tools::plant::testing {
namespace {

using Catch::Matchers::Contains;

struct Rig {
  std::unique_ptr<ModelBinding> m = model_binding("lane-keeping");
  FakeEcu ecu;
  FakeBus bus;
  BusController controller;

  explicit Rig(FakeEcuOptions options, BusTiming timing = {})
      : ecu(m->blob_path, with_period(options)), bus(ecu), controller(m->binding, bus, timing) {}
  FakeEcuOptions with_period(FakeEcuOptions options) const {
    options.period_ns = m->cycle_ns;
    return options;
  }
  sim::RunTrace run(uint64_t seed = 1) {
    sim::RunSetup setup;
    setup.seed = seed;
    setup.steps = 40;
    return sim::run_closed_loop(*m->plant, controller, setup);
  }
  std::string failure() {
    try {
      run();
    } catch (const ToolError& e) {
      return e.what();
    }
    return "(no error)";
  }
};

TEST_CASE("a cycle answered outside RUN during a run is applied and counted") {
  FakeEcuOptions options;
  options.faults.degraded_at = 11;  // step 10
  Rig rig(options);
  const sim::RunTrace trace = rig.run();
  CHECK(trace.actions[10][0] == 0.0);  // the safe action, applied
  CHECK(trace.actions[9][0] != 0.0);
  REQUIRE(rig.controller.runs().size() == 1);
  CHECK(rig.controller.runs()[0].non_run_cycles == 1);
}

TEST_CASE("an ECU that stops answering names the run, the step and the reply timeout") {
  FakeEcuOptions options;
  options.faults.mute_from = 6;  // step 5
  Rig rig(options);
  const int64_t before = rig.bus.now_ns();
  const std::string error = rig.failure();
  CHECK_THAT(error, Contains("run 1, step 5: no FLIPNET_Status frame within 1000 ms of the "
                             "sensor frames (nor LK_SteerCmd)"));
  CHECK(rig.bus.now_ns() - before >= 1000000000);  // it did wait the timeout, on the fake clock
}

TEST_CASE("a status frame without the actuator frame names the missing message") {
  FakeEcuOptions options;
  options.faults.drop_actuators_at = 8;  // step 7
  Rig rig(options);
  CHECK_THAT(rig.failure(),
             Contains("run 1, step 7: FLIPNET_Status (state RUN) came without LK_SteerCmd"));
}

TEST_CASE("an actuator frame refused by the plant's E2E check names the check's status") {
  FakeEcuOptions options;
  options.faults.corrupt_actuators_at = 3;  // step 2
  Rig rig(options);
  CHECK_THAT(rig.failure(), Contains("run 1, step 2: FLIPNET_Status (state RUN) came without "
                                     "LK_SteerCmd (refused by its E2E check: ERROR)"));
}

TEST_CASE("an ECU that stays in RUN when the plant goes silent stops the next run") {
  FakeEcuOptions options;
  options.degrades_on_stale = false;
  Rig rig(options);
  rig.run(1);
  try {
    rig.run(2);
    FAIL("the second run started");
  } catch (const ToolError& e) {
    CHECK_THAT(e.what(), Contains("run 2, step 0: the ECU still reports RUN 10 s after the plant "
                                  "went silent"));
  }
}

TEST_CASE("an ECU that never answers is named before the first step") {
  FakeEcuOptions options;
  options.mute = true;
  Rig rig(options);
  CHECK_THAT(rig.failure(), Contains("run 1, step 0: no FLIPNET_Status frame within 10 s; is the "
                                     "ECU running on the bus?"));
}

TEST_CASE("an ECU that never reaches RUN stops the warm-up after the ready timeout") {
  FakeEcuOptions options;
  options.good_cycles_to_run = 1000000;
  BusTiming timing;
  timing.ready_timeout_ns = 1000000000;
  Rig rig(options, timing);
  CHECK_THAT(rig.failure(),
             Contains("run 1, step 0: the ECU did not reach RUN within 1 s") && Contains("WARMUP"));
}

}  // namespace
}  // namespace flipnet::tools::plant::testing

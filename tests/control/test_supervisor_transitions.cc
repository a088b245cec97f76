// Every transition of the state machine, on its own (no bus, no policy).
#include <catch2/catch.hpp>

#include "runtime/control/supervisor.h"

namespace flipnet::control {
namespace {

SupervisorDecision feed(Supervisor& s, uint32_t faults, bool received = true, bool full = true) {
  return s.on_cycle({faults, received, full});
}

Supervisor running(uint32_t recover = 4, uint32_t misses = 3) {
  Supervisor s;
  s.init({recover, misses});
  feed(s, 0);
  REQUIRE(s.state() == EcuState::kRun);
  return s;
}

}  // namespace

TEST_CASE("INIT holds while inputs are missing, whatever else happens", "[supervisor]") {
  Supervisor s;
  s.init({4, 3});
  CHECK(feed(s, kFaultStaleInput | kFaultBusOff, false, false).state == EcuState::kInit);
  CHECK_FALSE(feed(s, kFaultStaleInput, false, false).send_policy_action);
  CHECK(feed(s, 0, true, false).state == EcuState::kWarmup);
}

TEST_CASE("INIT with inputs received but a fault goes DEGRADED", "[supervisor]") {
  Supervisor s;
  s.init({4, 3});
  CHECK(feed(s, kFaultE2e, true, false).state == EcuState::kDegraded);
}

TEST_CASE("WARMUP -> RUN when the window is full, the action goes out only in RUN",
          "[supervisor]") {
  Supervisor s;
  s.init({4, 3});
  CHECK(feed(s, 0, true, false).state == EcuState::kWarmup);
  CHECK_FALSE(feed(s, 0, true, false).send_policy_action);
  const SupervisorDecision d = feed(s, 0, true, true);
  CHECK(d.state == EcuState::kRun);
  CHECK(d.send_policy_action);
}

TEST_CASE("a fault in WARMUP goes DEGRADED", "[supervisor]") {
  Supervisor s;
  s.init({4, 3});
  feed(s, 0, true, false);
  CHECK(feed(s, kFaultLinkDown, true, false).state == EcuState::kDegraded);
}

TEST_CASE("each fault bit takes RUN to DEGRADED with the safe action", "[supervisor]") {
  for (uint32_t bit : {kFaultStaleInput, kFaultE2e, kFaultInvalidInput, kFaultBusOff,
                       kFaultLinkDown, kFaultNonFiniteOutput}) {
    INFO(fault_bit_name(bit));
    Supervisor s = running();
    const SupervisorDecision d = feed(s, bit);
    CHECK(d.state == EcuState::kDegraded);
    CHECK_FALSE(d.send_policy_action);
    CHECK(d.faults == bit);
  }
}

TEST_CASE("one deadline miss costs the cycle its action but keeps RUN", "[supervisor]") {
  Supervisor s = running();
  const SupervisorDecision d = feed(s, kFaultDeadlineMissed);
  CHECK(d.state == EcuState::kRun);
  CHECK_FALSE(d.send_policy_action);
  CHECK(feed(s, 0).send_policy_action);
}

TEST_CASE("miss_limit misses in a row add kFaultDeadlineStreak and degrade", "[supervisor]") {
  Supervisor s = running(4, 3);
  feed(s, kFaultDeadlineMissed);
  feed(s, kFaultDeadlineMissed);
  const SupervisorDecision d = feed(s, kFaultDeadlineMissed);
  CHECK(d.state == EcuState::kDegraded);
  CHECK((d.faults & kFaultDeadlineStreak) != 0);
  // Misses that are not in a row never add up to a streak.
  Supervisor t = running(4, 3);
  for (int k = 0; k < 10; ++k) {
    feed(t, kFaultDeadlineMissed);
    feed(t, 0);
  }
  CHECK(t.state() == EcuState::kRun);
}

TEST_CASE("DEGRADED -> RUN after recover_cycles fault-free cycles with the window full",
          "[supervisor]") {
  Supervisor s = running(4, 3);
  feed(s, kFaultBusOff);
  for (int k = 0; k < 3; ++k) CHECK(feed(s, 0).state == EcuState::kDegraded);
  const SupervisorDecision d = feed(s, 0);
  CHECK(d.state == EcuState::kRun);
  CHECK(d.send_policy_action);
}

TEST_CASE("a bad cycle during recovery starts the count again", "[supervisor]") {
  Supervisor s = running(4, 3);
  feed(s, kFaultBusOff);
  feed(s, 0);
  feed(s, 0);
  feed(s, kFaultDeadlineMissed);  // a miss breaks the streak too
  for (int k = 0; k < 3; ++k) CHECK(feed(s, 0).state == EcuState::kDegraded);
  CHECK(feed(s, 0).state == EcuState::kRun);
}

TEST_CASE("recovery waits for the window even after recover_cycles", "[supervisor]") {
  Supervisor s = running(2, 3);
  feed(s, kFaultStaleInput);
  for (int k = 0; k < 6; ++k) CHECK(feed(s, 0, true, false).state == EcuState::kDegraded);
  CHECK(feed(s, 0, true, true).state == EcuState::kRun);
}

}  // namespace flipnet::control

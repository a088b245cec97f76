// The actuator frames the ECU's runtime makes (ActionFrames on the exported blob) decode in the
// plant to the action rounded to the signal's factor; the plant's E2E check refuses a corrupted
// or repeated frame and says so when it reports what is missing.
#include <catch2/catch.hpp>
#include <cmath>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/action_frames.h"
#include "runtime/can/io_binding.h"
#include "tests/plant/model_binding.h"
#include "tools/plant/actuator_reader.h"

namespace flipnet::tools::plant::testing {
namespace {

using Catch::Matchers::Contains;

struct EcuSendSide {
  linux_port::LoadedPolicy loaded;
  can::IoBinding io;
  can::ActionFrames sender;

  explicit EcuSendSide(const std::string& blob) {
    char error[256] = {};
    REQUIRE(loaded.load(blob.c_str(), true, error, sizeof error));
    REQUIRE(can::prepare_io_binding(loaded.view(), loaded.model(), &io).ok());
    REQUIRE(sender.init(io).ok());
  }
  can::CanFrame frame_of(float action) {
    can::CanFrame frame{};
    can::EncodeReport report;
    REQUIRE(sender.encode_actions({&action, 1}, {&frame, 1}, &report).ok());
    REQUIRE(report.frame_count == 1);
    return frame;
  }
};

TEST_CASE(
    "an actuator frame made by the runtime's ActionFrames decodes in the plant to the action") {
  for (const char* task : {"lane-keeping", "double-integrator"}) {
    SECTION(task) {
      const auto m = model_binding(task);
      EcuSendSide ecu(m->blob_path);
      ActuatorReader reader(m->binding.actuators, 1);
      for (float action : {0.123456f, -0.99995f, 0.0f, 1.0f, -1.0f, 0.00005f}) {
        INFO("action " << action);
        reader.start_cycle();
        REQUIRE(reader.accept(ecu.frame_of(action)) == ActuatorVerdict::kAccepted);
        CHECK(reader.complete());
        CHECK(reader.action()[0] == static_cast<float>(std::round(action / 0.0001) * 0.0001));
      }
      CHECK(reader.e2e_rejections() == 0);
    }
  }
}

TEST_CASE("a corrupted or repeated actuator frame is refused and named as missing") {
  const auto m = model_binding("lane-keeping");
  EcuSendSide ecu(m->blob_path);
  ActuatorReader reader(m->binding.actuators, 1);
  const can::CanFrame good = ecu.frame_of(0.25f);
  REQUIRE(reader.accept(good) == ActuatorVerdict::kAccepted);

  reader.start_cycle();
  CHECK(reader.accept(good) == ActuatorVerdict::kE2eRejected);
  CHECK_THAT(reader.missing(), Contains("LK_SteerCmd (refused by its E2E check: REPEATED)"));

  can::CanFrame corrupted = ecu.frame_of(0.5f);
  corrupted.data[4] ^= 0x10;
  CHECK(reader.accept(corrupted) == ActuatorVerdict::kE2eRejected);
  CHECK_THAT(reader.missing(), Contains("ERROR"));
  CHECK_FALSE(reader.complete());
  CHECK(reader.action()[0] == 0.25f);  // the last accepted value stays
  CHECK(reader.e2e_rejections() == 2);

  can::CanFrame status{};
  status.id = 0x700;
  status.length = 8;
  CHECK(reader.accept(status) == ActuatorVerdict::kNotActuator);
}

}  // namespace
}  // namespace flipnet::tools::plant::testing

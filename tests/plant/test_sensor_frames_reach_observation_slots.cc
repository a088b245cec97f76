// The sensor frames the plant encodes are what the ECU's runtime reads: a blob exported from the
// shipped checkpoint with the manifest's binding, its ObservationSlots, and the frames of
// SensorFrames, E2E counters advancing, give each observation rounded to its signal's factor.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/observation_slots.h"
#include "tests/plant/model_binding.h"
#include "tools/can_peer/sensor_frames.h"

namespace flipnet::tools::plant::testing {
namespace {

struct EcuReceiveSide {
  linux_port::LoadedPolicy loaded;
  can::IoBinding io;
  can::ObservationSlots slots;

  explicit EcuReceiveSide(const std::string& blob) {
    char error[256] = {};
    INFO(blob);
    REQUIRE(loaded.load(blob.c_str(), true, error, sizeof error));
    REQUIRE(can::prepare_io_binding(loaded.view(), loaded.model(), &io).ok());
    REQUIRE(slots.init(io).ok());
  }
};

// The value the bus carries: the nearest multiple of the factor (half away from zero).
float quantized(double value, double factor) {
  return static_cast<float>(std::round(value / factor) * factor);
}

TEST_CASE("a sensor frame the plant encodes is read by the runtime as the quantized observation") {
  struct Case {
    const char* task;
    double factors[2];
  };
  const Case cases[] = {{"lane-keeping", {0.0005, 0.001}}, {"double-integrator", {0.0002, 0.0002}}};
  for (const Case& c : cases) {
    SECTION(c.task) {
      const auto m = model_binding(c.task);
      EcuReceiveSide ecu(m->blob_path);
      SensorFrames sensors(m->binding.sensors);
      const std::vector<std::vector<float>> observations = {
          {0.123456f, -1.23456f}, {-0.9876f, 2.71828f}, {0.0f, 0.00049f}, {1.5f, -0.00011f}};
      int64_t now = 1000000000;
      for (const std::vector<float>& obs : observations) {
        const std::vector<can::CanFrame> frames = sensors.next_frames(obs);
        REQUIRE(frames.size() == 1);
        CHECK(ecu.slots.accept(frames[0], now) == can::FrameVerdict::kUpdated);
        CHECK(ecu.slots.e2e_status(0) == can::E2eP05Status::kOk);
        CHECK(ecu.slots.all_fresh(now));
        for (size_t i = 0; i < 2; ++i) {
          INFO("observation " << i << " = " << obs[i]);
          CHECK(ecu.slots.values()[i] == quantized(obs[i], c.factors[i]));
        }
        now += m->cycle_ns;
      }
      CHECK(sensors.clamped_count() == 0);
      CHECK(ecu.slots.e2e_rejections(0) == 0);
    }
  }
}

TEST_CASE("an observation beyond its signal's range goes out as the range's end, counted") {
  const auto m = model_binding("double-integrator");
  EcuReceiveSide ecu(m->blob_path);
  SensorFrames sensors(m->binding.sensors);
  REQUIRE(ecu.slots.accept(sensors.next_frames({7.0f, -9.0f})[0], 1) ==
          can::FrameVerdict::kUpdated);
  CHECK(ecu.slots.values()[0] == static_cast<float>(6.5534));
  CHECK(ecu.slots.values()[1] == static_cast<float>(-6.5536));
  CHECK(sensors.clamped_count() == 2);
}

TEST_CASE("a sensor frame sent twice unchanged is refused by the runtime's E2E check") {
  const auto m = model_binding("lane-keeping");
  EcuReceiveSide ecu(m->blob_path);
  SensorFrames sensors(m->binding.sensors);
  const can::CanFrame frame = sensors.next_frames({0.5f, 1.0f})[0];
  CHECK(ecu.slots.accept(frame, 1) == can::FrameVerdict::kUpdated);
  CHECK(ecu.slots.accept(frame, 2) == can::FrameVerdict::kE2eRejected);
  // which is why the plant encodes (and counts) every repeat of a warm-up observation afresh
  CHECK(ecu.slots.accept(sensors.next_frames({0.5f, 1.0f})[0], 3) == can::FrameVerdict::kUpdated);
}

}  // namespace
}  // namespace flipnet::tools::plant::testing

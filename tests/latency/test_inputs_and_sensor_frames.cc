// The inputs a run steps on: random rows lie within the model's input scale (the network sees
// (obs + shift) * scale in [-1, 1]) and are pinned by the seed; a CSV is read whole and cycled.
// The --can sensor frames, encoded from the blob's own binding, are accepted by the runtime's
// receive side (ObservationSlots) with their E2E counters advancing, and carry the values.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/observation_slots.h"
#include "tools/can_peer/sensor_frames.h"
#include "tools/common/tool_error.h"
#include "tools/latency/can_target.h"
#include "tools/latency/input_rows.h"

namespace latency = flipnet::tools::latency;
namespace lp = flipnet::linux_port;
namespace can = flipnet::can;

namespace {
const char* const kLaneKeeping = FLIPNET_SOURCE_DIR "/models/lane-keeping/flipnet.flip";
}

TEST_CASE("random rows map [-1, 1] through the input scale and shift", "[inputs]") {
  flipnet::Model model;
  model.obs_dim = 2;
  const float scale[2] = {2.0f, 0.5f};
  const float shift[2] = {1.0f, -3.0f};
  model.input_scale = scale;
  model.input_shift = shift;
  const latency::InputRows rows = latency::random_input_rows(model, 1000, 11);
  REQUIRE(rows.count() == 1000);
  for (uint32_t d = 0; d < 2; ++d) {
    double low = 1e9, high = -1e9;
    for (size_t r = 0; r < rows.count(); ++r) {
      const double x = (rows.row(r)[d] + shift[d]) * scale[d];
      low = std::min(low, x);
      high = std::max(high, x);
    }
    CHECK(low >= -1.0 - 1e-6);
    CHECK(high <= 1.0 + 1e-6);
    CHECK(low < -0.9);  // the whole interval, not a corner of it
    CHECK(high > 0.9);
  }
  const latency::InputRows same = latency::random_input_rows(model, 1000, 11);
  const latency::InputRows other = latency::random_input_rows(model, 1000, 12);
  CHECK(same.values == rows.values);
  CHECK(other.values != rows.values);
  CHECK(rows.row(1000) == rows.row(0));  // cycled
}

TEST_CASE("without a scale the rows lie in [-1, 1], at most 4096 of them", "[inputs]") {
  flipnet::Model model;
  model.obs_dim = 3;
  const latency::InputRows rows = latency::random_input_rows(model, 1000000, 1);
  CHECK(rows.count() == latency::kMaxRandomRows);
  for (float v : rows.values) CHECK(std::fabs(v) <= 1.0f);
}

TEST_CASE("a recorded stream is read whole with its line numbers", "[inputs]") {
  lp::LoadedPolicy loaded;
  char error[256];
  REQUIRE(loaded.load(kLaneKeeping, true, error, sizeof error));
  const latency::InputRows rows = latency::csv_input_rows(
      loaded.model(), FLIPNET_SOURCE_DIR "/models/lane-keeping/flipnet-observations.csv");
  CHECK(rows.count() == 300);
  CHECK(rows.lines.front() == 2);  // after the '#' header
  CHECK(rows.row(0)[0] == Approx(0.734372079f));
  CHECK(rows.row(300) == rows.row(0));
  CHECK_THROWS_AS(latency::csv_input_rows(loaded.model(), "/nonexistent.csv"),
                  flipnet::tools::ToolError);
}

TEST_CASE("sensor frames from the binding pass the runtime's receive side", "[can]") {
  lp::LoadedPolicy loaded;
  char error[256];
  REQUIRE(loaded.load(kLaneKeeping, true, error, sizeof error));
  can::IoBinding binding;
  REQUIRE(can::prepare_io_binding(loaded.view(), loaded.model(), &binding).ok());
  const uint32_t trigger = binding.find_message_by_name("LK_Sensors");
  REQUIRE(trigger != can::kNoMessage);
  flipnet::tools::SensorFrames sensors(latency::sensor_messages(binding, trigger));
  REQUIRE(sensors.count() == 1);
  can::ObservationSlots slots;
  REQUIRE(slots.init(binding).ok());

  const float rows[3][2] = {{0.1234f, -2.5f}, {-0.75f, 10.0f}, {100.0f, -1000.0f}};
  const double expected[3][2] = {{0.1235, -2.5}, {-0.75, 10.0}, {16.3835, -32.768}};
  for (int r = 0; r < 3; ++r) {
    can::CanFrame frame;
    const uint32_t moved = sensors.encode(rows[r], 2, &frame);
    CHECK(moved == (r == 2 ? 2u : 0u));  // the last row lies outside both DBC ranges
    sensors.protect(0, frame);
    CHECK(frame.data[2] == r);  // the E2E counter byte (header at byte 0)
    REQUIRE(slots.accept(frame, 1000 * r) == can::FrameVerdict::kUpdated);
    CHECK(slots.values()[0] == Approx(expected[r][0]).margin(1e-6));
    CHECK(slots.values()[1] == Approx(expected[r][1]).margin(1e-6));
  }
}

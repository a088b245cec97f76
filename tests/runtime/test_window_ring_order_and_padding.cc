#include <catch2/catch.hpp>

#include <vector>

#include "runtime/window_ring.h"

using flipnet::WindowRing;
using flipnet::blob::WindowOrder;
using flipnet::blob::WindowPad;

namespace {

// Window position of each age after `rows` rows since reset.
std::vector<uint32_t> positions_after(WindowOrder order, WindowPad pad, uint32_t rows) {
  WindowRing ring;
  ring.length = 4;
  ring.order = order;
  ring.pad = pad;
  ring.reset();
  for (uint32_t r = 0; r < rows; ++r) ring.advance();
  std::vector<uint32_t> out;
  for (uint32_t age = 0; age < ring.length; ++age) out.push_back(ring.position_of_age(age));
  return out;
}

}  // namespace

TEST_CASE("window ring maps ages to slots and window positions", "[window]") {
  WindowRing ring;
  ring.length = 4;
  ring.order = WindowOrder::kOldestFirst;
  ring.reset();
  CHECK(ring.is_padding(0));
  uint32_t slots[6];
  for (uint32_t& s : slots) s = ring.advance();
  // After six rows the newest sits in slot (6-1)%4 and the count saturates.
  CHECK(ring.count == 4);
  CHECK(ring.slot_of_age(0) == slots[5]);
  CHECK(ring.slot_of_age(3) == slots[2]);
  CHECK(ring.position_of_age(0) == 3);  // oldest-first: the newest row is the last row
  CHECK(ring.position_of_age(3) == 0);
  ring.order = WindowOrder::kNewestFirst;
  CHECK(ring.position_of_age(0) == 0);
  ring.reset();
  ring.advance();
  CHECK_FALSE(ring.is_padding(0));
  CHECK(ring.is_padding(1));
}

TEST_CASE("zeros and first padding sit before the rows (oldest-first) or after (newest-first)",
          "[window]") {
  for (WindowPad pad : {WindowPad::kZeros, WindowPad::kFirst}) {
    // Ages 0.. are x_t, x_{t-1}, ...; one row received: ages 1-3 are padding.
    CHECK(positions_after(WindowOrder::kOldestFirst, pad, 1) == std::vector<uint32_t>{3, 2, 1, 0});
    CHECK(positions_after(WindowOrder::kNewestFirst, pad, 1) == std::vector<uint32_t>{0, 1, 2, 3});
  }
}

TEST_CASE("short history: the rows received fill the window from row 0, padding after them",
          "[window]") {
  // As FlipNet.py fed a tensor of the t+1 rows it has: rfft2(x, s=(L, D)) zero-fills rows
  // t+1..L-1, so oldest-first puts x_0 in row 0 and x_t in row t while the window fills.
  const auto oldest = [](uint32_t rows) {
    return positions_after(WindowOrder::kOldestFirst, WindowPad::kShortHistory, rows);
  };
  CHECK(oldest(1) == std::vector<uint32_t>{0, 1, 2, 3});  // x_0 in row 0; ages 1-3 padding
  CHECK(oldest(2) == std::vector<uint32_t>{1, 0, 2, 3});  // x_1 in row 1, x_0 in row 0
  CHECK(oldest(3) == std::vector<uint32_t>{2, 1, 0, 3});
  CHECK(oldest(4) == std::vector<uint32_t>{3, 2, 1, 0});  // full: as the other paddings
  CHECK(oldest(9) == std::vector<uint32_t>{3, 2, 1, 0});
  // Newest-first already puts the rows first: x_t in row 0, padding after the oldest row.
  for (uint32_t rows : {1u, 2u, 4u, 9u})
    CHECK(positions_after(WindowOrder::kNewestFirst, WindowPad::kShortHistory, rows) ==
          std::vector<uint32_t>{0, 1, 2, 3});
}

TEST_CASE("every age has its own window position, at every fill count", "[window]") {
  for (WindowOrder order : {WindowOrder::kOldestFirst, WindowOrder::kNewestFirst}) {
    for (WindowPad pad : {WindowPad::kZeros, WindowPad::kFirst, WindowPad::kShortHistory}) {
      for (uint32_t rows = 1; rows <= 6; ++rows) {
        std::vector<bool> taken(4, false);
        for (uint32_t position : positions_after(order, pad, rows)) {
          REQUIRE(position < 4);
          CHECK_FALSE(taken[position]);
          taken[position] = true;
        }
      }
    }
  }
}

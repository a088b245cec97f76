#include <catch2/catch.hpp>

#include "runtime/window_ring.h"

using flipnet::WindowRing;
using flipnet::blob::WindowOrder;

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

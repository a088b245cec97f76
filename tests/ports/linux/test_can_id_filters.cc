// The CAN_RAW_FILTER list built from (id, extended) pairs: exact on the id, the frame format and
// data vs remote; duplicates once; ids too wide and lists too long refused.
#include <catch2/catch.hpp>
#include <vector>

#include "ports/linux/can_id_filters.h"

using flipnet::Span;
using flipnet::linux_port::build_can_filters;
using flipnet::linux_port::CanPortErrorCode;
using flipnet::linux_port::CanRxId;
using flipnet::linux_port::kMaxCanRxIds;

namespace {

std::vector<can_filter> build(const std::vector<CanRxId>& ids, CanPortErrorCode expected) {
  std::vector<can_filter> out(kMaxCanRxIds);
  size_t count = 99;
  const auto error = build_can_filters({ids.data(), ids.size()}, {out.data(), out.size()}, &count);
  CHECK(error.code == expected);
  out.resize(error.ok() ? count : 0);
  return out;
}

// What the kernel does with a filter (can_rcv_filter): (id & mask) == (filter id & mask).
bool matches(const can_filter& f, uint32_t can_id) {
  return (can_id & f.can_mask) == (f.can_id & f.can_mask);
}

}  // namespace

TEST_CASE("standard and extended ids get exact filters that tell the formats apart") {
  const auto filters =
      build({{0x123, false}, {0x123, true}, {0x1ABCDE0F, true}}, CanPortErrorCode::kOk);
  REQUIRE(filters.size() == 3);
  CHECK(filters[0].can_id == 0x123);
  CHECK(filters[0].can_mask == (CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG));
  CHECK(filters[1].can_id == (0x123 | CAN_EFF_FLAG));
  CHECK(filters[1].can_mask == (CAN_EFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG));
  CHECK(matches(filters[0], 0x123));
  CHECK_FALSE(matches(filters[0], 0x123 | CAN_EFF_FLAG));
  CHECK_FALSE(matches(filters[0], 0x123 | CAN_RTR_FLAG));
  CHECK_FALSE(matches(filters[0], 0x124));
  CHECK(matches(filters[1], 0x123 | CAN_EFF_FLAG));
  CHECK_FALSE(matches(filters[1], 0x123));
  CHECK_FALSE(matches(filters[1], 0x1123 | CAN_EFF_FLAG));
  CHECK(matches(filters[2], 0x1ABCDE0F | CAN_EFF_FLAG));
}

TEST_CASE("a duplicate id is kept once, in first-seen order") {
  const auto filters =
      build({{0x10, false}, {0x20, false}, {0x10, false}, {0x10, true}}, CanPortErrorCode::kOk);
  REQUIRE(filters.size() == 3);
  CHECK(filters[0].can_id == 0x10);
  CHECK(filters[1].can_id == 0x20);
  CHECK(filters[2].can_id == (0x10 | CAN_EFF_FLAG));
}

TEST_CASE("an empty list builds no filter: a send-only socket") {
  CHECK(build({}, CanPortErrorCode::kOk).empty());
}

TEST_CASE("an id wider than its format is refused and named") {
  std::vector<can_filter> out(4);
  size_t count = 0;
  const std::vector<CanRxId> ids = {{0x800, false}};
  const auto error = build_can_filters({ids.data(), 1}, {out.data(), out.size()}, &count);
  CHECK(error.code == CanPortErrorCode::kBadFilterId);
  CHECK(error.value == 0x800);
  CHECK(std::string(error.detail) == "11 bits");
  build({{0x20000000, true}}, CanPortErrorCode::kBadFilterId);
  build({{0x7FF, false}, {0x1FFFFFFF, true}}, CanPortErrorCode::kOk);
}

TEST_CASE("more ids than the kernel's 512 are refused, 512 are taken") {
  std::vector<CanRxId> ids;
  for (uint32_t id = 0; id < 512; ++id) ids.push_back({id, false});
  CHECK(build(ids, CanPortErrorCode::kOk).size() == 512);
  ids.push_back({0x7FF, true});
  build(ids, CanPortErrorCode::kTooManyFilters);
}

#include "ports/linux/can_id_filters.h"

namespace flipnet::linux_port {

namespace {

can_filter exact_filter(const CanRxId& rx) {
  can_filter filter{};
  if (rx.extended) {
    filter.can_id = rx.id | CAN_EFF_FLAG;
    filter.can_mask = CAN_EFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
  } else {
    filter.can_id = rx.id;
    filter.can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }
  return filter;
}

}  // namespace

CanPortError build_can_filters(Span<const CanRxId> ids, Span<can_filter> out, size_t* count) {
  *count = 0;
  const size_t capacity = out.size < kMaxCanRxIds ? out.size : kMaxCanRxIds;
  for (const CanRxId& rx : ids) {
    const uint32_t max_id = rx.extended ? CAN_EFF_MASK : CAN_SFF_MASK;
    if (rx.id > max_id) {
      return make_can_port_error(CanPortErrorCode::kBadFilterId, nullptr, 0,
                                 rx.extended ? "29 bits" : "11 bits", rx.id);
    }
    const can_filter filter = exact_filter(rx);
    bool duplicate = false;
    for (size_t i = 0; i < *count && !duplicate; ++i) {
      duplicate = out[i].can_id == filter.can_id;
    }
    if (duplicate) continue;
    if (*count == capacity) {
      return make_can_port_error(CanPortErrorCode::kTooManyFilters, nullptr, 0, "",
                                 static_cast<uint32_t>(ids.size));
    }
    out[(*count)++] = filter;
  }
  return CanPortError{};
}

}  // namespace flipnet::linux_port

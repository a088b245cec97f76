#include "runtime/control/status_frame.h"

namespace flipnet::control {
namespace {

uint64_t saturate(uint64_t value, uint64_t maximum) {
  return value < maximum ? value : maximum;
}

}  // namespace

can::CanFrame make_status_frame(const StatusReport& report, uint32_t id, bool extended) {
  can::CanFrame frame{};
  frame.id = id;
  frame.extended = extended ? 1 : 0;
  frame.length = kStatusFrameLength;
  // Packed by hand: eight whole or nibble fields do not need the signal codec's generality.
  frame.data[0] = static_cast<uint8_t>((static_cast<uint8_t>(report.state) & 0x0Fu) |
                                       ((report.bus_state & 0x03u) << 4));
  frame.data[1] = report.alive;
  const uint64_t misses = saturate(report.deadline_misses, 0xFFFFu);
  const uint64_t stale = saturate(report.stale_cycles, 0xFFFFu);
  frame.data[2] = static_cast<uint8_t>(misses & 0xFFu);
  frame.data[3] = static_cast<uint8_t>(misses >> 8);
  frame.data[4] = static_cast<uint8_t>(stale & 0xFFu);
  frame.data[5] = static_cast<uint8_t>(stale >> 8);
  frame.data[6] = static_cast<uint8_t>(saturate(report.e2e_rejections, 0xFFu));
  frame.data[7] = static_cast<uint8_t>(saturate(report.drops, 0xFFu));
  return frame;
}

bool read_status_frame(const can::CanFrame& frame, StatusReport* out) {
  if (frame.length != kStatusFrameLength || out == nullptr) return false;
  out->state = static_cast<EcuState>(frame.data[0] & 0x0Fu);
  out->bus_state = static_cast<uint8_t>((frame.data[0] >> 4) & 0x03u);
  out->alive = frame.data[1];
  out->deadline_misses = uint64_t{frame.data[2]} | uint64_t{frame.data[3]} << 8;
  out->stale_cycles = uint64_t{frame.data[4]} | uint64_t{frame.data[5]} << 8;
  out->e2e_rejections = frame.data[6];
  out->drops = frame.data[7];
  return true;
}

}  // namespace flipnet::control

#include "runtime/can/can_frame.h"

namespace flipnet::can {

Status validate_can_frame(const CanFrame& frame) {
  if (frame.extended > 1) return Status::Error(ErrorCode::kUnknownEnumValue, "CAN frame extended");
  if (frame.fd > 1) return Status::Error(ErrorCode::kUnknownEnumValue, "CAN frame fd");
  if (frame.reserved != 0) return Status::Error(ErrorCode::kUnknownEnumValue, "CAN frame reserved");
  const uint32_t max_id = frame.extended ? kMaxExtendedId : kMaxStandardId;
  if (frame.id > max_id) return Status::Error(ErrorCode::kBadCanId, "CAN frame id");
  const bool length_ok =
      frame.fd ? is_valid_fd_length(frame.length) : frame.length <= kMaxClassicPayload;
  if (!length_ok) return Status::Error(ErrorCode::kBadPayloadLength, "CAN frame length");
  return Status::Ok();
}

}  // namespace flipnet::can

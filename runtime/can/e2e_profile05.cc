#include "runtime/can/e2e_profile05.h"

#include "runtime/can/crc16.h"

namespace flipnet::can {
namespace {

constexpr uint32_t kHeaderBytes = 3;  // CRC low, CRC high, counter
constexpr uint32_t kMaxDataBytes = 4096;

Status check_data_length(const E2eP05Config& config, size_t size) {
  if (size != config.data_length_bits / 8u) {
    return Status::Error(ErrorCode::kBadPayloadLength, "E2E P05 data length");
  }
  return Status::Ok();
}

}  // namespace

Status validate_e2e_p05_config(const E2eP05Config& config) {
  const uint32_t length = config.data_length_bits, offset = config.offset_bits;
  if (length % 8 != 0 || length / 8 > kMaxDataBytes || offset % 8 != 0 ||
      offset / 8 + kHeaderBytes > length / 8 || config.max_delta_counter == 0 ||
      config.reserved != 0) {
    return Status::Error(ErrorCode::kBadE2eConfig, "E2E P05 config");
  }
  return Status::Ok();
}

uint16_t e2e_p05_crc(const E2eP05Config& config, ByteSpan data) {
  const size_t o = config.offset_bits / 8u;
  uint16_t crc = crc16_ccitt_false_update(kCrc16Init, data.data, o);
  crc = crc16_ccitt_false_update(crc, data.data + o + 2, data.size - o - 2);
  const uint8_t id[2] = {static_cast<uint8_t>(config.data_id & 0xFFu),
                         static_cast<uint8_t>(config.data_id >> 8)};
  return crc16_ccitt_false_update(crc, id, sizeof id);
}

Status e2e_p05_protect(const E2eP05Config& config, E2eP05ProtectState* state,
                       MutableByteSpan data) {
  FLIPNET_RETURN_IF_ERROR(validate_e2e_p05_config(config));
  FLIPNET_RETURN_IF_ERROR(check_data_length(config, data.size));
  const size_t o = config.offset_bits / 8u;
  data[o + 2] = state->counter;
  const uint16_t crc = e2e_p05_crc(config, {data.data, data.size});
  data[o] = static_cast<uint8_t>(crc & 0xFFu);
  data[o + 1] = static_cast<uint8_t>(crc >> 8);
  state->counter = static_cast<uint8_t>(state->counter + 1u);  // mod 256
  return Status::Ok();
}

Status e2e_p05_check(const E2eP05Config& config, E2eP05CheckState* state, ByteSpan data,
                     bool new_data_available) {
  FLIPNET_RETURN_IF_ERROR(validate_e2e_p05_config(config));
  if (!new_data_available) {
    state->status = E2eP05Status::kNoNewData;
    return Status::Ok();
  }
  FLIPNET_RETURN_IF_ERROR(check_data_length(config, data.size));
  const size_t o = config.offset_bits / 8u;
  const uint16_t received_crc = static_cast<uint16_t>(data[o] | (data[o + 1] << 8));
  if (received_crc != e2e_p05_crc(config, data)) {
    state->status = E2eP05Status::kError;  // the counter of a corrupted message means nothing
    return Status::Ok();
  }
  const uint8_t received_counter = data[o + 2];
  const uint8_t delta = static_cast<uint8_t>(received_counter - state->counter);  // mod 256
  if (delta == 0) {
    state->status = E2eP05Status::kRepeated;
  } else if (delta == 1) {
    state->status = E2eP05Status::kOk;
  } else if (delta <= config.max_delta_counter) {
    state->status = E2eP05Status::kOkSomeLost;
  } else {
    state->status = E2eP05Status::kWrongSequence;
  }
  // Also after WRONGSEQUENCE, as the profile does: the stream resynchronises on the next message.
  state->counter = received_counter;
  return Status::Ok();
}

}  // namespace flipnet::can

// AUTOSAR E2E Profile 05 (SWS E2E Library, E2E_P05Protect / E2E_P05Check): a 16-bit CRC and an
// 8-bit counter in a 3-byte header at a configurable byte of the data, so a receiver can tell a
// corrupted, repeated, lost or out-of-order message from a good one. The 16-bit DataID is never
// sent; it enters the CRC, so a message of another DataID fails the check.
//
// Header at byte o = offset_bits / 8:  [o] CRC low byte, [o+1] CRC high byte, [o+2] counter.
// CRC: CRC-16/CCITT-FALSE from 0xFFFF over bytes [0, o) and [o+2, end) (the counter included),
// then DataID low byte, then high byte, as one continuous CRC.
#pragma once

#include <cstdint>
#include <type_traits>

#include "runtime/span.h"
#include "runtime/status.h"

namespace flipnet::can {

// Plain data of a fixed 8-byte layout, to be stored in a blob beside the signal layouts.
struct E2eP05Config {
  uint16_t data_id;           // offset 0: the DataID, enters the CRC, never transmitted
  uint16_t data_length_bits;  // offset 2: protected data in bits (AUTOSAR DataLength), multiple
                              //   of 8, 24 to 4096 * 8; payloads must be exactly this long
  uint16_t offset_bits;       // offset 4: header position in bits (AUTOSAR Offset), multiple of 8
  uint8_t max_delta_counter;  // offset 6: largest counter step still accepted (1-255)
  uint8_t reserved;           // offset 7: 0
};
static_assert(sizeof(E2eP05Config) == 8, "E2eP05Config layout");
static_assert(std::is_trivial<E2eP05Config>::value, "E2eP05Config must stay plain data");
static_assert(std::is_standard_layout<E2eP05Config>::value, "E2eP05Config must stay plain data");

// E2E_P05CheckStatusType, with AUTOSAR's values.
enum class E2eP05Status : uint8_t {
  kOk = 0x00,             // counter advanced by 1
  kNoNewData = 0x01,      // check called without a new message
  kError = 0x07,          // CRC mismatch (corruption, or another DataID)
  kRepeated = 0x08,       // same counter as the last valid message
  kOkSomeLost = 0x20,     // counter advanced by 2 .. max_delta_counter: messages were lost
  kWrongSequence = 0x40,  // counter advanced by more than max_delta_counter
};

// E2E_P05ProtectStateType after E2E_P05ProtectInit: the next counter to send.
struct E2eP05ProtectState {
  uint8_t counter = 0;
};

// E2E_P05CheckStateType after E2E_P05CheckInit: counter 0xFF, so a first message with counter 0
// is OK (one with counter n is OKSOMELOST or WRONGSEQUENCE by the usual rule for delta n + 1).
struct E2eP05CheckState {
  uint8_t counter = 0xFF;                      // counter of the last message with a valid CRC
  E2eP05Status status = E2eP05Status::kError;  // result of the last check
};

// offset and length multiples of 8, header inside the data, length at most 4096 bytes,
// max_delta_counter >= 1 (0 would turn every in-order message into WRONGSEQUENCE), reserved 0.
Status validate_e2e_p05_config(const E2eP05Config& config);

// The CRC of `data` as Profile 05 computes it (the two CRC bytes skipped). data.size must be the
// configured length; no checks here beyond what protect and check do before calling it.
uint16_t e2e_p05_crc(const E2eP05Config& config, ByteSpan data);

// E2E_P05Protect: writes state->counter at byte o+2, then the CRC at bytes o, o+1, then advances
// the counter (255 -> 0). Errors (bad config, data.size != data_length_bits / 8) change nothing.
Status e2e_p05_protect(const E2eP05Config& config, E2eP05ProtectState* state, MutableByteSpan data);

// E2E_P05Check: sets state->status (and state->counter after a valid CRC) per the profile's state
// machine. new_data_available false gives NONEWDATA and ignores `data`. Errors (bad config, new
// data of the wrong length, AUTOSAR's E2E_E_INPUTERR_WRONG) leave the state unchanged; the
// caller must then treat the message as not received.
Status e2e_p05_check(const E2eP05Config& config, E2eP05CheckState* state, ByteSpan data,
                     bool new_data_available);

}  // namespace flipnet::can

// AUTOSAR E2E Profile 05 against docs/can-codec.md's reference vectors (cantools' tests and
// recomputed ones) and
// through every transition of the check's state machine.
#include <catch2/catch.hpp>

#include <array>

#include "runtime/can/e2e_profile05.h"

using namespace flipnet::can;
using flipnet::ErrorCode;
using Frame8 = std::array<uint8_t, 8>;

namespace {

E2eP05Config config_of(uint16_t data_id, uint16_t bytes, uint16_t offset_bytes = 0,
                       uint8_t max_delta = 2) {
  E2eP05Config c{};
  c.data_id = data_id;
  c.data_length_bits = static_cast<uint16_t>(8 * bytes);
  c.offset_bits = static_cast<uint16_t>(8 * offset_bytes);
  c.max_delta_counter = max_delta;
  return c;
}

const Frame8 kPayload = {0, 0, 0, 0x11, 0x22, 0x33, 0x44, 0x55};

// A protected copy of kPayload (DataID 0x1234) with the given counter.
Frame8 protected_frame(uint8_t counter, uint16_t data_id = 0x1234) {
  Frame8 f = kPayload;
  E2eP05ProtectState sender;
  sender.counter = counter;
  REQUIRE(e2e_p05_protect(config_of(data_id, 8), &sender, {f.data(), f.size()}).ok());
  return f;
}

E2eP05Status check(const E2eP05Config& config, E2eP05CheckState* state, const Frame8& f) {
  REQUIRE(e2e_p05_check(config, state, {f.data(), f.size()}, true).ok());
  return state->status;
}

}  // namespace

TEST_CASE("E2E P05 CRC: cantools' vector 00 00 11 22 with DataID 321", "[e2e]") {
  const uint8_t data[4] = {0x00, 0x00, 0x11, 0x22};
  CHECK(e2e_p05_crc(config_of(321, 4), {data, 4}) == 12201);
}

TEST_CASE("E2E P05 protect: cantools' FF EE 22 33 with DataID 321 -> CF EC 22 33", "[e2e]") {
  // cantools only writes the CRC; the counter byte 0x22 is what the sender's state holds here.
  std::array<uint8_t, 4> data = {0xFF, 0xEE, 0x22, 0x33};
  E2eP05ProtectState sender;
  sender.counter = 0x22;
  REQUIRE(e2e_p05_protect(config_of(321, 4), &sender, {data.data(), 4}).ok());
  CHECK(data == std::array<uint8_t, 4>{0xCF, 0xEC, 0x22, 0x33});
  CHECK(sender.counter == 0x23);
}

TEST_CASE("E2E P05 protect: the DataID 0x1234 reference frames, counter 0, 1, 255 and the wrap",
          "[e2e]") {
  const E2eP05Config config = config_of(0x1234, 8);
  E2eP05ProtectState sender;  // ProtectInit: counter 0
  Frame8 f = kPayload;
  REQUIRE(e2e_p05_protect(config, &sender, {f.data(), 8}).ok());
  CHECK(f == Frame8{0x21, 0x08, 0x00, 0x11, 0x22, 0x33, 0x44, 0x55});
  REQUIRE(e2e_p05_protect(config, &sender, {f.data(), 8}).ok());
  CHECK(f == Frame8{0xF2, 0x4F, 0x01, 0x11, 0x22, 0x33, 0x44, 0x55});
  sender.counter = 255;
  REQUIRE(e2e_p05_protect(config, &sender, {f.data(), 8}).ok());
  CHECK(f == Frame8{0x6E, 0x9C, 0xFF, 0x11, 0x22, 0x33, 0x44, 0x55});
  CHECK(sender.counter == 0);  // 255 -> 0
  REQUIRE(e2e_p05_protect(config, &sender, {f.data(), 8}).ok());
  CHECK(f == Frame8{0x21, 0x08, 0x00, 0x11, 0x22, 0x33, 0x44, 0x55});
}

TEST_CASE("E2E P05 header at a byte offset: CRC over the bytes before and after it", "[e2e]") {
  // Offset 16 bits: CRC in bytes 2-3, counter in byte 4; recomputed independently.
  const E2eP05Config config = config_of(0x1234, 8, 2);
  Frame8 f = {0xAA, 0xBB, 0, 0, 0, 0x11, 0x22, 0x33};
  E2eP05ProtectState sender;
  REQUIRE(e2e_p05_protect(config, &sender, {f.data(), 8}).ok());
  CHECK(f == Frame8{0xAA, 0xBB, 0x0A, 0x8C, 0x00, 0x11, 0x22, 0x33});
  E2eP05CheckState receiver;
  CHECK(check(config, &receiver, f) == E2eP05Status::kOk);
  f[0] ^= 0x01;  // a byte before the header is covered too
  CHECK(check(config, &receiver, f) == E2eP05Status::kError);
}

TEST_CASE("E2E P05 check: every status of the state machine", "[e2e]") {
  const E2eP05Config config = config_of(0x1234, 8, 0, 2);
  E2eP05CheckState receiver;  // CheckInit: counter 0xFF, status ERROR
  CHECK(receiver.counter == 0xFF);
  CHECK(receiver.status == E2eP05Status::kError);

  CHECK(check(config, &receiver, protected_frame(0)) == E2eP05Status::kOk);  // first frame
  CHECK(check(config, &receiver, protected_frame(0)) == E2eP05Status::kRepeated);
  CHECK(check(config, &receiver, protected_frame(1)) == E2eP05Status::kOk);
  CHECK(check(config, &receiver, protected_frame(3)) == E2eP05Status::kOkSomeLost);     // delta 2
  CHECK(check(config, &receiver, protected_frame(6)) == E2eP05Status::kWrongSequence);  // 3 > 2
  CHECK(receiver.counter == 6);  // resynchronised on the new counter
  CHECK(check(config, &receiver, protected_frame(7)) == E2eP05Status::kOk);
  CHECK(check(config, &receiver, protected_frame(6)) == E2eP05Status::kWrongSequence);  // back
  CHECK(receiver.counter == 6);

  Frame8 corrupted = protected_frame(7);
  corrupted[5] ^= 0x10;
  CHECK(check(config, &receiver, corrupted) == E2eP05Status::kError);
  CHECK(receiver.counter == 6);  // a bad CRC leaves the counter
  CHECK(check(config, &receiver, protected_frame(8, 0x1235)) == E2eP05Status::kError);  // DataID
  CHECK(receiver.counter == 6);

  REQUIRE(e2e_p05_check(config, &receiver, {}, false).ok());
  CHECK(receiver.status == E2eP05Status::kNoNewData);
  CHECK(receiver.counter == 6);
  CHECK(check(config, &receiver, protected_frame(7)) == E2eP05Status::kOk);
}

TEST_CASE("E2E P05 check: counter wrap 255 -> 0 and first frames after init", "[e2e]") {
  const E2eP05Config config = config_of(0x1234, 8, 0, 2);
  E2eP05CheckState receiver;
  receiver.counter = 254;
  CHECK(check(config, &receiver, protected_frame(255)) == E2eP05Status::kOk);
  CHECK(check(config, &receiver, protected_frame(0)) == E2eP05Status::kOk);
  receiver.counter = 254;
  CHECK(check(config, &receiver, protected_frame(0)) == E2eP05Status::kOkSomeLost);  // 254 -> 0

  E2eP05CheckState fresh;  // after init a first counter of n is a delta of n + 1
  CHECK(check(config, &fresh, protected_frame(1)) == E2eP05Status::kOkSomeLost);
  E2eP05CheckState fresh2;
  CHECK(check(config, &fresh2, protected_frame(5)) == E2eP05Status::kWrongSequence);
  CHECK(check(config, &fresh2, protected_frame(6)) == E2eP05Status::kOk);
  E2eP05CheckState fresh3;
  CHECK(check(config, &fresh3, protected_frame(255)) == E2eP05Status::kRepeated);

  // max_delta_counter 255 accepts every step but a repeat.
  E2eP05CheckState lenient;
  const E2eP05Config wide = config_of(0x1234, 8, 0, 255);
  CHECK(check(wide, &lenient, protected_frame(100)) == E2eP05Status::kOkSomeLost);
  CHECK(check(wide, &lenient, protected_frame(99)) == E2eP05Status::kOkSomeLost);  // delta 255
}

TEST_CASE("E2E P05 check: every single flipped bit is an ERROR", "[e2e]") {
  const E2eP05Config config = config_of(0x1234, 8);
  const Frame8 good = protected_frame(42);
  for (uint32_t bit = 0; bit < 64; ++bit) {
    Frame8 f = good;
    f[bit / 8] = static_cast<uint8_t>(f[bit / 8] ^ (1u << (bit % 8)));
    E2eP05CheckState receiver;
    receiver.counter = 41;
    INFO("bit " << bit);
    CHECK(check(config, &receiver, f) == E2eP05Status::kError);
    CHECK(receiver.counter == 41);
  }
}

TEST_CASE("E2E P05 refuses bad configurations and wrong lengths, changing nothing", "[e2e]") {
  Frame8 f = kPayload;
  E2eP05ProtectState sender;
  E2eP05CheckState receiver;
  auto refused = [&](const E2eP05Config& c) {
    return e2e_p05_protect(c, &sender, {f.data(), 8}).code == ErrorCode::kBadE2eConfig &&
           e2e_p05_check(c, &receiver, {f.data(), 8}, true).code == ErrorCode::kBadE2eConfig;
  };
  E2eP05Config c = config_of(1, 8);
  c.offset_bits = 4;
  CHECK(refused(c));
  c = config_of(1, 8);
  c.data_length_bits = 63;
  CHECK(refused(c));
  CHECK(refused(config_of(1, 8, 6)));     // header bytes 6..8 past the end
  CHECK(refused(config_of(1, 2)));        // shorter than the header
  CHECK(refused(config_of(1, 8, 0, 0)));  // max delta 0
  c = config_of(1, 8);
  c.reserved = 1;
  CHECK(refused(c));
  CHECK(validate_e2e_p05_config(config_of(1, 8, 5)).ok());  // header in the last 3 bytes
  CHECK(validate_e2e_p05_config(config_of(1, 3)).ok());

  // The configured length must match the data exactly (AUTOSAR: E2E_E_INPUTERR_WRONG).
  CHECK(e2e_p05_protect(config_of(1, 12), &sender, {f.data(), 8}).code ==
        ErrorCode::kBadPayloadLength);
  CHECK(e2e_p05_check(config_of(1, 4), &receiver, {f.data(), 8}, true).code ==
        ErrorCode::kBadPayloadLength);
  CHECK(f == kPayload);
  CHECK(sender.counter == 0);
  CHECK(receiver.counter == 0xFF);
  CHECK(receiver.status == E2eP05Status::kError);
}

// tests/can/fixtures/canmatrix_reference.csv, written by make_reference.py with canmatrix (an
// independent DBC implementation): hundreds of random signals, both byte orders, signed and
// unsigned, float32/float64, odd start bits, classic and CAN FD lengths, several per frame.
// Every signal decodes to canmatrix's raw bits and physical value, and encoding every signal of a
// frame into a zeroed payload gives canmatrix's bytes. The physical values are exact multiples of
// the factor (floats scaled by powers of two), so canmatrix's truncation and our half-away
// rounding agree on them; rounding itself is proven in test_signal_scaling_rounds_and_clamps.cc.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/can/signal_bits.h"
#include "runtime/can/signal_codec.h"

using namespace flipnet::can;

namespace {

struct Row {
  int frame;
  SignalLayout signal;
  std::string name;
  uint64_t raw_bits;
  std::string physical_text;
  double physical;
  std::vector<uint8_t> payload;
};

std::vector<uint8_t> from_hex(const std::string& hex) {
  std::vector<uint8_t> bytes;
  for (size_t i = 0; i + 1 < hex.size(); i += 2) {
    bytes.push_back(static_cast<uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  }
  return bytes;
}

std::vector<Row> read_fixture() {
  std::ifstream in(std::string(FLIPNET_SOURCE_DIR) + "/tests/can/fixtures/canmatrix_reference.csv");
  REQUIRE(in.good());
  std::vector<Row> rows;
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;  // column names
      continue;
    }
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    REQUIRE(f.size() == 15);
    Row r{};
    r.frame = std::stoi(f[0]);
    const size_t length = std::stoul(f[1]);
    r.name = f[2];
    r.signal.start_bit = static_cast<uint16_t>(std::stoul(f[3]));
    r.signal.length = static_cast<uint8_t>(std::stoul(f[4]));
    r.signal.byte_order =
        static_cast<uint8_t>(f[5] == "intel" ? ByteOrder::kIntel : ByteOrder::kMotorola);
    r.signal.is_signed = static_cast<uint8_t>(std::stoul(f[6]));
    r.signal.value_type = static_cast<uint8_t>(
        f[7] == "f32" ? ValueType::kFloat32
                      : (f[7] == "f64" ? ValueType::kFloat64 : ValueType::kInteger));
    r.signal.factor = std::strtod(f[8].c_str(), nullptr);
    r.signal.offset = std::strtod(f[9].c_str(), nullptr);
    r.signal.minimum = std::strtod(f[10].c_str(), nullptr);
    r.signal.maximum = std::strtod(f[11].c_str(), nullptr);
    r.raw_bits = std::stoull(f[12], nullptr, 16);
    r.physical_text = f[13];
    r.physical = std::strtod(f[13].c_str(), nullptr);
    r.payload = from_hex(f[14]);
    REQUIRE(r.payload.size() == length);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("decode matches canmatrix on every reference signal", "[reference]") {
  const std::vector<Row> rows = read_fixture();
  REQUIRE(rows.size() >= 300);
  size_t motorola = 0, floats = 0, fd = 0, odd_start = 0;
  for (const Row& r : rows) {
    INFO(r.name << " " << r.signal.start_bit << "|" << int{r.signal.length} << "@"
                << int{r.signal.byte_order} << " payload " << r.payload.size());
    REQUIRE(validate_signal_layout(r.signal, r.payload.size()).ok());
    uint64_t bits = 0;
    REQUIRE(read_signal_bits(r.signal, {r.payload.data(), r.payload.size()}, &bits).ok());
    CHECK(bits == r.raw_bits);
    double physical = 0;
    REQUIRE(decode_signal(r.signal, {r.payload.data(), r.payload.size()}, &physical).ok());
    // canmatrix computes in decimal; the double result must be its nearest neighbours.
    CHECK(physical == Approx(r.physical).epsilon(1e-14).margin(1e-300));
    motorola += r.signal.byte_order == 0 ? 1 : 0;
    floats += r.signal.value_type != 0 ? 1 : 0;
    fd += r.payload.size() > 8 ? 1 : 0;
    odd_start += r.signal.start_bit % 2;
  }
  // The fixture covers what it claims to.
  CHECK(motorola > 100);
  CHECK(rows.size() - motorola > 100);
  CHECK(floats > 30);
  CHECK(fd > 100);
  CHECK(odd_start > 100);
}

TEST_CASE("encode reproduces canmatrix's bytes for every reference frame", "[reference]") {
  const std::vector<Row> rows = read_fixture();
  std::map<int, std::vector<const Row*>> frames;
  for (const Row& r : rows) frames[r.frame].push_back(&r);
  REQUIRE(frames.size() >= 100);
  for (const auto& [frame, signals] : frames) {
    std::vector<uint8_t> payload(signals.front()->payload.size(), 0);
    for (const Row* r : signals) {
      INFO("frame " << frame << " " << r->name << " physical " << r->physical_text);
      bool clamped = true;
      REQUIRE(
          encode_signal(r->signal, r->physical, {payload.data(), payload.size()}, &clamped).ok());
      CHECK_FALSE(clamped);
    }
    INFO("frame " << frame);
    CHECK(payload == signals.front()->payload);
  }
}

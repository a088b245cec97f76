// The signal layout as docs/can-codec.md defines it: 1 = Intel with the LSB as start, 0 =
// Motorola with the MSB as start; the fit check at the message's length; IEEE float signals; the
// numbers of the SG_ line read exactly.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "tests/dbc/dbc_test_support.h"
#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_lookup.h"
#include "tools/dbc/dbc_reader.h"
#include "tools/dbc/dbc_signal_layout.h"

namespace flipnet::tools::testing {
namespace {

// docs/can-codec.md's extraction formulas, written here independently of the reader: raw bits of an
// 8-byte payload for a parsed signal, sign-extended if signed.
int64_t extract(const DbcSignal& signal, const std::vector<uint8_t>& payload) {
  uint64_t le = 0, be = 0;
  for (size_t i = 0; i < 8; ++i) {
    le |= uint64_t{payload[i]} << (8 * i);
    be = (be << 8) | payload[i];
  }
  const uint64_t mask = signal.length == 64 ? ~uint64_t{0} : (uint64_t{1} << signal.length) - 1;
  uint64_t raw;
  if (signal.byte_order == DbcByteOrder::kIntel) {
    raw = (le >> signal.start_bit) & mask;
  } else {
    const uint64_t n = 8 * (signal.start_bit / 8) + (7 - signal.start_bit % 8);
    raw = (be >> (64 - n - signal.length)) & mask;
  }
  if (signal.is_signed && signal.length < 64 && (raw >> (signal.length - 1)) != 0) raw |= ~mask;
  return static_cast<int64_t>(raw);
}

double physical(const DbcSignal& signal, const std::vector<uint8_t>& payload) {
  return static_cast<double>(extract(signal, payload)) * signal.factor + signal.offset;
}

}  // namespace

TEST_CASE("layout: the reference payloads decode through the parsed signals") {
  // cantools' motohawk.dbc, the first two reference rows, and the three single-signal rows.
  const DbcDatabase db = parse(
      "BO_ 496 ExampleMessage: 8 PCM1\n"
      " SG_ Enable : 7|1@0+ (1,0) [0|0] \"-\" Vector__XXX\n"
      " SG_ AverageRadius : 6|6@0+ (0.1,0) [0|5] \"m\" Vector__XXX\n"
      " SG_ Temperature : 0|12@0- (0.01,250) [229.52|270.47] \"degK\" Vector__XXX\n"
      "BO_ 1 Rows: 8 PCM1\n"
      " SG_ Moto16 : 7|16@0+ (1,0) [0|0] \"\" Vector__XXX\n"
      " SG_ Moto12 : 3|12@0+ (1,0) [0|0] \"\" Vector__XXX\n"
      " SG_ Intel12 : 4|12@1+ (1,0) [0|0] \"\" Vector__XXX\n");
  const std::vector<uint8_t> first = {0xC0, 0x06, 0xE0, 0, 0, 0, 0, 0};
  CHECK(physical(signal_of(db, "ExampleMessage.Temperature"), first) == Approx(250.55));
  CHECK(physical(signal_of(db, "ExampleMessage.AverageRadius"), first) == Approx(3.2));
  CHECK(extract(signal_of(db, "ExampleMessage.Enable"), first) == 1);
  const std::vector<uint8_t> second = {0x01, 0x00, 0x20, 0, 0, 0, 0, 0};
  CHECK(extract(signal_of(db, "ExampleMessage.Temperature"), second) == -2047);
  CHECK(physical(signal_of(db, "ExampleMessage.Temperature"), second) == Approx(229.53));
  CHECK(extract(signal_of(db, "Rows.Moto16"), {0x12, 0x34, 0, 0, 0, 0, 0, 0}) == 0x1234);
  CHECK(extract(signal_of(db, "Rows.Moto12"), {0x0A, 0xBC, 0, 0, 0, 0, 0, 0}) == 0xABC);
  CHECK(extract(signal_of(db, "Rows.Intel12"), {0xC0, 0xAB, 0, 0, 0, 0, 0, 0}) == 0xABC);

  // Where the library puts the LSB: the same rows ("LSB at bit 8").
  CHECK(dbc_signal_lsb_bit(signal_of(db, "Rows.Moto16")) == 8);
  CHECK(dbc_signal_lsb_bit(signal_of(db, "Rows.Moto12")) == 8);
  CHECK(dbc_signal_msb_bit(signal_of(db, "Rows.Intel12")) == 15);
  CHECK(dbc_signal_lsb_bit(signal_of(db, "ExampleMessage.Temperature")) == 21);  // byte 2, bit 5
}

TEST_CASE("layout: a signal fits if start + length (Intel) or n + length (Motorola) <= 8 L") {
  struct Row {
    std::string layout;
    uint32_t bytes;
    bool fits;
  };
  const std::vector<Row> rows = {
      {"56|8@1+", 8, true},   {"57|8@1+", 8, false},   {"0|64@1+", 8, true},
      {"63|8@0+", 8, true},   {"56|1@0+", 8, true},    {"56|2@0+", 8, false},
      {"7|64@0+", 8, true},   {"7|8@0+", 1, true},     {"7|9@0+", 1, false},
      {"0|1@1+", 0, false},   {"511|1@0+", 64, true},  {"504|1@0+", 64, true},
      {"511|1@1+", 64, true}, {"512|1@1+", 64, false}, {"7|1@0+", 0, false},
  };
  for (const Row& row : rows) {
    INFO(row.layout << " in " << row.bytes << " bytes");
    const DbcDatabase db = parse("BO_ 1 M: " + std::to_string(row.bytes) +
                                 " E\n SG_ S : " + row.layout + " (1,0) [0|0] \"\" E\n");
    const DbcSignal& signal = db.messages[0].signals[0];
    CHECK(signal.defect.empty() == row.fits);
    CHECK(dbc_signal_fits(signal, row.bytes) == row.fits);
  }
}

TEST_CASE("layout: a signal outside its message is kept with a defect that find_signal raises") {
  // The one such signal in the fixtures.
  const DbcDatabase db = read_dbc_file(production_dbc("mazda_2017.dbc"));
  const std::string expected = production_dbc("mazda_2017.dbc") +
                               ":290: signal 'NEW_SIGNAL_4' (Motorola, MSB at bit 56, 5 bits) "
                               "does not fit message 'HVAC' of 8 bytes: it needs 9 bytes";
  CHECK(signal_of(db, "HVAC.NEW_SIGNAL_4").defect == expected);
  CHECK(has_warning(db, expected));
  CHECK_THROWS_WITH(find_signal(db, "HVAC.NEW_SIGNAL_4"), expected);
  CHECK(find_signal(db, "HVAC.NEW_SIGNAL_3").signal->defect.empty());
  size_t defects = 0;
  for (const char* name : {"ESR", "mazda_2017", "tesla_can", "toyota_2017_ref_pt", "vw_mqb"}) {
    const DbcDatabase other = read_dbc_file(production_dbc(std::string(name) + ".dbc"));
    for (const DbcMessage& message : other.messages)
      for (const DbcSignal& signal : message.signals) defects += signal.defect.empty() ? 0 : 1;
  }
  CHECK(defects == 1);
}

TEST_CASE("types: SIG_VALTYPE_ makes IEEE float and double signals") {
  const DbcDatabase db = parse(
      "BO_ 2147483905 Imu: 24 Sensor\n"
      " SG_ YawRate : 0|32@1- (1,0) [-100|100] \"deg/s\" ECU\n"
      " SG_ Latitude : 32|64@1- (1,0) [-90|90] \"deg\" ECU\n"
      " SG_ Speed : 103|32@0- (0.5,1) [0|0] \"m/s\" ECU\n"
      " SG_ Count : 128|8@1+ (1,0) [0|0] \"\" ECU\n"
      "SIG_VALTYPE_ 2147483905 YawRate : 1;\n"
      "SIG_VALTYPE_ 2147483905 Latitude : 2;\n"
      "SIG_VALTYPE_ 2147483905 Speed 1;\n"  // without ':' as some generators write it
      "SIG_VALTYPE_ 2147483905 Count : 0;\n");
  CHECK(signal_of(db, "Imu.YawRate").value_type == DbcValueType::kFloat32);
  CHECK(signal_of(db, "Imu.Latitude").value_type == DbcValueType::kFloat64);
  CHECK(signal_of(db, "Imu.Speed").value_type == DbcValueType::kFloat32);
  CHECK(signal_of(db, "Imu.Speed").byte_order == DbcByteOrder::kMotorola);
  CHECK(signal_of(db, "Imu.Speed").factor == 0.5);  // scaling still applies to floats
  CHECK(signal_of(db, "Imu.Count").value_type == DbcValueType::kInteger);
  CHECK(db.warnings.size() == 1);  // 24 bytes, but not marked CAN FD
}

TEST_CASE("numbers: the SG_ line's numbers are read exactly, in every spelling") {
  const DbcDatabase db = parse(
      "BO_ 1 M: 8 E\n"
      " SG_ A : 0|8@1- (1E-005,+1.5) [-1.2e+3|.5] \"\" E\n"
      " SG_ B : 8|8@1+ (0.1,-686) [0|25.5] \"\" E\n"
      " SG_ C : 16|8@1+ (2.,0) [0|0] \"\" A,B , C\n"
      " SG_ D : 24|8@1+ (1,0) [0|0] \"\"\n");  // no receivers at all
  const DbcSignal& a = signal_of(db, "M.A");
  CHECK(a.is_signed);
  CHECK(a.factor == 1e-5);
  CHECK(a.offset == 1.5);
  CHECK(a.minimum == -1200.0);
  CHECK(a.maximum == 0.5);
  CHECK(signal_of(db, "M.B").factor == 0.1);
  CHECK(signal_of(db, "M.B").offset == -686.0);
  CHECK(signal_of(db, "M.C").factor == 2.0);
  CHECK(signal_of(db, "M.C").receivers == std::vector<std::string>{"A", "B", "C"});
  CHECK(signal_of(db, "M.D").receivers.empty());
  CHECK(parse_error("BO_ 1 M: 8 E\n SG_ A : 0|8@1+ (inf,0) [0|0] \"\" E\n") ==
        "test.dbc:2: expected the factor (a number) (near 'inf')");
  CHECK(parse_error("BO_ 1 M: 8 E\n SG_ A : 0|8@1+ (1,0) [0|1e999] \"\" E\n") ==
        "test.dbc:2: expected the maximum (a number) (near '1e999')");
}

}  // namespace flipnet::tools::testing

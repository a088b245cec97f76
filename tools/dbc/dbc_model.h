// What the DBC reader hands to the exporter: plain data, one struct per DBC object, in file order.
// Only what binding model inputs/outputs to CAN signals needs is kept (docs/dbc.md lists what is
// read and what is skipped). Text is UTF-8: the reader converts Latin-1 comments and units.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flipnet::tools {

enum class DbcByteOrder { kIntel, kMotorola };             // @1, @0
enum class DbcValueType { kInteger, kFloat32, kFloat64 };  // SIG_VALTYPE_ 0 / 1 / 2
enum class DbcMuxRole { kNone, kSwitch, kMultiplexed, kMultiplexedSwitch };  // -, M, mN, mNM

// One "lo-hi" of SG_MUL_VAL_: the signal is present while its switch is in [low, high].
struct DbcMuxRange {
  uint64_t low = 0;
  uint64_t high = 0;
};

struct DbcSignal {
  std::string name;
  // As written in the SG_ line: Intel counts the LSB, Motorola the MSB, both in the numbering
  // b = 8 * byte + bit_in_byte (docs/can-codec.md; dbc_signal_layout.h).
  uint32_t start_bit = 0;
  uint32_t length = 0;  // 1..64 bits
  DbcByteOrder byte_order = DbcByteOrder::kIntel;
  bool is_signed = false;
  DbcValueType value_type = DbcValueType::kInteger;
  double factor = 1.0;  // physical = raw * factor + offset
  double offset = 0.0;
  double minimum = 0.0;  // physical range as written; [0|0] means "no range"
  double maximum = 0.0;
  std::string unit;
  std::vector<std::string> receivers;  // Vector__XXX ("no node") is left out
  DbcMuxRole mux_role = DbcMuxRole::kNone;
  uint64_t mux_value = 0;  // N of mN and mNM
  // SG_MUL_VAL_ (extended multiplexing): the switch this signal follows and its value ranges.
  std::string mux_switch;
  std::vector<DbcMuxRange> mux_ranges;
  std::optional<double> start_value_raw;  // GenSigStartValue, BA_DEF_DEF_ applied; raw, unscaled
  std::string comment;
  std::map<int64_t, std::string> value_descriptions;  // VAL_; a later entry for a value wins
  int line = 0;                                       // of the SG_ line
  // Non-empty when the signal cannot be decoded: it does not fit its message. Vehicles ship
  // such signals (mazda_2017.dbc), so the file still reads; find_signal() refuses the signal
  // with this text, which names the file and line.
  std::string defect;
};

struct DbcMessage {
  std::string name;
  uint32_t id = 0;        // the CAN identifier, without the DBC's bit 31
  bool extended = false;  // bit 31 of the DBC id: a 29-bit identifier
  // The DBC number cannot be a CAN identifier: above 0x7FF without bit 31, or above 0x1FFFFFFF
  // with it. Generators encode sub-frames this way (toyota_2017_ref_pt.dbc's 0x40SSxxxx); such a
  // message never matches a received frame. `id` then keeps every bit but 31.
  bool pseudo_id = false;
  uint32_t length = 0;         // payload bytes, 0..64
  std::string transmitter;     // "" for Vector__XXX
  uint32_t cycle_time_ms = 0;  // GenMsgCycleTime, default applied; 0 = not periodic / unknown
  bool fd = false;             // VFrameFormat StandardCAN_FD / ExtendedCAN_FD
  std::string comment;
  std::vector<DbcSignal> signals;  // in file order
  int line = 0;                    // of the BO_ line
};

struct DbcNode {
  std::string name;
  std::string comment;
  int line = 0;  // where BU_ lists it
};

struct DbcValueTable {  // VAL_TABLE_: named, shared enumerations
  std::string name;
  std::map<int64_t, std::string> entries;
};

struct DbcDatabase {
  std::string file;  // the path given to the reader: errors and warnings start with it
  std::string version;
  std::string comment;
  std::vector<DbcNode> nodes;        // BU_, without Vector__XXX
  std::vector<DbcMessage> messages;  // file order, without VECTOR__INDEPENDENT_SIG_MSG
  std::vector<DbcValueTable> value_tables;
  // "FILE:LINE: ..." for what was read but looks wrong and is not fatal: a missing ';', a
  // comment or value table for an unknown signal, a signal outside its message.
  std::vector<std::string> warnings;
};

}  // namespace flipnet::tools

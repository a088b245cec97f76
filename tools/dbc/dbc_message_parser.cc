// BO_ and SG_: the messages and the layout and scaling of their signals.
#include <cstdint>
#include <string>

#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_parse_state.h"
#include "tools/dbc/dbc_signal_layout.h"

namespace flipnet::tools {
namespace {

constexpr uint64_t kExtendedFlag = 0x80000000u;  // bit 31 of a DBC id: 29-bit identifier
constexpr const char* kNoNode = "Vector__XXX";

// The production fixtures have at most 143 messages (toyota_2017_ref_pt.dbc) and a whole
// vehicle's DBC a few thousand; 65,536 is ten times that and 32 times every 11-bit id.
constexpr size_t kMaxDbcMessages = 65536;
// A 64-byte CAN FD payload holds at most 512 one-bit signals; 4,096 leaves room for eight full
// multiplexed layouts of them, 95 times the largest production message (tesla_can.dbc's 43).
constexpr size_t kMaxDbcSignalsPerMessage = 4096;
// The production fixtures have at most 1,348 signals (vw_mqb.dbc) and a whole vehicle's DBC a
// few tens of thousands; 2^18 is ten times that and bounds the signals to about 200 MiB.
constexpr size_t kMaxDbcSignals = size_t{1} << 18;

// "M", "m<N>" or "m<N>M" between the signal name and ':'.
void parse_mux_indicator(DbcCursor& cursor, DbcSignal& signal) {
  const DbcToken& token = cursor.peek();
  const std::string& word = token.text;
  const char* const what = "expected ':' or the multiplexer indicator M, mN or mNM";
  if (token.kind != DbcTokenKind::kWord) cursor.fail(what);
  if (word == "M") {
    signal.mux_role = DbcMuxRole::kSwitch;
  } else {
    const bool switch_too = word.size() > 2 && word.back() == 'M';
    const std::string digits = word.substr(1, word.size() - 1 - (switch_too ? 1 : 0));
    const bool digits_only =
        !digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos;
    if (word.size() < 2 || word[0] != 'm' || !digits_only || digits.size() > 19) cursor.fail(what);
    signal.mux_role = switch_too ? DbcMuxRole::kMultiplexedSwitch : DbcMuxRole::kMultiplexed;
    signal.mux_value = std::stoull(digits);
  }
  cursor.next();
}

// "1+" of "@1+": the byte order flag and the sign, one word to the lexer.
void parse_order_and_sign(DbcCursor& cursor, DbcSignal& signal) {
  const char* const what = "expected the byte order and sign after '@': 1+, 1-, 0+ or 0-";
  if (cursor.peek().kind != DbcTokenKind::kWord) cursor.fail(what);
  std::string word = cursor.peek().text;
  const DbcToken& after = cursor.peek(1);
  if ((word == "0" || word == "1") && after.kind == DbcTokenKind::kWord &&
      (after.text == "+" || after.text == "-")) {
    cursor.next();  // "@1 +": the same, spaced out
    word += cursor.peek().text;
  }
  if (word.size() != 2 || (word[0] != '0' && word[0] != '1') || (word[1] != '+' && word[1] != '-'))
    cursor.fail(what);
  // 1 = Intel, 0 = Motorola, as CANdb++ and cantools read it (docs/dbc.md).
  signal.byte_order = word[0] == '1' ? DbcByteOrder::kIntel : DbcByteOrder::kMotorola;
  signal.is_signed = word[1] == '-';
  cursor.next();
}

// The defect text of a signal outside its message: both numbers the user needs to fix it.
std::string fit_defect(const DbcSignal& signal, const DbcMessage& message,
                       const std::string& file) {
  const bool intel = signal.byte_order == DbcByteOrder::kIntel;
  return dbc_message(file, signal.line,
                     "signal '" + signal.name + "' (" + (intel ? "Intel, LSB" : "Motorola, MSB") +
                         " at bit " + std::to_string(signal.start_bit) + ", " +
                         std::to_string(signal.length) + " bits) does not fit message '" +
                         message.name + "' of " + std::to_string(message.length) +
                         " bytes: it needs " +
                         std::to_string((dbc_signal_bits_needed(signal) + 7) / 8) + " bytes");
}

}  // namespace

void parse_message(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  DbcMessage message;
  message.line = keyword.line;
  const DbcToken id_token = cursor.peek();
  const uint64_t dbc_id = cursor.expect_unsigned("the message id", UINT32_MAX);
  message.name = cursor.expect_name("the message name");
  cursor.expect_punctuation(':', "':' after the message name");
  message.length = static_cast<uint32_t>(cursor.expect_unsigned("the message length in bytes", 64));
  const std::string transmitter = cursor.expect_name("the transmitting node");
  message.transmitter = transmitter == kNoNode ? "" : transmitter;

  // CANdb++'s holder of signals that belong to no message (id 0xC0000000): not a frame.
  if (message.name == "VECTOR__INDEPENDENT_SIG_MSG") {
    state.skipped_dbc_ids.insert(dbc_id);
    state.signals_allowed = true;
    state.open_message.reset();
    return;
  }
  const auto same_id = state.message_by_dbc_id.find(dbc_id);
  if (same_id != state.message_by_dbc_id.end()) {
    const DbcMessage& other = state.db.messages[same_id->second];
    cursor.fail_at(id_token, "message id " + std::to_string(dbc_id) + " is already used by '" +
                                 other.name + "' at line " + std::to_string(other.line));
  }
  const auto same_name = state.message_by_name.find(message.name);
  if (same_name != state.message_by_name.end())
    cursor.fail_at(keyword, "message name '" + message.name + "' is already used at line " +
                                std::to_string(state.db.messages[same_name->second].line));
  if (state.db.messages.size() == kMaxDbcMessages)
    throw_dbc_limit(state.db.file, message.line, "messages", kMaxDbcMessages + 1, kMaxDbcMessages);

  message.extended = (dbc_id & kExtendedFlag) != 0;
  message.id = static_cast<uint32_t>(dbc_id & ~kExtendedFlag);
  message.pseudo_id = message.id > (message.extended ? 0x1FFFFFFFu : 0x7FFu);
  if (message.pseudo_id)
    state.warn(message.line, "message '" + message.name + "': id " + std::to_string(dbc_id) + " (" +
                                 dbc_hex(dbc_id) + ") is not a CAN identifier (" +
                                 (message.extended ? "above 0x1FFFFFFF with bit 31 set"
                                                   : "above 0x7FF without bit 31") +
                                 "); it is read, but no frame on a bus can match it");
  state.message_by_dbc_id[dbc_id] = state.db.messages.size();
  state.message_by_name.emplace(message.name, state.db.messages.size());
  state.signal_by_name.emplace_back();
  state.db.messages.push_back(std::move(message));
  state.signals_allowed = true;
  state.open_message = state.db.messages.size() - 1;
}

void parse_signal(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  DbcSignal signal;
  signal.line = keyword.line;
  const DbcToken name_token = cursor.peek();
  signal.name = cursor.expect_name("the signal name");
  if (!cursor.peek_punctuation(':')) parse_mux_indicator(cursor, signal);
  cursor.expect_punctuation(':', "':' after the signal name");
  signal.start_bit = static_cast<uint32_t>(cursor.expect_unsigned("the start bit", UINT32_MAX));
  cursor.expect_punctuation('|', "'|' between the start bit and the length");
  const DbcToken length_token = cursor.peek();
  signal.length = static_cast<uint32_t>(cursor.expect_unsigned("the length in bits", UINT32_MAX));
  if (signal.length == 0 || signal.length > 64)
    cursor.fail_at(length_token, "signal '" + signal.name + "' is " + length_token.text +
                                     " bits long; a signal has 1 to 64 bits");
  cursor.expect_punctuation('@', "'@' before the byte order");
  parse_order_and_sign(cursor, signal);
  cursor.expect_punctuation('(', "'(' before the factor");
  signal.factor = cursor.expect_number("the factor");
  cursor.expect_punctuation(',', "',' between the factor and the offset");
  signal.offset = cursor.expect_number("the offset");
  cursor.expect_punctuation(')', "')' after the offset");
  cursor.expect_punctuation('[', "'[' before the minimum");
  signal.minimum = cursor.expect_number("the minimum");
  cursor.expect_punctuation('|', "'|' between the minimum and the maximum");
  signal.maximum = cursor.expect_number("the maximum");
  cursor.expect_punctuation(']', "']' after the maximum");
  signal.unit = cursor.expect_string("the unit");
  // Receivers: "A,B,C" on the same line; none at all is read as none (canmatrix does the same).
  while (cursor.peek().kind == DbcTokenKind::kWord && !cursor.at_statement_end()) {
    const int line = cursor.peek().line;
    const std::string receiver = cursor.expect_name("a receiving node");
    if (receiver != kNoNode) {
      state.count_entries(1, line);
      signal.receivers.push_back(receiver);
    }
    if (!cursor.accept_punctuation(',')) break;
  }

  if (!state.open_message) return;  // a signal of VECTOR__INDEPENDENT_SIG_MSG
  DbcMessage& message = state.db.messages[*state.open_message];
  auto& by_name = state.signal_by_name[*state.open_message];
  const auto same_name = by_name.find(signal.name);
  if (same_name != by_name.end())
    cursor.fail_at(name_token, "signal '" + signal.name + "' is already in message '" +
                                   message.name + "' (line " +
                                   std::to_string(message.signals[same_name->second].line) + ")");
  if (message.signals.size() == kMaxDbcSignalsPerMessage)
    throw_dbc_limit(state.db.file, signal.line, "signals in message '" + message.name + "'",
                    kMaxDbcSignalsPerMessage + 1, kMaxDbcSignalsPerMessage);
  if (state.signal_count == kMaxDbcSignals)
    throw_dbc_limit(state.db.file, signal.line, "signals", kMaxDbcSignals + 1, kMaxDbcSignals);
  if (!dbc_signal_fits(signal, message.length)) {
    signal.defect = fit_defect(signal, message, state.db.file);
    state.db.warnings.push_back(signal.defect);
  }
  by_name.emplace(signal.name, message.signals.size());
  ++state.signal_count;
  message.signals.push_back(std::move(signal));
}

}  // namespace flipnet::tools

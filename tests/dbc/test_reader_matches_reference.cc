// Every production DBC in tests/fixtures/third_party/dbc is read without an error and agrees with
// an independent reader, canmatrix (tests/dbc/make_reference.py wrote its summaries), message by
// message and signal by signal. Where canmatrix departs from the DBC text the test says so and
// holds flipnet to the DBC text as CANdb++ and cantools read it instead (docs/dbc.md):
//   1. A BO_ id without bit 31 that does not fit 29 bits (toyota_2017_ref_pt.dbc's 0x40SSxxxx
//      sub-frames): canmatrix throws on the BO_ line and adds the SG_ lines that follow to the
//      message before it. Rule: bit 31 alone marks a 29-bit id; anything else above 0x7FF is not
//      a CAN id. flipnet keeps the message with pseudo_id set, so its signals are compared with
//      the ones canmatrix put on the previous message.
//   2. Such an id that fits 29 bits once masked (0x40000682): canmatrix masks with 0x1FFFFFFF
//      and calls it standard 0x682. flipnet keeps every bit but 31 and sets pseudo_id.
//   3. A VAL_ without its ';' (mazda_2017.dbc's last two lines): canmatrix's regex needs the
//      ';' and drops the value descriptions. flipnet ends the statement at the next keyword on
//      a new line or the end of the file, keeps them and warns.
//   4. BU_ names of one letter (vw_mqb.dbc's "l c i"): canmatrix drops them; flipnet keeps them.
//   5. mNM (a multiplexed switch): canmatrix reports "M" and loses N. The fixtures have none; the
//      comparison accepts "M" for it (test_multiplexing.cc checks N).
//   6. BU_ names on the lines after "BU_:" (tesla_can.dbc): canmatrix reads only the BU_ line
//      and so misses SBW, which no message names either. flipnet reads the whole list (the
//      grammar's white space includes newlines).
// Text is compared with runs of white space as one space: canmatrix strips each line of a
// multi-line comment.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/dbc/dbc_test_support.h"
#include "tools/dbc/dbc_reader.h"

namespace flipnet::tools::testing {
namespace {

using nlohmann::json;

json load_json(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return json::parse(in);
}

std::string squeezed(const std::string& text) {
  std::string out;
  bool space = false;
  for (const char c : text) {
    if (c == ' ' || c == '\n' || c == '\t' || c == '\r') {
      space = !out.empty();
    } else {
      if (space) out += ' ';
      out += c;
      space = false;
    }
  }
  return out;
}

std::string mux_text(const DbcSignal& signal) {
  switch (signal.mux_role) {
    case DbcMuxRole::kNone:
      return "";
    case DbcMuxRole::kSwitch:
      return "M";
    case DbcMuxRole::kMultiplexed:
      return "m" + std::to_string(signal.mux_value);
    case DbcMuxRole::kMultiplexedSwitch:
      return "M";  // disagreement 5
  }
  return "?";
}

// (message id, signal) of each "missing ';' after VAL_ <id> <signal>" warning: disagreement 3.
std::set<std::pair<std::string, std::string>> vals_without_semicolon(const DbcDatabase& db) {
  std::set<std::pair<std::string, std::string>> found;
  const std::string marker = "missing ';' after VAL_ ";
  for (const std::string& warning : db.warnings) {
    const size_t at = warning.find(marker);
    if (at == std::string::npos) continue;
    std::istringstream rest(warning.substr(at + marker.size()));
    std::string id, signal;
    rest >> id >> signal;
    found.insert({id, signal});
  }
  return found;
}

// The 1-based number of the first line of `path` that starts with `prefix`, 0 if none.
int line_starting_with(const std::string& path, const std::string& prefix) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
    if (line.compare(0, prefix.size(), prefix) == 0) return number;
  return 0;
}

struct Counts {
  size_t messages = 0, signals = 0, rejected_by_reference = 0;
};

void compare_signal(const DbcSignal& ours, const json& ref, bool values_dropped_by_reference) {
  INFO("signal " << ours.name << " (line " << ours.line << ")");
  CHECK(ours.name == ref.at("name").get<std::string>());
  CHECK(ours.start_bit == ref.at("start").get<uint32_t>());
  CHECK(ours.length == ref.at("length").get<uint32_t>());
  CHECK((ours.byte_order == DbcByteOrder::kIntel ? "intel" : "motorola") ==
        ref.at("order").get<std::string>());
  CHECK(ours.is_signed == ref.at("signed").get<bool>());
  CHECK((ours.value_type != DbcValueType::kInteger) == ref.value("float", false));
  // Exact: both sides turn the same decimal text into the nearest double.
  CHECK(ours.factor == ref.at("factor").get<double>());
  CHECK(ours.offset == ref.at("offset").get<double>());
  CHECK(ours.minimum == ref.at("min").get<double>());
  CHECK(ours.maximum == ref.at("max").get<double>());
  CHECK(mux_text(ours) == ref.value("mux", std::string()));
  CHECK(squeezed(ours.unit) == ref.value("unit", std::string()));
  std::vector<std::string> receivers = ours.receivers;
  std::sort(receivers.begin(), receivers.end());
  CHECK(receivers == ref.value("receivers", std::vector<std::string>()));
  CHECK(squeezed(ours.comment) == ref.value("comment", std::string()));

  std::map<std::string, std::string> values;
  for (const auto& [value, text] : ours.value_descriptions)
    values[std::to_string(value)] = squeezed(text);
  const auto ref_values = ref.value("values", std::map<std::string, std::string>());
  if (values_dropped_by_reference) {
    CHECK(ref_values.empty());
    CHECK(!values.empty());
  } else {
    CHECK(values == ref_values);
  }
}

// Compares tests/fixtures/third_party/dbc/<name>.dbc with tests/dbc/fixtures/<name>.json.
Counts compare_fixture(const std::string& name) {
  const std::string dbc_name = name + ".dbc";
  const DbcDatabase db = read_dbc_file(production_dbc(dbc_name));
  const json ref = load_json(reference_json(name + ".json"));
  REQUIRE(ref.at("file").get<std::string>() == dbc_name);
  Counts counts;

  // Disagreement 1: the BO_ lines canmatrix rejected are exactly our standard pseudo ids that
  // stay above 0x7FF after canmatrix's mask of 0x1FFFFFFF.
  std::set<int> rejected_lines;
  for (const json& error : ref.at("reference_errors"))
    rejected_lines.insert(error.at("line").get<int>());
  std::set<int> expected_rejections;
  for (const DbcMessage& message : db.messages)
    if (!message.extended && (message.id & 0x1FFFFFFFu) > 0x7FFu)
      expected_rejections.insert(message.line);
  CHECK(rejected_lines == expected_rejections);
  counts.rejected_by_reference = rejected_lines.size();

  // Our messages canmatrix kept, each with the signals canmatrix gave it.
  struct Expected {
    const DbcMessage* message;
    std::vector<const DbcSignal*> signals;
  };
  std::vector<Expected> expected;
  for (const DbcMessage& message : db.messages) {
    if (rejected_lines.count(message.line) == 0) expected.push_back({&message, {}});
    REQUIRE(!expected.empty());  // a rejected first message would lose its signals
    for (const DbcSignal& signal : message.signals) expected.back().signals.push_back(&signal);
  }
  const json& ref_messages = ref.at("messages");
  REQUIRE(expected.size() == ref_messages.size());

  const auto dropped_values = vals_without_semicolon(db);
  for (size_t i = 0; i < expected.size(); ++i) {
    const DbcMessage& ours = *expected[i].message;
    const json& theirs = ref_messages[i];
    INFO(dbc_name << ": message " << ours.name << " (line " << ours.line << ")");
    CHECK(ours.name == theirs.at("name").get<std::string>());
    if (ours.pseudo_id) {  // disagreement 2
      CHECK(theirs.at("id").get<uint32_t>() == (ours.id & 0x1FFFFFFFu));
      CHECK(!theirs.at("extended").get<bool>());
    } else {
      CHECK(ours.id == theirs.at("id").get<uint32_t>());
      CHECK(ours.extended == theirs.at("extended").get<bool>());
    }
    CHECK(ours.length == theirs.at("length").get<uint32_t>());
    CHECK(ours.cycle_time_ms == theirs.at("cycle_time_ms").get<uint32_t>());
    CHECK(ours.fd == theirs.at("fd").get<bool>());
    const std::vector<std::string> transmitters = ours.transmitter.empty()
                                                      ? std::vector<std::string>{}
                                                      : std::vector<std::string>{ours.transmitter};
    CHECK(transmitters == theirs.at("transmitters").get<std::vector<std::string>>());
    CHECK(squeezed(ours.comment) == theirs.value("comment", std::string()));

    const json& ref_signals = theirs.at("signals");
    REQUIRE(expected[i].signals.size() == ref_signals.size());
    for (size_t k = 0; k < ref_signals.size(); ++k) {
      const DbcSignal& signal = *expected[i].signals[k];
      const bool dropped =
          dropped_values.count(
              {std::to_string(ours.extended ? ours.id | 0x80000000u : ours.id), signal.name}) > 0;
      compare_signal(signal, ref_signals[k], dropped);
    }
    ++counts.messages;
    counts.signals += ref_signals.size();
  }

  // canmatrix's node list: BU_ plus every transmitter and receiver, without Vector__XXX and,
  // disagreement 4, without one-letter names nor, disagreement 6, the BU_ names written on the
  // lines after "BU_:" (tesla_can.dbc lists one a line; canmatrix reads the BU_ line only).
  const int bu_line = line_starting_with(production_dbc(dbc_name), "BU_:");
  std::set<std::string> nodes;
  for (const DbcNode& node : db.nodes)
    if (node.line == bu_line) nodes.insert(node.name);
  for (const DbcMessage& message : db.messages) {
    if (!message.transmitter.empty()) nodes.insert(message.transmitter);
    for (const DbcSignal& signal : message.signals)
      nodes.insert(signal.receivers.begin(), signal.receivers.end());
  }
  for (auto it = nodes.begin(); it != nodes.end();)
    it = it->size() == 1 ? nodes.erase(it) : std::next(it);
  const auto ref_nodes = ref.at("nodes").get<std::vector<std::string>>();
  CHECK(nodes == std::set<std::string>(ref_nodes.begin(), ref_nodes.end()));
  return counts;
}

}  // namespace

// One test per fixture, so a failure names the vehicle.
TEST_CASE("reference: ESR.dbc matches canmatrix") {
  compare_fixture("ESR");
}
TEST_CASE("reference: mazda_2017.dbc matches canmatrix") {
  compare_fixture("mazda_2017");
}
TEST_CASE("reference: tesla_can.dbc matches canmatrix") {
  compare_fixture("tesla_can");
}
TEST_CASE("reference: toyota_2017_ref_pt.dbc matches canmatrix") {
  compare_fixture("toyota_2017_ref_pt");
}
TEST_CASE("reference: vw_mqb.dbc matches canmatrix") {
  compare_fixture("vw_mqb");
}

// The figures docs/dbc.md quotes: every fixture, every message and signal canmatrix read.
TEST_CASE("reference: totals over all fixtures") {
  Counts total;
  for (const char* name : {"ESR", "mazda_2017", "tesla_can", "toyota_2017_ref_pt", "vw_mqb"}) {
    const Counts counts = compare_fixture(name);
    total.messages += counts.messages;
    total.signals += counts.signals;
    total.rejected_by_reference += counts.rejected_by_reference;
  }
  CHECK(total.messages == 453);
  CHECK(total.signals == 4618);
  CHECK(total.rejected_by_reference == 29);
}

TEST_CASE("reference: what canmatrix gets wrong is read as the DBC text says") {
  const DbcDatabase toyota = read_dbc_file(production_dbc("toyota_2017_ref_pt.dbc"));
  size_t pseudo = 0;
  for (const DbcMessage& message : toyota.messages) pseudo += message.pseudo_id ? 1 : 0;
  CHECK(toyota.messages.size() == 143);
  CHECK(pseudo == 32);
  const DbcSignal& ws =
      signal_of(toyota, "BDB1F01_14.WS_DATA");  // canmatrix: on the message before
  CHECK(ws.start_bit == 55);
  CHECK(ws.length == 16);
  const auto& sub_frame = *std::find_if(toyota.messages.begin(), toyota.messages.end(),
                                        [](const DbcMessage& m) { return m.name == "YGW1S01_0"; });
  CHECK(sub_frame.id == 0x40000682u);  // canmatrix: standard 0x682
  CHECK(sub_frame.pseudo_id);
  CHECK(!sub_frame.extended);

  const DbcDatabase mazda = read_dbc_file(production_dbc("mazda_2017.dbc"));
  const DbcSignal& left = signal_of(mazda, "BSM.LEFT_BS_STATUS");
  CHECK(left.value_descriptions ==
        std::map<int64_t, std::string>{
            {0, "No object detected"},
            {1, "Object detected in left blindspot"},
            {2, "Object detected in left blindspot with blinker - warning"}});
  CHECK(has_warning(mazda, "mazda_2017.dbc:790: missing ';' after VAL_ 1143 LEFT_BS_STATUS"));

  const DbcDatabase vw = read_dbc_file(production_dbc("vw_mqb.dbc"));
  std::set<std::string> one_letter;
  for (const DbcNode& node : vw.nodes)
    if (node.name.size() == 1) one_letter.insert(node.name);
  CHECK(one_letter == std::set<std::string>{"c", "i", "l"});
}

}  // namespace flipnet::tools::testing

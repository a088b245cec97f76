// What production files are made of besides DBC: a UTF-8 byte order mark, CR LF line ends
// (ESR.dbc), Latin-1 umlauts in comments and units (CANdb++ output), UTF-8 in others
// (vw_mqb.dbc), escaped quotes and comments that span lines.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/dbc/dbc_test_support.h"
#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_reader.h"

namespace flipnet::tools::testing {
namespace {

const char* const kBom = "\xEF\xBB\xBF";

// A file under the system temp folder, removed at the end of the test.
class TempFile {
 public:
  explicit TempFile(const std::string& bytes) {
    path_ = (std::filesystem::temp_directory_path() /
             ("flipnet_dbc_test_" + std::to_string(reinterpret_cast<uintptr_t>(this)) + ".dbc"))
                .string();
    std::ofstream out(path_, std::ios::binary);
    out << bytes;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string with_line_ends(std::string text, const std::string& end) {
  std::string out;
  for (const char c : text) out += c == '\n' ? end : std::string(1, c);
  return out;
}

const std::string kText =
    "VERSION \"1.0\"\n"
    "BU_: ECU\n"
    "BO_ 100 Msg: 8 ECU\n"
    " SG_ Sig : 0|8@1+ (1,0) [0|255] \"km/h\" ECU\n"
    "CM_ SG_ 100 Sig \"two\nlines\";\n"
    "BO_ 100 Again: 8 ECU\n";  // line 7 (the comment takes 5-6): an error to count lines by

}  // namespace

TEST_CASE("encoding: BOM, CR LF, LF and lone CR give the same lines") {
  for (const std::string end : {"\n", "\r\n", "\r"}) {
    for (const bool bom : {false, true}) {
      INFO("line end " << (end == "\n" ? "LF" : end == "\r\n" ? "CRLF" : "CR") << ", BOM " << bom);
      const std::string text = (bom ? kBom : "") + with_line_ends(kText, end);
      CHECK(parse_error(text) ==
            "test.dbc:7: message id 100 is already used by 'Msg' at line 3 (near '100')");
      const std::string good = text.substr(0, text.rfind("BO_"));
      const DbcDatabase db = parse(good);
      CHECK(db.version == "1.0");
      REQUIRE(db.messages.size() == 1);
      CHECK(db.messages[0].signals[0].unit == "km/h");
      CHECK(db.messages[0].signals[0].comment == "two\nlines");  // LF whatever the file used
    }
  }
}

TEST_CASE("encoding: a BOM is only skipped at the very start") {
  // (U+FEFF is valid UTF-8, so the near text shows it as it is: invisible.)
  CHECK(parse_error("BU_: ECU\n" + std::string(kBom) + "BO_ 1 M: 8 ECU\n") ==
        "test.dbc:2: unexpected character outside a string (near '" + std::string(kBom) +
            "BO_ 1 M: 8 ECU\\x0a')");
}

TEST_CASE("encoding: Latin-1 text becomes UTF-8, UTF-8 stays as it is") {
  const DbcDatabase db = parse(
      "BO_ 100 Msg: 8 ECU\n"
      " SG_ Temp : 0|8@1+ (1,-40) [-40|215] \"\xB0"
      "C\" ECU\n"  // Latin-1 degree sign
      " SG_ Level : 8|8@1+ (1,0) [0|100] \"%\" ECU\n"
      "CM_ SG_ 100 Temp \"K\xFChlmitteltemperatur\";\n"  // Latin-1 u-umlaut
      "CM_ SG_ 100 Level \"Tankf\xC3\xBCllstand\";\n"    // UTF-8 u-umlaut
      "VAL_ 100 Level 0 \"leer \xE4\" 100 \"voll\" ;\n");
  CHECK(signal_of(db, "Msg.Temp").unit ==
        "\xC2\xB0"
        "C");
  CHECK(signal_of(db, "Msg.Temp").comment == "K\xC3\xBChlmitteltemperatur");
  CHECK(signal_of(db, "Msg.Level").comment == "Tankf\xC3\xBCllstand");
  CHECK(signal_of(db, "Msg.Level").value_descriptions.at(0) == "leer \xC3\xA4");
}

TEST_CASE("encoding: the production file with UTF-8 comments reads them as written") {
  const DbcDatabase db = read_dbc_file(production_dbc("vw_mqb.dbc"));
  CHECK(signal_of(db, "Kombi_03.KBI_Tankfuellstand_Prozent").comment ==
        "Tankf\xC3\xBCllstand in %");
  CHECK(signal_of(db, "Kombi_03.KBI_Reifenumfang_Sekundaer").comment ==
        "Fahrzeuge mit unterschiedlichen Reifenumf\xC3\xA4ngen Vorderachse / Hinterachse:\n\n"
        "Prim\xC3\xA4rachse: KBI_Reifenumfang\nSekund\xC3\xA4rachse: KBI_Reifenumfang_Sekundaer\n");
}

TEST_CASE("encoding: escapes, // comments and a read through a file with BOM and CR LF") {
  const std::string text =
      std::string(kBom) + with_line_ends(
                              "// written by hand\n"
                              "BO_ 100 Msg: 8 ECU // the only message\n"
                              " SG_ Sig : 0|8@1+ (1,0) [0|255] \"\" ECU\n"
                              "CM_ SG_ 100 Sig \"say \\\"hi\\\" in C:\\\\dir // not a comment\";\n",
                              "\r\n");
  const TempFile file(text);
  const DbcDatabase db = read_dbc_file(file.path());
  CHECK(db.file == file.path());
  CHECK(signal_of(db, "Msg.Sig").comment == "say \"hi\" in C:\\dir // not a comment");
  CHECK(db.warnings.empty());
}

TEST_CASE("encoding: an unreadable file is an error naming it") {
  const std::string missing = production_dbc("no_such_file.dbc");
  try {
    read_dbc_file(missing);
    FAIL("no error");
  } catch (const ToolError& e) {
    CHECK(std::string(e.what()).find(missing) != std::string::npos);
  }
}

}  // namespace flipnet::tools::testing

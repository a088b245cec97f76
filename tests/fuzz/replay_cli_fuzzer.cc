// Fuzz target: flipnet-replay's run from memory, through its library (tools/replay/
// replay_stream.h) as main.cc calls it. The input is a blob (as long as its header's blob_bytes
// says, or the whole input), one byte of flags, then the observation CSV:
//   bit 0 --header, bit 1 --no-header (both: refused as the command line refuses them),
//   bit 2 --index-column, bit 3 --skip-self-test.
// The seeds are the shipped blobs, "@" (no flags) and their observations. A run must end in a
// ToolError with a message or write one line per step and per reset marker.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>

#include "ports/linux/loaded_policy.h"
#include "runtime/blob_format.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/tool_input.h"
#include "tools/replay/replay_stream.h"

namespace {

// The action file, counted instead of kept: its lines and whether the last one ended.
class LineCounter : public std::streambuf {
 public:
  size_t lines = 0;
  char last = '\n';

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    last = traits_type::to_char_type(c);
    lines += last == '\n';
    return c;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  size_t blob_size = size;
  constexpr size_t kSizeField = offsetof(flipnet::blob::Header, blob_bytes);
  if (size >= sizeof(flipnet::blob::Header)) {
    uint32_t declared = 0;
    std::memcpy(&declared, data + kSizeField, sizeof declared);
    if (declared < size) blob_size = declared;
  }
  const uint8_t flags = blob_size < size ? data[blob_size] : 0;
  const size_t csv_start = blob_size < size ? blob_size + 1 : size;
  if ((flags & 3) == 3) return 0;  // --header with --no-header: a usage error before any work

  flipnet::testing::AlignedInput blob(data, blob_size);
  flipnet::linux_port::LoadedPolicy loaded;
  char error[512];
  const bool self_test = (flags & 8) == 0;
  if (!loaded.open({blob.data(), blob.size()}, self_test, error, sizeof error)) {
    FLIPNET_FUZZ_REQUIRE(error[0] != '\0');
    return 0;
  }
  using Header = flipnet::tools::ObservationCsvOptions::Header;
  flipnet::tools::ObservationCsvOptions csv;
  csv.header = (flags & 1) ? Header::kPresent : (flags & 2) ? Header::kAbsent : Header::kDetect;
  csv.index_column = (flags & 4) != 0;
  std::istringstream input(
      std::string(reinterpret_cast<const char*>(data) + csv_start, size - csv_start));
  LineCounter counter;
  std::ostream output(&counter);
  flipnet::testing::expect_tool_error_or_success([&] {
    const flipnet::tools::ReplayResult result = flipnet::tools::replay_observations(
        loaded, input, "fuzz.csv", csv, output, "fuzz-actions.csv");
    FLIPNET_FUZZ_REQUIRE(counter.last == '\n');
    FLIPNET_FUZZ_REQUIRE(counter.lines == result.step_times.count() + result.resets);
  });
  return 0;
}

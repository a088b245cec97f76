// --noise and the number flags: every accepted spelling, and a message naming the flag and the
// value for everything else.
#include <catch2/catch.hpp>

#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"
#include "tools/sim/observation_noise.h"

namespace sim = flipnet::tools::sim;
namespace tools = flipnet::tools;
using Catch::Matchers::Contains;

TEST_CASE("noise specs parse and print back", "[noise]") {
  CHECK(sim::parse_noise_spec("none").kind == sim::NoiseKind::kNone);
  const sim::NoiseSpec u = sim::parse_noise_spec("uniform:0.1");
  CHECK(u.kind == sim::NoiseKind::kUniform);
  CHECK(u.amplitude == 0.1);
  const sim::NoiseSpec g = sim::parse_noise_spec("gaussian:2.5e-2");
  CHECK(g.kind == sim::NoiseKind::kGaussian);
  CHECK(g.amplitude == 0.025);
  CHECK(sim::parse_noise_spec("uniform:0").amplitude == 0.0);
  CHECK(sim::noise_spec_text(u) == "uniform:0.1");
  CHECK(sim::noise_spec_text(g) == "gaussian:0.025");
  CHECK(sim::noise_spec_text({}) == "none");
}

TEST_CASE("bad noise specs name the flag and the value", "[noise]") {
  CHECK_THROWS_WITH(sim::parse_noise_spec("pink:0.1"),
                    Contains("--noise: unknown noise 'pink:0.1'") && Contains("uniform:A"));
  CHECK_THROWS_WITH(sim::parse_noise_spec("uniform"), Contains("'uniform' needs an amplitude"));
  CHECK_THROWS_WITH(sim::parse_noise_spec("uniform:"), Contains("'uniform:'"));
  CHECK_THROWS_WITH(sim::parse_noise_spec("uniform:-0.1"), Contains("is negative"));
  CHECK_THROWS_WITH(sim::parse_noise_spec("gaussian:nan"), Contains("not a finite number"));
  CHECK_THROWS_WITH(sim::parse_noise_spec("gaussian:inf"), Contains("not a finite number"));
  CHECK_THROWS_WITH(sim::parse_noise_spec("gaussian:1e999"), Contains("not a finite number"));
  CHECK_THROWS_WITH(sim::parse_noise_spec("uniform:0.1x"), Contains("'uniform:0.1x'"));
  CHECK_THROWS_WITH(sim::parse_noise_spec(""), Contains("--noise"));
  CHECK_THROWS_WITH(sim::parse_noise_spec("Uniform:0.1"), Contains("unknown noise"));
}

TEST_CASE("number flags name the flag and the text", "[noise]") {
  CHECK(tools::parse_number_list("0,0.02,1e-1", "--sweep") == std::vector<double>{0, 0.02, 0.1});
  CHECK_THROWS_WITH(tools::parse_number_list("0.1,,0.2", "--sweep"), Contains("--sweep: empty"));
  // A lone number is the whole text; in a list, white space after a comma is allowed.
  CHECK_THROWS_WITH(tools::parse_number(" 0.2", "--sweep"), Contains("' 0.2'"));
  CHECK(tools::parse_number_list("0.1, 0.2", "--sweep") == std::vector<double>{0.1, 0.2});
  CHECK(tools::parse_count("200", "--steps", 2, 1000) == 200);
  CHECK_THROWS_WITH(tools::parse_count("1", "--steps", 2, 1000), Contains("--steps: 1 is out of"));
  CHECK_THROWS_WITH(tools::parse_count("-3", "--runs", 1, 10), Contains("--runs: not a whole"));
  CHECK_THROWS_WITH(tools::parse_count("99999999999999999999999", "--seed", 0, UINT64_MAX),
                    Contains("out of range"));
  CHECK(tools::shortest_text(0.1) == "0.1");
  CHECK(tools::shortest_text(1.0 / 3.0) == "0.3333333333333333");
}

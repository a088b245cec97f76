#include "torch_fixtures.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ports/linux/loaded_policy.h"
#include "tools/common/aligned_bytes.h"
#include "tools/export/reference_policy.h"

namespace flipnet::tools::testing {
namespace {

const nlohmann::json& expected_json() {
  static const nlohmann::json parsed = [] {
    std::ifstream in(torch_fixture("expected.json"));
    return nlohmann::json::parse(in);
  }();
  return parsed;
}

}  // namespace

std::string torch_fixture(const std::string& name) {
  return std::string(FLIPNET_SOURCE_DIR) + "/tests/export/fixtures/torch/" + name;
}

ExportResult export_torch_fixture(const std::string& name, ExportOptions options) {
  options.input = torch_fixture(name);
  return export_blob(options);
}

void check_actions_match_pytorch(const ExportResult& r, const std::string& expected_name) {
  INFO(expected_name);
  const nlohmann::json& expected = expected_json().at(expected_name);
  AlignedBytes bytes(r.blob);
  flipnet::linux_port::LoadedPolicy opened;
  REQUIRE(opened.open(bytes.span()));
  Policy& policy = opened.policy();
  REQUIRE(r.spec.obs_len == 1);  // each observation stands alone
  const auto& observations = expected.at("observations");
  const auto& actions = expected.at("actions");
  REQUIRE(observations.size() == actions.size());
  for (size_t row = 0; row < observations.size(); ++row) {
    const std::vector<double> obs = observations[row].get<std::vector<double>>();
    const std::vector<double> want = actions[row].get<std::vector<double>>();
    REQUIRE(obs.size() == r.spec.obs_dim);
    REQUIRE(want.size() == r.spec.action_dim);
    const std::vector<double> reference = ReferencePolicy(r.spec).step(obs);
    std::vector<float> in(obs.begin(), obs.end()), out(want.size());
    REQUIRE(policy.step({in.data(), in.size()}, {out.data(), out.size()}).ok());
    for (size_t i = 0; i < want.size(); ++i) {
      INFO("observation " << row << " action " << i);
      CHECK(std::fabs(reference[i] - want[i]) <= 1e-9 * std::fmax(1.0, std::fabs(want[i])));
      CHECK(std::fabs(out[i] - want[i]) <= 1e-4 * std::fmax(1.0, std::fabs(want[i])));
    }
  }
}

}  // namespace flipnet::tools::testing

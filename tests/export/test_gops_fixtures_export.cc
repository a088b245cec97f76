// The real GOPS runs in tests/fixtures/third_party/gops export to blobs whose reference action is
// the GOPS DetermPolicy formula computed here from the raw tensors.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <cmath>

#include "tools/export/exporter.h"
#include "tools/export/reference_policy.h"

namespace flipnet::tools {
namespace {

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

// action = (high - low)/2 * tanh(pi(obs)) + (high + low)/2, pi = relu MLP, linear output.
std::vector<double> gops_determ_policy(const TensorMap& t, std::vector<double> x) {
  for (int j = 0; j < 3; ++j) {
    const Tensor& w = t.at("policy.pi." + std::to_string(2 * j) + ".weight");
    const Tensor& b = t.at("policy.pi." + std::to_string(2 * j) + ".bias");
    std::vector<double> y(static_cast<size_t>(w.shape[0]));
    for (int64_t r = 0; r < w.shape[0]; ++r) {
      double s = b.values[r];
      for (int64_t c = 0; c < w.shape[1]; ++c) s += w.values[r * w.shape[1] + c] * x[c];
      y[r] = j < 2 ? std::fmax(s, 0.0) : s;
    }
    x = y;
  }
  const auto& hi = t.at("policy.act_high_lim").values;
  const auto& lo = t.at("policy.act_low_lim").values;
  for (size_t i = 0; i < x.size(); ++i)
    x[i] = (hi[i] - lo[i]) / 2 * std::tanh(x[i]) + (hi[i] + lo[i]) / 2;
  return x;
}

TEST_CASE("GOPS DDPG pendulum and INFADP vehicle runs export and match DetermPolicy") {
  for (const char* run : {"ddpg_gym_pendulum", "infadp_veh3dofconti"}) {
    const std::string dir = std::string(FLIPNET_THIRD_PARTY_FIXTURES) + "/gops/" + run;
    REQUIRE(exists(dir));
    INFO(run);
    ExportOptions o;
    o.input = dir;
    const ExportResult r = export_blob(o);
    CHECK(r.warnings.empty());
    CHECK(r.spec.source.prefix == "policy.");
    CHECK(r.spec.source.format == "gops-run");
    CHECK(r.spec.output_map == blob::OutputMap::kLimits);
    CHECK(r.spec.policy[0].activation == blob::Activation::kRelu);
    CHECK(r.spec.policy[2].activation == blob::Activation::kIdentity);
    const CheckpointSource src = read_checkpoint(dir);
    std::vector<double> obs(r.spec.obs_dim);
    for (size_t i = 0; i < obs.size(); ++i) obs[i] = 0.1 * static_cast<double>(i) - 0.4;
    std::vector<double> x = obs;
    for (size_t i = 0; i < x.size(); ++i)
      x[i] *= r.spec.input_scale.empty() ? 1.0 : r.spec.input_scale[i];
    const std::vector<double> expected = gops_determ_policy(src.tensors, x);
    const std::vector<double> got = ReferencePolicy(r.spec).step(obs);
    REQUIRE(got.size() == expected.size());
    for (size_t i = 0; i < got.size(); ++i) CHECK(got[i] == Approx(expected[i]).epsilon(1e-12));
  }
}

}  // namespace
}  // namespace flipnet::tools

// Times a TorchScript FlipNet as a LibTorch user runs it: batch 1, one thread, inference mode,
// the same (1, obs_len, obs_dim) window every call. Warms up, times each forward call on its own
// and prints the action and the per-call quantiles as one JSON object (the keys flipnet-latency
// writes).
//   libtorch_step MODULE.pt WINDOW.txt --obs-len L --obs-dim D [--steps N] [--warmup N]
// WINDOW.txt holds obs_len * obs_dim numbers, row-major, in the network's row order.
#include <ATen/Parallel.h>
#include <torch/script.h>
#include <torch/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct Options {
  std::string module, window;
  long obs_len = 0, obs_dim = 0, steps = 10000, warmup = 1000;
};

bool parse(int argc, char** argv, Options* o) {
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    long* target = a == "--obs-len"   ? &o->obs_len
                   : a == "--obs-dim" ? &o->obs_dim
                   : a == "--steps"   ? &o->steps
                   : a == "--warmup"  ? &o->warmup
                                      : nullptr;
    if (target != nullptr && i + 1 < argc) {
      *target = std::strtol(argv[++i], nullptr, 10);
    } else if (target == nullptr && a.rfind("--", 0) != 0) {
      positional.push_back(a);
    } else {
      return false;
    }
  }
  if (positional.size() != 2 || o->obs_len <= 0 || o->obs_dim <= 0 || o->steps <= 0 ||
      o->warmup < 0)
    return false;
  o->module = positional[0];
  o->window = positional[1];
  return true;
}

// Nearest rank: the smallest sample with at least q of all samples at or below it.
double quantile_us(const std::vector<double>& sorted_ns, double q) {
  const auto n = static_cast<double>(sorted_ns.size());
  const auto rank = static_cast<size_t>(std::max(1.0, std::ceil(q * n - 1e-9)));
  return sorted_ns[std::min(rank, sorted_ns.size()) - 1] * 1e-3;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o)) {
    std::fprintf(stderr,
                 "usage: libtorch_step MODULE.pt WINDOW.txt --obs-len L --obs-dim D "
                 "[--steps N] [--warmup N]\n");
    return 2;
  }
  std::vector<float> values;
  std::ifstream in(o.window);
  for (float v; in >> v;) values.push_back(v);
  if (static_cast<long>(values.size()) != o.obs_len * o.obs_dim) {
    std::fprintf(stderr, "libtorch_step: %s holds %zu numbers, expected %ld\n", o.window.c_str(),
                 values.size(), o.obs_len * o.obs_dim);
    return 1;
  }
  at::set_num_threads(1);
  at::set_num_interop_threads(1);
  c10::InferenceMode inference;
  torch::jit::script::Module module = torch::jit::load(o.module);
  module.eval();
  const torch::Tensor window =
      torch::from_blob(values.data(), {1, o.obs_len, o.obs_dim}, torch::kFloat32).clone();
  std::vector<torch::jit::IValue> inputs{window};

  torch::Tensor action;
  for (long i = 0; i < o.warmup; ++i) action = module.forward(inputs).toTensor();
  std::vector<double> ns(static_cast<size_t>(o.steps));
  double total = 0.0;
  for (double& t : ns) {
    const auto start = std::chrono::steady_clock::now();
    action = module.forward(inputs).toTensor();
    const auto stop = std::chrono::steady_clock::now();
    t = static_cast<double>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count());
    total += t;
  }
  std::sort(ns.begin(), ns.end());

  action = action.contiguous().to(torch::kFloat64);
  std::printf("{\"action\": [");
  for (long i = 0; i < action.numel(); ++i)
    std::printf("%s%.9g", i == 0 ? "" : ", ", action.data_ptr<double>()[i]);
  std::printf("], \"steps\": %ld, \"p50_us\": %.4f, \"p99_us\": %.4f, \"p999_us\": %.4f, ", o.steps,
              quantile_us(ns, 0.5), quantile_us(ns, 0.99), quantile_us(ns, 0.999));
  std::printf("\"max_us\": %.4f, \"mean_us\": %.4f, \"torch_version\": \"%s\"}\n", ns.back() * 1e-3,
              total / static_cast<double>(ns.size()) * 1e-3, TORCH_VERSION);
  return 0;
}

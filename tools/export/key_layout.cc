#include "tools/export/key_layout.h"

#include <algorithm>
#include <cctype>

#include "tools/common/tool_error.h"
#include "tools/export/dense_chain.h"

namespace flipnet::tools {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool has_key(const TensorMap& t, const std::string& key) {
  return t.find(key) != t.end();
}

// Distinct key prefixes holding an nn.Linear chain. A GOPS container has one per network
// (policy, its target, two critics and theirs, with pi./mlp./K.K. inside: about 20); the
// candidates are compared in pairs, so their number is bounded.
constexpr size_t kMaxChainPrefixes = 64;

// Keys used by all candidate layouts together, per tensor. A key belongs to at most 3 in every
// supported layout (a GOPS LipsNet's pi.mlp.{2j} is also a plain MLP's); nested numbered
// prefixes ("0.0.0.weight") could put one key in every candidate. The slack keeps a state dict of
// a few tensors far from the bound.
constexpr size_t kMaxCandidateUsesPerTensor = 4;
constexpr size_t kCandidateUsesSlack = 64;

// Every P (empty or ending in '.') such that P + "<digits>." + weight exists, in one pass over
// the keys: each key is asked once per '.'-separated segment.
std::set<std::string> chain_prefixes(const TensorMap& t) {
  std::set<std::string> out;
  for (const auto& entry : t) {
    const std::string& key = entry.first;
    size_t start = 0;
    while (start < key.size()) {
      if (is_dense_chain_weight(key, start) && out.insert(key.substr(0, start)).second &&
          out.size() > kMaxChainPrefixes) {
        throw ToolError("the checkpoint has more than " + std::to_string(kMaxChainPrefixes) +
                        " key prefixes holding nn.Linear layers; the limit is " +
                        std::to_string(kMaxChainPrefixes));
      }
      const size_t dot = key.find('.', start);
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
  }
  return out;
}

// Counts the keys the candidates take, refusing more than kMaxCandidateUsesPerTensor per tensor
// before they are copied.
class CandidateBudget {
 public:
  explicit CandidateBudget(size_t tensors)
      : limit_(kMaxCandidateUsesPerTensor * tensors + kCandidateUsesSlack) {}
  void take(size_t keys) {
    used_ += keys;
    if (used_ > limit_)
      throw ToolError("the candidate policy layouts use " + std::to_string(used_) +
                      " keys in all, more than " + std::to_string(kMaxCandidateUsesPerTensor) +
                      " per tensor (nested numbered prefixes?); the limit is " +
                      std::to_string(limit_));
  }

 private:
  size_t limit_;
  size_t used_ = 0;
};

void add_keys_with_prefix(const TensorMap& t, const std::string& prefix, std::set<std::string>* out,
                          CandidateBudget* budget) {
  for (auto it = t.lower_bound(prefix);
       it != t.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it) {
    budget->take(1);
    out->insert(it->first);
  }
}

void add_chain(const TensorMap& t, const std::string& prefix, KeyLayout* layout,
               CandidateBudget* budget) {
  const std::vector<std::string> keys = dense_chain_keys(t, prefix);
  budget->take(keys.size());
  for (const std::string& key : keys) {
    layout->keys.insert(key);
    if (ends_with(key, ".weight_orig") || ends_with(key, ".parametrizations.weight.original"))
      layout->spectral_norm = true;
  }
}

void add_limits(const TensorMap& t, const std::string& prefix, KeyLayout* layout) {
  for (const char* name : {"act_high_lim", "act_low_lim"}) {
    if (has_key(t, prefix + name)) layout->keys.insert(prefix + name);
  }
}

// GOPS trains several networks in one ApproxContainer; only the policy is exported by default.
bool is_skipped_root(const std::string& prefix) {
  const std::string root = prefix.substr(0, prefix.find('.'));
  if (root.empty() || prefix.find('.') == std::string::npos) return false;
  return is_training_network_name(root);
}

std::vector<KeyLayout> raw_candidates(const TensorMap& t) {
  std::vector<KeyLayout> out;
  const std::set<std::string> chains = chain_prefixes(t);
  CandidateBudget budget(t.size());
  for (const std::string& p : chains) {
    KeyLayout mlp{LayoutKind::kMlp, p, {}, false, ""};
    add_chain(t, p, &mlp, &budget);
    out.push_back(mlp);
    if (ends_with(p, "pi.")) {
      KeyLayout gops{LayoutKind::kGopsMlp, p.substr(0, p.size() - 3), {}, false, ""};
      add_chain(t, p, &gops, &budget);
      add_limits(t, gops.prefix, &gops);
      out.push_back(gops);
    }
    if (ends_with(p, "mean.")) {  // a Gaussian head: mean chain + log-std chain or parameter
      const std::string q = p.substr(0, p.size() - 5);
      const bool separated = chains.count(q + "log_std.") != 0;
      if (separated || has_key(t, q + "log_std")) {
        KeyLayout gauss{
            LayoutKind::kStochastic, q, {}, false, separated ? "mlp_separated" : "parameter"};
        add_chain(t, p, &gauss, &budget);
        if (separated) add_chain(t, q + "log_std.", &gauss, &budget);
        if (!separated) gauss.keys.insert(q + "log_std");
        add_limits(t, q, &gauss);
        out.push_back(gauss);
      }
    }
    if (ends_with(p, "policy.")) {  // GOPS StochaPolicy mlp_shared: its limits tell it
      const std::string q = p.substr(0, p.size() - 7);
      if (has_key(t, q + "act_high_lim") || has_key(t, q + "act_low_lim")) {
        KeyLayout gauss{LayoutKind::kStochastic, q, {}, false, "mlp_shared"};
        add_chain(t, p, &gauss, &budget);
        add_limits(t, q, &gauss);
        out.push_back(gauss);
      }
    }
    if (ends_with(p, "mlp.")) {
      const std::string q = p.substr(0, p.size() - 4);
      if (has_key(t, q + "filter_kernel")) {
        KeyLayout flip{LayoutKind::kFlipNet, q, {q + "filter_kernel"}, false, ""};
        add_chain(t, p, &flip, &budget);
        add_keys_with_prefix(t, q + "norm_layer.", &flip.keys, &budget);
        out.push_back(flip);
      }
      if (ends_with(q, "pi.") && (has_key(t, q + "K.K") || chains.count(q + "K.K.") != 0)) {
        KeyLayout lips{LayoutKind::kGopsLipsNet, q.substr(0, q.size() - 3), {}, false, ""};
        add_chain(t, p, &lips, &budget);
        if (has_key(t, q + "K.K")) lips.keys.insert(q + "K.K");
        add_chain(t, q + "K.K.", &lips, &budget);
        add_limits(t, lips.prefix, &lips);
        out.push_back(lips);
      }
    }
    if (ends_with(p, "f_net.")) {
      const std::string q = p.substr(0, p.size() - 6);
      if (has_key(t, q + "k_net.k") || chains.count(q + "k_net.k.") != 0) {
        KeyLayout lips{LayoutKind::kLipsNet, q, {}, false, ""};
        add_chain(t, p, &lips, &budget);
        if (has_key(t, q + "k_net.k")) lips.keys.insert(q + "k_net.k");
        add_chain(t, q + "k_net.k.", &lips, &budget);
        out.push_back(lips);
      }
    }
  }
  return out;
}

// A is dropped when its keys are all used by a bigger layout B (or an equal one with a shorter
// prefix: GOPS 'policy.' + pi.{2j} over plain 'policy.pi.' + {2j}).
bool is_dominated(const KeyLayout& a, const KeyLayout& b) {
  if (&a == &b || !std::includes(b.keys.begin(), b.keys.end(), a.keys.begin(), a.keys.end()))
    return false;
  return b.keys.size() > a.keys.size() || b.prefix.size() < a.prefix.size();
}

std::string list_layouts(const std::vector<KeyLayout>& layouts) {
  std::string out;
  for (const auto& l : layouts) out += "\n  " + describe_layout(l);
  return out;
}

}  // namespace

bool is_training_network_name(const std::string& root) {
  if (root.empty()) return false;
  if (root == "policy_target" || root == "log_alpha" || root == "value" || root == "v" ||
      ends_with(root, "_target") || root.compare(0, 6, "critic") == 0)
    return true;
  if (root[0] == 'q' && std::all_of(root.begin() + 1, root.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      }))
    return true;
  return root.compare(0, 5, "value") == 0;
}

const char* layout_kind_name(LayoutKind kind) {
  switch (kind) {
    case LayoutKind::kFlipNet:
      return "FlipNet (filter_kernel, mlp.{2j})";
    case LayoutKind::kLipsNet:
      return "LipsNet (f_net.{2j}, k_net.k)";
    case LayoutKind::kGopsLipsNet:
      return "GOPS LipsNet (pi.mlp.{2j}, pi.K.K)";
    case LayoutKind::kGopsMlp:
      return "GOPS DetermPolicy MLP (pi.{2j})";
    case LayoutKind::kStochastic:
      return "Gaussian policy (GOPS StochaPolicy: mean, log_std)";
    case LayoutKind::kMlp:
      return "MLP ({2j})";
  }
  return "?";
}

ArchFlag layout_arch(const KeyLayout& l) {
  switch (l.kind) {
    case LayoutKind::kFlipNet:
      return ArchFlag::kFlipNet;
    case LayoutKind::kLipsNet:
    case LayoutKind::kGopsLipsNet:
      return ArchFlag::kLipsNet;
    case LayoutKind::kGopsMlp:
    case LayoutKind::kStochastic:
    case LayoutKind::kMlp:
      return l.spectral_norm ? ArchFlag::kMlpSn : ArchFlag::kMlp;
  }
  return ArchFlag::kMlp;
}

std::string describe_layout(const KeyLayout& l) {
  return std::string(layout_kind_name(l.kind)) + (l.head.empty() ? "" : " " + l.head) +
         (l.spectral_norm ? ", spectrally normalized" : "") + " at prefix '" + l.prefix + "'";
}

std::vector<KeyLayout> find_key_layouts(const TensorMap& tensors,
                                        const std::optional<std::string>& prefix) {
  std::vector<KeyLayout> all = raw_candidates(tensors);
  std::vector<KeyLayout> kept;
  for (const auto& a : all) {
    if (prefix ? a.prefix != *prefix : is_skipped_root(a.prefix)) continue;
    kept.push_back(a);
  }
  std::vector<KeyLayout> out;
  for (const auto& a : kept) {
    if (std::none_of(kept.begin(), kept.end(),
                     [&](const KeyLayout& b) { return is_dominated(a, b); }))
      out.push_back(a);
  }
  return out;
}

KeyLayout select_key_layout(const TensorMap& tensors, const std::optional<ArchFlag>& arch,
                            const std::optional<std::string>& prefix) {
  const std::vector<KeyLayout> found = find_key_layouts(tensors, prefix);
  if (found.empty()) {
    std::string keys;
    size_t n = 0;
    for (auto it = tensors.begin(); it != tensors.end() && n < 8; ++it, ++n)
      keys += " " + it->first;
    throw ToolError(std::string("no known policy layout in the checkpoint") +
                    (prefix ? " at --prefix '" + *prefix + "'" : "") +
                    " (expected FlipNet filter_kernel+mlp.{2j}, LipsNet f_net/k_net or "
                    "pi.mlp/pi.K, or MLP {2j}.weight / pi.{2j}.weight); first keys:" +
                    (keys.empty() ? std::string(" none") : keys));
  }
  std::vector<KeyLayout> matching;
  for (const auto& l : found) {
    if (!arch || layout_arch(l) == *arch) matching.push_back(l);
  }
  if (matching.empty())
    throw ToolError(std::string("--arch ") + arch_flag_name(*arch) +
                    " does not match the checkpoint, which holds:" + list_layouts(found));
  if (matching.size() > 1)
    throw ToolError("the checkpoint holds several policy candidates; choose one with --prefix" +
                    std::string(arch ? "" : " or --arch") + ":" + list_layouts(matching));
  return matching.front();
}

}  // namespace flipnet::tools

#include "runtime/control/safe_action.h"

namespace flipnet::control {

void fill_safe_action(const SafeAction& safe, Span<const float> last_policy_action,
                      Span<float> out) {
  for (size_t i = 0; i < out.size; ++i) {
    float value = 0.0f;
    if (safe.kind == SafeActionKind::kFixed && i < safe.count) {
      value = safe.values[i];
    } else if (safe.kind == SafeActionKind::kHold && i < last_policy_action.size) {
      value = last_policy_action[i];
    }
    out[i] = value;
  }
}

}  // namespace flipnet::control

// Brings up one runtime component (SpectralWindow, TemporalWindow, LipschitzHead) on its own,
// over an arena sized by the same measuring pass Policy uses.
#pragma once

#include <memory>

#include "runtime/arena.h"
#include "runtime/model.h"
#include "tools/common/aligned_bytes.h"

namespace flipnet::microbench {

template <typename Component>
bool init_in_own_arena(Component& component, const Model& model,
                       std::unique_ptr<tools::AlignedBytes>& memory) {
  Arena measure = Arena::measuring();
  if (!component.init(model, measure).ok() || measure.overflowed()) return false;
  memory = std::make_unique<tools::AlignedBytes>(measure.used());
  Arena arena(memory->mutable_span());
  return component.init(model, arena).ok() && !arena.overflowed();
}

}  // namespace flipnet::microbench

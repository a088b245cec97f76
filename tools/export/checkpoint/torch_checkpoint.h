// torch.save (PyTorch >= 1.6) zip checkpoints: data.pkl's state dict plus the data/<key> storage
// records, turned into dense tensors (docs/checkpoint-formats.md sections 2-4).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tools/export/checkpoint/module_tree.h"
#include "tools/export/checkpoint/tensor.h"

namespace flipnet::tools {

// What to take from a torch.save file that holds more than one state dict.
struct StateDictChoice {
  std::string key;  // --key: a path into a wrapper dict ("model", "actor/state_dict"); "" = detect
  // Does the exporter's detection find a policy in these keys (the tensors hold names and
  // shapes, no values)? Picks among a wrapper's state dicts when `key` is empty; null = any.
  std::function<bool(const std::string& path, const TensorMap& names_and_shapes)> recognised;
};

struct TorchCheckpoint {
  TensorMap tensors;
  ModuleTree modules;  // whole-module pickles only
  std::string entry;   // the key path taken inside a wrapper dict; "" for the top level
  std::string note;    // what was taken, for the user; "" for a plain state dict
};

// Reads the zip in `bytes`; `display_name` starts every message. The state dict is the top level
// (a dict of tensors / Parameters, or torch.save(model) of a whole module, state_dict() keys),
// or one inside a wrapper dict (state_dict_entry.h): `choice.key`, else the one `recognised`
// accepts. Refuses, with a message saying what to do instead: TorchScript archives, byteorder
// 'big', unknown .format_version, GLOBALs outside the whitelist, negative strides, views outside
// their storage, storages whose record size is not numel x element size, a wrapper with no
// state dict or several recognised ones (listing them), and a --key that names none.
TorchCheckpoint read_torch_checkpoint(const std::vector<uint8_t>& bytes,
                                      const std::string& display_name,
                                      const StateDictChoice& choice = {});

// read_torch_checkpoint's tensors, any state dict accepted.
TensorMap read_torch_zip(const std::vector<uint8_t>& bytes, const std::string& display_name);

}  // namespace flipnet::tools

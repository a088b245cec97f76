// torch.save(model) and torch.save({'model': state_dict, 'optimizer': ..., 'epoch': ...}) are read
// as users save them: a whole module's tensors under its state_dict() keys with its classes
// beside them (nothing imported or called), and the one state dict inside a wrapper dict, by
// --key or by the caller's recognition, saying which was taken.
#include <catch2/catch.hpp>

#include "tests/checkpoint/test_support.h"
#include "tools/common/file_bytes.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_reader.h"
#include "tools/export/checkpoint/torch_checkpoint.h"

namespace flipnet::tools {
namespace {

using Catch::Contains;

TEST_CASE("whole module: nn.Sequential reads as its state_dict(), with its classes") {
  // whole_module.pt is torch.save(mlp) of the model whose state dict is mlp_state_dict.pt.
  const CheckpointSource source = read_checkpoint(testing::fixture("whole_module.pt"));
  testing::check_matches_expected("mlp_state_dict.pt", source.tensors);
  CHECK(source.entry == "whole module (torch.nn.modules.container Sequential)");
  REQUIRE(source.notes.size() == 1);
  CHECK_THAT(source.notes[0], Contains("read the whole module (torch.nn.modules.container "
                                       "Sequential)"));
  const ModuleTree& m = source.modules;
  REQUIRE(m.size() == 4);
  CHECK(m.at("").children == std::vector<std::string>{"0", "1", "2"});
  CHECK(m.at("0").class_name == "torch.nn.modules.linear Linear");
  CHECK(m.at("0").numbers.at("in_features") == 3);
  CHECK(m.at("0").numbers.at("out_features") == 4);
  CHECK(m.at("1").class_name == "torch.nn.modules.activation ReLU");
  CHECK(m.at("1").numbers.at("inplace") == 0);
  CHECK(m.at("2").class_name == "torch.nn.modules.linear Linear");
}

TEST_CASE("whole module: a user class (__main__ PolicyNet) stays a name") {
  const CheckpointSource source = read_checkpoint(testing::fixture("whole_module_user_class.pt"));
  REQUIRE(source.tensors.size() == 2);
  CHECK(source.tensors.at("fc.weight").shape == std::vector<int64_t>{1, 2});
  CHECK(source.tensors.at("fc.bias").shape == std::vector<int64_t>{1});
  CHECK(source.modules.at("").class_name == "__main__ PolicyNet");
  CHECK(source.modules.at("fc").class_name == "torch.nn.modules.linear Linear");
}

TEST_CASE("wrapped: {'model': state_dict, 'epoch': 3} reads 'model' and says so") {
  const CheckpointSource source =
      read_checkpoint(testing::fixture("nested_training_checkpoint.pt"));
  testing::check_matches_expected("mlp_state_dict.pt", source.tensors);
  CHECK(source.entry == "key 'model'");
  REQUIRE(source.notes.size() == 1);
  CHECK_THAT(source.notes[0],
             Contains("took the state dict under key 'model'") && Contains("'epoch' (int)"));
  StateDictChoice by_key;
  by_key.key = "model";
  CHECK(read_checkpoint(testing::fixture("nested_training_checkpoint.pt"), "", by_key).entry ==
        "key 'model'");
  by_key.key = "epoch";
  CHECK_THROWS_WITH(read_checkpoint(testing::fixture("nested_training_checkpoint.pt"), "", by_key),
                    Contains("--key epoch names no state dict or module") &&
                        Contains("the file holds 'model' (state dict, 4 tensors), 'epoch' (int)"));
}

TEST_CASE("wrapped: --key on a file without a wrapper, a safetensors file or a run is refused") {
  StateDictChoice choice;
  choice.key = "model";
  CHECK_THROWS_WITH(read_checkpoint(testing::fixture("mlp_state_dict.pt"), "", choice),
                    Contains("holds a plain state dict; leave --key out"));
  CHECK_THROWS_WITH(read_checkpoint(testing::fixture("whole_module.pt"), "", choice),
                    Contains("holds a whole module; leave --key out"));
  CHECK_THROWS_WITH(read_checkpoint(testing::fixture("good.safetensors"), "", choice),
                    Contains("this is a safetensors file"));
  CHECK_THROWS_WITH(read_checkpoint(testing::fixture("gops_run_multi"), "", choice),
                    Contains("this is a GOPS run folder"));
}

TEST_CASE("wrapped: the recognition picks among several state dicts, or names them") {
  const std::vector<uint8_t> bytes =
      read_file_bytes(testing::fixture("nested_training_checkpoint.pt"), kCheckpointFile);
  StateDictChoice none;
  none.recognised = [](const std::string&, const TensorMap&) { return false; };
  CHECK_THROWS_WITH(read_torch_checkpoint(bytes, "n.pt", none),
                    Contains("n.pt: none of the state dicts 'model' holds a policy layout") &&
                        Contains("--key NAME"));
  std::string seen_path;
  StateDictChoice spy;
  spy.recognised = [&](const std::string& path, const TensorMap& t) {
    seen_path = path;
    return t.count("0.weight") == 1 && t.at("0.weight").shape == std::vector<int64_t>{4, 3};
  };
  CHECK(read_torch_checkpoint(bytes, "n.pt", spy).entry == "model");
  CHECK(seen_path == "model");
}

}  // namespace
}  // namespace flipnet::tools

// The PyTorch-saved checkpoints of tests/export/fixtures/torch (make_torch_checkpoints.py) and
// the actions PyTorch computed for them: an exported blob must give those actions, in the
// exporter's double reference and in the runtime.
#pragma once

#include <string>

#include "tools/export/exporter.h"

namespace flipnet::tools::testing {

std::string torch_fixture(const std::string& name);  // tests/export/fixtures/torch/<name>

ExportResult export_torch_fixture(const std::string& name, ExportOptions options = {});

// expected.json[expected_name]: each observation through ReferencePolicy (within 1e-9) and the
// runtime's Policy::step (within the self-test tolerance 1e-4) gives PyTorch's action.
void check_actions_match_pytorch(const ExportResult& result, const std::string& expected_name);

}  // namespace flipnet::tools::testing

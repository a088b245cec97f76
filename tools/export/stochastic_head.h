// Stochastic actors (SAC, DSAC, GOPS StochaPolicy) output a Gaussian's mean and log-std; the
// deterministic action GOPS evaluates is the distribution's mode() (gops/utils/
// act_distribution_type.py): TanhGaussDistribution (high-low)/2 tanh(mean) + (high+low)/2, the
// 'limits' output map; GaussDistribution clamp(mean, low, high), which the runtime has no map
// for. The exported network is the mean's: its last layer keeps the mean rows.
#pragma once

#include <string>
#include <vector>

#include "tools/export/checkpoint/gops_run.h"
#include "tools/export/checkpoint/module_tree.h"
#include "tools/export/model_spec.h"

namespace flipnet::tools {

// Keeps the first half of the last layer's outputs (torch.chunk(logits, 2, -1)[0]: the mean);
// throws ToolError naming the layer if its output count is odd. `why` ends the description.
std::string keep_mean_rows(std::vector<DenseSpec>* policy, const std::string& why);

// The action distribution: config.json policy_act_distribution ("default" is GaussDistribution
// for StochaPolicy, gops/utils/common_utils.py), else the class a whole-module GOPS policy keeps
// in action_distribution_cls; "" if neither says.
std::string stochastic_distribution(const GopsConfig* gops, const ModuleTree& modules,
                                    const std::string& prefix);

}  // namespace flipnet::tools

// The --svg figure is well-formed XML with an <svg> root, one <polyline> per series (per
// controller: each state and each action) holding every step, and one dot per noisy observation.
#include <catch2/catch.hpp>

#include <sstream>

#include "tests/support/minimal_xml.h"
#include "tools/sim/plant.h"
#include "tools/sim/sim_report.h"

namespace sim = flipnet::tools::sim;

namespace {

size_t point_count(const std::string& points) {
  std::istringstream in(points);
  std::string pair;
  size_t n = 0;
  while (in >> pair) n += pair.find(',') != std::string::npos ? 1 : 0;
  return n;
}

std::string figure(const char* plant_name, bool with_baseline, size_t steps) {
  const auto plant = sim::make_plant(plant_name);
  sim::SimPlan plan;
  plan.plant = plant_name;
  plan.model = {sim::ControllerChoice::Kind::kLqr, ""};
  if (with_baseline) plan.baseline = sim::ControllerChoice{sim::ControllerChoice::Kind::kLqr, ""};
  plan.setup.steps = steps;
  plan.setup.levels = {sim::parse_noise_spec("uniform:0.1")};
  const auto model = sim::make_controller(plan.model, *plant);
  const auto baseline = with_baseline ? sim::make_controller(*plan.baseline, *plant) : nullptr;
  const sim::ExperimentResult result =
      sim::run_experiment(*plant, *model, baseline.get(), plan.setup);
  return sim::trace_svg({*plant, plan, result});
}

}  // namespace

TEST_CASE("the SVG is well formed with one polyline per series", "[svg]") {
  for (const char* plant : {"double-integrator", "lane-keeping"}) {
    for (bool with_baseline : {false, true}) {
      INFO(plant << (with_baseline ? " with baseline" : ""));
      const std::string svg = figure(plant, with_baseline, 120);
      const flipnet::testing::XmlSummary xml = flipnet::testing::summarize_xml(svg);
      REQUIRE(xml.error.empty());
      CHECK(xml.root == "svg");
      CHECK(svg.find("xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
      const int controllers = with_baseline ? 2 : 1;
      CHECK(xml.element_counts.at("polyline") == controllers * (2 + 1));  // 2 states, 1 action
      for (const std::string& points : xml.polyline_points) CHECK(point_count(points) == 120);
      CHECK(xml.element_counts.at("circle") == controllers * 2 * 120 + 1);  // + the legend's
      CHECK(svg.find("time [s]") != std::string::npos);
      CHECK(svg.find(plant) != std::string::npos);
      CHECK(svg.find("uniform:0.1") != std::string::npos);
    }
  }
}

TEST_CASE("the XML check itself refuses broken documents", "[svg]") {
  using flipnet::testing::summarize_xml;
  CHECK(summarize_xml("<svg><g></svg>").error.find("mismatched") != std::string::npos);
  CHECK_FALSE(summarize_xml("<svg a=\"1\"><g/>").error.empty());
  CHECK_FALSE(summarize_xml("<svg a=1/>").error.empty());
  CHECK_FALSE(summarize_xml("<svg/><svg/>").error.empty());
  CHECK_FALSE(summarize_xml("<svg>a & b</svg>").error.empty());
  CHECK(summarize_xml("<?xml version=\"1.0\"?>\n<svg><!-- c --><g x=\"&amp;\"/>t</svg>\n")
            .error.empty());
}

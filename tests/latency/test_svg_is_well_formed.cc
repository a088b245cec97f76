// The --svg figure of a made-up run is well-formed XML with an <svg> root, bars for the
// histogram, the series path, and labelled p50, p99, p99.9 and budget lines in both panels,
// with a linear axis for a tight run and a log axis when the samples span decades.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "tests/support/minimal_xml.h"
#include "tools/latency/latency_report.h"
#include "tools/latency/latency_svg.h"

namespace latency = flipnet::tools::latency;

namespace {

latency::LatencyReport report(bool outliers) {
  latency::LatencyReport r;
  r.plan.arguments.model = "models/x & <y>.flip";  // escaped in the title
  r.plan.budget_ns = 6000;
  r.mode = "step";
  for (int i = 0; i < 5000; ++i) r.samples.push_back(4000 + (i * 37) % 900);
  if (outliers) r.samples[1234] = 8000000;
  latency::summarize_samples(&r);
  return r;
}

std::string label(const char* name, int64_t ns) {
  char text[64];
  std::snprintf(text, sizeof text, "%s %.3f us", name, static_cast<double>(ns) * 1e-3);
  return text;
}

size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("the latency figure is well formed and labelled", "[svg]") {
  for (bool outliers : {false, true}) {
    INFO((outliers ? "with" : "without") << " outliers");
    const latency::LatencyReport r = report(outliers);
    const std::string svg = latency::latency_svg(r);
    const flipnet::testing::XmlSummary xml = flipnet::testing::summarize_xml(svg);
    REQUIRE(xml.error.empty());
    CHECK(xml.root == "svg");
    CHECK(svg.find("xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
    CHECK(xml.element_counts.at("path") == 1);  // the time series
    CHECK(xml.element_counts.at("rect") > 10);  // background, frames and the bars
    const latency::SampleSummary& s = r.summary;
    for (const std::string& name : {label("p50", s.p50_ns), label("p99", s.p99_ns),
                                    label("p99.9", s.p999_ns), label("budget", 6000)})
      CHECK(occurrences(svg, name) == 2);  // once per panel
    CHECK(svg.find("x &amp; &lt;y&gt;.flip") != std::string::npos);
    // Decades of spread (one 8 ms step among 4 us ones) switch the time axes to log.
    CHECK((svg.find("step time [us] (log)") != std::string::npos) == outliers);
  }
}

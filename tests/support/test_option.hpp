#pragma once
// A temporary option of a fusion run, declared the way every option is (one declaration in the
// run's OptionSet, bound here to a value of the test's own) and nowhere else: the tests that
// declare it prove that one declaration reaches the command line, the panel, the settings and
// the results file.

#include "pipeline/fusion_run_options.hpp"

namespace mvreid::test {

inline double& testMargin() {
  static double margin = 0.25;
  return margin;
}

// Declares "test_margin" (metres, 0 to 5, default 0.25, recorded under "fusion") once.
inline const OptionInfo& declareTestMargin() {
  static const OptionInfo* declared = [] {
    OptionInfo o;
    o.name = "test_margin";
    o.kind = OptionKind::Number;
    o.group = "Fusion";
    o.label = "Test margin";
    o.help = "A margin that only a test declares";
    o.unit = "m";
    o.minimum = 0;
    o.maximum = 5;
    o.resultsSection = "fusion";
    o.describe = "margin %1";
    return &fusionRunOptionSet().add(
        o, [](const FusionRunOptions&) -> OptionValue { return testMargin(); },
        [](FusionRunOptions&, const OptionValue& v) { testMargin() = std::get<double>(v); });
  }();
  return *declared;
}

}  // namespace mvreid::test

// What the scenario fuzz target does with one input, shared with the regression test that
// replays the corpus and every crash found (tests/src/scenario_fuzz_regressions_test.cc).
#pragma once

#include <string>

namespace ppcbed {

// `input`: scenario YAML text, optionally followed by a line "%%" and one --set assignment per
// line. Parses the scenario and the controller section, builds the controller and evaluates it
// once at the initial state. Throws ConfigError for bad input, and nothing else.
void ParseScenarioInput(const std::string& input);

}  // namespace ppcbed

// Shared test helpers: a fixture that fails on any MuJoCo warning, and repository paths.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "mujoco_error.h"

namespace ppcbed::testing {

inline std::string SourcePath(const std::string& relative) { return std::string(PPCBED_SOURCE_DIR) + "/" + relative; }

// Any MuJoCo warning raised during a test is a failure, as in MuJoCo's own test suite.
class MujocoTest : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const auto& w : recorder_.warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  }
  MujocoWarningRecorder recorder_;
};

}  // namespace ppcbed::testing

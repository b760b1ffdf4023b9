#include "plant/mujoco_error.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "plant/mujoco_handles.h"

namespace ppcbed {
namespace {

TEST(MujocoErrorTest, ErrorFromInsideMujocoThrowsInsteadOfExiting) {
  InstallMujocoHandlers();
  // mju_error runs MuJoCo's own error path; the default would write MUJOCO_LOG.TXT and exit.
  EXPECT_THROW(mju_error("raised by a test"), MujocoError);
  try {
    mju_error_i("value %d", 42);
  } catch (const MujocoError& error) {
    EXPECT_NE(std::string(error.what()).find("value 42"), std::string::npos);
  }
}

TEST(MujocoErrorTest, WarningsGoToTheInnermostRecorder) {
  MujocoWarningRecorder outer;
  {
    MujocoWarningRecorder inner;
    mju_warning("first");
    ASSERT_EQ(inner.warnings().size(), 1u);
    EXPECT_EQ(inner.warnings()[0], "first");
  }
  mju_warning("second");
  ASSERT_EQ(outer.warnings().size(), 1u);
  EXPECT_EQ(outer.warnings()[0], "second");
}

TEST(MujocoErrorTest, BadModelTextNamesTheSourceAndMujocosMessage) {
  try {
    LoadModelFromString("<mujoco><worldbody><body><geom type='sphere'/>", "test.xml");
    FAIL() << "expected MujocoError";
  } catch (const MujocoError& error) {
    EXPECT_NE(std::string(error.what()).find("test.xml"), std::string::npos) << error.what();
  }
  EXPECT_THROW(LoadModelFromFile("/nonexistent/model.xml"), MujocoError);
}

}  // namespace
}  // namespace ppcbed

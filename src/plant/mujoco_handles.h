// RAII owners for mjModel and mjData, and model loading that reports errors by file.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace ppcbed {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using DataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Loads and compiles an MJCF file. Throws MujocoError naming the file and MuJoCo's message.
ModelPtr LoadModelFromFile(const std::string& path);

// Compiles an MJCF document held in memory (tests keep small models inline). `label` names
// the source in error messages.
ModelPtr LoadModelFromString(const std::string& xml, const std::string& label = "<inline MJCF>");

DataPtr MakeData(const mjModel* model);

}  // namespace ppcbed

#include "plant/mujoco_handles.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "plant/mujoco_error.h"

namespace ppcbed {
namespace {

// MuJoCo 2.2.2's virtual file system and XML parser keep global state; serialise loading.
std::mutex& LoadMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

ModelPtr LoadModelFromFile(const std::string& path) {
  InstallMujocoHandlers();
  std::error_code error_code;  // a link loop, say: said, not thrown as an internal error
  const std::filesystem::file_status status = std::filesystem::status(path, error_code);
  if (error_code && error_code != std::errc::no_such_file_or_directory) {
    throw MujocoError("model file '" + path + "': " + error_code.message());
  }
  if (!std::filesystem::exists(status)) throw MujocoError("model file '" + path + "' does not exist");
  if (std::filesystem::is_directory(status)) throw MujocoError("model file '" + path + "' is a folder, not a file");
  if (!std::filesystem::is_regular_file(status) || !std::ifstream(path).good()) {
    throw MujocoError("model file '" + path + "' is not a readable file (check its permissions)");
  }
  char error[1000] = "";
  mjModel* model = nullptr;
  {
    std::lock_guard<std::mutex> lock(LoadMutex());
    model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  }
  if (model == nullptr) {
    throw MujocoError("cannot load model '" + path + "': " + error);
  }
  return ModelPtr(model);
}

ModelPtr LoadModelFromString(const std::string& xml, const std::string& label) {
  InstallMujocoHandlers();
  std::lock_guard<std::mutex> lock(LoadMutex());
  // mjVFS is about 2 MB: keep it off the stack.
  auto vfs_owner = std::make_unique<mjVFS>();
  mjVFS& vfs = *vfs_owner;
  mj_defaultVFS(&vfs);
  const char* name = "inline_model.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw MujocoError("cannot hold " + label + " in MuJoCo's virtual file system");
  }
  const int index = mj_findFileVFS(&vfs, name);
  std::memcpy(vfs.filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (model == nullptr) {
    throw MujocoError("cannot load model " + label + ": " + error);
  }
  return ModelPtr(model);
}

DataPtr MakeData(const mjModel* model) {
  InstallMujocoHandlers();
  mjData* data = mj_makeData(model);
  if (data == nullptr) throw MujocoError("mj_makeData failed");
  return DataPtr(data);
}

}  // namespace ppcbed

#include "run/scenario_reader.h"

#include <filesystem>

namespace ppcbed {

// A relative path in the file is relative to the file's folder; one given by --set is relative
// to the working directory, where the user typed it. The resolved path is absolute.
void ScenarioReader::Path(const std::string& key, std::string* x, bool required) {
  if (!required && !section_.Has(key)) return;
  std::string path = section_.String(key);
  if (path.empty()) section_.Fail(key, "must name an MJCF file (got an empty path)");
  const std::filesystem::path given(path);
  if (given.is_relative() && section_.origin().overridden.count(section_.FullKey(key)) == 0) {
    path = (std::filesystem::path(section_.origin().file).parent_path() / given).lexically_normal().string();
  }
  *x = std::filesystem::absolute(path).lexically_normal().string();
  section_.Resolved()[key] = *x;
}

}  // namespace ppcbed

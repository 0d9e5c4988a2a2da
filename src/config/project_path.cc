#include "config/project_path.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace evoball::config {
namespace {

namespace fs = std::filesystem;

bool FileExists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace

std::string ResolveProjectPath(const std::string& path) {
  if (path.empty() || FileExists(path) || fs::path(path).is_absolute()) return path;
  if (const char* src = std::getenv("EVOBALL_SOURCE_DIR")) {
    const std::string candidate = (fs::path(src) / path).string();
    if (FileExists(candidate)) return candidate;
  }
  const std::string built = (fs::path(EVOBALL_PROJECT_DIR) / path).string();
  if (FileExists(built)) return built;
  return path;
}

}  // namespace evoball::config

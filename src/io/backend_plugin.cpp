#include "io/backend_plugin.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace unpile {
namespace {

std::vector<std::filesystem::path> pluginFolders() {
  std::vector<std::filesystem::path> folders;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) folders.push_back(program.parent_path().parent_path() / UNPILE_PLUGIN_SUBDIR);
  folders.emplace_back(UNPILE_PLUGIN_BUILD_DIR);
  folders.emplace_back(UNPILE_PLUGIN_INSTALL_DIR);
  return folders;
}

}  // namespace

void* backendEntry(const std::string& name, const char* entry) {
  const std::string file = std::string("unpile_").append(name).append(".so");
  std::string reason;  // of the first file that exists but does not load
  for (const std::filesystem::path& folder : pluginFolders()) {
    const std::filesystem::path path = folder / file;
    std::error_code error;
    if (!std::filesystem::exists(path, error)) continue;
    // RTLD_LOCAL: the plugin's libraries stay out of the program's symbol scope.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (void* symbol = handle ? dlsym(handle, entry) : nullptr) return symbol;
    if (const char* why = dlerror(); reason.empty() && why) reason = why;
  }
  if (reason.empty()) {
    reason = "not found in";
    for (const std::filesystem::path& folder : pluginFolders()) reason.append(" ").append(folder.string());
  }
  throw MissingBackend("cannot load unpile's " + name + " backend " + file + ": " + reason);
}

}  // namespace unpile

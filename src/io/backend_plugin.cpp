#include "io/backend_plugin.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace unpile {
namespace {

// Where plugins are looked for, in order, each folder once: UNPILE_PLUGIN_DIR
// when set; the folder `unpile` beside the file that holds this code (a shared
// libunpile_io, the Python module, or a program linking unpile statically);
// <program>/../<libdir>/unpile; the install prefix's; last the build tree's
// (build-tree programs outside bin/, e.g. the Python module in build/python).
std::vector<std::filesystem::path> pluginFolders() {
  std::vector<std::filesystem::path> folders;
  auto add = [&](const std::filesystem::path& folder) {
    if (std::find(folders.begin(), folders.end(), folder) == folders.end()) folders.push_back(folder);
  };
  if (const char* override_dir = std::getenv("UNPILE_PLUGIN_DIR"); override_dir && *override_dir) add(override_dir);
  if (Dl_info info{}; dladdr(reinterpret_cast<void*>(&backendEntry), &info) && info.dli_fname)
    add(std::filesystem::path(info.dli_fname).parent_path() / "unpile");
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) add(program.parent_path().parent_path() / UNPILE_PLUGIN_SUBDIR);
  add(UNPILE_PLUGIN_INSTALL_DIR);
  add(UNPILE_PLUGIN_BUILD_DIR);
  return folders;
}

}  // namespace

void* backendEntry(const std::string& name, const char* entry) {
  // The version is in the file name: another version's plugin is not loaded
  // (its structures may differ), it is "not found".
  const std::string file = "unpile_" + name + "-" UNPILE_PLUGIN_VERSION ".so";
  std::string reason;  // of the first file that exists but does not load
  for (const std::filesystem::path& folder : pluginFolders()) {
    const std::filesystem::path path = folder / file;
    std::error_code error;
    if (!std::filesystem::exists(path, error)) continue;
    // RTLD_LOCAL: the plugin's libraries stay out of the program's symbol scope.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (void* symbol = handle ? dlsym(handle, entry) : nullptr) return symbol;
    if (const char* why = dlerror(); reason.empty() && why) reason = why;
    if (handle) dlclose(handle);
  }
  if (reason.empty()) {
    reason = "not found in";
    for (const std::filesystem::path& folder : pluginFolders()) reason.append(" ").append(folder.string());
  }
  throw MissingBackend("cannot load unpile's " + name + " backend " + file + ": " + reason);
}

}  // namespace unpile

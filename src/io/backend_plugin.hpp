#pragma once
// Third-party backends that most commands never use (OpenCV's and libsvm's
// learners, assimp's mesh reader) are built into small plugin libraries that
// are loaded when first needed. Linked into every program, their libraries
// were mapped and relocated at each start: a third of `unpile decide`'s time
// (docs/benchmarks.md, "unpile decide end to end"; issue 10).
#include <stdexcept>
#include <string>

namespace unpile {

// An installation without its plugin is not bad input: callers that turn a
// backend's errors into InputError let this one through.
struct MissingBackend : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The C function `entry` of the plugin `name`, the library
// unpile_<name>-<version>.so, loaded at the first call and kept for the life of
// the process. Searched in $UNPILE_PLUGIN_DIR, in the folder `unpile` beside
// the file holding unpile's code (<libdir>/unpile for shared libraries), beside
// the running program (<prefix>/bin/../<libdir>/unpile), in the install
// prefix's and last in the build tree's. Throws MissingBackend with the
// loader's reason when none loads.
void* backendEntry(const std::string& name, const char* entry);

}  // namespace unpile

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

// The C function `entry` of the plugin `name`, the library unpile_<name>.so,
// loaded at the first call and kept for the life of the process. Searched in
// the plugin folder beside the running program (<prefix>/bin/../<libdir>/unpile,
// installed or in the build tree), then in the build tree's and the install
// prefix's (for other programs linking unpile). Throws MissingBackend with the
// loader's reason when none loads.
void* backendEntry(const std::string& name, const char* entry);

}  // namespace unpile

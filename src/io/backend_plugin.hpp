#pragma once
// Third-party backends that most commands never use (OpenCV's and libsvm's
// learners, assimp's mesh reader) are built into small plugin libraries that
// are loaded when first needed. Linked into every program, their libraries
// were mapped and relocated at each start: a third of `unpile decide`'s time
// (docs/benchmarks.md, "unpile decide end to end"; issue 10).
#include <string>

namespace unpile {

// The C function `entry` of the plugin `name`, the library unpile_<name>.so,
// loaded at the first call and kept for the life of the process. Searched in
// the plugin folder beside the running program (<prefix>/bin/../<libdir>/unpile,
// installed or in the build tree), then in the build tree's and the install
// prefix's (for other programs linking unpile). Throws std::runtime_error with
// the loader's reason when none loads.
void* backendEntry(const std::string& name, const char* entry);

}  // namespace unpile

#pragma once
// The bytes of data/models/default.model, embedded at build time (cmake/embed_file.cmake).
#include <string_view>

namespace unpile {

std::string_view defaultModelBytes();

}  // namespace unpile

# cmake -DINPUT=file -DOUTPUT=file.cpp -P embed_file.cmake: the bytes of INPUT as
# unpile::defaultModelBytes() (src/learning/default_model.hpp); empty without INPUT.
if(EXISTS "${INPUT}")
  file(READ "${INPUT}" hex HEX)
else()
  set(hex "")
endif()
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
string(REGEX REPLACE "(('\\\\x[0-9a-f][0-9a-f]',){32})" "\\1\n" bytes "${bytes}")
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by cmake/embed_file.cmake; do not edit.
#include \"learning/default_model.hpp\"

namespace unpile {
namespace {
const char kBytes[] = {${bytes} '\\0'};
}  // namespace

std::string_view defaultModelBytes() { return {kBytes, sizeof(kBytes) - 1}; }

}  // namespace unpile
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")

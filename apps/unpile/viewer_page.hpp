#pragma once
// The viewer's page: web/src/page.html with the bundled web/src/viewer.js and
// three.js inlined, generated at build time by web/build.mjs. Its one
// placeholder, /*UNPILE_DATA*/, takes the JSON of viewData (view_data.hpp).
#include <string_view>

namespace unpile::cli {

std::string_view viewerPage();

}  // namespace unpile::cli

// Data files compiled into the fba binary (generated from tools/data/ at build time by
// embed_file.cmake), so commands work without the source tree.
#pragma once

#include <string_view>

namespace fba::cli::embedded {

// tools/data/demo.fap: a 2 s, 25 fps smile-and-blink track played by `fba demo`.
std::string_view DemoFap();

}  // namespace fba::cli::embedded

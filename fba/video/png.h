// PNG encoding and decoding of 8-bit RGB pictures with zlib (no FFmpeg needed). The encoder
// is deterministic: the same picture always gives the same bytes.
#pragma once

#include <string>
#include <string_view>

#include "fba/render/image.h"
#include "fba/status.h"

namespace fba::video {

std::string EncodePng(const render::Image& image);

// Decodes 8-bit RGB or RGBA (alpha dropped), non-interlaced PNGs, which is what EncodePng and
// most tools write. `source_name` names the data in errors.
Result<render::Image> DecodePng(std::string_view bytes, const std::string& source_name);

Status WritePng(const std::string& path, const render::Image& image);
Result<render::Image> ReadPng(const std::string& path);

}  // namespace fba::video

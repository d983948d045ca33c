#include "fba/video/png.h"

#include <zlib.h>

#include <array>
#include <cstdlib>
#include <vector>

#include "fba/file_io.h"

namespace fba::video {
namespace {

constexpr std::array<uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void Put32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

uint32_t Get32(std::string_view s, size_t at) {
  return (static_cast<uint32_t>(static_cast<uint8_t>(s[at])) << 24) |
         (static_cast<uint32_t>(static_cast<uint8_t>(s[at + 1])) << 16) |
         (static_cast<uint32_t>(static_cast<uint8_t>(s[at + 2])) << 8) | static_cast<uint8_t>(s[at + 3]);
}

void Chunk(std::string& out, const char type[5], const std::string& data) {
  Put32(out, static_cast<uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  Put32(out, static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

int Paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

std::string EncodePng(const render::Image& image) {
  const size_t row = static_cast<size_t>(image.width) * 3;
  // Every row uses the "Sub" filter: good on smooth shading and cheap.
  std::vector<uint8_t> raw;
  raw.reserve((row + 1) * static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* src = image.rgb.data() + static_cast<size_t>(y) * row;
    raw.push_back(1);
    for (size_t i = 0; i < row; ++i) raw.push_back(static_cast<uint8_t>(src[i] - (i >= 3 ? src[i - 3] : 0)));
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(packed_size, '\0');
  // Level 3: most of level 9's size on these flat-shaded pictures at a fraction of the time.
  compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 3);
  packed.resize(packed_size);

  std::string out(kSignature.begin(), kSignature.end());
  std::string ihdr;
  Put32(ihdr, static_cast<uint32_t>(image.width));
  Put32(ihdr, static_cast<uint32_t>(image.height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filters, no interlace
  Chunk(out, "IHDR", ihdr);
  Chunk(out, "IDAT", packed);
  Chunk(out, "IEND", "");
  return out;
}

Result<render::Image> DecodePng(std::string_view bytes, const std::string& source_name) {
  auto fail = [&](const std::string& what, size_t offset) {
    return ParseError(source_name + ": byte " + std::to_string(offset) + ": " + what);
  };
  if (bytes.size() < 8 || std::string_view(bytes.data(), 8) != std::string_view(reinterpret_cast<const char*>(kSignature.data()), 8))
    return fail("expected the PNG signature", 0);
  size_t at = 8;
  uint32_t width = 0, height = 0;
  int channels = 0;
  std::string idat;
  bool seen_header = false, seen_end = false;
  while (at + 12 <= bytes.size() && !seen_end) {
    const uint32_t length = Get32(bytes, at);
    const std::string_view type = bytes.substr(at + 4, 4);
    if (length > bytes.size() - at - 12) return fail("chunk '" + std::string(type) + "' runs past the end", at);
    const std::string_view data = bytes.substr(at + 8, length);
    if (type == "IHDR") {
      if (length != 13) return fail("IHDR must be 13 bytes", at);
      width = Get32(data, 0);
      height = Get32(data, 4);
      const int depth = static_cast<uint8_t>(data[8]), colour = static_cast<uint8_t>(data[9]);
      if (depth != 8 || (colour != 2 && colour != 6) || data[12] != 0)
        return fail("only 8-bit RGB/RGBA non-interlaced PNGs are supported", at);
      if (width == 0 || height == 0 || width > 16384 || height > 16384) return fail("picture size out of range", at);
      channels = colour == 2 ? 3 : 4;
      seen_header = true;
    } else if (type == "IDAT") {
      idat.append(data);
    } else if (type == "IEND") {
      seen_end = true;
    }
    at += 12 + length;
  }
  if (!seen_header || !seen_end) return fail("expected IHDR ... IEND chunks", at);
  const size_t stride = static_cast<size_t>(width) * static_cast<size_t>(channels);
  std::vector<uint8_t> raw((stride + 1) * height);
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())) != Z_OK ||
      raw_size != raw.size())
    return fail("the image data does not inflate to the picture size", 8);
  render::Image img(static_cast<int>(width), static_cast<int>(height));
  std::vector<uint8_t> prev(stride, 0), cur(stride);
  for (uint32_t y = 0; y < height; ++y) {
    const uint8_t* line = raw.data() + y * (stride + 1);
    const int filter = line[0];
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<size_t>(channels) ? cur[i - static_cast<size_t>(channels)] : 0;
      const int b = prev[i], c = i >= static_cast<size_t>(channels) ? prev[i - static_cast<size_t>(channels)] : 0;
      int pred = 0;
      switch (filter) {
        case 0: pred = 0; break;
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) / 2; break;
        case 4: pred = Paeth(a, b, c); break;
        default: return fail("row " + std::to_string(y) + " has unknown filter " + std::to_string(filter), 8);
      }
      cur[i] = static_cast<uint8_t>(line[1 + i] + pred);
    }
    for (uint32_t x = 0; x < width; ++x)
      for (int ch = 0; ch < 3; ++ch)
        img.rgb[(static_cast<size_t>(y) * width + x) * 3 + static_cast<size_t>(ch)] = cur[x * static_cast<size_t>(channels) + static_cast<size_t>(ch)];
    prev.swap(cur);
  }
  return img;
}

Status WritePng(const std::string& path, const render::Image& image) { return WriteFileAtomic(path, EncodePng(image)); }

Result<render::Image> ReadPng(const std::string& path) {
  FBA_ASSIGN_OR_RETURN(std::string bytes, ReadWholeFile(path, 256u << 20));
  return DecodePng(bytes, path);
}

}  // namespace fba::video

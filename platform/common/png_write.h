// PNG files through stb (Debian's libstb-dev): stb_image_write writes them (zlib-compressed,
// each row with the filter that packs it best), stb_image reads them. The implementations
// are compiled once, in stb_impl.cpp.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shizuku {

/// Writes `rgb` (width*height*3 bytes, top row first) as an 8-bit RGB PNG file. On failure
/// writes a one-line reason naming `path` into `error` and returns false.
bool Png_WriteRgb(const char* path, const uint8_t* rgb, int width, int height, char* error,
                  size_t error_size);

/// Reads a PNG file (any kind stb_image reads: grey, palette, alpha, 16-bit, interlaced) as
/// 8-bit RGB, top row first, into `rgb` (at most `capacity` bytes). False with a one-line
/// reason in `error` when it is not a PNG it can read or does not fit.
bool Png_ReadRgb(const char* path, uint8_t* rgb, size_t capacity, int* width, int* height,
                 char* error, size_t error_size);

}  // namespace shizuku

// A minimal PNG encoder (and the matching reader), no libpng, no zlib: 8-bit RGB images,
// the CRC-32 of every chunk and the Adler-32 of the zlib stream, written in one of two ways:
//  - stored: zlib "stored" (uncompressed) deflate blocks, rows unfiltered: the simplest
//    valid PNG (a 640x480 frame is about 900 KiB);
//  - compressed (the default): each row filtered by Sub or Up (whichever leaves smaller
//    bytes), then runs of equal bytes as deflate matches at distance 1 and everything else
//    as literals, with the fixed Huffman codes of RFC 1951. Rendered frames are mostly flat
//    colour: a 640x480 frame is typically 30-80 KiB.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shizuku {

/// CRC-32 (ISO 3309, as PNG uses it) of `n` bytes, continuing from `crc` (start with 0).
uint32_t Png_Crc32(uint32_t crc, const uint8_t* data, size_t n);
/// Adler-32 (RFC 1950) of `n` bytes, continuing from `adler` (start with 1).
uint32_t Png_Adler32(uint32_t adler, const uint8_t* data, size_t n);

enum class PngMode : uint8_t { kStored, kCompressed };

/// Writes `rgb` (width*height*3 bytes, top row first) as a PNG file. On failure writes a
/// one-line reason into `error` and returns false.
bool Png_WriteRgb(const char* path, const uint8_t* rgb, int width, int height, char* error,
                  size_t error_size, PngMode mode = PngMode::kCompressed);

/// Reads a PNG like those Png_WriteRgb writes (8-bit RGB, not interlaced; deflate blocks
/// stored or with fixed Huffman codes, dynamic ones are refused; row filters None, Sub, Up)
/// into `rgb` (at most `capacity` bytes). False for anything else or on a bad CRC/Adler-32.
bool Png_ReadRgb(const char* path, uint8_t* rgb, size_t capacity, int* width, int* height,
                 char* error, size_t error_size);

}  // namespace shizuku

// The heads-up text's font: 5x7 pixel glyphs of printable ASCII (32..126), a constant table
// written for Shizuku, and the 128x64 texture atlas built from it (8x8 cells, 16 a row).
#pragma once

#include <cstdint>

namespace shizuku {

constexpr int kFontFirst = 32;        ///< first glyph: ' '
constexpr int kFontCount = 95;        ///< glyphs ' ' .. '~'
constexpr int kFontBlock = 127;       ///< a cell with every texel on (for backgrounds)
constexpr int kFontAtlasWidth = 128;  ///< texels
constexpr int kFontAtlasHeight = 64;  ///< texels
constexpr int kFontCell = 8;          ///< texels per cell side
constexpr int kFontAdvance = 6;       ///< pixels from one character to the next (at scale 1)
constexpr int kFontLineHeight = 9;    ///< pixels from one line to the next (at scale 1)

/// Rows of each glyph, top first; bit 4 is the leftmost of the 5 columns.
extern const uint8_t kFont5x7[kFontCount][7];

/// Fills a kFontAtlasWidth x kFontAtlasHeight one-byte-per-texel image (0 or 255): glyph c
/// in cell (c % 16, c / 16) at its top-left corner, and cell kFontBlock all on.
void Font_BuildAtlas(uint8_t* texels);

/// True if glyph c has the texel (x, y) of its 5x7 box on (any other c: false).
bool Font_Pixel(int c, int x, int y);

}  // namespace shizuku

// PNG frames and the contact sheet: frame_0000.png... read back from the display, and
// contact.png, kContactTiles frames at half size tiled 4 x 2: the first frame, the last, and
// between them, from each equal share of the run, its frame with the most liquid in the air
// (the stream, the pour), so that the sheet tells the experiment's story.
#pragma once

#include <cstddef>
#include <cstdint>

#include "platform/display/display.h"

namespace shizuku {

constexpr int kContactTiles = 8;

/// Where a run's frames go, and the one frame's read-back pixels (sized once, at open).
struct FrameFiles {
  char dir[1024];  ///< absolute when it could be resolved
  uint8_t* rgb;    ///< width x height RGB, top row first
  int width, height;
  int written;  ///< frame files written
};

/// Creates `dir` and its parents (mkdir -p); false, with a one-line message, if it cannot
/// or `dir` is something else than a directory (/dev/null, a file).
bool FrameFiles_MakeDir(const char* dir, char* error, size_t n);
/// The read-back buffer for width x height frames, written into `dir` (FrameFiles_MakeDir).
bool FrameFiles_Open(FrameFiles* f, const char* dir, int width, int height, char* error, size_t n);
/// Reads the frame just drawn back from `display` into f->rgb and writes frame_NNNN.png.
bool FrameFiles_Write(FrameFiles* f, Platform* display, int index, char* error, size_t n);
void FrameFiles_Close(FrameFiles* f);

struct ContactSheet {
  int tile_w, tile_h;  ///< half the frame
  int filled;          ///< tiles that hold a frame
  bool has[kContactTiles];
  int64_t score[kContactTiles];  ///< the tile's frame: µL in the air
  uint8_t* pixels;               ///< (4 tile_w) x (2 tile_h) RGB
};

bool ContactSheet_Open(ContactSheet* c, int width, int height);
/// Which tile frame k of `frames` competes for.
int ContactSheet_Tile(int k, int frames);
/// Frame k of `frames` (RGB, width x height, at t_s seconds, `in_air_ul` in the air) takes its
/// tile if the tile is empty or holds a frame with less liquid in the air.
void ContactSheet_Offer(ContactSheet* c, int k, int frames, int64_t in_air_ul, const uint8_t* rgb,
                        int width, int height, double t_s);
/// Writes DIR/contact.png (nothing when no tile is filled); prints where, with how many frames.
bool ContactSheet_Write(const ContactSheet& c, const char* dir, char* error, size_t n);
void ContactSheet_Close(ContactSheet* c);

}  // namespace shizuku

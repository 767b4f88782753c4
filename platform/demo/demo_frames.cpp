#include "platform/demo/demo_frames.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "platform/common/png_write.h"
#include "render_gles/render_font.h"

namespace shizuku {
namespace {

// Half size: each pixel the mean of a 2 x 2 block of the frame.
void Shrink(const uint8_t* rgb, int w, int h, uint8_t* sheet, int sheet_w, int tx, int ty,
            int tile_w, int tile_h) {
  for (int y = 0; y < tile_h; ++y) {
    for (int x = 0; x < tile_w; ++x) {
      for (int k = 0; k < 3; ++k) {
        int sum = 0;
        for (int dy = 0; dy < 2; ++dy) {
          for (int dx = 0; dx < 2; ++dx) {
            const int sx = x * 2 + dx < w ? x * 2 + dx : w - 1;
            const int sy = y * 2 + dy < h ? y * 2 + dy : h - 1;
            sum += rgb[(static_cast<size_t>(sy) * w + sx) * 3 + k];
          }
        }
        sheet[(static_cast<size_t>(ty + y) * sheet_w + tx + x) * 3 + k] =
            static_cast<uint8_t>(sum / 4);
      }
    }
  }
}

// The time, in the tile's lower left corner, with the heads-up font.
void Label(ContactSheet* c, int tx, int ty, double t_s) {
  const int sheet_w = 4 * c->tile_w;
  char label[32];
  snprintf(label, sizeof label, "t=%.2fs", t_s);
  for (int i = 0; label[i] != 0; ++i) {
    for (int gy = -1; gy < 8; ++gy) {
      for (int gx = -1; gx < 6; ++gx) {
        const int px = tx + 3 + i * kFontAdvance + gx, py = ty + c->tile_h - 11 + gy;
        if (px < tx || px >= tx + c->tile_w || py < ty || py >= ty + c->tile_h) continue;
        uint8_t* p = c->pixels + (static_cast<size_t>(py) * sheet_w + px) * 3;
        const bool on = Font_Pixel(static_cast<unsigned char>(label[i]), gx, gy);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(on ? 255 : p[k] / 3);
      }
    }
  }
}

}  // namespace

bool FrameFiles_MakeDir(const char* path, char* error, size_t n) {
  char buf[1024];
  if (snprintf(buf, sizeof buf, "%s", path) >= static_cast<int>(sizeof buf)) {
    snprintf(error, n, "the path is longer than %zu characters", sizeof buf - 1);
    return false;
  }
  for (char* p = buf + 1;; ++p) {
    const bool end = *p == 0;
    if (*p == '/' || end) {
      *p = 0;
      if (mkdir(buf, 0755) != 0 && errno != EEXIST) {
        snprintf(error, n, "%.300s: cannot create: %s", buf, strerror(errno));
        return false;
      }
      if (end) break;
      *p = '/';
    }
  }
  struct stat st;
  if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
    snprintf(error, n, "%.300s: not a directory", path);
    return false;
  }
  return true;
}

bool FrameFiles_Open(FrameFiles* f, const char* dir, int width, int height, char* error, size_t n) {
  *f = FrameFiles{};
  char* real = realpath(dir, nullptr);
  snprintf(f->dir, sizeof f->dir, "%s", real != nullptr ? real : dir);
  free(real);
  f->rgb = static_cast<uint8_t*>(malloc(static_cast<size_t>(width) * height * 3));
  if (f->rgb == nullptr) {
    snprintf(error, n, "out of memory for a %dx%d frame", width, height);
    return false;
  }
  f->width = width, f->height = height;
  return true;
}

bool FrameFiles_Write(FrameFiles* f, Platform* display, int index, char* error, size_t n) {
  if (f->rgb == nullptr || !display->read_rgb(display, f->rgb)) {
    snprintf(error, n, "cannot read the frame back");
    return false;
  }
  char path[1100];
  snprintf(path, sizeof path, "%s/frame_%04d.png", f->dir, index);
  if (!Png_WriteRgb(path, f->rgb, f->width, f->height, error, n)) return false;
  ++f->written;
  return true;
}

void FrameFiles_Close(FrameFiles* f) {
  free(f->rgb);
  f->rgb = nullptr;
}

bool ContactSheet_Open(ContactSheet* c, int width, int height) {
  *c = ContactSheet{};
  c->tile_w = width / 2;
  c->tile_h = height / 2;
  c->pixels = static_cast<uint8_t*>(
      calloc(static_cast<size_t>(c->tile_w) * c->tile_h * kContactTiles * 3, 1));
  return c->pixels != nullptr;
}

int ContactSheet_Tile(int k, int frames) {
  if (frames <= kContactTiles) return k;
  if (k == 0) return 0;
  if (k == frames - 1) return kContactTiles - 1;
  // Tiles 1 .. kContactTiles-2 share the frames 1 .. frames-2 equally.
  const int inner = kContactTiles - 2;
  return 1 + static_cast<int>(static_cast<int64_t>(k - 1) * inner / (frames - 2));
}

void ContactSheet_Offer(ContactSheet* c, int k, int frames, int64_t in_air_ul, const uint8_t* rgb,
                        int width, int height, double t_s) {
  const int tile = ContactSheet_Tile(k, frames);
  if (c->pixels == nullptr || tile < 0 || tile >= kContactTiles) return;
  if (c->has[tile] && in_air_ul <= c->score[tile]) return;
  if (!c->has[tile]) ++c->filled;
  c->has[tile] = true;
  c->score[tile] = in_air_ul;
  const int tx = (tile % 4) * c->tile_w, ty = (tile / 4) * c->tile_h;
  Shrink(rgb, width, height, c->pixels, 4 * c->tile_w, tx, ty, c->tile_w, c->tile_h);
  Label(c, tx, ty, t_s);
}

bool ContactSheet_Write(const ContactSheet& c, const char* dir, char* error, size_t n) {
  if (c.pixels == nullptr || c.filled == 0) return true;
  char path[1100];
  snprintf(path, sizeof path, "%s/contact.png", dir);
  const int tiles = c.filled < kContactTiles ? c.filled : kContactTiles;
  const int rows = tiles > 4 ? 2 : 1;
  if (!Png_WriteRgb(path, c.pixels, 4 * c.tile_w, rows * c.tile_h, error, n)) return false;
  printf(
      "contact sheet: %s (%d frames: the first, the last, and between them the most liquid in "
      "the air)\n",
      path, tiles);
  return true;
}

void ContactSheet_Close(ContactSheet* c) {
  free(c->pixels);
  c->pixels = nullptr;
}

}  // namespace shizuku

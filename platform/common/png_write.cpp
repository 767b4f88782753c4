// PNG files through stb_image_write and stb_image (png_write.h).
#include "platform/common/png_write.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace shizuku {

namespace {

struct Sink {
  FILE* file;
  bool ok;
};

void WriteToFile(void* context, void* data, int size) {
  Sink* s = static_cast<Sink*>(context);
  if (size > 0 &&
      fwrite(data, 1, static_cast<size_t>(size), s->file) != static_cast<size_t>(size)) {
    s->ok = false;
  }
}

}  // namespace

bool Png_WriteRgb(const char* path, const uint8_t* rgb, int width, int height, char* error,
                  size_t error_size) {
  if (width <= 0 || height <= 0 || width > (1 << 24) / height) {
    snprintf(error, error_size, "%s: no PNG of %dx%d pixels", path, width, height);
    return false;
  }
  Sink sink{fopen(path, "wb"), true};
  if (sink.file == nullptr) {
    snprintf(error, error_size, "%s: cannot write: %s", path, strerror(errno));
    return false;
  }
  const bool encoded =
      stbi_write_png_to_func(WriteToFile, &sink, width, height, 3, rgb, width * 3) != 0;
  const int saved = errno;
  const bool closed = fclose(sink.file) == 0;
  if (!encoded || !sink.ok || !closed) {
    snprintf(error, error_size, "%s: cannot write: %s", path,
             !encoded ? "the encoder failed" : strerror(sink.ok ? errno : saved));
    return false;
  }
  return true;
}

bool Png_ReadRgb(const char* path, uint8_t* rgb, size_t capacity, int* width, int* height,
                 char* error, size_t error_size) {
  FILE* f = fopen(path, "rb");
  if (f == nullptr) {
    snprintf(error, error_size, "%s: cannot open: %s", path, strerror(errno));
    return false;
  }
  int w = 0, h = 0, channels = 0;
  if (stbi_info_from_file(f, &w, &h, &channels) == 0) {  // stb_impl.cpp: PNG only
    fclose(f);
    snprintf(error, error_size, "%s: not a PNG file", path);
    return false;
  }
  if (static_cast<size_t>(w) * static_cast<size_t>(h) * 3 > capacity) {
    fclose(f);
    snprintf(error, error_size, "%s: %dx%d pixels do not fit in %zu bytes", path, w, h, capacity);
    return false;
  }
  uint8_t* pixels = stbi_load_from_file(f, &w, &h, &channels, 3);
  fclose(f);
  if (pixels == nullptr) {
    snprintf(error, error_size, "%s: bad PNG: %s", path, stbi_failure_reason());
    return false;
  }
  memcpy(rgb, pixels, static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  stbi_image_free(pixels);
  *width = w;
  *height = h;
  return true;
}

}  // namespace shizuku

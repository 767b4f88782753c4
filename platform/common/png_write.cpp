#include "platform/common/png_write.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace shizuku {
namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr size_t kStoredMax = 65535;   // bytes of one stored deflate block
constexpr size_t kChunkMax = 1 << 16;  // bytes of zlib data per IDAT chunk (compressed mode)

struct CrcTable {
  uint32_t v[256];
  constexpr CrcTable() : v() {
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      v[n] = c;
    }
  }
};
constexpr CrcTable kCrc;

// RFC 1951 3.2.5: match lengths 3..258 as codes 257..285 with extra bits; distances.
constexpr uint16_t kLengthBase[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                      15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                      67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr uint8_t kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                      2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr uint16_t kDistBase[30] = {1,    2,    3,    4,    5,    7,    9,    13,    17,    25,
                                    33,   49,   65,   97,   129,  193,  257,  385,   513,   769,
                                    1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr uint8_t kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                    6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

void Be32(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v >> 24), p[1] = static_cast<uint8_t>(v >> 16);
  p[2] = static_cast<uint8_t>(v >> 8), p[3] = static_cast<uint8_t>(v);
}
uint32_t GetBe32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 |
         static_cast<uint32_t>(p[2]) << 8 | p[3];
}

// Writes bytes into the file and the running CRC of the chunk being written.
struct Out {
  FILE* f;
  uint32_t crc;
  bool ok;
  void Put(const uint8_t* p, size_t n, bool in_crc = true) {
    if (n == 0) return;
    if (in_crc) crc = Png_Crc32(crc, p, n);
    if (ok && fwrite(p, 1, n, f) != n) ok = false;
  }
  void BeginChunk(const char* type, uint32_t length) {
    uint8_t h[8];
    Be32(h, length);
    memcpy(h + 4, type, 4);
    Put(h, 4, false);
    crc = 0;
    Put(h + 4, 4);
  }
  void EndChunk() {
    uint8_t c[4];
    Be32(c, crc);
    Put(c, 4, false);
  }
  void Chunk(const char* type, const uint8_t* data, size_t n) {
    BeginChunk(type, static_cast<uint32_t>(n));
    if (n > 0) Put(data, n);
    EndChunk();
  }
};

// The compressed zlib stream, cut into IDAT chunks of kChunkMax bytes as it fills.
struct Deflater {
  Out* out;
  uint8_t buf[kChunkMax];
  size_t used;
  uint32_t bits;  // pending bits, LSB first
  int nbits;
  void Byte(uint8_t b) {
    buf[used++] = b;
    if (used == kChunkMax) Flush();
  }
  void Flush() {
    if (used > 0) out->Chunk("IDAT", buf, used);
    used = 0;
  }
  void Bits(uint32_t v, int n) {  // n <= 16, LSB first
    bits |= v << nbits;
    nbits += n;
    while (nbits >= 8) {
      Byte(static_cast<uint8_t>(bits));
      bits >>= 8;
      nbits -= 8;
    }
  }
  void Code(uint32_t code, int n) {  // Huffman codes go most significant bit first
    uint32_t r = 0;
    for (int i = 0; i < n; ++i) r |= ((code >> i) & 1u) << (n - 1 - i);
    Bits(r, n);
  }
  void Literal(int sym) {  // fixed literal/length code of symbol 0..287
    if (sym < 144) {
      Code(0x30u + static_cast<uint32_t>(sym), 8);
    } else if (sym < 256) {
      Code(0x190u + static_cast<uint32_t>(sym - 144), 9);
    } else if (sym < 280) {
      Code(static_cast<uint32_t>(sym - 256), 7);
    } else {
      Code(0xc0u + static_cast<uint32_t>(sym - 280), 8);
    }
  }
  void Match(int length) {  // 3..258 at distance 1
    int k = 28;
    while (kLengthBase[k] > length) --k;
    Literal(257 + k);
    if (kLengthExtra[k] > 0) Bits(static_cast<uint32_t>(length - kLengthBase[k]), kLengthExtra[k]);
    Code(0, 5);  // distance code 0: distance 1
  }
  // Runs of one byte: the byte, then matches at distance 1 for the rest.
  void Data(const uint8_t* p, size_t n) {
    size_t i = 0;
    while (i < n) {
      Literal(p[i]);
      size_t run = 0;
      while (i + 1 + run < n && p[i + 1 + run] == p[i]) ++run;
      ++i;
      while (run >= 3) {
        const int len = run > 258 ? 258 : static_cast<int>(run);
        Match(len);
        run -= static_cast<size_t>(len);
        i += static_cast<size_t>(len);
      }
    }
  }
};

bool WriteCompressed(Out* o, const uint8_t* rgb, int width, int height) {
  const size_t stride = static_cast<size_t>(width) * 3;
  uint8_t* rows = static_cast<uint8_t*>(malloc(3 * (stride + 1)));
  Deflater* d = static_cast<Deflater*>(malloc(sizeof(Deflater)));
  if (rows == nullptr || d == nullptr) {
    free(rows);
    free(d);
    return false;
  }
  d->out = o, d->used = 0, d->bits = 0, d->nbits = 0;
  d->Byte(0x78), d->Byte(0x01);
  d->Bits(1, 1);  // BFINAL: one block
  d->Bits(1, 2);  // BTYPE 01: fixed Huffman codes
  uint32_t adler = 1;
  uint8_t* sub = rows;
  uint8_t* up = rows + stride + 1;
  for (int y = 0; y < height; ++y) {
    const uint8_t* cur = rgb + static_cast<size_t>(y) * stride;
    const uint8_t* above = y > 0 ? cur - stride : nullptr;
    sub[0] = 1, up[0] = 2;
    unsigned long cost_sub = 0, cost_up = 0;
    for (size_t x = 0; x < stride; ++x) {
      const uint8_t left = x >= 3 ? cur[x - 3] : 0;
      sub[1 + x] = static_cast<uint8_t>(cur[x] - left);
      up[1 + x] = static_cast<uint8_t>(cur[x] - (above != nullptr ? above[x] : 0));
      // Small signed values compress best: cost |v| as a signed byte.
      cost_sub += sub[1 + x] < 128 ? sub[1 + x] : 256u - sub[1 + x];
      cost_up += up[1 + x] < 128 ? up[1 + x] : 256u - up[1 + x];
    }
    const uint8_t* row = cost_up < cost_sub ? up : sub;
    adler = Png_Adler32(adler, row, stride + 1);
    d->Data(row, stride + 1);
  }
  d->Literal(256);  // end of block
  if (d->nbits > 0) d->Bits(0, 8 - d->nbits);
  uint8_t tail[4];
  Be32(tail, adler);
  for (uint8_t b : tail) d->Byte(b);
  d->Flush();
  free(rows);
  free(d);
  return true;
}

bool WriteStored(Out* o, const uint8_t* rgb, int width, int height) {
  const size_t row = static_cast<size_t>(width) * 3 + 1;
  const size_t raw = row * static_cast<size_t>(height);
  const size_t blocks = (raw + kStoredMax - 1) / kStoredMax;
  const size_t zlen = 2 + raw + 5 * blocks + 4;
  if (zlen > 0x7fffffffu) return false;
  o->BeginChunk("IDAT", static_cast<uint32_t>(zlen));
  const uint8_t zhead[2] = {0x78, 0x01};
  o->Put(zhead, 2);
  uint32_t adler = 1;
  size_t done = 0;      // raw bytes written so far
  size_t in_block = 0;  // bytes left in the current stored block
  const uint8_t zero = 0;
  auto raw_put = [&](const uint8_t* p, size_t n) {
    while (n > 0) {
      if (in_block == 0) {
        const size_t len = raw - done < kStoredMax ? raw - done : kStoredMax;
        const bool final = done + len == raw;
        const uint8_t h[5] = {static_cast<uint8_t>(final ? 1 : 0), static_cast<uint8_t>(len),
                              static_cast<uint8_t>(len >> 8), static_cast<uint8_t>(~len),
                              static_cast<uint8_t>(~len >> 8)};
        o->Put(h, 5);
        in_block = len;
      }
      const size_t k = n < in_block ? n : in_block;
      o->Put(p, k);
      adler = Png_Adler32(adler, p, k);
      p += k, n -= k, in_block -= k, done += k;
    }
  };
  for (int y = 0; y < height; ++y) {
    raw_put(&zero, 1);
    raw_put(rgb + static_cast<size_t>(y) * width * 3, row - 1);
  }
  uint8_t tail[4];
  Be32(tail, adler);
  o->Put(tail, 4);
  o->EndChunk();
  return true;
}

}  // namespace

uint32_t Png_Crc32(uint32_t crc, const uint8_t* data, size_t n) {
  uint32_t c = crc ^ 0xffffffffu;
  for (size_t i = 0; i < n; ++i) c = kCrc.v[(c ^ data[i]) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

uint32_t Png_Adler32(uint32_t adler, const uint8_t* data, size_t n) {
  uint32_t a = adler & 0xffff, b = adler >> 16;
  while (n > 0) {
    // 5552 bytes keep b below 2^32 before the reduction (RFC 1950's NMAX).
    const size_t chunk = n < 5552 ? n : 5552;
    for (size_t i = 0; i < chunk; ++i) {
      a += data[i];
      b += a;
    }
    a %= 65521, b %= 65521;
    data += chunk, n -= chunk;
  }
  return b << 16 | a;
}

bool Png_WriteRgb(const char* path, const uint8_t* rgb, int width, int height, char* error,
                  size_t error_size, PngMode mode) {
  if (width <= 0 || height <= 0) {
    snprintf(error, error_size, "%s: empty image", path);
    return false;
  }
  FILE* f = fopen(path, "wb");
  if (f == nullptr) {
    snprintf(error, error_size, "%s: cannot write: %s", path, strerror(errno));
    return false;
  }
  Out o{f, 0, true};
  o.Put(kSignature, 8, false);
  uint8_t ihdr[13];
  Be32(ihdr, static_cast<uint32_t>(width));
  Be32(ihdr + 4, static_cast<uint32_t>(height));
  ihdr[8] = 8;   // bit depth
  ihdr[9] = 2;   // colour type: RGB
  ihdr[10] = 0;  // deflate
  ihdr[11] = 0;  // filter method 0
  ihdr[12] = 0;  // no interlace
  o.Chunk("IHDR", ihdr, 13);
  const bool body = mode == PngMode::kStored ? WriteStored(&o, rgb, width, height)
                                             : WriteCompressed(&o, rgb, width, height);
  o.Chunk("IEND", nullptr, 0);
  const bool closed = fclose(f) == 0;
  if (!body) {
    snprintf(error, error_size, "%s: image too large", path);
    return false;
  }
  if (!o.ok || !closed) {
    snprintf(error, error_size, "%s: write failed: %s", path, strerror(errno));
    return false;
  }
  return true;
}

namespace {

// Inflates stored and fixed-Huffman deflate blocks (what Png_WriteRgb writes).
struct Inflater {
  const uint8_t* in;
  size_t n, pos;
  uint32_t bits;
  int nbits;
  bool bad;
  uint32_t Bits(int count) {  // LSB first
    while (nbits < count) {
      if (pos >= n) {
        bad = true;
        return 0;
      }
      bits |= static_cast<uint32_t>(in[pos++]) << nbits;
      nbits += 8;
    }
    const uint32_t v = bits & ((1u << count) - 1);
    bits >>= count;
    nbits -= count;
    return v;
  }
  int Symbol() {  // fixed literal/length code
    uint32_t code = 0;
    for (int i = 0; i < 7; ++i) code = code << 1 | Bits(1);
    if (code <= 0x17) return 256 + static_cast<int>(code);
    code = code << 1 | Bits(1);
    if (code >= 0x30 && code <= 0xbf) return static_cast<int>(code - 0x30);
    if (code >= 0xc0 && code <= 0xc7) return 280 + static_cast<int>(code - 0xc0);
    code = code << 1 | Bits(1);
    return 144 + static_cast<int>(code - 0x190);
  }
  bool Run(uint8_t* out, size_t cap, size_t* produced) {
    size_t o = 0;
    bool final = false;
    while (!final && !bad) {
      final = Bits(1) != 0;
      const uint32_t type = Bits(2);
      if (type == 0) {
        bits = 0, nbits = 0;  // to the byte boundary
        if (pos + 4 > n) return false;
        const size_t len = static_cast<size_t>(in[pos] | in[pos + 1] << 8);
        const size_t nlen = static_cast<size_t>(in[pos + 2] | in[pos + 3] << 8);
        pos += 4;
        if ((len ^ nlen) != 0xffff || pos + len > n || o + len > cap) return false;
        memcpy(out + o, in + pos, len);
        pos += len, o += len;
      } else if (type == 1) {
        for (;;) {
          const int sym = Symbol();
          if (bad || sym > 285) return false;
          if (sym < 256) {
            if (o >= cap) return false;
            out[o++] = static_cast<uint8_t>(sym);
            continue;
          }
          if (sym == 256) break;
          const int k = sym - 257;
          const size_t len = kLengthBase[k] + Bits(kLengthExtra[k]);
          uint32_t dc = 0;
          for (int i = 0; i < 5; ++i) dc = dc << 1 | Bits(1);
          if (dc > 29) return false;
          const size_t dist = kDistBase[dc] + Bits(kDistExtra[dc]);
          if (bad || dist > o || o + len > cap) return false;
          for (size_t i = 0; i < len; ++i, ++o) out[o] = out[o - dist];
        }
      } else {
        return false;  // dynamic Huffman codes: not what this writer makes
      }
    }
    *produced = o;
    return !bad;
  }
};

}  // namespace

bool Png_ReadRgb(const char* path, uint8_t* rgb, size_t capacity, int* width, int* height,
                 char* error, size_t error_size) {
  FILE* f = fopen(path, "rb");
  if (f == nullptr) {
    snprintf(error, error_size, "%s: cannot open: %s", path, strerror(errno));
    return false;
  }
  fseek(f, 0, SEEK_END);
  const long size = ftell(f);
  fseek(f, 0, SEEK_SET);
  uint8_t* file = size > 0 ? static_cast<uint8_t*>(malloc(static_cast<size_t>(size))) : nullptr;
  const bool got =
      file != nullptr && fread(file, 1, static_cast<size_t>(size), f) == static_cast<size_t>(size);
  fclose(f);
  uint8_t* z = nullptr;    // the IDAT chunks' data, joined
  uint8_t* raw = nullptr;  // inflated: filter byte + row, per row
  bool ok = false;
  do {
    const size_t len = static_cast<size_t>(size);
    if (!got || len < 8 + 25 || memcmp(file, kSignature, 8) != 0) {
      snprintf(error, error_size, "%s: not a PNG file", path);
      break;
    }
    size_t pos = 8, zlen = 0;
    uint32_t w = 0, h = 0;
    bool header = false, end = false, bad = false;
    z = static_cast<uint8_t*>(malloc(len));
    while (!end && !bad && z != nullptr) {
      if (pos + 12 > len) {
        bad = true;
        break;
      }
      const uint32_t n = GetBe32(file + pos);
      const uint8_t* type = file + pos + 4;
      if (n > len - pos - 12) {
        bad = true;
        break;
      }
      if (Png_Crc32(0, type, 4 + n) != GetBe32(file + pos + 8 + n)) {
        snprintf(error, error_size, "%s: bad CRC in a %.4s chunk", path,
                 reinterpret_cast<const char*>(type));
        bad = true;
        break;
      }
      const uint8_t* data = file + pos + 8;
      if (memcmp(type, "IHDR", 4) == 0 && n == 13) {
        w = GetBe32(data), h = GetBe32(data + 4);
        header = data[8] == 8 && data[9] == 2 && data[10] == 0 && data[11] == 0 && data[12] == 0;
      } else if (memcmp(type, "IDAT", 4) == 0) {
        memcpy(z + zlen, data, n);
        zlen += n;
      } else if (memcmp(type, "IEND", 4) == 0) {
        end = true;
      }
      pos += 12 + n;
    }
    if (bad) {
      if (strstr(error, "CRC") == nullptr) snprintf(error, error_size, "%s: damaged chunks", path);
      break;
    }
    if (!header || w == 0 || h == 0 || w > 16384 || h > 16384 || !end) {
      snprintf(error, error_size, "%s: not an 8-bit RGB PNG", path);
      break;
    }
    const size_t stride = static_cast<size_t>(w) * 3;
    if (stride * h > capacity) {
      snprintf(error, error_size, "%s: image larger than the buffer", path);
      break;
    }
    const size_t total = (stride + 1) * h;
    raw = static_cast<uint8_t*>(malloc(total));
    if (zlen < 6 || (z[0] & 0x0f) != 8 || raw == nullptr) {
      snprintf(error, error_size, "%s: bad zlib header", path);
      break;
    }
    Inflater inf{z + 2, zlen - 2, 0, 0, 0, false};
    size_t produced = 0;
    if (!inf.Run(raw, total, &produced) || produced != total) {
      snprintf(error, error_size, "%s: image data is not what Png_WriteRgb writes", path);
      break;
    }
    const size_t tail = 2 + inf.pos;
    if (tail + 4 > zlen || GetBe32(z + tail) != Png_Adler32(1, raw, total)) {
      snprintf(error, error_size, "%s: bad Adler-32", path);
      break;
    }
    bool filters_ok = true;
    for (uint32_t y = 0; y < h && filters_ok; ++y) {
      const uint8_t* src = raw + y * (stride + 1);
      uint8_t* dst = rgb + y * stride;
      const uint8_t* above = y > 0 ? dst - stride : nullptr;
      for (size_t x = 0; x < stride; ++x) {
        const uint8_t v = src[1 + x];
        switch (src[0]) {
          case 0:
            dst[x] = v;
            break;
          case 1:
            dst[x] = static_cast<uint8_t>(v + (x >= 3 ? dst[x - 3] : 0));
            break;
          case 2:
            dst[x] = static_cast<uint8_t>(v + (above != nullptr ? above[x] : 0));
            break;
          default:
            filters_ok = false;
            break;
        }
      }
    }
    if (!filters_ok) {
      snprintf(error, error_size, "%s: a row filter other than None, Sub or Up", path);
      break;
    }
    *width = static_cast<int>(w), *height = static_cast<int>(h);
    ok = true;
  } while (false);
  free(file);
  free(z);
  free(raw);
  return ok;
}

}  // namespace shizuku

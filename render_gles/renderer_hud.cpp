// The heads-up text (renderer_internal.h): a dynamic quad list over the 5x7 font's atlas,
// drawn in two calls (a dark box, then the glyphs).
#include <cstring>
#include <new>

#include "render_gles/render_font.h"
#include "render_gles/renderer_internal.h"

namespace shizuku {
namespace render_detail {
namespace {

int AddTextQuad(Renderer* r, int q, float x, float y, float size, int cell) {
  if (q >= kRenderHudChars) return q;
  const float u0 = static_cast<float>((cell % 16) * kFontCell) / kFontAtlasWidth;
  const float v0 = static_cast<float>((cell / 16) * kFontCell) / kFontAtlasHeight;
  const float du = static_cast<float>(kFontCell) / kFontAtlasWidth;
  const float dv = static_cast<float>(kFontCell) / kFontAtlasHeight;
  float* v = r->text_vertices + q * 16;
  const float quad[16] = {x,        y,       u0,      v0, x + size, y,  u0 + du, v0, x + size,
                          y + size, u0 + du, v0 + dv, x,  y + size, u0, v0 + dv};
  memcpy(v, quad, sizeof quad);
  return q + 1;
}

}  // namespace

// The text's vertex buffer, its index list and the font. False: out of memory.
bool Hud_Build(Renderer* r) {
  glGenBuffers(1, &r->text_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, r->text_vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof r->text_vertices, nullptr, GL_DYNAMIC_DRAW);
  // Text quads share one static index list: 0 1 2, 0 2 3 for every quad.
  uint16_t* quad_indices = new (std::nothrow) uint16_t[kRenderHudChars * 6];
  uint8_t* atlas = new (std::nothrow) uint8_t[kFontAtlasWidth * kFontAtlasHeight];
  if (quad_indices == nullptr || atlas == nullptr) {
    delete[] quad_indices;
    delete[] atlas;
    return false;
  }
  for (int q = 0; q < kRenderHudChars; ++q) {
    const uint16_t b = static_cast<uint16_t>(q * 4);
    const uint16_t list[6] = {b, static_cast<uint16_t>(b + 1), static_cast<uint16_t>(b + 2),
                              b, static_cast<uint16_t>(b + 2), static_cast<uint16_t>(b + 3)};
    for (int k = 0; k < 6; ++k) quad_indices[q * 6 + k] = list[k];
  }
  glGenBuffers(1, &r->text_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->text_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, kRenderHudChars * 6 * sizeof(uint16_t), quad_indices,
               GL_STATIC_DRAW);
  delete[] quad_indices;

  Font_BuildAtlas(atlas);
  glGenTextures(1, &r->font_texture);
  glBindTexture(GL_TEXTURE_2D, r->font_texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, kFontAtlasWidth, kFontAtlasHeight, 0, GL_LUMINANCE,
               GL_UNSIGNED_BYTE, atlas);
  delete[] atlas;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return true;
}

void Hud_Draw(Renderer* r, const char* text, int width, int height) {
  const int scale = height >= 700 ? 2 : 1;
  const float cell = static_cast<float>(kFontCell * scale);
  const float adv = static_cast<float>(kFontAdvance * scale);
  const float line = static_cast<float>(kFontLineHeight * scale);
  const float x0 = 6.0f * static_cast<float>(scale), y0 = 6.0f * static_cast<float>(scale);
  // Background: one stretched full-block cell behind the text.
  int columns = 0, lines = 0, col = 0;
  for (const char* c = text; *c != 0; ++c) {
    if (*c == '\n') {
      ++lines, col = 0;
    } else if (++col > columns) {
      columns = col;
    }
  }
  if (col > 0) ++lines;
  if (lines == 0) return;
  int q = 0;
  float x = x0, y = y0;
  for (const char* c = text; *c != 0 && q < kRenderHudChars - 1; ++c) {
    if (*c == '\n') {
      x = x0, y += line;
      continue;
    }
    const int ch = static_cast<unsigned char>(*c);
    if (ch > kFontFirst && ch < kFontFirst + kFontCount) q = AddTextQuad(r, q, x, y, cell, ch);
    x += adv;
  }
  const int glyphs = q;
  // The background quad goes last in the buffer but is drawn first.
  {
    const float pad = 3.0f * static_cast<float>(scale);
    const float bw = static_cast<float>(columns) * adv + 2 * pad;
    const float bh = static_cast<float>(lines) * line + 2 * pad;
    const float u = (static_cast<float>((kFontBlock % 16) * kFontCell) + 4) / kFontAtlasWidth;
    const float v = (static_cast<float>((kFontBlock / 16) * kFontCell) + 4) / kFontAtlasHeight;
    float* b = r->text_vertices + q * 16;
    const float quad[16] = {x0 - pad,      y0 - pad,      u, v, x0 - pad + bw, y0 - pad,      u, v,
                            x0 - pad + bw, y0 - pad + bh, u, v, x0 - pad,      y0 - pad + bh, u, v};
    memcpy(b, quad, sizeof quad);
  }
  glUseProgram(r->text.id);
  glBindBuffer(GL_ARRAY_BUFFER, r->text_vbo);
  r->bound_vbo = r->text_vbo;
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>((glyphs + 1) * 16 * sizeof(float)),
                  r->text_vertices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->text_ibo);
  glDisableVertexAttribArray(kAttribPosition);
  glDisableVertexAttribArray(kAttribNormal);
  glEnableVertexAttribArray(static_cast<GLuint>(r->text.position));
  glEnableVertexAttribArray(static_cast<GLuint>(r->text.uv));
  glVertexAttribPointer(static_cast<GLuint>(r->text.position), 2, GL_FLOAT, GL_FALSE,
                        4 * sizeof(float), nullptr);
  glVertexAttribPointer(static_cast<GLuint>(r->text.uv), 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                        reinterpret_cast<const void*>(2 * sizeof(float)));
  glUniform2f(r->text.screen, static_cast<float>(width), static_cast<float>(height));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, r->font_texture);
  glUniform1i(r->text.font, 0);
  glUniform4f(r->text.color, 0.0f, 0.0f, 0.0f, 0.45f);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT,
                 reinterpret_cast<const void*>(static_cast<uintptr_t>(glyphs) * 12));
  glUniform4f(r->text.color, 1.0f, 1.0f, 0.92f, 1.0f);
  glDrawElements(GL_TRIANGLES, glyphs * 6, GL_UNSIGNED_SHORT, nullptr);
  r->stats.draw_calls += 2;
  glDisableVertexAttribArray(static_cast<GLuint>(r->text.position));
  glDisableVertexAttribArray(static_cast<GLuint>(r->text.uv));
}

}  // namespace render_detail
}  // namespace shizuku

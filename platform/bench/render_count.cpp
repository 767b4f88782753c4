// Fragments shaded, counted with the stencil buffer (render_count.h).
#include "platform/bench/render_count.h"

#include <cstdio>
#include <cstring>
#include <new>

namespace shizuku {
namespace {

#ifndef GL_DEPTH24_STENCIL8_OES
#define GL_DEPTH24_STENCIL8_OES 0x88F0
#endif

const char* const kQuadVertex = R"(
attribute vec2 a_position;
void main() {
  gl_Position = vec4(a_position, 0.0, 1.0);
}
)";
const char* const kQuadFragment = R"(
precision mediump float;
uniform vec4 u_color;
void main() {
  gl_FragColor = u_color;
}
)";

GLuint Shader(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok) return s;
  glDeleteShader(s);
  return 0;
}

// The renderer's hook: the stencil test (and so the increment) on in the counted passes only.
void CountHook(void* user, RenderPass pass) {
  const FragmentCounter* c = static_cast<const FragmentCounter*>(user);
  if (pass != RenderPass::kEnd && c->counted[static_cast<int>(pass)]) {
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xff);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  } else {
    glDisable(GL_STENCIL_TEST);
  }
}

}  // namespace

bool FragmentCounter_Init(FragmentCounter* c, int width, int height, char* error, size_t n) {
  memset(static_cast<void*>(c), 0, sizeof *c);
  c->width = width;
  c->height = height;
  const char* ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (ext == nullptr || strstr(ext, "GL_OES_packed_depth_stencil") == nullptr) {
    snprintf(error, n, "no GL_OES_packed_depth_stencil: fragments are not counted");
    return false;
  }
  glGenFramebuffers(1, &c->framebuffer);
  // Colour in an RGBA8 texture (GLES 2.0's colour renderbuffers have at most 5 bits red).
  glGenTextures(1, &c->colour);
  glBindTexture(GL_TEXTURE_2D, c->colour);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenRenderbuffers(1, &c->depth_stencil);
  glBindRenderbuffer(GL_RENDERBUFFER, c->depth_stencil);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8_OES, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, c->framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, c->colour, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, c->depth_stencil);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            c->depth_stencil);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    snprintf(error, n, "the counting framebuffer is incomplete (0x%x)", status);
    FragmentCounter_Destroy(c);
    return false;
  }
  const GLuint vs = Shader(GL_VERTEX_SHADER, kQuadVertex);
  const GLuint fs = Shader(GL_FRAGMENT_SHADER, kQuadFragment);
  c->program = glCreateProgram();
  glAttachShader(c->program, vs);
  glAttachShader(c->program, fs);
  glBindAttribLocation(c->program, 0, "a_position");
  glLinkProgram(c->program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(c->program, GL_LINK_STATUS, &linked);
  if (!linked) {
    snprintf(error, n, "the counting program does not link");
    FragmentCounter_Destroy(c);
    return false;
  }
  c->colour_uniform = glGetUniformLocation(c->program, "u_color");
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  glGenBuffers(1, &c->quad);
  glBindBuffer(GL_ARRAY_BUFFER, c->quad);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  c->rgba = new (std::nothrow) uint8_t[static_cast<size_t>(width) * height * 4];
  if (c->rgba == nullptr) {
    snprintf(error, n, "out of memory");
    FragmentCounter_Destroy(c);
    return false;
  }
  for (bool& b : c->counted) b = true;
  return true;
}

void FragmentCounter_Destroy(FragmentCounter* c) {
  if (c->program != 0) glDeleteProgram(c->program);
  if (c->quad != 0) glDeleteBuffers(1, &c->quad);
  if (c->framebuffer != 0) glDeleteFramebuffers(1, &c->framebuffer);
  if (c->colour != 0) glDeleteTextures(1, &c->colour);
  if (c->depth_stencil != 0) glDeleteRenderbuffers(1, &c->depth_stencil);
  delete[] c->rgba;
  memset(static_cast<void*>(c), 0, sizeof *c);
}

void FragmentCounter_Begin(FragmentCounter* c, Renderer* renderer) {
  glBindFramebuffer(GL_FRAMEBUFFER, c->framebuffer);
  glStencilMask(0xff);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  Renderer_SetPassHook(renderer, CountHook, c);
}

uint64_t FragmentCounter_End(FragmentCounter* c, Renderer* renderer, uint64_t* covered, int* most) {
  Renderer_SetPassHook(renderer, nullptr, nullptr);
  // Each stencil bit's value added into red where the bit is set: red is then the count.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glUseProgram(c->program);
  glBindBuffer(GL_ARRAY_BUFFER, c->quad);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  for (int bit = 0; bit < 8; ++bit) {
    glStencilFunc(GL_EQUAL, 1 << bit, 1u << bit);
    glUniform4f(c->colour_uniform, static_cast<float>(1 << bit) / 255.0f, 0, 0, 0);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  glDisableVertexAttribArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glReadPixels(0, 0, c->width, c->height, GL_RGBA, GL_UNSIGNED_BYTE, c->rgba);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  uint64_t total = 0, hit = 0;
  int top = 0;
  const size_t pixels = static_cast<size_t>(c->width) * c->height;
  for (size_t i = 0; i < pixels; ++i) {
    const int v = c->rgba[i * 4];
    total += static_cast<uint64_t>(v);
    hit += v > 0;
    top = v > top ? v : top;
  }
  if (covered != nullptr) *covered = hit;
  if (most != nullptr) *most = top;
  return total;
}

}  // namespace shizuku

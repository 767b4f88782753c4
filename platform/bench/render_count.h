// Fragments shaded, counted on the GPU (shizuku-render-bench): the frame is drawn into a
// framebuffer object with a stencil buffer, and every fragment that passes the depth test in
// the passes counted adds one to its pixel's stencil (GL_INCR on depth pass, the stencil
// test always passing). Afterwards eight full-screen quads, one per stencil bit, add that
// bit's value into the red channel (additive blending, the stencil test selecting the
// pixels with the bit set), and one glReadPixels gives each pixel's count (up to 255).
//
// A fragment is counted where it is shaded and blended: on a GPU with early depth testing
// that is what it pays for, whatever its shader and its speed. GLES 2.0 only, but for the
// stencil and depth buffer in one (OES_packed_depth_stencil: Mesa has it); without it the
// counter says so and the bench prints no counts.
#pragma once

#include <GLES2/gl2.h>

#include <cstdint>

#include "render_gles/renderer.h"

namespace shizuku {

struct FragmentCounter {
  int width, height;
  GLuint framebuffer, colour, depth_stencil;
  GLuint program, quad;
  GLint colour_uniform;
  uint8_t* rgba;  ///< width * height * 4 bytes, the read-back
  /// Which passes add to the count (RenderPass as the index); the frame's other passes draw
  /// as usual without it.
  bool counted[kRenderPassCount];
};

/// Makes the framebuffer (w x h) and the read-back program; false, with a reason, if the
/// implementation has no packed depth-stencil buffer or the framebuffer is incomplete.
bool FragmentCounter_Init(FragmentCounter* c, int width, int height, char* error, size_t n);
void FragmentCounter_Destroy(FragmentCounter* c);

/// Binds the counter's framebuffer, clears its stencil and sets `renderer`'s pass hook so
/// that the passes in `counted` increment it; draw the frame next.
void FragmentCounter_Begin(FragmentCounter* c, Renderer* renderer);
/// After the frame: the fragments counted, and how many pixels got at least one (`covered`)
/// and the most any pixel got (`most`, 255 at most); the default framebuffer is bound again
/// and the hook removed.
uint64_t FragmentCounter_End(FragmentCounter* c, Renderer* renderer, uint64_t* covered, int* most);

}  // namespace shizuku

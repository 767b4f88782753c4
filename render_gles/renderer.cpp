// Renderer_Draw (renderer.h): the draw order, the opaque pass and the falling liquid; the
// containers are drawn by renderer_containers.cpp, the text by renderer_hud.cpp.
#include <chrono>
#include <cmath>
#include <initializer_list>

#include "render_gles/renderer_internal.h"

namespace shizuku {
namespace render_detail {

void BindMesh(Renderer* r, GLuint vbo, uint32_t base) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  r->bound_vbo = vbo;
  const uintptr_t offset = static_cast<uintptr_t>(base) * sizeof(MeshVertex);
  glVertexAttribPointer(kAttribPosition, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offset));
  glVertexAttribPointer(kAttribNormal, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offset + 12));
}

void SetMaterial(Renderer* r, const float* rgba, float alpha, const Material& m) {
  glUniform4f(r->lit->color, rgba[0], rgba[1], rgba[2], alpha);
  glUniform3f(r->lit->material, m.specular, m.shininess, m.fresnel);
}

// Switches to a lit program (no-op if it is in use).
void UseLit(Renderer* r, LitProgram* p) {
  if (r->lit == p) return;
  r->lit = p;
  glUseProgram(p->id);
}

// Back faces of the glass are lit as seen from the camera (vertex-lit program only).
void SetFlip(Renderer* r, bool back) {
  if (r->lit->flip >= 0) glUniform1f(r->lit->flip, back ? -1.0f : 1.0f);
}

void DrawPart(Renderer* r, const Part& p) {
  if (p.count == 0) return;
  BindMesh(r, r->static_vbo, p.base);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(p.count), GL_UNSIGNED_SHORT,
                 reinterpret_cast<const void*>(static_cast<uintptr_t>(p.first) * 2));
  ++r->stats.draw_calls;
}

M4 ContainerModel(const RenderContainer& c) {
  return M4_FromRotationTranslation(c.axis_x, c.axis_y, c.axis_z, c.position);
}

void SetModel(Renderer* r, const M4& m) {
  glUniformMatrix4fv(r->lit->model, 1, GL_FALSE, m.m);
}

}  // namespace render_detail

namespace {

using render_detail::BeginPass;
using render_detail::BindMesh;
using render_detail::Containers_Draw;
using render_detail::Containers_Upload;
using render_detail::DrawPart;
using render_detail::Hud_Draw;
using render_detail::kAttribNormal;
using render_detail::kAttribPosition;
using render_detail::kAttribRgb;
using render_detail::kMatLiquid;
using render_detail::kMatMetal;
using render_detail::kMatRim;
using render_detail::kMatRod;
using render_detail::kMatTable;
using render_detail::kPuddleDepth;
using render_detail::kRodColor;
using render_detail::kTableBelowGround;
using render_detail::LitProgram;
using render_detail::Part;
using render_detail::SetMaterial;
using render_detail::SetModel;
using render_detail::UseLit;

// The lowest world height of a static part drawn with container c's pose.
float LowestY(const Renderer* r, const Part& p, const RenderContainer& c) {
  float lowest = 1e30f;
  for (uint32_t k = 0; k < p.count; ++k) {
    const float* v = r->static_vertices[p.base + r->static_indices[p.first + k]].position;
    const float y = c.position.y + c.axis_x.y * v[0] + c.axis_y.y * v[1] + c.axis_z.y * v[2];
    lowest = y < lowest ? y : lowest;
  }
  return lowest;
}

// Whether the table may be drawn as a background: from an eye above its top, a plane hides
// nothing that lies above it; so it needs the depth test only when the eye is below it or
// something reaches under its top (a container pushed into it, a scene's track, the
// falling liquid's mesh in the step it lands).
bool TableIsBackground(const Renderer* r, const RenderFrame& f, V3 eye) {
  const float top = r->ground_y + kTableBelowGround;
  if (!(eye.y > top)) return false;
  const int n = f.container_count < r->container_count ? f.container_count : r->container_count;
  for (int i = 0; i < n; ++i) {
    if (LowestY(r, r->containers[i].outer, f.containers[i]) < top) return false;
  }
  if (r->layers.envelope && f.envelope != nullptr) {
    const MeshBuffer& m = *f.envelope;
    const uint32_t nv =
        m.vertex_count < r->envelope_vertices ? m.vertex_count : r->envelope_vertices;
    for (uint32_t k = 0; k < nv; ++k) {
      if (m.vertices[k].position[1] < top) return false;
    }
  }
  if (r->layers.rods) {
    const int rods = f.rod_count < r->rod_count ? f.rod_count : r->rod_count;
    for (int i = 0; i < rods; ++i) {
      // A cylinder's lowest point: its lower end's centre, less its radius across the axis.
      const float ay = f.rods[i].axis_y.y;
      const float lowest = f.rods[i].position.y - std::fabs(ay) * r->rod_half[i] -
                           r->rod_radius[i] * std::sqrt(std::fmax(0.0f, 1 - ay * ay));
      if (lowest < top) return false;
    }
  }
  return r->min_tap_y > top;
}

}  // namespace

void Renderer_Draw(Renderer* r, const RenderFrame& f, int width, int height) {
  r->stats = RenderStats{};
  const RenderLayers& L = r->layers;
  r->camera.aspect = height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f;
  const M4 view_proj = Camera_ViewProjection(r->camera);
  const V3 eye = r->camera.eye;
  const V3 forward = V3_Normalize(r->camera.target - eye);
  const V3 light = V3_Normalize({-0.35f, 0.85f, 0.45f});

  BeginPass(r, RenderPass::kClear);
  glViewport(0, 0, width, height);
  glClearColor(0.17f, 0.19f, 0.23f, 1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  glEnableVertexAttribArray(kAttribPosition);
  glEnableVertexAttribArray(kAttribNormal);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->static_ibo);
  // The vertex-lit program last: it is the one in use for the opaque pass.
  for (LitProgram* p : {&r->pixel_lit, &r->surface_lit, &r->pixel_dyed, &r->surface_dyed,
                        &r->falling_rgb, &r->vertex_lit}) {
    glUseProgram(p->id);
    glUniformMatrix4fv(p->view_proj, 1, GL_FALSE, view_proj.m);
    glUniform3f(p->eye, eye.x, eye.y, eye.z);
    glUniform3f(p->light, light.x, light.y, light.z);
    if (p->flip >= 0) glUniform1f(p->flip, 1.0f);
  }
  r->lit = &r->vertex_lit;
  const M4 identity = M4_Identity();
  SetModel(r, identity);

  // Opaque: the table, the taps and the rods.
  if (L.table) {
    BeginPass(r, RenderPass::kTable);
    const float wood[4] = {0.50f, 0.43f, 0.36f, 1};
    SetMaterial(r, wood, 1, kMatTable);
    r->stats.table_as_background = L.table_background && TableIsBackground(r, f, eye);
    if (r->stats.table_as_background) glDisable(GL_DEPTH_TEST);
    DrawPart(r, r->table);
    glEnable(GL_DEPTH_TEST);
  }
  if (L.taps) {
    BeginPass(r, RenderPass::kTaps);
    const float metal[4] = {0.62f, 0.64f, 0.68f, 1};
    const float open[4] = {0.15f, 0.75f, 0.25f, 1}, closed[4] = {0.8f, 0.18f, 0.15f, 1};
    for (int i = 0; i < r->source_count; ++i) {
      SetMaterial(r, metal, 1, kMatMetal);
      DrawPart(r, r->tap_pipe[i]);
      const bool is_open = i < f.source_count && f.source_open[i];
      SetMaterial(r, is_open ? open : closed, 1, kMatMetal);
      DrawPart(r, r->tap_knob[i]);
    }
  }
  if (L.rods && r->rod_count > 0) {
    BeginPass(r, RenderPass::kRods);
    const int rods = f.rod_count < r->rod_count ? f.rod_count : r->rod_count;
    SetMaterial(r, kRodColor, 1, kMatRod);
    for (int i = 0; i < rods; ++i) {
      const RenderRod& rod = f.rods[i];
      SetModel(r, M4_FromRotationTranslation(rod.axis_x, rod.axis_y, rod.axis_z, rod.position));
      DrawPart(r, r->rods[i]);
    }
    SetModel(r, identity);
  }

  glEnable(GL_BLEND);
  UseLit(r, &r->pixel_lit);
  SetModel(r, identity);
  // The puddle: a disc on the table whose area is the spilled volume over a fixed depth.
  if (L.puddle && f.ground_ml > 0.05f) {
    BeginPass(r, RenderPass::kPuddle);
    const float radius = std::sqrt(f.ground_ml / (kPuddleDepth * 3.14159265f));
    SetModel(r,
             M4_TranslateScale({f.puddle_x, r->ground_y + 0.03f, f.puddle_z}, {radius, 1, radius}));
    float dyed[4];
    const float* colour = r->palette.stream;
    if (f.puddle_dyed) {
      const float mix[4] = {f.puddle_mix[0], f.puddle_mix[1], f.puddle_mix[2], colour[3]};
      Render_LiquidColour(mix, dyed);
      colour = dyed;
    }
    SetMaterial(r, colour, 0.8f, kMatLiquid);
    DrawPart(r, r->puddle);
    SetModel(r, identity);
  }

  // Falling liquid: the envelope meshes, world coordinates. Drawn before the containers,
  // with depth, so that glass in front of a stream tints it.
  if (L.envelope && f.envelope != nullptr && f.envelope->index_count > 0) {
    BeginPass(r, RenderPass::kFalling);
    std::chrono::steady_clock::time_point pass_start;
    if (r->time_falling_pass) {
      glFinish();
      pass_start = std::chrono::steady_clock::now();
    }
    const MeshBuffer& m = *f.envelope;
    const uint32_t nv =
        m.vertex_count < r->envelope_vertices ? m.vertex_count : r->envelope_vertices;
    const uint32_t ni = m.index_count < r->envelope_indices ? m.index_count : r->envelope_indices;
    glBindBuffer(GL_ARRAY_BUFFER, r->envelope_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(nv * sizeof(MeshVertex)),
                    m.vertices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->envelope_ibo);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(ni * sizeof(uint16_t)),
                    m.indices);
    // With a colour per vertex (and a buffer for them: a `color` scene), each particle in its
    // own mixture's colour: the vertex colours as a third attribute, the palette's alpha.
    const bool per_vertex = f.falling_rgba != nullptr && r->envelope_rgb_vbo != 0;
    if (per_vertex) {
      glBindBuffer(GL_ARRAY_BUFFER, r->envelope_rgb_vbo);
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(nv * 4), f.falling_rgba);
      glVertexAttribPointer(kAttribRgb, 3, GL_UNSIGNED_BYTE, GL_TRUE, 4, nullptr);
      glEnableVertexAttribArray(kAttribRgb);
      UseLit(r, &r->falling_rgb);
      SetModel(r, identity);
    }
    BindMesh(r, r->envelope_vbo, 0);
    float dyed[4];
    const float* stream = r->palette.stream;
    if (f.falling_dyed && !per_vertex) {
      const float mix[4] = {f.falling_mix[0], f.falling_mix[1], f.falling_mix[2], stream[3]};
      Render_LiquidColour(mix, dyed);
      dyed[3] = stream[3];
      stream = dyed;
    }
    SetMaterial(r, stream, stream[3] > 0.7f ? stream[3] : 0.7f,
                f.conventional ? kMatRim : kMatLiquid);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(ni), GL_UNSIGNED_SHORT, nullptr);
    ++r->stats.draw_calls;
    if (per_vertex) {
      glDisableVertexAttribArray(kAttribRgb);
      UseLit(r, &r->pixel_lit);
      r->stats.falling_per_particle = true;
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->static_ibo);
    r->stats.envelope_vertices = nv;
    r->stats.envelope_segments_dropped = m.segments_dropped;
    if (r->time_falling_pass) {
      glFinish();
      r->stats.falling_pass_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                     std::chrono::steady_clock::now() - pass_start)
                                     .count();
    }
  }

  // The containers from the farthest to the nearest, each with its liquid.
  BeginPass(r, RenderPass::kUpload);
  Containers_Upload(r, f);
  Containers_Draw(r, f, eye, forward);
  UseLit(r, &r->vertex_lit);
  SetModel(r, identity);

  if (L.hud && f.hud != nullptr && f.hud[0] != 0) {
    BeginPass(r, RenderPass::kHud);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    Hud_Draw(r, f.hud, width, height);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
  }
  glDisableVertexAttribArray(kAttribPosition);
  glDisableVertexAttribArray(kAttribNormal);
  glDisable(GL_BLEND);
  BeginPass(r, RenderPass::kEnd);
}

}  // namespace shizuku

// What the renderer derives from a scene description without GL: colours and the default
// camera.
#include <cmath>

#include "render_gles/render_geometry.h"
#include "render_gles/renderer.h"

namespace shizuku {
namespace {

float E6(Dec d) {
  return static_cast<float>(static_cast<double>(d.e6) / 1e6);
}

void SetRgba(float* out, const Rgba& c) {
  out[0] = E6(c.r), out[1] = E6(c.g), out[2] = E6(c.b), out[3] = E6(c.a);
}

// The direction of a local +y axis tilted by theta (about z) and phi (about x), degrees
// (CONTRACT.md: spin, then phi, then theta; the spin leaves the axis where it is).
V3 RodAxis(Dec theta, Dec phi) {
  const float t = E6(theta) * 3.14159265f / 180.0f, f = E6(phi) * 3.14159265f / 180.0f;
  return {-std::cos(f) * std::sin(t), std::cos(f) * std::cos(t), std::sin(f)};
}

}  // namespace

// Liquid is drawn denser and more saturated than its colour: a pale water colour (the
// scenes' default, 0.8 0.9 1) would otherwise look grey against the table.
void Render_LiquidColour(const float* c, float* out) {
  const float luma = 0.3f * c[0] + 0.59f * c[1] + 0.11f * c[2];
  for (int k = 0; k < 3; ++k) {
    const float v = (luma + (c[k] - luma) * 2.5f) * 0.85f;
    out[k] = v < 0 ? 0 : v > 1 ? 1 : v;
  }
  out[3] = c[3] > 0.6f ? c[3] : 0.6f;
}

RenderPalette Render_Palette(const SceneDesc& scene) {
  RenderPalette p{};
  float source_mean[4] = {0, 0, 0, 0};
  for (int i = 0; i < scene.source_count; ++i) {
    float c[4];
    SetRgba(c, scene.sources[i].color);
    for (int k = 0; k < 4; ++k) source_mean[k] += c[k] / static_cast<float>(scene.source_count);
  }
  for (int i = 0; i < scene.container_count; ++i) {
    float c[4];
    SetRgba(c, scene.containers[i].color);
    for (int k = 0; k < 4; ++k) p.glass[i][k] = c[k];
    if ((scene.features & kFeatureColor) != 0) {
      // With dyes a container's `color` is its liquid's (CONTRACT.md): the glass itself is
      // clear, tinted as a pale water glass, with the scene's A as its opacity hint.
      p.glass[i][0] = 0.85f, p.glass[i][1] = 0.93f, p.glass[i][2] = 1.0f;
    }
    // The liquid comes from the taps; without taps it is the container's own colour.
    Render_LiquidColour(scene.source_count > 0 ? source_mean : c, p.liquid[i]);
  }
  if (scene.source_count > 0) {
    Render_LiquidColour(source_mean, p.stream);
  } else if (scene.container_count > 0) {
    for (int k = 0; k < 4; ++k) p.stream[k] = p.liquid[0][k];
  } else {
    p.stream[0] = 0.6f, p.stream[1] = 0.75f, p.stream[2] = 0.95f, p.stream[3] = 0.6f;
  }
  if (p.stream[3] < 0.55f) p.stream[3] = 0.55f;
  return p;
}

Camera Render_DefaultCamera(const SceneDesc& scene, int width, int height) {
  // Bounds of everything the scene places: containers and rods where they start and wherever
  // their tracks take them, and the taps.
  V3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  auto add = [&](V3 p, float r) {
    lo = {std::fmin(lo.x, p.x - r), std::fmin(lo.y, p.y - r), std::fmin(lo.z, p.z - r)};
    hi = {std::fmax(hi.x, p.x + r), std::fmax(hi.y, p.y + r), std::fmax(hi.z, p.z + r)};
  };
  for (int i = 0; i < scene.container_count; ++i) {
    const ContainerDesc& c = scene.containers[i];
    const float r = ContainerGeom_BoundingRadius(ContainerGeom_FromDesc(c));
    add({E6(c.position.x), E6(c.position.y), E6(c.position.z)}, r);
    for (int k = 0; k < c.track_count; ++k) {
      const TrackKey& key = scene.track_keys[c.track_first + k];
      add({E6(key.position.x), E6(key.position.y), E6(key.position.z)}, r);
    }
  }
  for (int i = 0; i < scene.source_count; ++i) {
    const SourceDesc& s = scene.sources[i];
    add({E6(s.position.x), E6(s.position.y) + 2, E6(s.position.z)}, 2);
  }
  // Rods: both ends of the axis, where it starts and at each key of its track.
  for (int i = 0; i < scene.rod_count; ++i) {
    const RodDesc& d = scene.rods[i];
    const float half = E6(d.length) * 0.5f, r = E6(d.radius);
    auto add_rod = [&](const Dec3& at, Dec theta, Dec phi) {
      const V3 c{E6(at.x), E6(at.y), E6(at.z)};
      const V3 axis = RodAxis(theta, phi);
      add(c + axis * half, r);
      add(c - axis * half, r);
    };
    add_rod(d.position, d.theta, d.phi);
    for (int k = 0; k < d.track_count; ++k) {
      const TrackKey& key = scene.track_keys[d.track_first + k];
      add_rod(key.position, key.theta, key.phi);
    }
  }
  const float ground = E6(scene.ground_y);
  if (lo.x > hi.x) lo = {-10, ground, -10}, hi = {10, ground + 20, 10};
  lo.y = std::fmin(lo.y, ground);
  Camera cam{};
  cam.up = {0, 1, 0};
  cam.fov_y = 40.0f * 3.14159265f / 180.0f;
  cam.aspect = height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f;
  cam.target = (lo + hi) * 0.5f;
  const float pitch = 20.0f * 3.14159265f / 180.0f;
  const V3 size = hi - lo;
  // The nearest distance at which every corner of the bounds is inside the picture, with a
  // margin (bisection on the projected corners).
  float near_d = 1, far_d = 40 * (V3_Length(size) + 10);
  for (int it = 0; it < 40; ++it) {
    const float d = 0.5f * (near_d + far_d);
    cam.eye = Camera_OrbitEye(cam.target, d, 0, pitch);
    cam.z_near = 1, cam.z_far = 10 * d;
    bool fits = true;
    for (int k = 0; k < 8 && fits; ++k) {
      const V3 p{(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z};
      float w = 0;
      const V3 clip = M4_MulPoint(Camera_ViewProjection(cam), p, &w);
      fits = w > 0 && std::fabs(clip.x / w) < 0.9f && std::fabs(clip.y / w) < 0.86f;
    }
    if (fits) {
      far_d = d;
    } else {
      near_d = d;
    }
  }
  cam.eye = Camera_OrbitEye(cam.target, far_d, 0, pitch);
  cam.z_near = std::fmax(1.0f, far_d * 0.05f);
  cam.z_far = far_d * 6 + 200;
  return cam;
}

}  // namespace shizuku

// The renderer's own small float math: 3-vectors, column-major 4x4 matrices, a look-at
// camera with a perspective projection, and projection of world points to pixels. No glm.
//
// Matrices are column-major (m[col * 4 + row]), as glUniformMatrix4fv wants them with
// transpose = GL_FALSE. Pixels: (0, 0) is the top-left corner of the image, y down.
#pragma once

#include <cmath>

namespace shizuku {

struct V3 {
  float x, y, z;
};

inline V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V3 operator*(V3 a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
inline float V3_Dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 V3_Cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float V3_Length(V3 a) {
  return std::sqrt(V3_Dot(a, a));
}
inline V3 V3_Normalize(V3 a) {
  const float l = V3_Length(a);
  return l > 0 ? a * (1.0f / l) : V3{0, 0, 0};
}

struct M4 {
  float m[16];
};

inline M4 M4_Identity() {
  M4 r{};
  r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1;
  return r;
}

inline M4 M4_Mul(const M4& a, const M4& b) {
  M4 r{};
  for (int c = 0; c < 4; ++c) {
    for (int row = 0; row < 4; ++row) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a.m[k * 4 + row] * b.m[c * 4 + k];
      r.m[c * 4 + row] = s;
    }
  }
  return r;
}

/// A rigid transform: rotation columns (images of the x, y, z axes) and a translation.
inline M4 M4_FromRotationTranslation(V3 c0, V3 c1, V3 c2, V3 t) {
  M4 r{};
  r.m[0] = c0.x, r.m[1] = c0.y, r.m[2] = c0.z;
  r.m[4] = c1.x, r.m[5] = c1.y, r.m[6] = c1.z;
  r.m[8] = c2.x, r.m[9] = c2.y, r.m[10] = c2.z;
  r.m[12] = t.x, r.m[13] = t.y, r.m[14] = t.z, r.m[15] = 1;
  return r;
}

/// Translation by t, then scale by s per axis (scale applied first).
inline M4 M4_TranslateScale(V3 t, V3 s) {
  M4 r{};
  r.m[0] = s.x, r.m[5] = s.y, r.m[10] = s.z;
  r.m[12] = t.x, r.m[13] = t.y, r.m[14] = t.z, r.m[15] = 1;
  return r;
}

/// M p for a point (w = 1); returns clip coordinates x, y, z and w in `w`.
inline V3 M4_MulPoint(const M4& a, V3 p, float* w) {
  const float* m = a.m;
  if (w != nullptr) *w = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12],
          m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

/// A look-at camera with a perspective projection (right-handed, OpenGL clip space).
struct Camera {
  V3 eye;        ///< cm, world
  V3 target;     ///< cm, world: the point looked at
  V3 up;         ///< world up hint
  float fov_y;   ///< radians, vertical field of view
  float aspect;  ///< width / height
  float z_near;  ///< cm
  float z_far;   ///< cm
};

inline M4 Camera_View(const Camera& c) {
  const V3 f = V3_Normalize(c.target - c.eye);
  const V3 s = V3_Normalize(V3_Cross(f, c.up));
  const V3 u = V3_Cross(s, f);
  M4 r = M4_Identity();
  r.m[0] = s.x, r.m[4] = s.y, r.m[8] = s.z;
  r.m[1] = u.x, r.m[5] = u.y, r.m[9] = u.z;
  r.m[2] = -f.x, r.m[6] = -f.y, r.m[10] = -f.z;
  r.m[12] = -V3_Dot(s, c.eye);
  r.m[13] = -V3_Dot(u, c.eye);
  r.m[14] = V3_Dot(f, c.eye);
  return r;
}

inline M4 Camera_Projection(const Camera& c) {
  const float t = 1.0f / std::tan(c.fov_y * 0.5f);
  M4 r{};
  r.m[0] = t / c.aspect;
  r.m[5] = t;
  r.m[10] = (c.z_far + c.z_near) / (c.z_near - c.z_far);
  r.m[11] = -1;
  r.m[14] = 2 * c.z_far * c.z_near / (c.z_near - c.z_far);
  return r;
}

inline M4 Camera_ViewProjection(const Camera& c) {
  return M4_Mul(Camera_Projection(c), Camera_View(c));
}

/// The pixel (x right, y down from the top-left corner) where world point p appears in an
/// image of width x height; false if p is behind the camera.
inline bool Camera_Project(const Camera& c, V3 p, int width, int height, float* px, float* py) {
  float w = 0;
  const V3 clip = M4_MulPoint(Camera_ViewProjection(c), p, &w);
  if (!(w > 1e-6f)) return false;
  *px = (clip.x / w * 0.5f + 0.5f) * static_cast<float>(width);
  *py = (0.5f - clip.y / w * 0.5f) * static_cast<float>(height);
  return true;
}

/// The ray from the eye through pixel (px, py) of a width x height image (unit direction).
inline void Camera_Ray(const Camera& c, float px, float py, int width, int height, V3* origin,
                       V3* dir) {
  const V3 f = V3_Normalize(c.target - c.eye);
  const V3 s = V3_Normalize(V3_Cross(f, c.up));
  const V3 u = V3_Cross(s, f);
  const float t = std::tan(c.fov_y * 0.5f);
  const float nx = (px / static_cast<float>(width)) * 2 - 1;
  const float ny = 1 - (py / static_cast<float>(height)) * 2;
  *origin = c.eye;
  *dir = V3_Normalize(f + s * (nx * t * c.aspect) + u * (ny * t));
}

/// Eye position of an orbit about `target`: `distance` cm away, `yaw` radians about world y
/// (0: looking along -z), `pitch` radians above the horizontal.
inline V3 Camera_OrbitEye(V3 target, float distance, float yaw, float pitch) {
  return {target.x + distance * std::cos(pitch) * std::sin(yaw),
          target.y + distance * std::sin(pitch),
          target.z + distance * std::cos(pitch) * std::cos(yaw)};
}

}  // namespace shizuku

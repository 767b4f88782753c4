// From input to container poses: the mapping shared by the mouse, touch and the tracker,
// kept apart from any window so that tests drive it with rays and numbers.
//
// What input moves are the scene's *objects*: its containers (index i < container_count)
// followed by its stirring rods (index container_count + k for rod k); only movable ones
// are picked or selected. A drag moves the selected object in the vertical plane through its
// centre that faces the camera; tilting adds to theta (about z) and phi (about x); a tracker
// sets the pose outright. Objects are kept above the table (their lowest outer point at
// ground_y or higher; a rod is a solid cylinder). Every change comes out as an InputRecord (a
// `pose` command for a container, a `rod` command for a rod, with exact decimal numbers),
// which the program logs and applies with Input_Apply: the live run and a replay of its log
// apply the very same numbers.
#pragma once

#include <cstdint>

#include "platform/input/input_log.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {

struct ControlRay {
  double origin[3];  ///< cm, world
  double dir[3];     ///< unit
};

/// Containers first, then rods: the objects input can select.
constexpr int kMaxControlObjects = kMaxContainers + kMaxRods;
/// A rod is picked by a ray passing within this many cm of its axis (or its radius, if
/// larger): a thin rod is hard to hit on the screen.
constexpr double kRodPickCm = 1.0;

struct Control {
  int container_count;
  int rod_count;     ///< objects container_count .. container_count + rod_count - 1
  int object_count;  ///< container_count + rod_count
  bool movable[kMaxControlObjects];
  double radius[kMaxControlObjects];  ///< cm, bounding sphere about C (picking)
  Shape shape[kMaxControlObjects];    ///< a rod: kCylinder
  double wall[kMaxControlObjects];    ///< a rod: 0
  /// Revolution shapes: the outer surface's rings, bottom first: the outer bottom's edge,
  /// then one per profile point (inner radius + wall). y along the axis from C, r outer.
  /// A rod: its two end discs (-length/2 and +length/2, its radius).
  int ring_count[kMaxControlObjects];
  double ring_y[kMaxControlObjects][kMaxProfilePoints + 1];
  double ring_r[kMaxControlObjects][kMaxProfilePoints + 1];
  double half[kMaxControlObjects][3];  ///< box inner half extents
  double ground_y;

  int selected;                       ///< object index; -1: none movable
  double pos[kMaxControlObjects][3];  ///< cm, the pose input works from
  double ang[kMaxControlObjects][3];  ///< degrees: theta, phi, psi
  bool held[kMaxControlObjects];      ///< input has set its pose (the world no longer tracks it)

  bool dragging;
  double plane_normal[3];  ///< the drag plane through the grab point
  double plane_d;
  double offset[3];  ///< C minus the grab point
};

/// Object i is a rod (its rod index is i - container_count).
inline bool Control_IsRod(const Control* c, int i) {
  return i >= c->container_count && i < c->object_count;
}

void Control_Init(Control* c, const SceneDesc& scene);
/// After a reset: nothing is held, the selection stays.
void Control_Reset(Control* c);

/// Copies the world's poses of the containers and rods input does not hold.
template <class R>
void Control_Sync(Control* c, const World<R>& w) {
  auto copy = [c](int i, const Pose<R>& p) {
    c->pos[i][0] = ToDouble(p.position.x);
    c->pos[i][1] = ToDouble(p.position.y);
    c->pos[i][2] = ToDouble(p.position.z);
    c->ang[i][0] = Angle_ToDegrees(p.theta);
    c->ang[i][1] = Angle_ToDegrees(p.phi);
    c->ang[i][2] = Angle_ToDegrees(p.psi);
  };
  for (int i = 0; i < c->container_count && i < w.container_count(); ++i) {
    if (!c->held[i]) copy(i, w.container(i).pose);
  }
  for (int k = 0; k < c->rod_count && k < w.rod_count(); ++k) {
    if (!c->held[c->container_count + k]) copy(c->container_count + k, w.rod(k).pose);
  }
}

/// The movable object under the ray, or -1: a rod whose axis the ray passes within its pick
/// distance (kRodPickCm) of, nearest first; else the container whose bounding sphere the ray
/// meets nearest. A rod wins over the container it stands in: it is the smaller target.
int Control_Pick(const Control* c, const ControlRay& ray);
/// Tab: the next movable object (containers, then rods, then round again).
void Control_CycleSelection(Control* c);
/// The selected object's name (the scene's), or "" with nothing selected.
const char* Control_SelectedName(const Control* c, const SceneDesc& scene);

/// Starts a drag of the selected object: the ray through the pointer, and the camera's
/// viewing direction (the plane faces it). False if nothing is selected.
bool Control_BeginDrag(Control* c, const ControlRay& ray, const double view_dir[3]);
/// The pointer moved: a pose (or rod) command for the dragged object into `out`.
bool Control_Drag(Control* c, const ControlRay& ray, InputRecord* out);
void Control_EndDrag(Control* c);
/// Adds to the selected object's tilt (degrees; theta > 0 tips its top towards -x,
/// phi > 0 towards +z), each kept within +-180.
bool Control_Tilt(Control* c, double dtheta, double dphi, InputRecord* out);
/// Sets object i's pose outright (the tracker), kept above the table.
bool Control_SetPose(Control* c, int i, const double pos[3], const double ang[3], InputRecord* out);

/// The lowest y of object i's outer surface at a pose (cm): its lowest box corner, or its
/// lowest outer ring (the outer surface is straight between rings, so one of them holds it).
double Control_LowestPoint(const Control* c, int i, const double pos[3], const double ang[3]);

/// Applies a pose, rod or tap command to the world (reset, splash and end are the caller's).
/// Returns false if the world refused it (not movable, no such index) or the core has no
/// input path.
template <class R>
bool Input_Apply(World<R>* w, const InputRecord& r) {
  if (r.kind == InputKind::kTap) {
    if (r.index < 0 || r.index >= w->source_count()) return false;
    w->SetSourceOpen(r.index, r.on);
    return true;
  }
  if (r.kind != InputKind::kPose && r.kind != InputKind::kRodPose) return false;
#if defined(SHIZUKU_HAVE_SET_POSE)
  const Vec3<R> p{FromE6<R>(r.pos_e6[0]), FromE6<R>(r.pos_e6[1]), FromE6<R>(r.pos_e6[2])};
  const Angle theta = Angle_FromDegreesE6(r.deg_e6[0]), phi = Angle_FromDegreesE6(r.deg_e6[1]),
              psi = Angle_FromDegreesE6(r.deg_e6[2]);
  if (r.kind == InputKind::kRodPose) return w->SetRodPose(r.index, p, theta, phi, psi);
  return w->SetContainerPose(r.index, p, theta, phi, psi);
#else
  // The core has no World::SetContainerPose yet: input cannot move containers.
  return false;
#endif
}

}  // namespace shizuku

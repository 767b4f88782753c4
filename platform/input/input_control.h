// From input to container poses: the mapping shared by the mouse, touch and the tracker,
// kept apart from any window so that tests drive it with rays and numbers.
//
// A drag moves the selected container in the vertical plane through its centre that faces
// the camera; tilting adds to theta (about z) and phi (about x); a tracker sets the pose
// outright. Containers are kept above the table (their lowest outer point at ground_y or
// higher). Every change comes out as an InputRecord (a `pose` command with exact decimal
// numbers), which the program logs and applies with Input_Apply: the live run and a replay
// of its log apply the very same numbers.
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

struct Control {
  int container_count;
  bool movable[kMaxContainers];
  double radius[kMaxContainers];  ///< cm, bounding sphere about C (picking)
  Shape shape[kMaxContainers];
  double wall[kMaxContainers];
  /// Revolution shapes: the outer surface's rings, bottom first: the outer bottom's edge,
  /// then one per profile point (inner radius + wall). y along the axis from C, r outer.
  int ring_count[kMaxContainers];
  double ring_y[kMaxContainers][kMaxProfilePoints + 1];
  double ring_r[kMaxContainers][kMaxProfilePoints + 1];
  double half[kMaxContainers][3];  ///< box inner half extents
  double ground_y;

  int selected;                   ///< -1: none movable
  double pos[kMaxContainers][3];  ///< cm, the pose input works from
  double ang[kMaxContainers][3];  ///< degrees: theta, phi, psi
  bool held[kMaxContainers];      ///< input has set its pose (the world no longer tracks it)

  bool dragging;
  double plane_normal[3];  ///< the drag plane through the grab point
  double plane_d;
  double offset[3];  ///< C minus the grab point
};

void Control_Init(Control* c, const SceneDesc& scene);
/// After a reset: nothing is held, the selection stays.
void Control_Reset(Control* c);

/// Copies the world's poses of the containers input does not hold.
template <class R>
void Control_Sync(Control* c, const World<R>& w) {
  for (int i = 0; i < c->container_count && i < w.container_count(); ++i) {
    if (c->held[i]) continue;
    const ContainerState<R>& s = w.container(i);
    c->pos[i][0] = ToDouble(s.pose.position.x);
    c->pos[i][1] = ToDouble(s.pose.position.y);
    c->pos[i][2] = ToDouble(s.pose.position.z);
    c->ang[i][0] = Angle_ToDegrees(s.pose.theta);
    c->ang[i][1] = Angle_ToDegrees(s.pose.phi);
    c->ang[i][2] = Angle_ToDegrees(s.pose.psi);
  }
}

/// The movable container whose bounding sphere the ray meets first, or -1.
int Control_Pick(const Control* c, const ControlRay& ray);
/// Tab: the next movable container.
void Control_CycleSelection(Control* c);

/// Starts a drag of the selected container: the ray through the pointer, and the camera's
/// viewing direction (the plane faces it). False if nothing is selected.
bool Control_BeginDrag(Control* c, const ControlRay& ray, const double view_dir[3]);
/// The pointer moved: a pose command for the dragged container into `out`.
bool Control_Drag(Control* c, const ControlRay& ray, InputRecord* out);
void Control_EndDrag(Control* c);
/// Adds to the selected container's tilt (degrees; theta > 0 tips its top towards -x,
/// phi > 0 towards +z), each kept within +-180.
bool Control_Tilt(Control* c, double dtheta, double dphi, InputRecord* out);
/// Sets a container's pose outright (the tracker), kept above the table.
bool Control_SetPose(Control* c, int i, const double pos[3], const double ang[3], InputRecord* out);

/// The lowest y of container i's outer surface at a pose (cm): its lowest box corner, or its
/// lowest outer ring (the outer surface is straight between rings, so one of them holds it).
double Control_LowestPoint(const Control* c, int i, const double pos[3], const double ang[3]);

/// Applies a pose or tap command to the world (reset, splash and end are the caller's).
/// Returns false if the world refused it (not movable, no such index) or the core has no
/// input path.
template <class R>
bool Input_Apply(World<R>* w, const InputRecord& r) {
  if (r.kind == InputKind::kTap) {
    if (r.index < 0 || r.index >= w->source_count()) return false;
    w->SetSourceOpen(r.index, r.on);
    return true;
  }
  if (r.kind != InputKind::kPose) return false;
#if defined(SHIZUKU_HAVE_SET_POSE)
  const Vec3<R> p{FromE6<R>(r.pos_e6[0]), FromE6<R>(r.pos_e6[1]), FromE6<R>(r.pos_e6[2])};
  return w->SetContainerPose(r.index, p, Angle_FromDegreesE6(r.deg_e6[0]),
                             Angle_FromDegreesE6(r.deg_e6[1]), Angle_FromDegreesE6(r.deg_e6[2]));
#else
  // The core has no World::SetContainerPose yet: input cannot move containers.
  return false;
#endif
}

}  // namespace shizuku

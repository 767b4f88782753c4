// One run of the scene in the demo app: the world built from the app's scene, commands
// applied before their steps, the steps, the draw, the frames written, the report at the end.
// A window frame steps the real time since the last one (whole steps, at most
// kMaxStepsPerFrame, the rest carried); a headless frame steps to the next of the frames
// spread evenly over the run (the first shows the start, the last the end) and writes it.
// Each is instantiated for Fixed, float and double.
#pragma once

#include "platform/demo/demo_app.h"

namespace shizuku {

/// The app's world of scalar type R.
template <class R>
World<R>* DemoApp_World(DemoApp* a);
template <>
World<Fixed>* DemoApp_World(DemoApp* a);
template <>
World<float>* DemoApp_World(DemoApp* a);
template <>
World<double>* DemoApp_World(DemoApp* a);

/// Builds the world and works out the steps (and, headless, the frames) the run lasts.
/// False after one line on stderr (a->status says the exit status).
template <class R>
bool DemoRun_Begin(DemoApp* a);
/// One frame. False when the run is over (or failed: a->status is then not 0).
template <class R>
bool DemoRun_HeadlessFrame(DemoApp* a);
template <class R>
bool DemoRun_WindowFrame(DemoApp* a);
/// The end of the run: a window's last frame counted, the report printed if `report`.
template <class R>
void DemoRun_End(DemoApp* a, bool report);

}  // namespace shizuku

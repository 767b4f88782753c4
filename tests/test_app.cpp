// The app loop (platform/app): backends by name, and App_Run calling init / frame / cleanup
// on a headless display until the app or the frame count stops it.
#if SHIZUKU_TEST_RENDER

#include <gtest/gtest.h>

#include <cstring>

#include "platform/app/app.h"
#include "platform/app/display_open.h"

namespace shizuku {
namespace test_app {
namespace {

TEST(DisplayOpen, KnowsTheBackendsByName) {
  for (const char* name : {"auto", "x11", "drm", "surfaceless", "headless"}) {
    EXPECT_TRUE(Display_IsBackend(name)) << name;
  }
  EXPECT_FALSE(Display_IsBackend("wayland"));
  EXPECT_FALSE(Display_IsBackend(""));
  Platform p{};
  char error[256];
  EXPECT_FALSE(Display_Open("wayland", PlatformOptions{}, &p, error, sizeof error));
  EXPECT_NE(strstr(error, "'wayland' is not a display backend"), nullptr) << error;
  EXPECT_EQ(strchr(error, '\n'), nullptr);
}

// Counts the callbacks; stops itself after `stop_after` frames (0: never).
struct Counter {
  bool init_ok = true;
  int stop_after = 0;
  int inits = 0, frames = 0, cleanups = 0;
  int width = 0, height = 0;
  const char* backend = "";
};

App CounterApp(Counter* c) {
  App a{};
  a.user = c;
  a.init = [](void* u, Platform* d) {
    Counter* k = static_cast<Counter*>(u);
    ++k->inits;
    k->width = d->width, k->height = d->height;
    k->backend = d->name;
    return k->init_ok;
  };
  a.frame = [](void* u) {
    Counter* k = static_cast<Counter*>(u);
    ++k->frames;
    return k->stop_after == 0 || k->frames < k->stop_after;
  };
  a.event = [](void*, const PlatformEvent&) {
    ADD_FAILURE() << "a headless display has no events";
  };
  a.cleanup = [](void* u) {
    ++static_cast<Counter*>(u)->cleanups;
    return 7;
  };
  return a;
}

class AppRun : public ::testing::Test {
 protected:
  void SetUp() override {
    Platform p{};
    char error[256];
    if (!Display_Open("surfaceless", PlatformOptions{}, &p, error, sizeof error)) {
      GTEST_SKIP() << "no headless EGL display: " << error;
    }
    p.close(&p);
  }
  static AppDesc Headless(int64_t frames) {
    AppDesc d;
    d.program = "test";
    d.backend = "headless";
    d.display.width = 96;
    d.display.height = 64;
    d.frames = frames;
    return d;
  }
};

TEST_F(AppRun, FramesUntilTheAppStops) {
  Counter c;
  c.stop_after = 5;
  EXPECT_EQ(App_Run(CounterApp(&c), Headless(0)), 7);  // cleanup's status
  EXPECT_EQ(c.inits, 1);
  EXPECT_EQ(c.frames, 5);
  EXPECT_EQ(c.cleanups, 1);
  EXPECT_EQ(c.width, 96);
  EXPECT_EQ(c.height, 64);
  EXPECT_STREQ(c.backend, "surfaceless");
}

TEST_F(AppRun, FramesUntilTheFrameCount) {
  Counter c;
  EXPECT_EQ(App_Run(CounterApp(&c), Headless(3)), 7);
  EXPECT_EQ(c.frames, 3);
  EXPECT_EQ(c.cleanups, 1);
}

TEST_F(AppRun, AFailedInitRunsNoFrameButCleansUp) {
  Counter c;
  c.init_ok = false;
  EXPECT_EQ(App_Run(CounterApp(&c), Headless(0)), 7);
  EXPECT_EQ(c.inits, 1);
  EXPECT_EQ(c.frames, 0);
  EXPECT_EQ(c.cleanups, 1);
}

TEST(AppRunNames, AnUnknownBackendCallsNothing) {
  Counter c;
  AppDesc d;
  d.program = "test";
  d.backend = "wayland";
  testing::internal::CaptureStderr();
  EXPECT_EQ(App_Run(CounterApp(&c), d), 1);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "test: 'wayland' is not a display backend (auto, x11, drm, surfaceless)\n");
  EXPECT_EQ(c.inits + c.frames + c.cleanups, 0);
}

}  // namespace
}  // namespace test_app
}  // namespace shizuku

#endif  // SHIZUKU_TEST_RENDER

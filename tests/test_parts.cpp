// Concave containers as convex parts (parts.h): the split, the volume a vessel keeps past
// 90° against an independent quadrature of its profile below the sill, the neck's rate and
// glugging, and the ledger at every step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "real_names.h"
#include "shizuku/parts.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_parts {
namespace {

alignas(16) unsigned char g_buffer[8 << 20];

SceneDesc ParseOk(const std::string& text) {
  SceneDesc desc{};
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text.data(), text.size(), "parts.scene", &desc, &status))
      << status.message << "\n"
      << text;
  return desc;
}

template <class R>
class Parts : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Parts, Reals, RealNames);

struct Point {
  double z, r;
};
using Profile = std::vector<Point>;

std::string ProfileText(const Profile& p) {
  std::string s;
  char buf[64];
  for (size_t i = 0; i < p.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.6f %.6f", i ? ", " : "", p[i].z, p[i].r);
    s += buf;
  }
  return s;
}

// The glassware of the issue, and others for the acceptance's sake.
Profile Bottle() {
  return {{0, 4}, {10, 4}, {11.5, 1.2}, {15, 1.2}};
}
Profile Erlenmeyer() {
  return {{0, 4.5}, {0.4, 4.6}, {9, 1.4}, {13, 1.4}};
}
// A round-bottom flask: a sphere of radius 5 (cut flat where its radius is 1, as it stands)
// in 10 slices up to where the neck (radius 1.3) leaves it, then the neck.
Profile RoundFlask() {
  Profile p;
  const double R0 = 5, neck = 1.3;
  const double a0 = std::asin(1.0 / R0), a1 = M_PI - std::asin(neck / R0);
  const double z0 = R0 - R0 * std::cos(a0);
  for (int i = 0; i <= 10; ++i) {
    const double a = a0 + (a1 - a0) * i / 10.0;  // from the bottom pole
    p.push_back({R0 - R0 * std::cos(a) - z0, R0 * std::sin(a)});
  }
  p.push_back({p.back().z + 5, neck});
  return p;
}

double RadiusAt(const Profile& p, double z) {
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    if (z <= p[i + 1].z) {
      const double t = (z - p[i].z) / (p[i + 1].z - p[i].z);
      return p[i].r + (p[i + 1].r - p[i].r) * t;
    }
  }
  return p.back().r;
}

// The independent reference: the volume of the profile from z = 0 to z_top below the plane
// through the lowest point of the circle (z_sill, r_sill), the container tilted by theta:
// 20000 slices, each a disc cut by a chord (its segment's area in closed form).
double VolumeBelowSill(const Profile& p, double z_top, double z_sill, double r_sill,
                       double theta_deg) {
  const double height = p.back().z;
  const double th = theta_deg * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
  const double sill = c * (z_sill - height / 2) - s * r_sill;
  const int n = 20000;
  double v = 0;
  for (int i = 0; i < n; ++i) {
    const double z = z_top * (i + 0.5) / n, r = RadiusAt(p, z);
    const double d = (sill - c * (z - height / 2)) / s;  // the chord's distance from the axis
    double a = 0;
    if (d >= r) {
      a = M_PI * r * r;
    } else if (d > -r) {
      const double phi = std::acos(-d / r);
      a = r * r * (phi - std::sin(phi) * std::cos(phi));
    }
    v += a * z_top / n;
  }
  return v;
}

template <class R>
void Build(World<R>* w, const SceneDesc& desc) {
  ASSERT_LE(World<R>::BufferBytes(desc), sizeof(g_buffer));
  ASSERT_EQ(w->Init(desc, g_buffer, sizeof(g_buffer)), WorldError::kOk);
}

// Steps with the ledger checked at every step; returns the largest volume on its way
// between parts.
template <class R>
int64_t RunChecked(World<R>* w, int steps) {
  int64_t most_in_flow = 0;
  for (int i = 0; i < steps; ++i) {
    w->Step();
    const VolumeLedger l = w->Ledger();
    EXPECT_EQ(l.error_ul, 0) << "step " << w->steps();
    if (l.error_ul != 0) break;
    if (l.flows_ul > most_in_flow) most_in_flow = l.flows_ul;
    int64_t parts = 0;
    const ContainerParts<R>* ps = w->parts(0);
    for (int k = 0; ps != nullptr && k < ps->count; ++k) {
      EXPECT_GE(ps->part[k].volume_ul, 0);
      parts += ps->part[k].volume_ul;
    }
    if (ps != nullptr) {
      EXPECT_EQ(parts, w->container(0).volume_ul);
    }
  }
  return most_in_flow;
}

std::string TippedScene(const Profile& p, double volume_ml, double theta, const char* features) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "[scene]\nfeatures = %s\n[container v]\nshape = profile\nprofile = %s\n"
                "position = 0 30 0\nvolume = %.3f\nmovable = yes\n[track v]\n"
                "0 0 30 0 0 0 0\n1 0 30 0 %.3f 0 0\n100 0 30 0 %.3f 0 0\n",
                features, ProfileText(p).c_str(), volume_ml, theta, theta);
  return buf;
}

TEST(PartsSplit, ConvexShapesAreOnePartAndConcaveOnesSplitAtTheirNecks) {
  auto parts = [](const std::string& profile, int* starts) {
    const SceneDesc d =
        ParseOk("[container v]\nshape = profile\nprofile = " + profile + "\nposition = 0 9 0\n");
    return Container_SplitProfile(d.containers[0], starts);
  };
  int st[kMaxParts + 1];
  EXPECT_EQ(parts("0 4, 10 4", st), 1);
  EXPECT_EQ(parts("0 3, 10 4.5", st), 1);                // a frustum widening
  EXPECT_EQ(parts("0 1, 1 3, 3 4, 6 3.5, 8 1", st), 1);  // a convex bulb
  EXPECT_EQ(parts(ProfileText(Bottle()), st), 2);
  EXPECT_EQ(st[1], 2);  // body and shoulder | neck
  EXPECT_EQ(parts(ProfileText(Erlenmeyer()), st), 2);
  EXPECT_EQ(st[1], 2);
  EXPECT_EQ(parts(ProfileText(RoundFlask()), st), 2);
  EXPECT_EQ(st[1], 10);
  // A funnel's cup over its stem, and a lip flaring at the top of a neck: three parts.
  EXPECT_EQ(parts("0 5, 6 5, 10 1.5, 16 1.5, 17 2.5", st), 3);
  EXPECT_EQ(st[1], 2);
  EXPECT_EQ(st[2], 3);
  // A narrow foot under a widening cup splits at the foot's top.
  EXPECT_EQ(parts("0 1, 2 1, 8 4", st), 2);
  EXPECT_EQ(st[1], 1);
}

TEST(PartsSplit, TooManyPartsAndUnknownGlasswareAreOneLineErrors) {
  auto error = [](const std::string& profile) {
    const std::string text =
        "[container v]\nshape = profile\nprofile = " + profile + "\nposition = 0 9 0\n";
    SceneDesc desc{};
    SceneStatus status{};
    EXPECT_FALSE(Scene_Parse(text.data(), text.size(), "bad.scene", &desc, &status)) << profile;
    return std::string(status.message);
  };
  // A zigzag that turns outwards 7 times: 8 parts.
  const std::string zigzag =
      "0 4, 1 2, 2 4, 3 2, 4 4, 5 2, 6 4, 7 2, 8 4, 9 2, 10 4, 11 2, 12 4, 13 2, 14 4, 15 2";
  const std::string e = error(zigzag);
  EXPECT_NE(e.find("at most 6 convex parts"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_NE(error("beaker").find("no built-in profile \"beaker\""), std::string::npos);
  EXPECT_NE(error("erlenmeyer 0").find("out of range"), std::string::npos);
  EXPECT_NE(error("erlenmeyer 1 2").find("profile = NAME [SCALE]"), std::string::npos);
  // A scale multiplies every length: the volume by its cube.
  const SceneDesc one =
      ParseOk("[container v]\nshape = profile\nprofile = bottle\nposition = 0 9 0\n");
  const SceneDesc two =
      ParseOk("[container v]\nshape = profile\nprofile = bottle 2\nposition = 0 9 0\n");
  ASSERT_EQ(one.containers[0].profile_count, two.containers[0].profile_count);
  for (int i = 0; i < one.containers[0].profile_count; ++i) {
    EXPECT_EQ(two.containers[0].profile_z[i].e6, 2 * one.containers[0].profile_z[i].e6);
    EXPECT_EQ(two.containers[0].profile_r[i].e6, 2 * one.containers[0].profile_r[i].e6);
  }
}

// A vessel tipped past 90° keeps what its lower parts hold below the sill (the lowest point
// of the opening to the neck): within 2 % or 1 mL of the reference, in every scalar type.
TYPED_TEST(Parts, TippedPastHorizontalKeepsTheLowerPartsBelowTheSill) {
  using R = TypeParam;
  struct Case {
    const char* name;
    Profile p;
    int split;  // the profile point where the neck begins
    double volume;
    std::vector<double> tilts;
  };
  const Case cases[] = {{"bottle", Bottle(), 2, 500, {100, 120, 150}},
                        {"erlenmeyer", Erlenmeyer(), 2, 220, {95, 100, 110}},
                        {"round flask", RoundFlask(), 10, 480, {105, 125, 140}}};
  for (const Case& k : cases) {
    for (double tilt : k.tilts) {
      static World<R> w;
      Build(&w, ParseOk(TippedScene(k.p, k.volume, tilt, "flows")));
      if (::testing::Test::HasFatalFailure()) return;
      RunChecked(&w, 30 * 60);
      const Point sill = k.p[static_cast<size_t>(k.split)];
      const double want = VolumeBelowSill(k.p, sill.z, sill.z, sill.r, tilt);
      const double got = static_cast<double>(w.container(0).volume_ul) / 1000.0;
      EXPECT_NEAR(got, want, std::max(1.0, 0.02 * want))
          << k.name << " at " << tilt << " degrees (" << RealName<R>() << ")";
      std::printf("%-12s %5.0f deg: keeps %8.3f mL, reference %8.3f mL (%s)\n", k.name, tilt, got,
                  want, RealName<R>());
    }
  }
}

// Inverted, the bottle full of 500 mL empties through its neck: never faster than an open
// neck's Torricelli rate under the bottle's whole length allows, glugging (a bubble of air
// in for each gulp of liquid out), completely, with the neck flow counted in `flows`.
TYPED_TEST(Parts, AnInvertedBottleGlugsAndEmptiesCompletelyNoFasterThanTorricelli) {
  using R = TypeParam;
  static World<R> w;
  const std::string scene =
      "[scene]\nfeatures = flows\n[container bottle]\nshape = profile\nprofile = bottle\n"
      "position = 0 30 0\nvolume = 500\nmovable = yes\n[track bottle]\n0 0 30 0 0 0 0\n"
      "0.5 0 30 0 180 0 0\n100 0 30 0 180 0 0\n";
  Build(&w, ParseOk(scene));
  if (::testing::Test::HasFatalFailure()) return;
  const double g = 980.665, r_neck = 1.2, length = 15.0, volume = 500.0;
  const double fastest = volume / (M_PI * r_neck * r_neck * std::sqrt(2 * g * length));
  int64_t first = -1, last = -1, most_in_flow = 0;
  for (int s = 0; s < 30 * 60; ++s) {
    const int64_t before = w.container(0).volume_ul + w.Ledger().flows_ul;
    most_in_flow = std::max(most_in_flow, RunChecked(&w, 1));
    const int64_t after = w.container(0).volume_ul + w.Ledger().flows_ul;
    if (after < before && first < 0) first = w.steps() - 1;
    if (after == 0 && before > 0) last = w.steps();
    // No step passes more than the open neck could: pi r^2 sqrt(2 g L) dt.
    EXPECT_LE(static_cast<double>(before - after) / 1000.0,
              M_PI * r_neck * r_neck * std::sqrt(2 * g * length) / 60.0 * 1.0001)
        << "step " << w.steps();
  }
  ASSERT_GE(first, 0);
  ASSERT_GT(last, first) << "the bottle did not empty";
  EXPECT_EQ(w.container(0).volume_ul, 0);
  EXPECT_EQ(w.Ledger().flows_ul, 0);
  const double seconds = static_cast<double>(last - first) / 60.0;
  EXPECT_GE(seconds, fastest);
  // Glugging limits it to about k A sqrt(g d) (parts.h): about 6 s for this bottle.
  const double glug_rate = kGlugFlux * M_PI * r_neck * r_neck * std::sqrt(g * 2 * r_neck);
  EXPECT_GT(seconds, 0.6 * volume / glug_rate);
  EXPECT_LT(seconds, 1.6 * volume / glug_rate);
  EXPECT_GT(w.parts(0)->flow[0].glugs, 20u);
  EXPECT_GT(most_in_flow, 0) << "the neck flow is counted in `flows`";
  std::printf(
      "inverted bottle (%s): empties in %.2f s (open neck: %.2f s, glug limit %.2f s), "
      "%u glugs, at most %.1f mL in the neck flow\n",
      RealName<R>(), seconds, fastest, volume / glug_rate, w.parts(0)->flow[0].glugs,
      static_cast<double>(most_in_flow) / 1000.0);
}

// Filled upright from a tap over its neck, a bottle's liquid falls through the neck into
// its body: a falling flow, counted while it falls; the body fills, the neck stays empty.
TYPED_TEST(Parts, AnUprightBottleFilledThroughItsNeckFillsItsBody) {
  using R = TypeParam;
  static World<R> w;
  const std::string scene =
      "[scene]\nfeatures = flows\n[container bottle]\nshape = profile\nprofile = bottle\n"
      "position = 0 7.7 0\n[source tap]\nposition = 0 25 0\nrate = 50\nopen = 0-4\n";
  Build(&w, ParseOk(scene));
  if (::testing::Test::HasFatalFailure()) return;
  bool fell = false;
  for (int s = 0; s < 6 * 60; ++s) {
    RunChecked(&w, 1);
    if (w.parts(0)->flow[0].kind == FlowKind::kFalling) fell = true;
  }
  EXPECT_TRUE(fell) << "no falling flow through the neck";
  const ContainerParts<R>& ps = *w.parts(0);
  EXPECT_EQ(ps.part[1].volume_ul, 0);
  EXPECT_EQ(w.Ledger().flows_ul, 0);
  EXPECT_EQ(ps.part[0].volume_ul, w.container(0).volume_ul);
  EXPECT_GT(w.container(0).volume_ul, 150000);  // of 200 mL poured; the rest splashed off
}

// Without `flows` nothing is on its way: the same vessel settles to the same volume.
TYPED_TEST(Parts, WithoutFlowsNothingIsOnItsWayAndTheSameVolumeStays) {
  using R = TypeParam;
  static World<R> w;
  Build(&w, ParseOk(TippedScene(Bottle(), 500, 120, "none")));
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_EQ(RunChecked(&w, 30 * 60), 0);
  const double want = VolumeBelowSill(Bottle(), 11.5, 11.5, 1.2, 120);
  EXPECT_NEAR(static_cast<double>(w.container(0).volume_ul) / 1000.0, want, 0.02 * want);
}

// Random concave vessels (a body narrowing to a neck, sometimes a lip; from a 1 cm vial to a
// 2 m tank, necks down to 1 mm), filled at random, thrown about by random tracks (flips and
// fast spins): the ledger is exact at every step, no part is ever negative, the parts hold
// the container's volume, and nothing overflows (the sanitizer build traps Q16.16).
TYPED_TEST(Parts, RandomVesselsThrownAboutKeepEveryMicrolitre) {
  using R = TypeParam;
  uint32_t seed = 12345;
  auto next = [&seed]() {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<double>(seed >> 8) / static_cast<double>(1u << 24);
  };
  for (int trial = 0; trial < 40; ++trial) {
    const double size = std::pow(10.0, -0.3 + 2.3 * next());  // about 0.5 .. 100 cm
    const double body = size * (0.5 + next()), height = size * (1 + 2 * next());
    const double neck = std::max(0.1, body * (0.02 + 0.4 * next()));
    Profile p = {{0, body}, {height * 0.6, body}, {height * 0.8, neck}, {height, neck}};
    if (next() < 0.4) p.push_back({height * 1.1, neck * 1.8});  // a lip
    for (Point& q : p) q.z = std::min(q.z, 199.0), q.r = std::min(q.r, 120.0);
    double capacity = 0;
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      const double a = p[i].r, b = p[i + 1].r;
      capacity += M_PI * (p[i + 1].z - p[i].z) * (a * a + a * b + b * b) / 3;
    }
    if (capacity > 1.9e6) continue;  // the reader's 2000 L
    std::string track = "[track v]\n";
    const double y = 2 * p.back().z + 10;
    for (int k = 0; k <= 8; ++k) {
      char row[128];
      std::snprintf(row, sizeof row, "%.3f 0 %.3f 0 %.3f %.3f %.3f\n", 0.4 * k, y,
                    360 * (next() - 0.5), 180 * (next() - 0.5), 700 * (next() - 0.5));
      track += row;
    }
    char head[512];
    std::snprintf(head, sizeof head,
                  "[scene]\nfeatures = flows\nduration = 4\n[container v]\nshape = profile\n"
                  "profile = %s\nposition = 0 %.3f 0\nvolume = %.3f\nmovable = yes\n",
                  ProfileText(p).c_str(), y, capacity * next());
    static World<R> w;
    Build(&w, ParseOk(std::string(head) + track));
    if (::testing::Test::HasFatalFailure()) return;
    RunChecked(&w, 4 * 60);
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "trial " << trial << ":\n" << head << track;
      return;
    }
  }
}

}  // namespace
}  // namespace test_parts
}  // namespace shizuku

// The pH by charge balance (chemistry.h): the issue's values within 0.01 in every scalar
// type, and random mixtures against an independent reference (double, libm, the balance
// written out term by term and bisected to 1e-12).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "real_names.h"
#include "shizuku/chemistry.h"

namespace shizuku {
namespace test_chemistry {
namespace {

template <class R>
class Chemistry : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Chemistry, Reals, RealNames);

// A solute given by its amount (pmol) in a volume (µL), as the engine holds them.
struct Amount {
  SoluteKind kind;
  int64_t pmol;  ///< 1e-8 M in 25 mL is 250 pmol
  double pka;
};

template <class R>
R PhOf(const std::vector<Amount>& mix, int64_t volume_ul) {
  std::vector<Solute<R>> t;
  for (const Amount& a : mix) t.push_back({a.kind, a.pmol, Lit<R>(a.pka)});
  return Chem_Ph(t.data(), static_cast<int>(t.size()), volume_ul);
}

// The independent reference: the charge balance in double with libm.
double ReferencePh(const std::vector<Amount>& mix, int64_t volume_ul) {
  auto f = [&](double ph) {
    const double h = std::pow(10.0, -ph), oh = 1e-14 / h;
    double pos = h, neg = oh;
    for (const Amount& a : mix) {
      const double c = static_cast<double>(a.pmol) / (1e6 * static_cast<double>(volume_ul));
      switch (a.kind) {
        case SoluteKind::kStrongAcid:
          neg += c;
          break;
        case SoluteKind::kStrongBase:
          pos += c;
          break;
        case SoluteKind::kWeakBase:
          pos += c * h / (h + std::pow(10.0, -a.pka));
          break;
        default:
          neg += c * std::pow(10.0, -a.pka) / (h + std::pow(10.0, -a.pka));
          break;
      }
    }
    return pos - neg;
  };
  double lo = -2, hi = 16;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

constexpr double kAcetic = 4.756;

TYPED_TEST(Chemistry, TheIssuesValuesWithinAHundredth) {
  using R = TypeParam;
  struct Case {
    const char* what;
    std::vector<Amount> mix;
    int64_t volume_ul;
    double ph;
  };
  const Case cases[] = {
      {"0.01 M HCl", {{SoluteKind::kStrongAcid, 250000000, 0}}, 25000, 2.000},
      {"1e-8 M HCl", {{SoluteKind::kStrongAcid, 250, 0}}, 25000, 6.978},  // 25 mL: 250 pmol
      {"0.01 M NaOH", {{SoluteKind::kStrongBase, 250000000, 0}}, 25000, 12.000},
      {"0.1 M acetic acid", {{SoluteKind::kWeakAcid, 2500000000, kAcetic}}, 25000, 2.881},
      {"25 mL 0.1 M HCl + 24.9 mL 0.1 M NaOH",
       {{SoluteKind::kStrongAcid, 2500000000, 0}, {SoluteKind::kStrongBase, 2490000000, 0}},
       49900,
       3.698},
      {"25 mL 0.1 M HCl + 25.1 mL 0.1 M NaOH",
       {{SoluteKind::kStrongAcid, 2500000000, 0}, {SoluteKind::kStrongBase, 2510000000, 0}},
       50100,
       10.300},
      {"25 mL 0.1 M acetic acid + 25 mL 0.1 M NaOH",
       {{SoluteKind::kWeakAcid, 2500000000, kAcetic}, {SoluteKind::kStrongBase, 2500000000, 0}},
       50000,
       8.728},
      {"pure water", {}, 1000, 7.000},
  };
  for (const Case& c : cases) {
    const double ph = ToDouble(PhOf<R>(c.mix, c.volume_ul));
    const double ref = ReferencePh(c.mix, c.volume_ul);
    std::printf("%s: %-44s pH %.4f (reference %.4f, the issue's %.3f)\n", RealName<R>(), c.what, ph,
                ref, c.ph);
    EXPECT_NEAR(ph, c.ph, 0.01) << c.what;
    EXPECT_NEAR(ref, c.ph, 0.0015) << c.what << ": the reference itself";
  }
}

// Random mixtures of every kind (1e-7 to 1 M each; indicators at 1e-5 M; a quarter of them
// at an equivalence point), against the reference: within 0.01 everywhere, and the worst
// error printed.
TYPED_TEST(Chemistry, RandomMixturesAgainstTheReference) {
  using R = TypeParam;
  uint32_t s = 12345;
  auto next = [&s]() {
    s ^= s << 13, s ^= s >> 17, s ^= s << 5;
    return s;
  };
  const double pkas[] = {4.756, 3.17, 9.25, 7.1, 9.4, 3.7};
  double worst = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Amount> mix;
    const int n = 1 + static_cast<int>(next() % 4);
    const int64_t volume = 1000 + static_cast<int64_t>(next() % 500000);  // 1..500 mL
    for (int k = 0; k < n; ++k) {
      const SoluteKind kind = static_cast<SoluteKind>(next() % 5);
      const double log_c =
          kind == SoluteKind::kIndicator ? -5.0 : -7.0 + 7.0 * (next() % 1000) / 1000.0;
      const int64_t pmol =
          static_cast<int64_t>(std::pow(10.0, log_c) * 1e6 * static_cast<double>(volume));
      mix.push_back({kind, pmol > 0 ? pmol : 1, pkas[next() % 6]});
    }
    if (trial % 4 == 0) {
      // Near an equivalence point, where the large terms cancel: a weak acid and a strong
      // base (or a weak base and a strong acid) of nearly the same amount.
      const bool acid = (next() & 1) != 0;
      const int64_t pmol = mix[0].pmol * 10 + 1000000;
      mix.push_back(
          {acid ? SoluteKind::kWeakAcid : SoluteKind::kWeakBase, pmol, acid ? 4.756 : 9.25});
      mix.push_back({acid ? SoluteKind::kStrongBase : SoluteKind::kStrongAcid,
                     pmol + static_cast<int64_t>(next() % 3000) - 1500, 0});
    }
    const double ph = ToDouble(PhOf<R>(mix, volume));
    const double ref = ReferencePh(mix, volume);
    worst = std::max(worst, std::fabs(ph - ref));
    ASSERT_NEAR(ph, ref, 0.01) << "trial " << trial;
  }
  std::printf("%s: 400 random mixtures, the largest pH error %.5f\n", RealName<R>(), worst);
}

}  // namespace
}  // namespace test_chemistry
}  // namespace shizuku

// Median and 99th percentile of step times without storing every sample: a histogram with
// 10 ns bins up to 100 µs and 1 µs bins up to 10 ms (longer steps count in the last bin).
#pragma once

#include <cstdint>
#include <ctime>

namespace shizuku {

class StepStats {
 public:
  void Add(int64_t ns) {
    if (ns < 0) ns = 0;
    const int64_t bin = ns < 100000 ? ns / 10 : 10000 + (ns - 100000) / 1000;
    ++bins_[bin < kBins ? bin : kBins - 1];
    ++count_;
  }
  /// The q-quantile (0..1) in microseconds, at the bin's centre; 0 without samples.
  double QuantileUs(double q) const {
    if (count_ == 0) return 0.0;
    const int64_t rank = static_cast<int64_t>(q * static_cast<double>(count_ - 1));
    int64_t seen = 0;
    for (int64_t b = 0; b < kBins; ++b) {
      seen += bins_[b];
      if (seen > rank) {
        return b < 10000 ? (static_cast<double>(b) * 10 + 5) / 1000.0
                         : (100000.0 + static_cast<double>(b - 10000) * 1000 + 500) / 1000.0;
      }
    }
    return 0.0;
  }
  int64_t count() const { return count_; }

  static int64_t NowNs() {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
  }

 private:
  static constexpr int64_t kBins = 10000 + 9900;
  uint32_t bins_[kBins] = {};
  int64_t count_ = 0;
};

}  // namespace shizuku

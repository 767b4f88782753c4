// Timing and statistics shared by the programs (stats.h).
#include "platform/common/stats.h"

#include <algorithm>
#include <ctime>

namespace shizuku {

namespace {

constexpr uint64_t kSeed = 7;

// The q-quantile of sorted, non-empty `v`.
double SortedQuantile(const std::vector<double>& v, double q) {
  if (!(q > 0)) return v.front();
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  const double f = pos - static_cast<double>(i);
  return v[i] + (v[i + 1] - v[i]) * f;
}

}  // namespace

int64_t MonotonicNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return SortedQuantile(v, q);
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

SampleSet::SampleSet(size_t capacity) : capacity_(capacity > 0 ? capacity : 1) {
  kept_.reserve(capacity_);
  sorted_.reserve(capacity_);
  Clear();
}

void SampleSet::Add(double v) {
  if (count_ == 0 || v < min_) min_ = v;
  if (count_ == 0 || v > max_) max_ = v;
  sum_ += v;
  ++count_;
  if (kept_.size() < capacity_) {
    kept_.push_back(v);
    sorted_valid_ = false;
    return;
  }
  // Reservoir sampling (algorithm R): the n-th sample replaces a kept one with probability
  // capacity / n. splitmix64 for the draw; the kept set's order does not matter.
  random_ += 0x9E3779B97F4A7C15u;
  uint64_t z = random_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
  z ^= z >> 31;
  const uint64_t j = z % static_cast<uint64_t>(count_);
  if (j < capacity_) {
    kept_[static_cast<size_t>(j)] = v;
    sorted_valid_ = false;
  }
}

void SampleSet::Clear() {
  kept_.clear();
  sorted_.clear();
  sorted_valid_ = true;
  count_ = 0;
  sum_ = min_ = max_ = 0;
  random_ = kSeed;
}

double SampleSet::QuantileOf(double q) const {
  if (kept_.empty()) return 0.0;
  if (!sorted_valid_) {
    // A copy: sorting the reservoir itself would change which samples it replaces later,
    // so the figures would depend on when they were asked for.
    sorted_.assign(kept_.begin(), kept_.end());
    std::sort(sorted_.begin(), sorted_.end());
    sorted_valid_ = true;
  }
  return SortedQuantile(sorted_, q);
}

}  // namespace shizuku

// Timing and statistics shared by the programs: a monotonic clock, quantiles of a vector, and
// a sample set of fixed capacity (durations, usually) with its median, p99 and mean.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shizuku {

/// CLOCK_MONOTONIC in nanoseconds.
int64_t MonotonicNs();

/// The q-quantile (0..1) of `v` by linear interpolation between order statistics (the median
/// of an even count is the mean of the middle two); 0 if `v` is empty.
double Quantile(std::vector<double> v, double q);
inline double Median(const std::vector<double>& v) {
  return Quantile(v, 0.5);
}
/// The arithmetic mean; 0 if `v` is empty.
double Mean(const std::vector<double>& v);

/// Samples with their quantiles in memory fixed at construction (capacity * 16 bytes). Up to
/// `capacity` samples are all kept, so quantiles are exact; past that a uniform random
/// subset of `capacity` of them is kept (reservoir sampling with a fixed seed: the same
/// samples give the same figures), and quantiles are estimates from it. count, mean, min and
/// max are always of every sample added.
class SampleSet {
 public:
  explicit SampleSet(size_t capacity);

  void Add(double v);
  /// Forgets every sample (the capacity stays).
  void Clear();

  int64_t count() const { return count_; }
  size_t capacity() const { return capacity_; }
  /// The q-quantile (0..1), as Quantile() above; 0 without samples.
  double QuantileOf(double q) const;
  double median() const { return QuantileOf(0.5); }
  double p99() const { return QuantileOf(0.99); }
  double mean() const { return count_ > 0 ? sum_ / static_cast<double>(count_) : 0.0; }
  double min() const { return count_ > 0 ? min_ : 0.0; }
  double max() const { return count_ > 0 ? max_ : 0.0; }

 private:
  size_t capacity_;
  std::vector<double> kept_;            // in the order the reservoir keeps them
  mutable std::vector<double> sorted_;  // a sorted copy, made when a quantile is asked for
  mutable bool sorted_valid_ = true;
  int64_t count_ = 0;
  double sum_ = 0, min_ = 0, max_ = 0;
  uint64_t random_ = 0;
};

}  // namespace shizuku

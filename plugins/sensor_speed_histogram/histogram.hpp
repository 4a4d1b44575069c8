// SPDX-License-Identifier: MIT
#pragma once
// A histogram over fixed bin edges e_0 < e_1 < ... < e_n, bins [e_k, e_k+1)
// (half-open: a value equal to an edge goes to the bin above it). Values below
// e_0 go to an underflow count, values >= e_n (and NaN) to an overflow count,
// so every value added is counted once:
//   fraction_k = count_k / N,   density_k = count_k / (N (e_k+1 - e_k)),    (1)
// N the number of values, sum of all fractions (under- and overflow included) 1.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace granula::sensor {

class Histogram {
 public:
  Histogram() = default;
  explicit Histogram(std::vector<double> edges) : edges_(std::move(edges)), counts_(edges_.size() + 1, 0) {}

  // n equal bins on [0, max): e_k = k max / n (the last edge exactly max).
  static std::vector<double> equal_edges(std::int64_t n, double max) {
    std::vector<double> e(static_cast<std::size_t>(n) + 1);
    for (std::int64_t k = 0; k <= n; ++k)
      e[static_cast<std::size_t>(k)] = max * static_cast<double>(k) / static_cast<double>(n);
    e.back() = max;
    return e;
  }

  // Refuses edges that do not increase, naming params/<key>/<index>.
  static void check_edges(const std::vector<double>& e, const char* key) {
    if (e.size() < 2)
      throw std::invalid_argument(fmt::format("params/{}: needs at least 2 edges, got {}", key, e.size()));
    for (std::size_t k = 1; k < e.size(); ++k)
      if (!(e[k] > e[k - 1]))
        throw std::invalid_argument(
            fmt::format("params/{}/{}: edges must increase: {:.17g} after {:.17g}", key, k, e[k], e[k - 1]));
  }

  void add(double v) {
    // upper_bound: the first edge > v, so e_k <= v < e_k+1 lands at index k + 1;
    // below e_0 at 0 (underflow), at or above e_n (or NaN) at n + 1 (overflow).
    const auto at = std::upper_bound(edges_.begin(), edges_.end(), v) - edges_.begin();
    ++counts_[static_cast<std::size_t>(at)];
    ++total_;
  }

  const std::vector<double>& edges() const { return edges_; }
  std::size_t bins() const { return edges_.size() - 1; }
  std::uint64_t bin(std::size_t k) const { return counts_[k + 1]; }  // [e_k, e_k+1)
  std::uint64_t underflow() const { return counts_.front(); }
  std::uint64_t overflow() const { return counts_.back(); }
  std::uint64_t total() const { return total_; }
  // Checkpoints: the counts (the edges are config).
  void save(granula::StateWriter& out) const { out.write_vector(counts_), out.write(total_); }
  void restore(granula::StateReader& in) {
    std::vector<std::uint64_t> counts = in.read_vector<std::uint64_t>();
    if (counts.size() != counts_.size())
      throw std::runtime_error("the checkpoint's histogram has " + std::to_string(counts.size()) + " counts, this one " +
                               std::to_string(counts_.size()));
    counts_ = std::move(counts);
    total_ = in.read<std::uint64_t>();
  }

 private:
  std::vector<double> edges_;
  std::vector<std::uint64_t> counts_;  // underflow, bins, overflow
  std::uint64_t total_ = 0;
};

}  // namespace granula::sensor

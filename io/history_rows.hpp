#pragma once
// A recorder's rows (time, then one value per channel) in one block of memory. A vector per
// step cost an allocation each step and, for a study's case of 5,000 steps and a few
// recorders, a millisecond of frees at its end; the rows read the same either way.

#include <cstddef>
#include <iterator>
#include <span>
#include <vector>

namespace trestle {

class HistoryRows {
 public:
  using Row = std::span<const double>;

  // Rows as a random-access range (for std::lower_bound on the time, say).
  class iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = Row;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = Row;
    iterator() = default;
    iterator(const HistoryRows* rows, std::size_t k) : rows_(rows), k_(static_cast<difference_type>(k)) {}
    Row operator*() const { return (*rows_)[static_cast<std::size_t>(k_)]; }
    Row operator[](difference_type n) const { return *(*this + n); }
    iterator& operator++() { return ++k_, *this; }
    iterator operator++(int) { iterator old = *this; ++k_; return old; }
    iterator& operator--() { return --k_, *this; }
    iterator operator--(int) { iterator old = *this; --k_; return old; }
    iterator& operator+=(difference_type n) { return k_ += n, *this; }
    iterator& operator-=(difference_type n) { return k_ -= n, *this; }
    friend iterator operator+(iterator a, difference_type n) { return a += n; }
    friend iterator operator+(difference_type n, iterator a) { return a += n; }
    friend iterator operator-(iterator a, difference_type n) { return a -= n; }
    friend difference_type operator-(const iterator& a, const iterator& b) { return a.k_ - b.k_; }
    friend bool operator==(const iterator& a, const iterator& b) { return a.k_ == b.k_; }
    friend auto operator<=>(const iterator& a, const iterator& b) { return a.k_ <=> b.k_; }

   private:
    const HistoryRows* rows_ = nullptr;
    difference_type k_ = 0;
  };

  explicit HistoryRows(std::size_t width = 0) : width_(width) {}

  std::size_t size() const { return width_ == 0 ? 0 : values_.size() / width_; }
  bool empty() const { return values_.empty(); }
  std::size_t width() const { return width_; }  // values in a row: 1 + channels
  Row operator[](std::size_t k) const { return {values_.data() + k * width_, width_}; }
  Row front() const { return (*this)[0]; }
  Row back() const { return (*this)[size() - 1]; }
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, size()}; }

  // Appends one value of the row being recorded; a row is complete after width() of them.
  void push(double v) { values_.push_back(v); }

  // A copy as one vector per row, for code that wants plain vectors.
  operator std::vector<std::vector<double>>() const {
    std::vector<std::vector<double>> out;
    out.reserve(size());
    for (const Row r : *this) out.emplace_back(r.begin(), r.end());
    return out;
  }

 private:
  std::size_t width_;
  std::vector<double> values_;
};

}  // namespace trestle

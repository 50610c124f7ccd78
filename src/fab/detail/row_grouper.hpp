// Rows of numbers grouped into types: two rows are one type when each number agrees within
// its tolerance. The cut list's struts, hubs and panels are typed this way.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace geodome::detail {

// Rows of numbers, each padded to the table's width with -infinity (a shorter row sorts
// first), one after another in one array: no allocation per row.
class RowTable {
  public:
    RowTable(std::size_t rows, std::size_t width) : width_(width) { values_.reserve(rows * width); }
    std::size_t size() const { return rows_; }
    std::size_t width() const { return width_; }
    /// Where the numbers of the next row go, one push_back or insert after another.
    std::vector<double>& values() { return values_; }
    /// Ends the row of the numbers added since the last, padding it to the width.
    void endRow() {
        ++rows_;
        values_.resize(rows_ * width_, -INFINITY);
    }
    double at(std::size_t row, std::size_t c) const { return values_[row * width_ + c]; }

  private:
    std::size_t width_, rows_ = 0;
    std::vector<double> values_;
};

/// Each row's group: rows share a group when, component by component, each agrees with the
/// previous row's within its tolerance after sorting by it (tolerance[c] for component c,
/// the last for the rest). Splitting one component at a time keeps near-equal values of a
/// later component from interleaving. Groups are numbered in ascending order of the rows'
/// keys. O(rows x width): a group of `bucketedFrom` rows or more is cut without sorting;
/// the groups are the same whatever it is (a test sets it to compare the two ways).
std::vector<std::uint32_t> groupRows(const RowTable& rows, const std::vector<double>& tolerance,
                                     std::size_t bucketedFrom = 1024);

} // namespace geodome::detail

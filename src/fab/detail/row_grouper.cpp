// See row_grouper.hpp.
#include "row_grouper.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace geodome::detail {
namespace {

// The splits are made depth first: a group is cut into chains by one component, and each
// chain is finished, through every later component, before the next, so that a small
// group is done while its rows are in cache; the groups come out in the same order as
// splitting every group by one component at a time. A group that agrees on the component
// (a hub's valence, mostly) is not cut. A large group is cut in linear time, without
// sorting: see cutByBuckets.
class RowGrouper {
  public:
    RowGrouper(const RowTable& rows, const std::vector<double>& tolerance, std::size_t bucketedFrom)
        : rows_(rows), tolerance_(tolerance), bucketedFrom_(bucketedFrom), id_(rows.size()),
          group_(rows.size()) {
        std::iota(id_.begin(), id_.end(), 0U);
        if (!id_.empty()) {
            split(0, id_.size(), 0);
        }
    }
    std::vector<std::uint32_t> groups() && { return std::move(group_); }

  private:
    double at(std::size_t k, std::size_t c) const { return rows_.at(id_[k], c); }

    void split(std::size_t b, std::size_t e, std::size_t c) {
        if (e - b == 1 || c == rows_.width()) {
            for (std::size_t k = b; k < e; ++k) {
                group_[id_[k]] = groups_;
            }
            ++groups_;
            return;
        }
        const double tol = tolerance_[std::min(c, tolerance_.size() - 1)];
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t k = b; k < e; ++k) {
            const double x = at(k, c);
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        if (hi - lo <= tol) {
            split(b, e, c + 1);
            return;
        }
        const std::size_t first = cuts_.size();
        if (e - b < bucketedFrom_ || !cutByBuckets(b, e, c, tol)) {
            cutBySort(b, e, c, tol);
        }
        for (std::size_t i = first; i + 1 < cuts_.size(); ++i) {
            split(cuts_[i], cuts_[i + 1], c + 1); // pushes and pops past cuts_[first..]
        }
        cuts_.resize(first);
    }

    // Orders rows [b, e) by component c (ties by row) and pushes the chain bounds (b, each
    // place where the next value is more than tol above the last, e) onto cuts_.
    void cutBySort(std::size_t b, std::size_t e, std::size_t c, double tol) {
        keys_.clear();
        for (std::size_t k = b; k < e; ++k) {
            keys_.push_back({at(k, c), id_[k]});
        }
        std::sort(keys_.begin(), keys_.end());
        cuts_.push_back(b);
        for (std::size_t i = 0; i < keys_.size(); ++i) {
            id_[b + i] = keys_[i].second;
            if (i > 0 && keys_[i].first - keys_[i - 1].first > tol) {
                cuts_.push_back(b + i);
            }
        }
        cuts_.push_back(e);
    }

    // The same chains as cutBySort, in linear time: each row goes into the bucket
    // floor(x / tol), a map that never decreases with x, so that the buckets in key order
    // hold their values in order. A bucket whose values span no more than tol holds no
    // cut; consecutive buckets are one chain when the lowest value of the second is within
    // tol of the highest of the first. Only the distinct keys are sorted. The rows keep
    // their order within a chain (it changes no group: the later splits see only values).
    // Returns false, having changed nothing, where a bucket spans more than tol (floor's
    // rounding) or the keys would not fit: cutBySort then does it.
    bool cutByBuckets(std::size_t b, std::size_t e, std::size_t c, double tol) {
        buckets_.clear();
        slots_.assign(64, kEmpty);
        rowBucket_.resize(e - b);
        for (std::size_t k = b; k < e; ++k) {
            const double x = at(k, c), q = std::floor(x / tol);
            if (!(std::abs(q) < 0x1p62)) {
                return false;
            }
            rowBucket_[k - b] = bucketOf(static_cast<std::int64_t>(q), x);
        }
        for (const Bucket& bk : buckets_) {
            if (bk.hi - bk.lo > tol) {
                return false;
            }
        }
        order_.resize(buckets_.size());
        std::iota(order_.begin(), order_.end(), 0U);
        std::sort(order_.begin(), order_.end(), [&](std::uint32_t x, std::uint32_t y) {
            return buckets_[x].key < buckets_[y].key;
        });
        // Each bucket's chain, and where the chain's rows start (counted, then summed).
        std::vector<std::size_t>& start = chainStart_;
        start.clear();
        for (std::size_t i = 0; i < order_.size(); ++i) {
            const Bucket& bk = buckets_[order_[i]];
            if (i == 0 || bk.lo - buckets_[order_[i - 1]].hi > tol) {
                start.push_back(0);
            }
            buckets_[order_[i]].chain = static_cast<std::uint32_t>(start.size() - 1);
            start.back() += bk.count;
        }
        std::size_t at = b;
        for (std::size_t& s : start) {
            const std::size_t n = s;
            s = at;
            at += n;
        }
        for (std::size_t s : start) {
            cuts_.push_back(s);
        }
        cuts_.push_back(e);
        moved_.resize(e - b);
        for (std::size_t k = b; k < e; ++k) {
            moved_[start[buckets_[rowBucket_[k - b]].chain]++ - b] = id_[k];
        }
        std::copy(moved_.begin(), moved_.end(), id_.begin() + static_cast<std::ptrdiff_t>(b));
        return true;
    }

    struct Bucket {
        std::int64_t key;
        double lo, hi;
        std::size_t count;
        std::uint32_t chain;
    };
    static constexpr std::uint32_t kEmpty = 0xffffffff;

    // The bucket of key (an open-addressing table of bucket indexes), x counted into it.
    std::uint32_t bucketOf(std::int64_t key, double x) {
        std::size_t mask = slots_.size() - 1;
        std::size_t i = hashSlot(key, mask);
        while (slots_[i] != kEmpty && buckets_[slots_[i]].key != key) {
            i = (i + 1) & mask;
        }
        if (slots_[i] == kEmpty) {
            slots_[i] = static_cast<std::uint32_t>(buckets_.size());
            buckets_.push_back({key, x, x, 0, 0});
            if (2 * buckets_.size() > slots_.size()) {
                rehash();
                return bucketOf(key, x);
            }
        }
        Bucket& bk = buckets_[slots_[i]];
        bk.lo = std::min(bk.lo, x);
        bk.hi = std::max(bk.hi, x);
        ++bk.count;
        return slots_[i];
    }
    static std::size_t hashSlot(std::int64_t key, std::size_t mask) {
        return static_cast<std::size_t>((static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ULL) >>
                                        32) &
               mask;
    }
    void rehash() {
        slots_.assign(slots_.size() * 2, kEmpty);
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t j = 0; j < buckets_.size(); ++j) {
            std::size_t i = hashSlot(buckets_[j].key, mask);
            while (slots_[i] != kEmpty) {
                i = (i + 1) & mask;
            }
            slots_[i] = static_cast<std::uint32_t>(j);
        }
    }

    const RowTable& rows_;
    const std::vector<double>& tolerance_;
    std::size_t bucketedFrom_;
    std::vector<std::uint32_t> id_;    // the rows, group after group
    std::vector<std::uint32_t> group_; // per row
    std::uint32_t groups_ = 0;
    std::vector<std::size_t> cuts_; // the chains of the splits in progress, outermost first
    // Scratch, one cut at a time.
    std::vector<std::pair<double, std::uint32_t>> keys_;
    std::vector<Bucket> buckets_;
    std::vector<std::uint32_t> slots_, rowBucket_, order_, moved_;
    std::vector<std::size_t> chainStart_;
};

} // namespace

std::vector<std::uint32_t> groupRows(const RowTable& rows, const std::vector<double>& tolerance,
                                     std::size_t bucketedFrom) {
    return RowGrouper(rows, tolerance, bucketedFrom).groups();
}

} // namespace geodome::detail

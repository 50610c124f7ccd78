// Triangular solves on CHOLMOD's supernodal factor, the elimination tree's halves on both
// cores (see detail/supernodal.hpp).
#include "detail/supernodal.hpp"

#include <algorithm>
#include <climits>
#include <thread>

namespace geodome::detail {

namespace {
using Block = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
// Below this much of the factor (values), a second thread costs more than it saves.
constexpr double kParallelValues = 2e5;
} // namespace

Supernodal::Supernodal(const cholmod_factor& L) : n_(static_cast<Eigen::Index>(L.n)) {
    const auto count = static_cast<int>(L.nsuper);
    const auto* super = static_cast<const int*>(L.super);
    const auto* pi = static_cast<const int*>(L.pi);
    const auto* px = static_cast<const int*>(L.px);
    const auto* rowIndex = static_cast<const int*>(L.s);
    const auto* x = static_cast<const double*>(L.x);
    nodes_.resize(static_cast<std::size_t>(count));
    nodeOfColumn_.assign(static_cast<std::size_t>(n_), -1);
    for (int s = 0; s < count; ++s) {
        Node& node = nodes_[static_cast<std::size_t>(s)];
        node.first = super[s];
        node.cols = super[s + 1] - super[s];
        node.rows = pi[s + 1] - pi[s];
        node.index = rowIndex + pi[s];
        node.values = x + px[s];
        for (int c = node.first; c < node.first + node.cols; ++c) {
            nodeOfColumn_[static_cast<std::size_t>(c)] = s;
        }
    }
    // The supernodal elimination tree: a supernode's parent holds its first row below its
    // own columns. CHOLMOD postorders it, so each subtree is a run of supernodes ending at
    // its root; checked, and solved on one core if not.
    parent_.assign(static_cast<std::size_t>(count), -1);
    std::vector<int> firstOf(static_cast<std::size_t>(count)), size(firstOf.size(), 1);
    std::vector<double> work(firstOf.size());
    for (int s = 0; s < count; ++s) {
        firstOf[static_cast<std::size_t>(s)] = s;
    }
    double total = 0;
    bool runs = true;
    for (int s = 0; s < count; ++s) {
        const auto i = static_cast<std::size_t>(s);
        const Node& node = nodes_[i];
        work[i] += static_cast<double>(node.rows) * node.cols; // its children's already in
        total += static_cast<double>(node.rows) * node.cols;
        runs = runs && size[i] == s - firstOf[i] + 1;
        if (node.rows > node.cols) {
            const int p = nodeOfColumn_[static_cast<std::size_t>(node.index[node.cols])];
            runs = runs && p > s;
            parent_[i] = p;
            if (p > s) {
                const auto j = static_cast<std::size_t>(p);
                firstOf[j] = std::min(firstOf[j], firstOf[i]);
                size[j] += size[i];
                work[j] += work[i];
            }
        }
    }
    std::vector<char> inBin(static_cast<std::size_t>(count), 0);
    if (runs && total >= kParallelValues) {
        // Split the heaviest subtree (its root joins the top) until two bins balance.
        std::vector<std::vector<int>> children(static_cast<std::size_t>(count));
        std::vector<int> items;
        for (int s = 0; s < count; ++s) {
            const int p = parent_[static_cast<std::size_t>(s)];
            (p < 0 ? items : children[static_cast<std::size_t>(p)]).push_back(s);
        }
        const auto heavier = [&](int a, int b) {
            const double wa = work[static_cast<std::size_t>(a)],
                         wb = work[static_cast<std::size_t>(b)];
            return wa != wb ? wa > wb : a < b;
        };
        std::vector<int> binOf;
        for (int round = 0; round < 256 && !items.empty(); ++round) {
            std::sort(items.begin(), items.end(), heavier);
            double load[2] = {0, 0};
            binOf.assign(items.size(), 0);
            for (std::size_t i = 0; i < items.size(); ++i) {
                const int b = load[1] < load[0] ? 1 : 0;
                binOf[i] = b;
                load[b] += work[static_cast<std::size_t>(items[i])];
            }
            const int heaviest = items.front();
            if (std::max(load[0], load[1]) <= 0.52 * (load[0] + load[1]) ||
                children[static_cast<std::size_t>(heaviest)].empty()) {
                break;
            }
            items.erase(items.begin());
            for (int c : children[static_cast<std::size_t>(heaviest)]) {
                items.push_back(c);
            }
        }
        for (std::size_t i = 0; i < items.size(); ++i) {
            const int root = items[i];
            const int from = firstOf[static_cast<std::size_t>(root)];
            bins_[binOf[i]].emplace_back(from, root);
            std::fill(inBin.begin() + from, inBin.begin() + root + 1, 1);
        }
    }
    for (int s = 0; s < count; ++s) {
        if (!inBin[static_cast<std::size_t>(s)]) {
            top_.push_back(s);
        }
    }
    if (!bins_[0].empty() || !bins_[1].empty()) {
        outside_[0] = outside_[1] = Eigen::VectorXd::Zero(n_);
    }
}

// Solves a supernode's own columns of y and takes them from its rows below: into y where
// the row is below `end` (in its own subtree), else into `outside` (the other core's rows
// are never its ancestors, but the top's are both cores'). `scratch` holds the product.
void Supernodal::lowerNode(const Node& s, double* y, double* outside, int end,
                           Eigen::VectorXd& scratch) const {
    const Block l(s.values, s.rows, s.cols, Eigen::OuterStride<>(s.rows));
    Eigen::Map<Eigen::VectorXd> own(y + s.first, s.cols);
    l.topRows(s.cols).triangularView<Eigen::Lower>().solveInPlace(own);
    const int below = s.rows - s.cols;
    if (below > 0) {
        if (scratch.size() < below) {
            scratch.resize(below);
        }
        auto product = scratch.head(below);
        product.noalias() = l.bottomRows(below) * own;
        for (int r = 0; r < below; ++r) {
            const int row = s.index[s.cols + r];
            (row < end ? y : outside)[row] -= product(r);
        }
    }
}

void Supernodal::upperNode(const Node& s, double* x, Eigen::VectorXd& scratch) const {
    const Block l(s.values, s.rows, s.cols, Eigen::OuterStride<>(s.rows));
    Eigen::Map<Eigen::VectorXd> own(x + s.first, s.cols);
    const int below = s.rows - s.cols;
    if (below > 0) {
        if (scratch.size() < below) {
            scratch.resize(below);
        }
        auto above = scratch.head(below);
        for (int r = 0; r < below; ++r) {
            above(r) = x[s.index[s.cols + r]];
        }
        own.noalias() -= l.bottomRows(below).transpose() * above;
    }
    l.topRows(s.cols).triangularView<Eigen::Lower>().transpose().solveInPlace(own);
}

void Supernodal::lower(Eigen::Ref<Eigen::VectorXd> y) const {
    if (!bins_[0].empty() || !bins_[1].empty()) {
        const auto solveBin = [&](int b) {
            for (const auto& [from, root] : bins_[b]) {
                const Node& r = nodes_[static_cast<std::size_t>(root)];
                for (int s = from; s <= root; ++s) {
                    lowerNode(nodes_[static_cast<std::size_t>(s)], y.data(), outside_[b].data(),
                              r.first + r.cols, scratch_[b]);
                }
            }
        };
        std::thread other(solveBin, 1);
        solveBin(0);
        other.join();
        // The top's rows are all the cores wrote outside their own: gathered, and cleared
        // for the next solve.
        for (int s : top_) {
            const Node& node = nodes_[static_cast<std::size_t>(s)];
            for (int c = node.first; c < node.first + node.cols; ++c) {
                y(c) += outside_[0](c) + outside_[1](c);
                outside_[0](c) = outside_[1](c) = 0;
            }
        }
    }
    for (int s : top_) {
        lowerNode(nodes_[static_cast<std::size_t>(s)], y.data(), nullptr, INT_MAX, scratch_[0]);
    }
}

void Supernodal::upper(Eigen::Ref<Eigen::VectorXd> x) const {
    for (auto s = top_.rbegin(); s != top_.rend(); ++s) {
        upperNode(nodes_[static_cast<std::size_t>(*s)], x.data(), scratch_[0]);
    }
    if (!bins_[0].empty() || !bins_[1].empty()) {
        const auto solveBin = [&](int b) {
            for (const auto& [from, root] : bins_[b]) {
                for (int s = root; s >= from; --s) {
                    upperNode(nodes_[static_cast<std::size_t>(s)], x.data(), scratch_[b]);
                }
            }
        };
        std::thread other(solveBin, 1);
        solveBin(0);
        other.join();
    }
}

Eigen::MatrixXd Supernodal::inverseBlock(const std::vector<int>& rows) const {
    // The supernodes on the rows' paths to the root, in order (descendants first).
    std::vector<int> path;
    for (int k : rows) {
        for (int s = nodeOfColumn_[static_cast<std::size_t>(k)]; s >= 0;
             s = parent_[static_cast<std::size_t>(s)]) {
            if (std::find(path.begin(), path.end(), s) != path.end()) {
                break;
            }
            path.push_back(s);
        }
    }
    std::sort(path.begin(), path.end());
    // Their columns, numbered in a compact Y.
    std::vector<std::pair<int, int>> local; // (column, row of Y), sorted by column
    int height = 0;
    for (int s : path) {
        const Node& node = nodes_[static_cast<std::size_t>(s)];
        for (int c = 0; c < node.cols; ++c) {
            local.emplace_back(node.first + c, height++);
        }
    }
    const auto rowOf = [&](int column) {
        return std::lower_bound(local.begin(), local.end(), std::pair<int, int>(column, INT_MIN))
            ->second;
    };
    const auto m = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(height, m);
    for (Eigen::Index i = 0; i < m; ++i) {
        Y(rowOf(rows[static_cast<std::size_t>(i)]), i) = 1;
    }
    for (int s : path) {
        const Node& node = nodes_[static_cast<std::size_t>(s)];
        const Block l(node.values, node.rows, node.cols, Eigen::OuterStride<>(node.rows));
        const int at = rowOf(node.first);
        auto own = Y.middleRows(at, node.cols);
        l.topRows(node.cols).triangularView<Eigen::Lower>().solveInPlace(own);
        if (node.rows > node.cols) {
            const Eigen::MatrixXd below = l.bottomRows(node.rows - node.cols) * own;
            for (int r = 0; r < node.rows - node.cols; ++r) {
                Y.row(rowOf(node.index[node.cols + r])) -= below.row(r);
            }
        }
    }
    return Y.transpose() * Y;
}

} // namespace geodome::detail

// Triangular solves on CHOLMOD's supernodal factor L of K = P^T L L^T P, read in place:
// on both cores, where CHOLMOD's own solve uses one. The elimination tree's two halves
// below the top separators are independent, and a solve reads the whole factor for one
// vector (GD(100,0): 141 MB, 14 ms a half-solve on one core), so the two halves side by
// side take little more than half the time. And the sparse solve of a few unit vectors,
// which reads only their paths up the tree. Private to src/analysis/.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <suitesparse/cholmod.h>
#include <utility>
#include <vector>

namespace geodome::detail {

class Supernodal {
  public:
    /// L must be supernodal and LL^T, and stay alive and unchanged while this lives.
    explicit Supernodal(const cholmod_factor& L);
    /// y := L^-1 y, and x := L^-T x, in the permuted order; one at a time.
    void lower(Eigen::Ref<Eigen::VectorXd> y) const;
    void upper(Eigen::Ref<Eigen::VectorXd> x) const;
    /// The Gram matrix of L^-1 e_k for the rows k given (permuted order): the block of K^-1
    /// at those degrees of freedom. Reads only the supernodes on their paths to the root.
    Eigen::MatrixXd inverseBlock(const std::vector<int>& rows) const;
    /// Whether the solves are split between the cores (the factor is large enough).
    bool split() const { return !bins_[0].empty() || !bins_[1].empty(); }

  private:
    struct Node {
        int first = 0, cols = 0, rows = 0; // first column; columns; rows (cols of them its own)
        const int* index = nullptr;        // its rows
        const double* values = nullptr;    // rows x cols, column-major
    };
    using Ranges = std::vector<std::pair<int, int>>; // supernodes [first, last] of subtrees

    void lowerNode(const Node& s, double* y, double* outside, int end,
                   Eigen::VectorXd& scratch) const;
    void upperNode(const Node& s, double* x, Eigen::VectorXd& scratch) const;

    std::vector<Node> nodes_;
    std::vector<int> parent_, nodeOfColumn_;
    Ranges bins_[2];       // the subtrees each core solves
    std::vector<int> top_; // the supernodes above them, solved on one core
    Eigen::Index n_ = 0;
    // Each core's rows outside its subtree (zero between solves) and its products: kept, so
    // a solve allocates nothing. One solve at a time.
    mutable Eigen::VectorXd outside_[2], scratch_[2];
};

} // namespace geodome::detail

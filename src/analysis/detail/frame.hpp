// The frame's stiffness, shared by the static solve and buckling: the element matrices,
// the assembled K with its equation numbers, and CHOLMOD's factorization of it. Private to
// src/analysis/ (Eigen, CHOLMOD and Spectra stay behind analysis.hpp).
#pragma once

#include "analysis/analysis.hpp"
#include "supernodal.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace geodome::detail {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

/// Triangle-free normal and area of a planar (or nearly) polygon: Newell's method.
std::pair<Vec3, double> normalAndArea(const StructuralModel& m,
                                      const std::vector<std::uint32_t>& f);

/// A member's local axes (rows): x along a -> b, z toward the dome's radius at its middle.
std::array<Vec3, 3> memberAxes(Vec3 a, Vec3 b);
/// The 12 x 12 rotation from global to the local axes, for both ends' translations and
/// rotations.
Mat12 rotation12(const std::array<Vec3, 3>& ax);
/// A member's element matrix in its local axes: a truss bar's axial stiffness, or (rigid)
/// an Euler-Bernoulli beam's.
Mat12 memberLocal(const AnalysisOptions& o, bool rigid, double L);

// The BLAS on one thread while it lives: a triangular solve calls it once per supernode,
// on blocks too small to share, and OpenBLAS's threads then spend more time waking and
// yielding than solving (GD(100,0): 2.7 s of system time in a 4 s verdict). The
// factorization's large products keep both cores.
class SerialBlas {
  public:
    SerialBlas();
    SerialBlas(const SerialBlas&) = delete;
    SerialBlas& operator=(const SerialBlas&) = delete;
    ~SerialBlas();

  private:
    int threads_ = 0;
};

// CHOLMOD's supernodal Cholesky of K (its lower triangle), ordered by METIS's nested
// dissection of the hubs' graph rather than of the degrees of freedom: a ninth of the graph
// to order, and each hub's degrees of freedom kept together. ok() is false when K is not
// positive definite, or nearly not: the smallest pivot below 1e-9 of the largest
// (cholmod_rcond). The one place that calls CHOLMOD.
class Cholesky {
  public:
    Cholesky(const SparseMatrix& lower, const std::vector<std::int32_t>& nodeOfDof,
             const std::vector<std::array<std::uint32_t, 2>>& nodeEdges, std::size_t nodes);
    Cholesky(const Cholesky&) = delete;
    Cholesky& operator=(const Cholesky&) = delete;
    ~Cholesky();
    bool ok() const { return ok_; }
    /// K^-1 B, for one right-hand side or many at once.
    Eigen::MatrixXd solve(Eigen::MatrixXd b);
    /// The halves of that solve, K = P^T L L^T P: L^-1 P b and P^T L^-T b, on both cores.
    /// The eigenproblem of buckling is symmetric in them, with no product by K.
    Eigen::VectorXd forward(const Eigen::VectorXd& b) const;
    Eigen::VectorXd backward(const Eigen::VectorXd& b) const;
    /// The block of K^-1 at the degrees of freedom given, as (L^-1 P e_i) . (L^-1 P e_j):
    /// each L^-1 P e_i is sparse (the unit's path up the elimination tree), so a hub's
    /// block costs a few branches of the tree where a full solve reads the whole factor.
    Eigen::MatrixXd inverseBlock(const std::vector<std::int64_t>& dofs) const;
    /// The factor's halves, or null when CHOLMOD did not give a supernodal LL^T.
    const Supernodal* halves() const { return halves_.get(); }

  private:
    // CHOLMOD's solve on b into the buffer x_, reused from call to call (a fresh solution
    // of a large frame is megabytes of pages the kernel zeroes).
    void step(int sys, cholmod_dense* b);

    cholmod_common c_{};
    cholmod_sparse a_{};
    cholmod_factor* factor_ = nullptr;
    bool ok_ = false;
    cholmod_dense *x_ = nullptr, *y_ = nullptr, *e_ = nullptr;
    std::vector<int> rowOf_; // K's row d is the factor's rowOf_[d] (the inverse of its Perm)
    std::unique_ptr<Supernodal> halves_;
};

// The frame's stiffness matrix, its equation numbers and its factorization.
struct Stiffness {
    bool rigid = false;
    int per = 3;                    // degrees of freedom per node
    std::vector<std::int64_t> eq;   // per node and degree of freedom; -1 where held
    std::vector<std::uint8_t> held; // per node
    std::int64_t free = 0;
    SparseMatrix K; // lower triangle
    std::unique_ptr<Cholesky> llt;
};

// Assembles and factors K. Throws Mechanism when the frame can move without straining.
Stiffness stiffness(const StructuralModel& m, const AnalysisOptions& o);

/// How buckling's eigenvalue is found: our Lanczos, testing for convergence at every step
/// (Spectra its fallback), or Spectra's alone, the check beside it.
enum class EigenMethod { Lanczos, Spectra };

/// The lowest positive buckling factor of the frame st under member forces (see
/// analysis.hpp's bucklingFactor), with K already factored.
double bucklingFactor(const StructuralModel& m, const Stiffness& st,
                      const std::vector<double>& forces, EigenMethod method = EigenMethod::Lanczos);

/// analysis.hpp's solveLoads on a frame already factored; buckling: its factor too.
CaseResult solveLoads(const StructuralModel& m, const AnalysisOptions& o, const Stiffness& st,
                      const std::string& name, std::vector<Vec3> loads, bool buckling);
/// analysis.hpp's hubStiffness on a frame already factored.
std::vector<HubStiffness> hubStiffness(const StructuralModel& m, const AnalysisOptions& o,
                                       const Stiffness& st);

} // namespace geodome::detail

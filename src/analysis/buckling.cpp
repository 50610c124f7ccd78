// Global buckling: the lowest factor on a case's member forces at which the frame's
// stiffness K + lambda K_G is singular. With K = P^T L L^T P (CHOLMOD), the largest mu of
// C = L^-1 P (-K_G) P^T L^-T, a symmetric matrix with the eigenvalues of K^-1 (-K_G), gives
// lambda = 1 / mu; found by Lanczos on C, each step two half-solves on both cores
// (detail/supernodal.hpp) and K_G applied member by member, with Spectra's Lanczos on the
// same C as the check beside it and the fallback. GD(100,0) at 3 m: 35 steps, 0.7 s.
#include "analysis/analysis.hpp"
#include "detail/frame.hpp"

#include <Eigen/Eigenvalues>
#include <Spectra/SymEigsSolver.h>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace geodome {
using namespace detail;
namespace {

// -K_G x, member by member and never assembled: each member in compression (N < 0)
// softens its ends across itself, (-N / L)(I - e e^T) on the difference of their motions.
struct Geometric {
    struct Member {
        std::array<std::int64_t, 6> dofs; // its ends' translations; -1 where held
        Eigen::Vector3d e;
        double k; // -N / L
    };
    std::vector<Member> members;

    void apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
        y.setZero();
        for (const Member& m : members) {
            Eigen::Vector3d d = Eigen::Vector3d::Zero();
            for (int r = 0; r < 3; ++r) {
                const std::int64_t a = m.dofs[static_cast<std::size_t>(r)],
                                   b = m.dofs[static_cast<std::size_t>(r + 3)];
                d(r) = (a >= 0 ? x(a) : 0.0) - (b >= 0 ? x(b) : 0.0);
            }
            const Eigen::Vector3d f = m.k * (d - m.e * m.e.dot(d));
            for (int r = 0; r < 3; ++r) {
                const std::int64_t a = m.dofs[static_cast<std::size_t>(r)],
                                   b = m.dofs[static_cast<std::size_t>(r + 3)];
                if (a >= 0) {
                    y(a) += f(r);
                }
                if (b >= 0) {
                    y(b) -= f(r);
                }
            }
        }
    }
};

// C x = L^-1 P (-K_G) P^T L^-T x.
struct Symmetric {
    using Scalar = double;
    const Geometric& geometric;
    const Cholesky& llt;
    Eigen::Index n;
    Eigen::Index rows() const { return n; }
    Eigen::Index cols() const { return n; }
    Eigen::VectorXd apply(const Eigen::VectorXd& x) const {
        Eigen::VectorXd g(n);
        geometric.apply(llt.backward(x), g);
        return llt.forward(g);
    }
    void perform_op(const double* x, double* y) const {
        Eigen::Map<Eigen::VectorXd>(y, n) = apply(Eigen::Map<const Eigen::VectorXd>(x, n));
    }
};

// The largest eigenvalue of C by Lanczos with full reorthogonalization, testing the
// largest Ritz value at every step (its residual |C y - theta y| = beta |s_last|, under
// `tol` of it) where Spectra tests only when its basis is full (GD(100,0) at 1e-4: 40 steps,
// Spectra 49).
// Restarted from that Ritz vector when 64 vectors did not settle it; NaN after 8 restarts.
double lanczosLargest(const Symmetric& c, double tol) {
    const Eigen::Index n = c.rows(), cap = std::min<Eigen::Index>(n, 64);
    std::mt19937 random(20261221); // the same input, the same digits
    Eigen::MatrixXd Q(n, cap);
    Eigen::VectorXd q(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        q(i) = static_cast<double>(random()) / 4294967296.0 - 0.5;
    }
    q.normalize();
    for (int restart = 0; restart < 8; ++restart) {
        Eigen::VectorXd alpha(cap), beta(cap);
        Q.col(0) = q;
        for (Eigen::Index j = 0; j < cap; ++j) {
            Eigen::VectorXd w = c.apply(Q.col(j));
            alpha(j) = Q.col(j).dot(w);
            w -= alpha(j) * Q.col(j);
            if (j > 0) {
                w -= beta(j - 1) * Q.col(j - 1);
            }
            // And against every vector so far: the three-term recurrence alone loses
            // orthogonality as soon as a Ritz value converges.
            w.noalias() -= Q.leftCols(j + 1) * (Q.leftCols(j + 1).transpose() * w);
            beta(j) = w.norm();
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
            eig.computeFromTridiagonal(alpha.head(j + 1), beta.head(j), Eigen::ComputeEigenvectors);
            const double top = eig.eigenvalues()(j);
            const double residual = beta(j) * std::abs(eig.eigenvectors()(j, j));
            const double scale =
                std::max(std::abs(top), 1e-12 * eig.eigenvalues().cwiseAbs().maxCoeff());
            if (residual <= tol * scale || j + 1 == n || beta(j) <= 1e-14 * scale) {
                return top;
            }
            if (j + 1 == cap) {
                q = (Q * eig.eigenvectors().col(j)).normalized();
            } else {
                Q.col(j + 1) = w / beta(j);
            }
        }
    }
    return NAN;
}

// The same by Spectra's Lanczos (restarted implicitly, its convergence tested when the
// basis is full).
double spectraLargest(Symmetric& c, double tol) {
    const Eigen::Index ncv = std::min<Eigen::Index>(c.rows(), 24);
    Spectra::SymEigsSolver<Symmetric> eigs(c, 1, ncv);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestAlge, 2000, tol);
    if (eigs.info() != Spectra::CompInfo::Successful) {
        return NAN;
    }
    return eigs.eigenvalues()(0);
}

} // namespace

namespace detail {

double bucklingFactor(const StructuralModel& m, const Stiffness& st,
                      const std::vector<double>& forces, EigenMethod method) {
    if (st.free < 3) {
        return INFINITY;
    }
    const auto per = static_cast<std::size_t>(st.per);
    Geometric g;
    g.members.reserve(m.members.size());
    bool compressed = false;
    for (std::size_t e = 0; e < m.members.size(); ++e) {
        const auto [a, b] = m.members[e];
        const Vec3 d = m.nodes[b] - m.nodes[a];
        const double L = norm(d);
        compressed = compressed || forces[e] < 0; // tension stiffens: its part is negative
        Geometric::Member& k = g.members.emplace_back();
        for (std::size_t r = 0; r < 3; ++r) {
            k.dofs[r] = st.eq[a * per + r];
            k.dofs[r + 3] = st.eq[b * per + r];
        }
        k.e = Eigen::Vector3d(d.x / L, d.y / L, d.z / L);
        k.k = -forces[e] / L;
    }
    if (!compressed) {
        return INFINITY;
    }
    Symmetric c{g, *st.llt, static_cast<Eigen::Index>(st.free)};
    // The factor is reported to four figures and compared with one: a residual of 1e-3 of
    // the eigenvalue puts an eigenvalue within 0.1% of the Ritz value whatever the spectrum,
    // and the Ritz value's own error is of the order of the residual squared over the gap
    // (GD(100,0): 5e-6 of it, 34 solves where 1e-4 takes 40).
    const double tol = 1e-3;
    double mu = method == EigenMethod::Lanczos ? lanczosLargest(c, tol) : NAN;
    if (std::isnan(mu)) {
        mu = spectraLargest(c, tol);
    }
    if (std::isnan(mu)) {
        throw std::runtime_error("the buckling eigenvalue did not converge");
    }
    return mu > 0 ? 1 / mu : INFINITY;
}

} // namespace detail

double bucklingFactor(const StructuralModel& m, const AnalysisOptions& o,
                      const std::vector<double>& forces) {
    return bucklingFactor(m, stiffness(m, o), forces);
}

} // namespace geodome

// Global buckling: the lowest factor on a case's member forces at which the frame's
// stiffness K + lambda K_G is singular, by Spectra's shift-and-invert Lanczos on CHOLMOD's
// factorization of K.
#include "analysis/analysis.hpp"
#include "detail/frame.hpp"

#include <Spectra/SymGEigsSolver.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace geodome {
using namespace detail;
namespace {

// Spectra's operations: y = -K_G x (its lower triangle), and K x and K^-1 x (CHOLMOD).
struct GeometricProduct {
    using Scalar = double;
    const SparseMatrix& lower;
    Eigen::Index rows() const { return lower.rows(); }
    Eigen::Index cols() const { return lower.cols(); }
    void perform_op(const double* x, double* y) const {
        Eigen::Map<Eigen::VectorXd>(y, rows()) =
            lower.selfadjointView<Eigen::Lower>() * Eigen::Map<const Eigen::VectorXd>(x, rows());
    }
};
struct StiffnessInverse {
    using Scalar = double;
    const SparseMatrix& lower;
    Cholesky* llt;
    Eigen::Index rows() const { return lower.rows(); }
    Eigen::Index cols() const { return lower.cols(); }
    void solve(const double* x, double* y) const {
        Eigen::Map<Eigen::VectorXd>(y, rows()) =
            llt->solve(Eigen::Map<const Eigen::VectorXd>(x, rows()));
    }
    void perform_op(const double* x, double* y) const {
        Eigen::Map<Eigen::VectorXd>(y, rows()) =
            lower.selfadjointView<Eigen::Lower>() * Eigen::Map<const Eigen::VectorXd>(x, rows());
    }
};

} // namespace

namespace detail {

double bucklingFactor(const StructuralModel& m, const Stiffness& st,
                      const std::vector<double>& forces) {
    if (st.free < 3) {
        return INFINITY;
    }
    const auto per = static_cast<std::size_t>(st.per);
    // -K_G: a member in compression (N < 0) softens its ends across itself.
    Triplets trips;
    bool compressed = false;
    for (std::size_t e = 0; e < m.members.size(); ++e) {
        const auto [a, b] = m.members[e];
        const Vec3 d = m.nodes[b] - m.nodes[a];
        const double L = norm(d);
        compressed = compressed || forces[e] < 0; // tension stiffens: its part is negative
        const Eigen::Vector3d u(d.x / L, d.y / L, d.z / L);
        const Eigen::Matrix3d g =
            (-forces[e] / L) * (Eigen::Matrix3d::Identity() - u * u.transpose());
        const std::uint32_t ends[2] = {a, b};
        for (int i = 0; i < 2; ++i) {
            for (int j = 0; j < 2; ++j) {
                const double sign = i == j ? 1.0 : -1.0;
                for (int r = 0; r < 3; ++r) {
                    const std::int64_t gi = st.eq[ends[i] * per + static_cast<std::size_t>(r)];
                    for (int c = 0; c < 3; ++c) {
                        const std::int64_t gj = st.eq[ends[j] * per + static_cast<std::size_t>(c)];
                        if (gi >= 0 && gj >= 0 && gj <= gi && g(r, c) != 0) {
                            trips.emplace_back(static_cast<int>(gi), static_cast<int>(gj),
                                               sign * g(r, c));
                        }
                    }
                }
            }
        }
    }
    if (!compressed) {
        return INFINITY;
    }
    SparseMatrix G(st.K.rows(), st.K.cols());
    G.setFromTriplets(trips.begin(), trips.end());
    GeometricProduct op{G};
    StiffnessInverse bop{st.K, st.llt.get()};
    const Eigen::Index n = st.K.rows();
    const Eigen::Index ncv = std::min<Eigen::Index>(n, 24);
    Spectra::SymGEigsSolver<GeometricProduct, StiffnessInverse, Spectra::GEigsMode::RegularInverse>
        eigs(op, bop, 1, ncv);
    eigs.init();
    // The factor is reported to three figures and compared with one: a residual of 1e-4 of
    // the eigenvalue puts the Ritz value far closer than that (its error is of the order of
    // the residual squared over the gap), in half the Lanczos steps of 1e-9 (issue 38).
    eigs.compute(Spectra::SortRule::LargestAlge, 2000, 1e-4);
    if (eigs.info() != Spectra::CompInfo::Successful) {
        throw std::runtime_error("the buckling eigenvalue did not converge");
    }
    const double mu = eigs.eigenvalues()(0);
    return mu > 0 ? 1 / mu : INFINITY;
}

} // namespace detail

double bucklingFactor(const StructuralModel& m, const AnalysisOptions& o,
                      const std::vector<double>& forces) {
    return bucklingFactor(m, stiffness(m, o), forces);
}

} // namespace geodome

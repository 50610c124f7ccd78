// The static solve: K assembled from the members (truss bars, or beams with rigid joints),
// factored by CHOLMOD, solved for each case's loads; a frame that can move without
// straining is a Mechanism, its free motions placed. And the frame's stiffness at its
// weakest hubs.
#include "analysis/analysis.hpp"
#include "core/measure.hpp"
#include "detail/frame.hpp"
#include "detail/quantity.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseQR>
#include <algorithm>
#include <cmath>
#include <dlfcn.h>
#include <map>
#include <memory>
#include <utility>

namespace geodome {
using namespace detail;

namespace detail {

namespace {
// OpenBLAS's own calls, where it is the BLAS (Debian's libblas3 alternatives may be another).
using SetThreads = void (*)(int);
using GetThreads = int (*)();
SetThreads setBlasThreads() {
    static const auto f =
        reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    return f;
}
GetThreads getBlasThreads() {
    static const auto f =
        reinterpret_cast<GetThreads>(::dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    return f;
}
} // namespace

SerialBlas::SerialBlas() {
    if (setBlasThreads() && getBlasThreads()) {
        threads_ = getBlasThreads()();
        if (threads_ > 1) {
            setBlasThreads()(1);
        }
    }
}

SerialBlas::~SerialBlas() {
    if (threads_ > 1) {
        setBlasThreads()(threads_);
    }
}

Cholesky::Cholesky(const SparseMatrix& lower, const std::vector<std::int32_t>& nodeOfDof,
                   const std::vector<std::array<std::uint32_t, 2>>& nodeEdges, std::size_t nodes) {
    cholmod_start(&c_);
    c_.print = 0; // a refusal is ours to word
    c_.error_handler = nullptr;
    // The order of the free hubs' graph (each hub adjacent to itself).
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(nodeEdges.size() + nodes);
    for (std::size_t v = 0; v < nodes; ++v) {
        t.emplace_back(static_cast<int>(v), static_cast<int>(v), 1.0);
    }
    for (const auto& [a, b] : nodeEdges) {
        t.emplace_back(static_cast<int>(std::max(a, b)), static_cast<int>(std::min(a, b)), 1.0);
    }
    SparseMatrix graph(static_cast<Eigen::Index>(nodes), static_cast<Eigen::Index>(nodes));
    graph.setFromTriplets(t.begin(), t.end());
    cholmod_sparse g = Eigen::viewAsCholmod(std::as_const(graph).selfadjointView<Eigen::Lower>());
    std::vector<int> nodeOrder(nodes);
    const bool ordered = nodes > 0 && cholmod_metis(&g, nullptr, 0, 1, nodeOrder.data(), &c_);
    std::vector<int> perm;
    perm.reserve(nodeOfDof.size());
    if (ordered) {
        // Each hub's degrees of freedom, in the hubs' order.
        std::vector<std::vector<int>> dofs(nodes);
        for (std::size_t k = 0; k < nodeOfDof.size(); ++k) {
            dofs[static_cast<std::size_t>(nodeOfDof[k])].push_back(static_cast<int>(k));
        }
        for (int v : nodeOrder) {
            perm.insert(perm.end(), dofs[static_cast<std::size_t>(v)].begin(),
                        dofs[static_cast<std::size_t>(v)].end());
        }
        c_.nmethods = 1;
        c_.method[0].ordering = CHOLMOD_GIVEN;
    }
    c_.supernodal = CHOLMOD_SUPERNODAL;
    a_ = Eigen::viewAsCholmod(lower.selfadjointView<Eigen::Lower>());
    factor_ = cholmod_analyze_p(&a_, ordered ? perm.data() : nullptr, nullptr, 0, &c_);
    ok_ = factor_ != nullptr && cholmod_factorize(&a_, factor_, &c_) && c_.status == CHOLMOD_OK &&
          factor_->minor == factor_->n && cholmod_rcond(factor_, &c_) > 1e-9;
    if (ok_ && factor_->is_super && factor_->is_ll) {
        const auto* order = static_cast<const int*>(factor_->Perm);
        rowOf_.assign(factor_->n, 0);
        for (std::size_t k = 0; k < factor_->n; ++k) {
            rowOf_[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
        }
        halves_ = std::make_unique<Supernodal>(*factor_);
    }
}

Cholesky::~Cholesky() {
    halves_.reset();
    for (cholmod_dense** d : {&x_, &y_, &e_}) {
        if (*d) {
            cholmod_free_dense(d, &c_);
        }
    }
    if (factor_) {
        cholmod_free_factor(&factor_, &c_);
    }
    cholmod_finish(&c_);
}

void Cholesky::step(int sys, cholmod_dense* b) {
    const SerialBlas serial;
    if (!cholmod_solve2(sys, factor_, b, nullptr, &x_, nullptr, &y_, &e_, &c_)) {
        throw std::runtime_error("CHOLMOD could not solve");
    }
}

Eigen::MatrixXd Cholesky::solve(Eigen::MatrixXd b) {
    cholmod_dense B = Eigen::viewAsCholmod(b);
    step(CHOLMOD_A, &B);
    return Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x_->x),
                                             static_cast<Eigen::Index>(x_->nrow),
                                             static_cast<Eigen::Index>(x_->ncol));
}

Eigen::VectorXd Cholesky::forward(const Eigen::VectorXd& b) const {
    if (!halves_) {
        throw std::runtime_error("CHOLMOD gave no supernodal factor");
    }
    const auto* perm = static_cast<const int*>(factor_->Perm);
    Eigen::VectorXd y(b.size());
    for (Eigen::Index k = 0; k < b.size(); ++k) {
        y(k) = b(perm[k]);
    }
    halves_->lower(y);
    return y;
}

Eigen::VectorXd Cholesky::backward(const Eigen::VectorXd& b) const {
    if (!halves_) {
        throw std::runtime_error("CHOLMOD gave no supernodal factor");
    }
    Eigen::VectorXd z = b;
    halves_->upper(z);
    const auto* perm = static_cast<const int*>(factor_->Perm);
    Eigen::VectorXd x(b.size());
    for (Eigen::Index k = 0; k < b.size(); ++k) {
        x(perm[k]) = z(k);
    }
    return x;
}

Eigen::MatrixXd Cholesky::inverseBlock(const std::vector<std::int64_t>& dofs) const {
    if (!halves_) {
        throw std::runtime_error("CHOLMOD gave no supernodal factor");
    }
    std::vector<int> rows;
    for (std::int64_t d : dofs) {
        rows.push_back(rowOf_[static_cast<std::size_t>(d)]);
    }
    return halves_->inverseBlock(rows);
}

// A member's local axes (rows): x along a -> b, z toward the dome's radius at its middle.
std::array<Vec3, 3> memberAxes(Vec3 a, Vec3 b) {
    const Vec3 x = normalized(b - a);
    Vec3 r = a + b;
    if (norm(r - dot(r, x) * x) < 1e-9 * norm(b - a)) {
        r = std::abs(x.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    }
    const Vec3 z = normalized(r - dot(r, x) * x);
    return {x, cross(z, x), z};
}

Mat12 rotation12(const std::array<Vec3, 3>& ax) {
    Mat12 t = Mat12::Zero();
    for (int b = 0; b < 4; ++b) {
        for (int r = 0; r < 3; ++r) {
            const Vec3 a = ax[static_cast<std::size_t>(r)];
            t(3 * b + r, 3 * b + 0) = a.x;
            t(3 * b + r, 3 * b + 1) = a.y;
            t(3 * b + r, 3 * b + 2) = a.z;
        }
    }
    return t;
}

} // namespace detail

namespace {

Mat12 beamLocal(const Section& s, const Material& mat, double L) {
    Mat12 k = Mat12::Zero();
    const double E = mat.E, ea = E * s.area / L, gj = mat.G * s.J / L;
    const double z12 = 12 * E * s.Iz / (L * L * L), z6 = 6 * E * s.Iz / (L * L),
                 z4 = 4 * E * s.Iz / L, z2 = 2 * E * s.Iz / L;
    const double y12 = 12 * E * s.Iy / (L * L * L), y6 = 6 * E * s.Iy / (L * L),
                 y4 = 4 * E * s.Iy / L, y2 = 2 * E * s.Iy / L;
    auto set = [&](int i, int j, double v) { k(i, j) = k(j, i) = v; };
    set(0, 0, ea), set(0, 6, -ea), set(6, 6, ea);
    set(3, 3, gj), set(3, 9, -gj), set(9, 9, gj);
    // v, theta_z (bending in x-y, Iz)
    set(1, 1, z12), set(1, 5, z6), set(1, 7, -z12), set(1, 11, z6);
    set(5, 5, z4), set(5, 7, -z6), set(5, 11, z2);
    set(7, 7, z12), set(7, 11, -z6), set(11, 11, z4);
    // w, theta_y (bending in x-z, Iy)
    set(2, 2, y12), set(2, 4, -y6), set(2, 8, -y12), set(2, 10, -y6);
    set(4, 4, y4), set(4, 8, y6), set(4, 10, y2);
    set(8, 8, y12), set(8, 10, y6), set(10, 10, y4);
    return k;
}

// The free motions of a stiffness matrix that CHOLMOD found singular (or nearly): counted
// and placed by the pivots of an LDL^T, or by a rank-revealing QR when that breaks down.
// Returns the number of motions and the nodes whose degrees of freedom they are.
std::pair<std::size_t, std::vector<std::uint32_t>>
freeMotions(const SparseMatrix& lower, const std::vector<std::uint32_t>& nodeOf) {
    const SparseMatrix K = lower.selfadjointView<Eigen::Lower>();
    const auto free = K.rows();
    Eigen::SimplicialLDLT<SparseMatrix> ldlt(K);
    std::vector<std::uint32_t> moving;
    std::size_t motions = 0;
    if (ldlt.info() == Eigen::Success) {
        const Eigen::VectorXd D = ldlt.vectorD();
        double biggest = 0;
        for (Eigen::Index i = 0; i < D.size(); ++i) {
            biggest = std::max(biggest, std::abs(D(i)));
        }
        const auto& perm = ldlt.permutationP().indices();
        std::vector<Eigen::Index> original(static_cast<std::size_t>(free));
        for (Eigen::Index j = 0; j < perm.size(); ++j) {
            original[static_cast<std::size_t>(perm(j))] = j;
        }
        for (Eigen::Index i = 0; i < D.size(); ++i) {
            if (!(std::abs(D(i)) > 1e-9 * biggest)) {
                ++motions;
                moving.push_back(
                    nodeOf[static_cast<std::size_t>(original[static_cast<std::size_t>(i)])]);
            }
        }
    } else {
        SparseMatrix C = K;
        C.makeCompressed();
        Eigen::SparseQR<SparseMatrix, Eigen::COLAMDOrdering<int>> qr(C);
        qr.setPivotThreshold(1e-9 * C.coeffs().cwiseAbs().maxCoeff());
        const auto rank = qr.rank();
        motions = static_cast<std::size_t>(std::max<Eigen::Index>(1, free - rank));
        const auto& cols = qr.colsPermutation().indices();
        for (Eigen::Index i = rank; i < cols.size(); ++i) {
            moving.push_back(nodeOf[static_cast<std::size_t>(cols(i))]);
        }
    }
    std::sort(moving.begin(), moving.end());
    moving.erase(std::unique(moving.begin(), moving.end()), moving.end());
    return {std::max<std::size_t>(motions, 1), moving};
}

} // namespace

namespace detail {

// A member's element matrix in its local axes: a truss bar's axial stiffness, or a beam's.
Mat12 memberLocal(const AnalysisOptions& o, bool rigid, double L) {
    if (rigid) {
        return beamLocal(o.section, o.material, L);
    }
    Mat12 kl = Mat12::Zero();
    const double ea = o.material.E * o.section.area / L;
    kl(0, 0) = kl(6, 6) = ea;
    kl(0, 6) = kl(6, 0) = -ea;
    return kl;
}

// Assembles and factors K. Throws Mechanism when the frame can move without straining.
Stiffness stiffness(const StructuralModel& m, const AnalysisOptions& o) {
    Stiffness st;
    const bool rigid = st.rigid = o.joints == Joints::Rigid;
    const int per = st.per = rigid ? 6 : 3;
    const std::size_t n = m.nodes.size();
    std::vector<std::int64_t>& eq = st.eq;
    std::vector<std::uint8_t>& held = st.held;

    // Free degrees of freedom get equation numbers; supports hold their translations (and,
    // with rigid joints, their rotations: a frame's feet are bolted down).
    eq.assign(n * static_cast<std::size_t>(per), -1);
    held.assign(n, 0);
    for (std::uint32_t s : m.supports) {
        held[s] = 1;
    }
    std::int64_t& free = st.free;
    for (std::size_t v = 0; v < n; ++v) {
        for (int d = 0; d < per; ++d) {
            if (!held[v]) {
                eq[v * static_cast<std::size_t>(per) + static_cast<std::size_t>(d)] = free++;
            }
        }
    }
    auto dofOf = [&](std::uint32_t a, std::uint32_t b, int i) -> std::int64_t {
        const int node = i / 6, d = i % 6;
        if (d >= per) {
            return -1;
        }
        const std::uint32_t v = node == 0 ? a : b;
        return eq[v * static_cast<std::size_t>(per) + static_cast<std::size_t>(d)];
    };
    // The lower triangle of K, which is all CHOLMOD reads. Element matrices are made again
    // when the forces are recovered rather than kept: 2.3 KB a member otherwise.
    Triplets trips;
    trips.reserve(m.members.size() * static_cast<std::size_t>(per * (2 * per + 1)));
    for (std::size_t e = 0; e < m.members.size(); ++e) {
        const std::uint32_t a = m.members[e][0], b = m.members[e][1];
        const Vec3 d = m.nodes[b] - m.nodes[a];
        const double L = norm(d);
        Mat12 kg;
        if (rigid) {
            const Mat12 T = rotation12(memberAxes(m.nodes[a], m.nodes[b]));
            kg = T.transpose() * memberLocal(o, rigid, L) * T;
        } else {
            // A bar: EA/L e e^T, and its negative between the ends (what T^T k T gives, a
            // twelfth of the work).
            const Eigen::Vector3d u(d.x / L, d.y / L, d.z / L);
            const Eigen::Matrix3d k = (o.material.E * o.section.area / L) * u * u.transpose();
            kg.setZero();
            kg.block<3, 3>(0, 0) = k;
            kg.block<3, 3>(6, 6) = k;
            kg.block<3, 3>(0, 6) = -k;
            kg.block<3, 3>(6, 0) = -k;
        }
        for (int i = 0; i < 12; ++i) {
            const std::int64_t gi = dofOf(a, b, i);
            if (gi < 0) {
                continue;
            }
            for (int j = 0; j < 12; ++j) {
                const std::int64_t gj = dofOf(a, b, j);
                if (gj >= 0 && gj <= gi && kg(i, j) != 0) {
                    trips.emplace_back(static_cast<int>(gi), static_cast<int>(gj), kg(i, j));
                }
            }
        }
    }
    SparseMatrix& K = st.K;
    K.resize(static_cast<Eigen::Index>(free), static_cast<Eigen::Index>(free));
    K.setFromTriplets(trips.begin(), trips.end());
    Triplets().swap(trips);
    if (free > 0) {
        // A free motion shows as a failed factorization or a pivot that is zero to rounding
        // (below 1e-9 of the largest); then the pivots of an LDL^T name the hubs.
        std::vector<std::uint32_t> nodeOf(static_cast<std::size_t>(free));
        std::vector<std::int32_t> freeIndex(n, -1), freeNodeOfDof(static_cast<std::size_t>(free));
        std::size_t freeNodes = 0;
        for (std::size_t v = 0; v < n; ++v) {
            if (!held[v]) {
                freeIndex[v] = static_cast<std::int32_t>(freeNodes++);
            }
        }
        for (std::size_t k = 0; k < eq.size(); ++k) {
            if (eq[k] >= 0) {
                const std::size_t v = k / static_cast<std::size_t>(per);
                nodeOf[static_cast<std::size_t>(eq[k])] = static_cast<std::uint32_t>(v);
                freeNodeOfDof[static_cast<std::size_t>(eq[k])] = freeIndex[v];
            }
        }
        std::vector<std::array<std::uint32_t, 2>> freeEdges;
        freeEdges.reserve(m.members.size());
        for (const auto& [a, b] : m.members) {
            if (!held[a] && !held[b]) {
                freeEdges.push_back({static_cast<std::uint32_t>(freeIndex[a]),
                                     static_cast<std::uint32_t>(freeIndex[b])});
            }
        }
        st.llt = std::make_unique<Cholesky>(K, freeNodeOfDof, freeEdges, freeNodes);
        if (!st.llt->ok()) {
            const auto [motions, moving] = freeMotions(K, nodeOf);
            std::string hubs;
            for (std::size_t i = 0; i < std::min<std::size_t>(moving.size(), 5); ++i) {
                hubs += (i ? ", " : "") + std::to_string(moving[i]);
            }
            throw Mechanism(
                "the frame is a mechanism with " + std::string(rigid ? "rigid" : "pinned") +
                " joints: " + std::to_string(motions) + " free motion" + (motions == 1 ? "" : "s") +
                (hubs.empty() ? "" : " (hubs " + hubs + " move)") + "; " +
                (rigid ? "its supports do not hold it"
                       : "use --joints rigid, or --riser-bracing diagonal for a riser wall"));
        }
    }
    return st;
}
} // namespace detail

namespace {

// The same from each hub's own struts alone (sum of EA/L e e^T, its smallest eigenvalue):
// cheap, and a hub whose struts are nearly coplanar is low on it, so its weakest are where
// the frame's own stiffness is worth measuring.
std::vector<HubStiffness> localHubStiffness(const StructuralModel& m, const AnalysisOptions& o) {
    std::vector<Eigen::Matrix3d> k(m.nodes.size(), Eigen::Matrix3d::Zero());
    for (const auto& [a, b] : m.members) {
        const Vec3 d = m.nodes[b] - m.nodes[a];
        const double L = norm(d);
        const Eigen::Vector3d e(d.x / L, d.y / L, d.z / L);
        const Eigen::Matrix3d ke = (o.material.E * o.section.area / L) * e * e.transpose();
        k[a] += ke;
        k[b] += ke;
    }
    std::vector<std::uint8_t> held(m.nodes.size(), 0);
    for (std::uint32_t s : m.supports) {
        held[s] = 1;
    }
    std::vector<HubStiffness> out;
    for (std::uint32_t v = 0; v < m.nodes.size(); ++v) {
        if (!held[v]) {
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(k[v], Eigen::EigenvaluesOnly);
            out.push_back({v, std::max(0.0, eig.eigenvalues()(0))});
        }
    }
    if (out.empty()) {
        return out;
    }
    std::vector<double> values;
    for (const HubStiffness& h : out) {
        values.push_back(h.ratio);
    }
    std::nth_element(values.begin(),
                     values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    const double median = values[values.size() / 2];
    for (HubStiffness& h : out) {
        h.ratio = median > 0 ? h.ratio / median : 0;
    }
    std::stable_sort(out.begin(), out.end(), [](const HubStiffness& x, const HubStiffness& y) {
        return x.ratio < y.ratio;
    });
    return out;
}
} // namespace

std::vector<HubStiffness> detail::hubStiffness(const StructuralModel& m, const AnalysisOptions& o,
                                               const Stiffness& st) {
    // The frame's stiffness at a hub: the least force that moves it a unit, 1 / the largest
    // eigenvalue of its 3 x 3 block of K^-1 (its translations' flexibility, the whole frame
    // taking part). Measured at the weakest hubs by their own struts, and at up to 24 hubs
    // spread over the dome for the median; each block is three sparse half-solves.
    const std::vector<HubStiffness> local = localHubStiffness(m, o);
    if (local.empty()) {
        return {};
    }
    std::vector<std::uint32_t> sample, weakest;
    const std::size_t step = std::max<std::size_t>(1, local.size() / 24);
    std::vector<std::uint32_t> byNode;
    for (const HubStiffness& h : local) {
        byNode.push_back(h.node);
    }
    std::sort(byNode.begin(), byNode.end());
    for (std::size_t i = 0; i < byNode.size(); i += step) {
        sample.push_back(byNode[i]);
    }
    for (std::size_t i = 0; i < std::min<std::size_t>(8, local.size()); ++i) {
        weakest.push_back(local[i].node);
    }
    std::vector<std::uint32_t> probe = sample;
    probe.insert(probe.end(), weakest.begin(), weakest.end());
    std::sort(probe.begin(), probe.end());
    probe.erase(std::unique(probe.begin(), probe.end()), probe.end());
    const auto per = static_cast<std::size_t>(st.per);
    std::map<std::uint32_t, double> at;
    for (std::uint32_t v : probe) {
        const Eigen::Matrix3d c =
            st.llt->inverseBlock({st.eq[v * per], st.eq[v * per + 1], st.eq[v * per + 2]});
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c, Eigen::EigenvaluesOnly);
        at[v] = 1 / eig.eigenvalues()(2);
    }
    std::vector<double> values;
    for (std::uint32_t v : sample) {
        values.push_back(at[v]);
    }
    std::nth_element(values.begin(),
                     values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    const double median = values[values.size() / 2];
    std::vector<HubStiffness> out;
    for (const auto& [v, k] : at) {
        out.push_back({v, median > 0 ? k / median : 0});
    }
    std::stable_sort(out.begin(), out.end(), [](const HubStiffness& x, const HubStiffness& y) {
        return x.ratio < y.ratio;
    });
    return out;
}
std::vector<HubStiffness> hubStiffness(const StructuralModel& m, const AnalysisOptions& o) {
    return detail::hubStiffness(m, o, stiffness(m, o));
}

namespace {

// The load vector on the free degrees of freedom: each node's force on its translations.
Eigen::VectorXd loadVector(const Stiffness& st, const std::vector<Vec3>& loads) {
    const auto per = static_cast<std::size_t>(st.per);
    Eigen::VectorXd F = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(st.free));
    for (std::size_t v = 0; v < loads.size(); ++v) {
        const Vec3 f = loads[v];
        const double xyz[3] = {f.x, f.y, f.z};
        for (std::size_t d = 0; d < 3; ++d) {
            const std::int64_t g = st.eq[v * per + d];
            if (g >= 0) {
                F(static_cast<Eigen::Index>(g)) = xyz[d];
            }
        }
    }
    return F;
}

// A member's utilization and what governs it: tension, compression (yield or Euler
// buckling over its length), or with rigid joints the axial stress and the bending
// stress (`bend`, Pa) together.
struct MemberCheck {
    double utilization = 0;
    const char* mode = nullptr;
};

MemberCheck memberCheck(const AnalysisOptions& o, bool rigid, double N, double L, double bend) {
    const double A = o.section.area, fy = o.material.fy;
    double u = 0;
    const char* mode = nullptr;
    if (N >= 0) {
        u = N / (A * fy);
        mode = "tension";
    } else {
        const double ncr = kPi * kPi * o.material.E * o.section.minI() / (L * L);
        const double yield = -N / (A * fy), buckling = -N / ncr;
        u = std::max(yield, buckling);
        mode = buckling >= yield ? "compression, buckling" : "compression, yield";
    }
    if (rigid) {
        const double combined = (std::abs(N) / A + bend) / fy;
        if (combined > u) {
            u = combined;
            mode = N >= 0 ? "tension and bending" : "compression and bending";
        }
    }
    return {u, mode};
}

// The sums of the loads and of the reactions, and how far they are from balancing.
void addEquilibrium(CaseResult& r) {
    for (const Vec3& f : r.loads) {
        r.loadSum = r.loadSum + f;
    }
    for (const Vec3& q : r.reactions) {
        r.reactionSum = r.reactionSum + q;
    }
    double scale = 0;
    for (const Vec3& f : r.loads) {
        scale += norm(f);
    }
    r.equilibrium = scale > 0 ? norm(r.loadSum + r.reactionSum) / scale : 0.0;
}

} // namespace

CaseResult solveLoads(const StructuralModel& m, const AnalysisOptions& o, const std::string& name,
                      std::vector<Vec3> loads) {
    return detail::solveLoads(m, o, stiffness(m, o), name, std::move(loads), o.buckling);
}

CaseResult detail::solveLoads(const StructuralModel& m, const AnalysisOptions& o,
                              const Stiffness& st, const std::string& name, std::vector<Vec3> loads,
                              bool buckling) {
    const bool rigid = st.rigid;
    const int per = st.per;
    const std::size_t n = m.nodes.size();
    const std::vector<std::int64_t>& eq = st.eq;
    const std::int64_t free = st.free;
    CaseResult r;
    r.name = name;
    r.loads = std::move(loads);
    // A load that overflowed (1e308*self, a wind speed of 1e308) is no load: refused, never a
    // verdict of infinities and NaNs that compare as "OK" (issue 38).
    const auto refuse = [&](const char* what) {
        throw Error(ErrorCode::InvalidInput,
                    "the case '" + name + "' (--load or --combine) " + what +
                        ": a factor, pressure, speed or azimuth in it is too large");
    };
    for (const Vec3& f : r.loads) {
        if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z)) {
            refuse("gives loads that are not finite");
        }
    }
    const Eigen::VectorXd F = loadVector(st, r.loads);

    Eigen::VectorXd U = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free));
    if (free > 0) {
        U = st.llt->solve(F);
    }
    if (!U.allFinite()) {
        refuse("gives displacements that are not finite");
    }

    auto nodeDofs = [&](std::uint32_t v) {
        Eigen::Matrix<double, 6, 1> u = Eigen::Matrix<double, 6, 1>::Zero();
        for (int d = 0; d < per; ++d) {
            const std::int64_t g =
                eq[v * static_cast<std::size_t>(per) + static_cast<std::size_t>(d)];
            if (g >= 0) {
                u(d) = U(static_cast<Eigen::Index>(g));
            }
        }
        return u;
    };
    r.displacements.resize(n);
    r.rotations.resize(n);
    for (std::uint32_t v = 0; v < n; ++v) {
        const auto u = nodeDofs(v);
        r.displacements[v] = {u(0), u(1), u(2)};
        r.rotations[v] = {u(3), u(4), u(5)};
    }
    // Member end forces; what each member does to its nodes gives the reactions.
    std::vector<Vec3> internal(n);
    const double A = o.section.area;
    r.forces.reserve(m.members.size());
    r.moments.reserve(m.members.size());
    r.utilization.reserve(m.members.size());
    r.modes.reserve(m.members.size());
    for (std::size_t e = 0; e < m.members.size(); ++e) {
        const auto [a, b] = m.members[e];
        const Vec3 d = m.nodes[b] - m.nodes[a];
        const double L = norm(d);
        Eigen::Matrix<double, 12, 1> fl = Eigen::Matrix<double, 12, 1>::Zero();
        double N = 0;
        if (rigid) {
            const Mat12 T = rotation12(memberAxes(m.nodes[a], m.nodes[b]));
            Eigen::Matrix<double, 12, 1> ue;
            ue << nodeDofs(a), nodeDofs(b);
            fl = memberLocal(o, rigid, L) * (T * ue);
            const Eigen::Matrix<double, 12, 1> fg = T.transpose() * fl;
            internal[a] = internal[a] + Vec3{fg(0), fg(1), fg(2)};
            internal[b] = internal[b] + Vec3{fg(6), fg(7), fg(8)};
            N = fl(6);
        } else {
            // A bar's force is EA/L times its stretch along itself; it pulls its ends together.
            const Vec3 e1 = d / L;
            N = o.material.E * A / L * dot(e1, r.displacements[b] - r.displacements[a]);
            internal[a] = internal[a] - N * e1;
            internal[b] = internal[b] + N * e1;
        }
        r.forces.push_back(N);
        double bend = 0, moment = 0;
        if (rigid) {
            for (int end : {0, 6}) {
                bend = std::max(bend, std::abs(fl(end + 4)) / o.section.Wy +
                                          std::abs(fl(end + 5)) / o.section.Wz);
                moment = std::max(moment, std::hypot(fl(end + 4), fl(end + 5)));
            }
        }
        r.moments.push_back(moment);
        const MemberCheck c = memberCheck(o, rigid, N, L, bend);
        r.utilization.push_back(c.utilization * o.safety);
        r.modes.emplace_back(c.mode);
    }
    for (std::uint32_t s : m.supports) {
        r.reactions.push_back(internal[s] - r.loads[s]);
    }
    if (!std::all_of(r.forces.begin(), r.forces.end(), [](double f) { return std::isfinite(f); }) ||
        !std::all_of(r.utilization.begin(), r.utilization.end(),
                     [](double u) { return std::isfinite(u); })) {
        refuse("gives strut forces that are not finite");
    }
    addEquilibrium(r);
    if (buckling) {
        r.buckling = bucklingFactor(m, st, r.forces);
    }
    return r;
}

} // namespace geodome

// The primary triangle OAB of GD(m,n) and the labelling of the facet vertices inside it:
// the design in ../shared/design/, sections 2, 4.1 (RC+ and RC-) and 4.3 (facet
// isometric coordinates, the maximal inner triangle CDE, and the g - 1 positions shared
// along each edge, from the HCF g of m and n).
#pragma once

#include "isometric.hpp"

#include <cstdint>
#include <vector>

namespace geodome {

/// Corners of a primary triangle, in counter-clockwise order.
enum class Corner : std::uint8_t { O = 0, A = 1, B = 2 };

/// Edges of a primary triangle, each directed counter-clockwise from its first corner:
/// OA runs O -> A, AB runs A -> B, BO runs B -> O.
enum class Edge : std::uint8_t { OA = 0, AB = 1, BO = 2 };

/// Where a lattice point lies relative to the closed primary triangle.
struct Site {
    enum class Kind : std::uint8_t { Corner, Edge, Interior, Outside };
    Kind kind = Kind::Outside;
    /// Corner: the corner (0 O, 1 A, 2 B). Edge: the edge (0 OA, 1 AB, 2 BO).
    /// Interior: the row-major index among the interior points, 0 .. interiorCount()-1.
    std::int64_t index = 0;
    /// Edge only: steps from the edge's first corner, 1 .. hcf()-1.
    std::int64_t step = 0;
};

/// The primary triangle O(0,0), A(m,n), B(-n,m+n) on the isometric grid.
class PrimaryTriangle {
  public:
    /// m, n >= 0 and not both 0; the caller validates (see geodesic.hpp).
    PrimaryTriangle(std::int64_t m, std::int64_t n);

    std::int64_t m() const { return m_; }
    std::int64_t n() const { return n_; }
    /// The triangulation number T = m^2 + m n + n^2 = |OA|^2.
    std::int64_t triangulationNumber() const { return m_ * m_ + m_ * n_ + n_ * n_; }
    /// g = HCF(m, n): the edge OA passes through g - 1 lattice points between O and A.
    std::int64_t hcf() const { return hcf_; }

    IsoVec corner(Corner c) const;
    IsoVec o() const { return {0, 0}; }
    IsoVec a() const { return {m_, n_}; }
    IsoVec b() const { return {-n_, m_ + n_}; }

    /// RC+: 120 degrees counter-clockwise about the centre; O -> A -> B -> O.
    IsoVec rotateCentrePlus(IsoVec p) const { return {m_ - p.x - p.y, n_ + p.x}; }
    /// RC-: 120 degrees clockwise about the centre; O -> B -> A -> O.
    IsoVec rotateCentreMinus(IsoVec p) const { return {p.y - n_, m_ + n_ - p.x - p.y}; }

    /// Corners C, D, E of the largest equilateral triangle inside OAB along grid lines
    /// (section 4.3): C = (0, n), D = RC+(C) = (m - n, n), E = RC-(C) = (0, m).
    IsoVec innerC() const { return {0, n_}; }
    IsoVec innerD() const { return rotateCentrePlus(innerC()); }
    IsoVec innerE() const { return rotateCentreMinus(innerC()); }

    /// The g - 1 lattice points strictly inside an edge, in order from its first corner
    /// (section 4.3): k (m1 i + n1 j) along OA, RC+ of those along AB, RC- along BO.
    std::vector<IsoVec> sharedEdgePositions(Edge e) const;

    /// Twice the signed area (0, p - first corner of e, e's direction): >= 0 for points on
    /// the triangle's side of edge e's line, 0 on the line.
    std::int64_t edgeSide(Edge e, IsoVec p) const;
    bool containsClosed(IsoVec p) const;

    /// Classify a lattice point; O(1).
    Site classify(IsoVec p) const;
    /// Lattice points strictly inside OAB: (T - 3g + 2) / 2 of them.
    std::int64_t interiorCount() const { return interiorCount_; }

    /// Lattice rows run y = 0 .. m + n; closed-triangle x range of a row (lo > hi if empty).
    struct Range {
        std::int64_t lo, hi;
    };
    Range closedRow(std::int64_t y) const { return rowRange(y, false); }

  private:
    Range rowRange(std::int64_t y, bool strict) const;
    std::int64_t stepAlongOA(IsoVec p) const;

    std::int64_t m_, n_, hcf_;
    std::int64_t m1_, n1_; // (m, n) / g: the step between shared edge positions
    std::vector<std::int64_t> interiorRowStart_; // per row y: index of its first interior point
    std::vector<std::int64_t> interiorRowLo_;    // per row y: x of its first interior point
    std::int64_t interiorCount_ = 0;
};

} // namespace geodome

// Primary triangle labelling; see primary_triangle.hpp and the design's section 4.3.
#include "primary_triangle.hpp"

#include <cassert>
#include <numeric>

namespace geodome {
namespace {

// floor(a / b) and ceil(a / b) for b > 0 and any sign of a.
std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}
std::int64_t ceilDiv(std::int64_t a, std::int64_t b) {
    return -floorDiv(-a, b);
}

} // namespace

PrimaryTriangle::PrimaryTriangle(std::int64_t m, std::int64_t n)
    : m_(m), n_(n), hcf_(std::gcd(m, n)), m1_(m / hcf_), n1_(n / hcf_) {
    assert(m >= 0 && n >= 0 && m + n > 0);
    const std::int64_t rows = m_ + n_ + 1;
    interiorRowStart_.resize(static_cast<std::size_t>(rows));
    interiorRowLo_.resize(static_cast<std::size_t>(rows));
    for (std::int64_t y = 0; y < rows; ++y) {
        const Range r = rowRange(y, true);
        interiorRowStart_[static_cast<std::size_t>(y)] = interiorCount_;
        interiorRowLo_[static_cast<std::size_t>(y)] = r.lo;
        if (r.hi >= r.lo) {
            interiorCount_ += r.hi - r.lo + 1;
        }
    }
    assert(2 * interiorCount_ == triangulationNumber() - 3 * hcf_ + 2);
}

IsoVec PrimaryTriangle::corner(Corner c) const {
    switch (c) {
    case Corner::O:
        return o();
    case Corner::A:
        return a();
    case Corner::B:
        return b();
    }
    return o();
}

std::int64_t PrimaryTriangle::edgeSide(Edge e, IsoVec p) const {
    const auto i = static_cast<int>(e);
    const IsoVec from = corner(static_cast<Corner>(i));
    const IsoVec to = corner(static_cast<Corner>((i + 1) % 3));
    return cross(to - from, p - from);
}

bool PrimaryTriangle::containsClosed(IsoVec p) const {
    return edgeSide(Edge::OA, p) >= 0 && edgeSide(Edge::AB, p) >= 0 && edgeSide(Edge::BO, p) >= 0;
}

// Each edge constraint edgeSide >= 0 (or >= 1 when strict) is linear in x for a fixed row y:
//   OA:  m y - n x                     >= 0
//   AB:  m^2 - (m + n)(y - n) - m x    >= 0
//   BO:  (m + n) x + n y               >= 0
PrimaryTriangle::Range PrimaryTriangle::rowRange(std::int64_t y, bool strict) const {
    const std::int64_t s = strict ? 1 : 0;
    std::int64_t lo = ceilDiv(s - n_ * y, m_ + n_);
    std::int64_t hi = m_ > 0 ? floorDiv(m_ * m_ - (m_ + n_) * (y - n_) - s, m_) : INT64_MAX;
    if (n_ > 0) {
        hi = std::min(hi, floorDiv(m_ * y - s, n_));
    } else if (m_ * y < s) {
        hi = lo - 1; // the OA constraint m y >= s fails for the whole row
    }
    if (m_ == 0 && m_ * m_ - (m_ + n_) * (y - n_) < s) {
        hi = lo - 1; // the AB constraint does not involve x when m = 0
    }
    return {lo, hi};
}

std::int64_t PrimaryTriangle::stepAlongOA(IsoVec p) const {
    return m1_ != 0 ? p.x / m1_ : p.y / n1_;
}

Site PrimaryTriangle::classify(IsoVec p) const {
    const std::int64_t sOA = edgeSide(Edge::OA, p);
    const std::int64_t sAB = edgeSide(Edge::AB, p);
    const std::int64_t sBO = edgeSide(Edge::BO, p);
    if (sOA < 0 || sAB < 0 || sBO < 0) {
        return {Site::Kind::Outside, 0, 0};
    }
    if (sOA == 0 && sBO == 0) {
        return {Site::Kind::Corner, 0, 0};
    }
    if (sOA == 0 && sAB == 0) {
        return {Site::Kind::Corner, 1, 0};
    }
    if (sAB == 0 && sBO == 0) {
        return {Site::Kind::Corner, 2, 0};
    }
    if (sOA == 0) {
        return {Site::Kind::Edge, 0, stepAlongOA(p)};
    }
    if (sAB == 0) {
        return {Site::Kind::Edge, 1, stepAlongOA(rotateCentreMinus(p))};
    }
    if (sBO == 0) {
        return {Site::Kind::Edge, 2, stepAlongOA(rotateCentrePlus(p))};
    }
    const auto row = static_cast<std::size_t>(p.y);
    return {Site::Kind::Interior, interiorRowStart_[row] + p.x - interiorRowLo_[row], 0};
}

std::vector<IsoVec> PrimaryTriangle::sharedEdgePositions(Edge e) const {
    std::vector<IsoVec> out;
    for (std::int64_t k = 1; k < hcf_; ++k) {
        const IsoVec onOA = k * IsoVec{m1_, n1_};
        switch (e) {
        case Edge::OA:
            out.push_back(onOA);
            break;
        case Edge::AB:
            out.push_back(rotateCentrePlus(onOA));
            break;
        case Edge::BO:
            out.push_back(rotateCentreMinus(onOA));
            break;
        }
    }
    return out;
}

} // namespace geodome

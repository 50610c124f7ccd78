// The STL reader (binary and ASCII) and the mesh check: any bytes parse or give nullopt,
// never a crash; every corner read is finite; checkMesh takes whatever parses; a parsed
// soup written as binary STL reads back to the same floats.
#include "emit/stl.hpp"
#include "fuzz.hpp"

#include <cmath>
#include <cstring>
#include <string>

using namespace geodome;

namespace {

std::string binaryStl(const TriangleSoup& soup) {
    std::string out(80, ' ');
    const auto n = static_cast<std::uint32_t>(soup.size());
    out.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : soup) {
        out.append(12, '\0'); // the normal
        for (const Vec3& v : t) {
            const float xyz[3] = {static_cast<float>(v.x), static_cast<float>(v.y),
                                  static_cast<float>(v.z)};
            out.append(reinterpret_cast<const char*>(xyz), 12);
        }
        out.append(2, '\0');
    }
    return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto soup = parseStl(fuzz::text(data, size));
    if (!soup) {
        return 0;
    }
    for (const auto& t : *soup) {
        for (const Vec3& v : t) {
            fuzz::require(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z),
                          "every corner is finite");
        }
    }
    const MeshCheck c = checkMesh(*soup);
    fuzz::require(c.triangles <= soup->size(), "no triangle is made up");
    // Binary STL holds floats: round the soup to floats, then it must read back exactly.
    TriangleSoup rounded = *soup;
    for (auto& t : rounded) {
        for (Vec3& v : t) {
            v = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
        }
    }
    bool finite = true;
    for (const auto& t : rounded) {
        for (const Vec3& v : t) {
            finite = finite && std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
        }
    }
    if (!finite) {
        return 0; // a double too large for a float
    }
    const auto back = parseStl(binaryStl(rounded));
    fuzz::require(back && back->size() == rounded.size(), "binary STL round-trips");
    for (std::size_t i = 0; i < rounded.size(); ++i) {
        for (std::size_t k = 0; k < 3; ++k) {
            const Vec3 a = rounded[i][k], b = (*back)[i][k];
            fuzz::require(a.x == b.x && a.y == b.y && a.z == b.z, "binary STL round-trips");
        }
    }
    return 0;
}

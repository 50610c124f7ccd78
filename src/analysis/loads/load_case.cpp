// Load cases as typed (self, snow, wind, a point load, with factors) and the nodal loads
// each puts on the frame; the codes' own rules are in a file each beside this one.
#include "analysis/analysis.hpp"
#include "analysis/detail/frame.hpp"
#include "analysis/detail/quantity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <optional>

namespace geodome {
using namespace detail;

namespace {

// An azimuth past a whole turn, as the same direction within one: 1e308 degrees is a
// direction, not a reason for the loads to come out as NaN (issue 38).
double turned(double degrees) {
    return std::abs(degrees) > 360 ? std::fmod(degrees, 360.0) : degrees;
}

} // namespace

LoadCase parseLoadCase(std::string_view text) {
    LoadCase c;
    c.name = std::string(text);
    auto need = [&](bool ok, const std::string& why) {
        if (!ok) {
            throw bad("--load " + c.name + ": " + why);
        }
    };
    // A pressure, then '@' and an azimuth in degrees.
    auto pressureAt = [&](std::string_view value, const char* what, LoadPart& p) {
        const std::size_t at = value.find('@');
        need(at != std::string_view::npos,
             std::string(what) + "=Q@AZ needs an azimuth: " + what + "=0.5kPa@270");
        const auto q = quantity(value.substr(0, at), kPressures, 1.0);
        need(q && *q >= 0, std::string(what) + "=Q@AZ takes a pressure >= 0 in Pa, kPa or psf");
        const auto az = quantity(value.substr(at + 1), {}, 1.0);
        need(az.has_value(), std::string(what) + "=Q@AZ takes an azimuth in degrees");
        p.value = *q;
        p.azimuth = turned(*az);
    };
    for (std::string_view part : split(text, '+')) {
        LoadPart p;
        if (const std::size_t star = part.find('*'); star != std::string_view::npos) {
            const auto f = quantity(part.substr(0, star), {}, 1.0);
            need(f && *f >= 0, "a factor is a number >= 0 before '*', as in 1.35*self");
            p.factor = *f;
            part = part.substr(star + 1);
        }
        p.text = std::string(part);
        const std::size_t eq = part.find('=');
        const std::string_view key = part.substr(0, eq),
                               value = eq == std::string_view::npos ? "" : part.substr(eq + 1);
        if (part == "self") {
            p.kind = LoadPart::Self;
        } else if (key == "snow" || key == "snow-uniform") {
            p.kind = key == "snow" ? LoadPart::Snow : LoadPart::SnowUniform;
            const auto q = quantity(value, kPressures, 1.0);
            need(q && *q >= 0, std::string(key) + "=P takes a pressure >= 0 in Pa, kPa or psf");
            p.value = *q;
        } else if (key == "snow-half") {
            p.kind = LoadPart::SnowHalf;
            pressureAt(value, "snow-half", p);
        } else if (key == "wind") {
            p.kind = LoadPart::Wind;
            pressureAt(value, "wind", p);
        } else if (key == "wind-a" || key == "wind-b") {
            // qp at h + f as a pressure, or the basic wind speed vb.
            p.kind = key == "wind-a" ? LoadPart::DomeWindA : LoadPart::DomeWindB;
            const std::size_t at = value.find('@');
            need(at != std::string_view::npos,
                 std::string(key) + "=V@AZ needs the azimuth the wind comes from: " +
                     std::string(key) + "=26m/s@270 or " + std::string(key) + "=0.8kPa@270");
            const auto q = quantity(value.substr(0, at), kPressures, 1.0);
            const auto v = quantity(value.substr(0, at), kSpeeds, 1.0);
            need((q && *q >= 0) || (v && *v >= 0),
                 std::string(key) + "=V@AZ takes a basic wind speed vb in m/s, km/h or mph, or "
                                    "the peak velocity pressure qp at the dome's top in Pa, kPa "
                                    "or psf");
            p.speed = !q.has_value();
            p.value = q ? *q : *v;
            const auto az = quantity(value.substr(at + 1), {}, 1.0);
            need(az.has_value(), std::string(key) + "=V@AZ takes an azimuth in degrees");
            p.azimuth = turned(*az);
        } else if (key == "point") {
            p.kind = LoadPart::Point;
            const auto q = quantity(value, kForces, 1.0);
            need(q && *q >= 0, "point=F takes a force >= 0 in N, kN or lbf");
            p.value = *q;
        } else {
            need(false, "each part is self, snow=SK, snow-half=SK@AZ, snow-uniform=P, wind=Q@AZ, "
                        "wind-a=V@AZ, wind-b=V@AZ or point=F, each after an optional factor "
                        "(1.5*snow=1kPa), joined by +");
        }
        c.parts.push_back(p);
    }
    return c;
}
std::optional<double> parseForce(std::string_view text) {
    const auto q = quantity(text, kForces, 1.0);
    return q && std::isfinite(*q) ? q : std::nullopt;
}

double combinationFactor(LoadPart::Kind kind) {
    switch (kind) {
    case LoadPart::Snow:
    case LoadPart::SnowHalf:
    case LoadPart::SnowUniform:
        return 0.5;
    case LoadPart::Wind:
    case LoadPart::DomeWindA:
    case LoadPart::DomeWindB:
        return 0.6;
    case LoadPart::Point:
    case LoadPart::Self:
        break;
    }
    return 0;
}

namespace {

bool isWind(LoadPart::Kind k) {
    return k == LoadPart::Wind || k == LoadPart::DomeWindA || k == LoadPart::DomeWindB;
}

const char* kindWord(LoadPart::Kind k) {
    switch (k) {
    case LoadPart::Snow:
    case LoadPart::SnowHalf:
    case LoadPart::SnowUniform:
        return "snow";
    case LoadPart::Wind:
    case LoadPart::DomeWindA:
    case LoadPart::DomeWindB:
        return "wind";
    case LoadPart::Point:
        return "the point load";
    case LoadPart::Self:
        break;
    }
    return "self weight";
}

// One combination: the permanent parts times gammaG, the leading part (if any) times 1.5,
// and every other variable part times 1.5 psi0 (left out where that is 0, or when `alone`).
LoadCase combination(const LoadCase& c, double gammaG, std::optional<std::size_t> leading,
                     bool alone) {
    LoadCase out;
    out.use = CaseUse::Strength;
    for (std::size_t i = 0; i < c.parts.size(); ++i) {
        LoadPart p = c.parts[i];
        if (p.kind == LoadPart::Self) {
            p.factor = gammaG;
        } else if (leading && i == *leading) {
            p.factor = 1.5;
        } else {
            p.factor = alone ? 0 : 1.5 * combinationFactor(p.kind);
        }
        if (p.factor == 0) {
            continue;
        }
        out.name += (out.name.empty() ? "" : "+") +
                    (p.factor == 1 ? p.text : fmt::format("{:g}*{}", p.factor, p.text));
        out.parts.push_back(p);
    }
    const std::string lead = leading ? std::string(kindWord(c.parts[*leading].kind)) + " leading"
                                     : "permanent loads alone";
    out.basis = fmt::format("EN 1990 6.10, {}{}", lead,
                            gammaG < 1.35 ? ", self weight holding it down (1.0)" : "");
    return out;
}

} // namespace

std::vector<LoadCase> designCombinations(const LoadCase& c) {
    std::vector<LoadCase> out;
    auto add = [&](LoadCase k) {
        for (const LoadCase& o : out) {
            if (o.name == k.name) {
                return;
            }
        }
        if (!k.parts.empty()) {
            out.push_back(std::move(k));
        }
    };
    bool variable = false;
    for (std::size_t i = 0; i < c.parts.size(); ++i) {
        if (c.parts[i].kind != LoadPart::Self) {
            variable = true;
            add(combination(c, 1.35, i, false));
        }
    }
    for (std::size_t i = 0; i < c.parts.size(); ++i) {
        if (isWind(c.parts[i].kind)) {
            add(combination(c, 1.0, i, true));
        }
    }
    if (!variable) {
        add(combination(c, 1.35, std::nullopt, false));
    }
    return out;
}

std::vector<Vec3> caseLoads(const StructuralModel& m, const AnalysisOptions& o, const LoadCase& c) {
    std::vector<Vec3> f(m.nodes.size());
    // The dome's axis, for which half a panel is on: the mean of the hubs, in plan.
    Vec3 centre{};
    for (const Vec3& q : m.nodes) {
        centre = centre + q / static_cast<double>(m.nodes.size());
    }
    auto spread = [&](const std::vector<std::uint32_t>& panel, Vec3 force) {
        for (std::uint32_t v : panel) {
            f[v] = f[v] + force / static_cast<double>(panel.size());
        }
    };
    for (const LoadPart& p : c.parts) {
        const double k = p.factor;
        const double az = p.azimuth * kPi / 180;
        const Vec3 s{std::cos(az), std::sin(az), 0};
        switch (p.kind) {
        case LoadPart::Self:
            for (const auto& [a, b] : m.members) {
                const double w = k * o.material.density * o.section.area *
                                 norm(m.nodes[b] - m.nodes[a]) * kGravity;
                f[a].z -= w / 2;
                f[b].z -= w / 2;
            }
            if (o.panelWeight > 0) {
                for (const auto& panel : m.panels) {
                    spread(panel,
                           {0, 0, -k * o.panelWeight * kGravity * normalAndArea(m, panel).second});
                }
            }
            break;
        case LoadPart::Snow:
        case LoadPart::SnowHalf:
        case LoadPart::SnowUniform:
            for (const auto& panel : m.panels) {
                const auto [n, area] = normalAndArea(m, panel);
                if (!(n.z > 0)) {
                    continue; // facing down: no snow lies on it
                }
                double q = p.value; // SnowUniform: the value itself on the plan area
                if (p.kind != LoadPart::SnowUniform) {
                    const double slope = std::acos(std::min(1.0, n.z)) * 180 / kPi;
                    q = snowShape(slope) * o.snowExposure * o.snowThermal * p.value;
                }
                if (p.kind == LoadPart::SnowHalf) {
                    Vec3 mid{};
                    for (std::uint32_t v : panel) {
                        mid = mid + m.nodes[v] / static_cast<double>(panel.size());
                    }
                    q *= dot(mid - centre, s) >= 0 ? 1.0 : 0.5;
                }
                spread(panel, {0, 0, -k * q * area * n.z});
            }
            break;
        case LoadPart::Wind:
            for (const auto& panel : m.panels) {
                const auto [n, area] = normalAndArea(m, panel);
                if (dot(n, s) > 0) {
                    spread(panel, (-k * p.value * area * dot(n, s)) * n);
                }
            }
            break;
        case LoadPart::DomeWindA:
        case LoadPart::DomeWindB: {
            // Each panel takes qp (cpe - cpi), positive toward it; the riser's panels too, at
            // their place along the wind (A at the windward springline's foot, C at the
            // leeward's), which the figure leaves to the walls' own rules.
            const DomeShape shape = domeShape(m);
            const double fd = shape.f / shape.d, hd = shape.h / shape.d;
            char at[64];
            std::snprintf(at, sizeof at, "f/d = %.3f and h/d = %.3f", fd, hd);
            if (!o.windCp) {
                throw bad("--load " + c.name +
                          ": the dome wind procedure needs the external pressure coefficients, "
                          "which geodome does not carry: read cpe,10 at A (windward "
                          "springline), B (crown) and C (leeward springline) from EN 1991-1-4 "
                          "Figure 7.12 (or ASCE 7 Fig. 27.3-2) at this dome's " +
                          std::string(at) + ", and give them as --wind-cp A,B,C");
            }
            // Past Figure 7.12's range (f/d over 0.5, h/d over 1) the coefficients are still
            // the user's to give; windText says in every output that the figure does not
            // cover the dome (issue 38), rather than refusing the commonest domes.
            const double qp =
                p.speed ? peakVelocityPressure(p.value, shape.h + shape.f, o.terrain) : p.value;
            for (const auto& panel : m.panels) {
                const auto [n, area] = normalAndArea(m, panel);
                Vec3 mid{};
                for (std::uint32_t v : panel) {
                    mid = mid + m.nodes[v] / static_cast<double>(panel.size());
                }
                const double u = -dot(mid - Vec3{centre.x, centre.y, mid.z}, s);
                const double cpe =
                    domeWindCoefficient(m, o.windCp.value_or(std::array<double, 3>{}), u,
                                        p.kind == LoadPart::DomeWindB);
                spread(panel, (-k * qp * (cpe - o.windCpi) * area) * n);
            }
            break;
        }
        case LoadPart::Point: {
            std::uint32_t top = 0;
            for (std::uint32_t v = 1; v < m.nodes.size(); ++v) {
                if (m.nodes[v].z > m.nodes[top].z) {
                    top = v;
                }
            }
            f[top].z -= k * p.value;
            break;
        }
        }
    }
    return f;
}

CaseResult solveCase(const StructuralModel& m, const AnalysisOptions& o, const LoadCase& c) {
    CaseResult r = solveLoads(m, o, c.name, caseLoads(m, o, c));
    r.use = c.use;
    r.basis = c.basis;
    return r;
}
} // namespace geodome

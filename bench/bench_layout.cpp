// Benchmark of the sheet layouts: panel sheets (layOutPanels) and the net with glue tabs
// (unfoldNet), for whole GD(m,0) spheres from about 100 to 10,000 panels. The radius grows
// with m so that every panel is about 0.3 m across and the count of sheets grows with the
// panels, as for a real dome cut from 2440 x 1220 mm boards. A program that prints
// figures, not a test: the last columns, microseconds per panel, should stay about flat
// (n log n), since each placement asks the spatial index only about its neighbours.
//
// Then the paper models of issue 24, as `geodome paper` makes them: pieces, one-face pieces,
// sheets, the share of each sheet's area the pieces' boxes cover, and the time.
//
//   build/geodome_bench_layout
#include "core/core.hpp"
#include "fab/fab.hpp"

#include <chrono>
#include <fmt/core.h>

using namespace geodome;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

} // namespace

int main() {
    fmt::print("polyhedron  panels   sheets  panels s   net sheets  pieces  net s    us/panel  "
               "us/panel net\n");
    for (int m : {2, 3, 5, 7, 10, 14, 18, 22}) {
        GeodesicOptions g;
        g.radius = 0.3 * m; // metres: chords of about 0.3 m
        const Polyhedron p = buildGeodesic(m, 0, g);
        const Dome d = makeDome(p, {});
        const CutList cl = makeCutList(d, {});
        SheetOptions s;
        s.width = 2.44;
        s.height = 1.22;
        s.margin = 0.01;
        s.gap = 0.003;
        s.units = Unit::Metre;
        NetOptions n;
        n.sheet = s;
        n.tabs = true;
        n.tabHeight = 0.03;
        n.minTabHeight = 0.02;
        const auto t0 = Clock::now();
        const SheetLayout layout = layOutPanels(d, cl, s);
        const auto t1 = Clock::now();
        const Net net = unfoldNet(d, n);
        const auto t2 = Clock::now();
        const auto panels = static_cast<double>(d.panels.size());
        fmt::print(
            "GD({},0){:>{}}{:>8}  {:>7}  {:>8.3f}  {:>11}  {:>6}  {:>6.3f}  {:>9.1f}  {:>12.1f}\n",
            m, "", m < 10 ? 3 : 2, d.panels.size(), layout.sheetCount, seconds(t0, t1),
            net.sheetCount, net.pieces.size(), seconds(t1, t2), 1e6 * seconds(t0, t1) / panels,
            1e6 * seconds(t1, t2) / panels);
    }
    struct Paper {
        const char* name;
        PolyhedronKind kind;
        int m, n;
        double radius, width, height; // mm
    };
    fmt::print(
        "\npaper model                 faces  pieces  one-face  sheets  least used  net s\n");
    for (const Paper& c :
         {Paper{"GD(5,2) r 120 Letter", PolyhedronKind::Geodesic, 5, 2, 120, 215.9, 279.4},
          Paper{"GP(2,1) r 100 A4", PolyhedronKind::Goldberg, 2, 1, 100, 210, 297},
          Paper{"GD(15,0) r 300 A3", PolyhedronKind::Geodesic, 15, 0, 300, 297, 420}}) {
        GeodesicOptions g;
        g.radius = c.radius;
        GoldbergOptions gp;
        gp.radius = c.radius;
        const Polyhedron p = c.kind == PolyhedronKind::Geodesic ? buildGeodesic(c.m, c.n, g)
                                                                : buildGoldberg(c.m, c.n, gp);
        const Dome d = makeDome(p, {});
        NetOptions n;
        n.sheet.width = c.width;
        n.sheet.height = c.height;
        n.sheet.units = Unit::Millimetre;
        n.tabs = true;
        const auto t0 = Clock::now();
        const Net net = unfoldNet(d, n);
        const auto t1 = Clock::now();
        std::size_t single = 0;
        std::vector<double> used(net.sheetCount, 0); // faces and tabs, of the printable area
        for (const NetPiece& piece : net.pieces) {
            single += piece.faces.size() == 1;
            for (const NetFace& f : piece.faces) {
                used[piece.sheet] += area(f.outline);
            }
            for (const NetTab& t : piece.tabs) {
                used[piece.sheet] += area(t.outline);
            }
        }
        const double room = (c.width - 2 * n.sheet.margin) * (c.height - 2 * n.sheet.margin);
        double least = 1; // the last sheet aside
        for (std::size_t i = 0; i + 1 < used.size(); ++i) {
            least = std::min(least, used[i] / room);
        }
        fmt::print("{:<26}{:>7}{:>8}{:>10}{:>8}{:>11.0f}%{:>7.3f}\n", c.name, d.panels.size(),
                   net.pieces.size(), single, net.sheetCount, 100 * least, seconds(t0, t1));
    }
}

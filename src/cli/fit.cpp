// geodome fit: the radius, in a range, at which the struts waste least of their stock.
#include "args.hpp"
#include "emit/cutlist_writer.hpp"

#include <fmt/core.h>
#include <memory>

namespace geodome::cli {
namespace {

// fit scales each type's cut with the radius; merged types follow their shortest chord
// only while the merge holds, so fit plans the types unmerged.
void refuseMerged(const FabricationOptions& o) {
    if (o.mergeWithin > 0) {
        throw Error(ErrorCode::InvalidInput,
                    "fit plans each chord's struts: leave --merge-within out, and give it to "
                    "info or build with the radius fit finds");
    }
}

// --radius or --hub-offset as fit takes them: one length, or the range LO..HI to search.
struct Searched {
    Length one, lo, hi;
    bool range = false;
    std::string text;
};

// fit --radius: one radius (as build takes it) or LO..HI, like 2m..3m; a bare side takes the
// other's unit, both bare the output units.
Searched readRadii(const std::string& text) {
    Searched s;
    s.text = text;
    const std::size_t dots = text.find("..");
    if (dots == std::string::npos) {
        s.one = Length::dome(text, "--radius", ranges::kRadius);
        return s;
    }
    s.range = true;
    std::string a = text.substr(0, dots), b = text.substr(dots + 2);
    const LengthReading ra = readLength(a, "--radius"), rb = readLength(b, "--radius");
    if (!ra.unit && rb.unit) {
        a += " " + std::string(unitName(*rb.unit));
    }
    if (!rb.unit && ra.unit) {
        b += " " + std::string(unitName(*ra.unit));
    }
    s.lo = Length::dome(a, "--radius", ranges::kRadius);
    s.hi = Length::dome(b, "--radius", ranges::kRadius);
    return s;
}

// fit --hub-offset: one offset, or LO..HI (each side a part's length: mm if bare).
Searched readOffsets(const std::string& text) {
    Searched s;
    s.text = text;
    const std::size_t dots = text.find("..");
    if (dots == std::string::npos) {
        s.one = Length::part(text, "--hub-offset", ranges::kStrutEnd);
        return s;
    }
    s.range = true;
    s.lo = Length::part(text.substr(0, dots), "--hub-offset", ranges::kStrutEnd);
    s.hi = Length::part(text.substr(dots + 2), "--hub-offset", ranges::kStrutEnd);
    return s;
}

struct FitArgs {
    PolyhedronArgs poly;
    FabricationArgs fab;
    Searched radius = readRadii("1"), hubOffset = readOffsets("0");
    std::size_t best = 5;
    Length step; // default 0.1 mm, or 1/64 in
    std::string out;
    bool apply = false;
};

std::string fitRadiusText; // --apply: the radius that build is run with, as typed
std::string fitOffsetText; // --apply with a --hub-offset range: the offset

// The rounding step of a search in `units`: --step, else 0.1 mm, or 1/64 in.
double stepIn(const FitArgs& a, Unit units) {
    if (a.step.given()) {
        return a.step.in(units);
    }
    return units == Unit::Inch || units == Unit::Foot ? 25.4 / 64 / millimetresPer(units)
                                                      : 0.1 / millimetresPer(units);
}

// A searched radius or hub offset as it is typed back: the very value the plan was made at
// (a multiple of the step), so that info, build or --apply at the printed value cut the
// printed plan (issue 37). Imperial: feet and inches to the step's fraction of an inch (64ths
// by default); metric: the step's decimals. Where the step has no short exact form, rounded
// toward shorter struts: down for a radius, up (`up`) for an offset.
std::string searchedLength(double v, Unit u, double step, bool up) {
    const auto toward = [up](double x) { return up ? std::ceil(x - 1e-6) : std::floor(x + 1e-6); };
    if (u == Unit::Inch || u == Unit::Foot) {
        const double per = u == Unit::Foot ? 12 : 1, inches = v * per, stepIn = step * per;
        for (long long den = 1; den <= 1024; den *= 2) {
            if (std::abs(stepIn * den - std::round(stepIn * den)) > 1e-6) {
                continue;
            }
            return inchesText(static_cast<long long>(toward(inches * den)), den, u);
        }
        return fmt::format("{:.6f}in", toward(inches * 1e6) / 1e6);
    }
    const int least = u == Unit::Metre ? 4 : u == Unit::Centimetre ? 2 : 1;
    for (int d = least; d <= 9; ++d) {
        const double scale = std::pow(10.0, d);
        if (std::abs(step * scale - std::round(step * scale)) < 1e-6 || d == 9) {
            return fmt::format("{:.{}f} {}", toward(v * scale) / scale, d, unitName(u));
        }
    }
    return {};
}

// The sticks of a plan by what each holds: "17 x B+B, 1 x B+A, 15 x A+A".
std::string sticksText(const CuttingPlan& plan, const CutList& cl) {
    std::string text;
    for (const auto& [piece, count] : patterns(plan)) {
        std::string set;
        for (std::size_t t : piece->cuts) {
            set += (set.empty() ? "" : "+") + cl.struts[t].name;
        }
        text += fmt::format("{}{} x {}", text.empty() ? "" : ", ", count, set);
    }
    return text;
}

// fit --radius R --hub-offset LO..HI: plate hubs at one radius, the offset searched. Each
// cut is chord - 2 offset + 2 overlap, affine in the offset with slope -2; fitRadius takes
// slopes > 0 over positive values, so it searches x = HI + step - offset, and an x rounded
// down is an offset rounded up (a strut never cut too long).
void runOffsetFit(const FitArgs& a) {
    FitArgs probe = a;
    probe.poly.radius = a.radius.one;
    const Unit units = a.fab.outputUnits(probe.poly);
    double lo = a.hubOffset.lo.in(units);
    const double hi = a.hubOffset.hi.in(units);
    if (!(hi > lo)) {
        throw Error(ErrorCode::InvalidInput,
                    "--hub-offset LO..HI must run from the smaller offset to the larger: got '" +
                        a.hubOffset.text + "'");
    }
    probe.fab.hubOffset = Length::of(hi, units);
    probe.fab.stock = Length();
    const Polyhedron p = probe.poly.build(units);
    const Dome dome = makeDome(p, probe.fab.dome(units));
    ScadOptions sizes; // the strut and clearance the least offset depends on
    const FabricationOptions at = probe.fab.fabrication(units, dome, &sizes);
    requireFrame(at);
    refuseMerged(at);
    const CutList cl = makeCutList(dome, at);
    // Only offsets whose flattened ends clear each other assemble (the probe at HI was
    // refused if HI does not).
    const double least = leastPlateHubOffset(dome, sizes.strutDiameter, sizes.clearance, units);
    const bool clipped = lo < least;
    lo = std::max(lo, least);
    const double step = stepIn(a, units);
    const double top = std::ceil(hi / step - 1e-9) * step + step;
    std::vector<AffineStrut> struts;
    for (const StrutType& t : cl.struts) {
        // At offset hi the cut is t.cutLength; at x = top - offset it is 2 x + (cut - 2 (top -
        // hi)).
        struts.push_back({2.0, t.cutLength - 2 * (top - hi), t.count});
    }
    probe.fab.stock = a.fab.stock;
    const FabricationOptions fo = probe.fab.fabrication(units, dome);
    const double stock = *fo.stock, kerf = fo.kerf;
    const std::vector<RadiusFit> fits =
        fitRadius(struts, stock, kerf, top - hi, top - lo, step, a.best);
    std::size_t pieces = 0;
    for (const AffineStrut& s : struts) {
        pieces += s.count;
    }
    fmt::print("{} radius {}: {} struts of {} types from {} stock, saw kerf {}; hub offset {} "
               "to {}{}\n",
               polyhedronName(dome.sphere), humanLengthWithUnit(p.radius, units), pieces,
               struts.size(), humanLengthWithUnit(stock, units), humanLengthWithUnit(kerf, units),
               humanLengthWithUnit(lo, units), humanLengthWithUnit(hi, units),
               clipped ? " (a smaller offset lets the flattened ends overlap)" : "");
    fmt::print("{:<14} {:>6} {:>14} {:>7}  sticks\n", "hub offset", "sticks", "waste", "waste%");
    for (const RadiusFit& f : fits) {
        const double total = stock * static_cast<double>(f.plan.pieces.size());
        fmt::print("{:<14} {:>6} {:>14} {:>6.1f}%  {}\n",
                   searchedLength(top - f.radius, units, step, true), f.plan.pieces.size(),
                   humanLengthWithUnit(f.plan.waste, units), 100 * f.plan.waste / total,
                   sticksText(f.plan, cl));
    }
    if (a.apply) {
        if (a.out.empty()) {
            throw Error(ErrorCode::InvalidInput, "--apply builds the best offset: give -o DIR");
        }
        fitOffsetText = fmt::format("{:.12g}{}", top - fits.front().radius, unitName(units));
        fmt::print("building the best, hub offset {}, in {}\n",
                   searchedLength(top - fits.front().radius, units, step, true), a.out);
    }
}

void runFit(const FitArgs& a) {
    if (!a.fab.stock.given()) {
        throw Error(ErrorCode::InvalidInput,
                    "fit needs the --stock length the struts are cut from, like --stock 10ft");
    }
    if (a.hubOffset.range) {
        if (a.radius.range) {
            throw Error(ErrorCode::InvalidInput,
                        "fit searches the radius or the hub offset, not both: give one --radius");
        }
        runOffsetFit(a);
        return;
    }
    if (!a.radius.range) {
        throw Error(ErrorCode::InvalidInput,
                    "fit takes a range of radii, --radius LO..HI, like 2m..3m: got '" +
                        a.radius.text + "'");
    }
    FitArgs probe = a;
    probe.fab.hubOffset = a.hubOffset.one; // plate hubs at one offset, if given
    const Unit units = a.fab.units.value_or(
        a.radius.lo.typedUnit().value_or(a.radius.hi.typedUnit().value_or(Unit::Metre)));
    double lo = a.radius.lo.in(units);
    const double hi = a.radius.hi.in(units);
    if (!(hi > lo)) {
        throw Error(ErrorCode::InvalidInput,
                    "--radius LO..HI must run from the smaller radius to the larger: got '" +
                        a.radius.text + "'");
    }
    // The cut list at the top of the range, without a plan: each strut's cut is its chord,
    // which scales with the radius, less what its hubs take, which does not.
    probe.poly.radius = Length::of(hi, units);
    probe.fab.stock = Length();
    const Polyhedron p = probe.poly.build(units);
    const Dome dome = makeDome(p, probe.fab.dome(units));
    const FabricationOptions atTop = probe.fab.fabrication(units, dome);
    requireFrame(atTop);
    refuseMerged(atTop);
    const CutList cl = makeCutList(dome, atTop);
    std::vector<AffineStrut> struts;
    for (const StrutType& t : cl.struts) {
        struts.push_back({t.length / hi, t.cutLength - t.length, t.count});
    }
    probe.fab.stock = a.fab.stock;
    const FabricationOptions fo = probe.fab.fabrication(units, dome);
    const double stock = *fo.stock, kerf = fo.kerf;
    const double step = stepIn(a, units);
    // The hubs take the same off each strut end at every radius: below some radius a strut
    // has no length left between them, and there is no dome to plan.
    double shortest = 0;
    for (const AffineStrut& s : struts) {
        shortest = std::max(shortest, -s.intercept / s.slope);
    }
    const bool clipped = lo <= shortest;
    if (clipped) {
        lo = (std::floor(shortest / step) + 1) * step;
        if (!(hi > lo)) {
            throw Error(ErrorCode::InvalidInput,
                        "--radius " + a.radius.text + ": below " + humanLengthWithUnit(lo, units) +
                            " the hubs leave a strut no length; give a larger range");
        }
    }
    const std::vector<RadiusFit> fits = fitRadius(struts, stock, kerf, lo, hi, step, a.best);
    std::size_t pieces = 0;
    for (const AffineStrut& s : struts) {
        pieces += s.count;
    }
    fmt::print("{}: {} struts of {} types from {} stock, saw kerf {}; radius {} to {}{}\n",
               polyhedronName(dome.sphere), pieces, struts.size(),
               humanLengthWithUnit(stock, units), humanLengthWithUnit(kerf, units),
               humanLengthWithUnit(lo, units), humanLengthWithUnit(hi, units),
               clipped ? " (a smaller radius leaves a strut no length between its hubs)" : "");
    fmt::print("{:<14} {:>6} {:>14} {:>7}  sticks\n", "radius", "sticks", "waste", "waste%");
    for (const RadiusFit& f : fits) {
        const double total = stock * static_cast<double>(f.plan.pieces.size());
        fmt::print("{:<14} {:>6} {:>14} {:>6.1f}%  {}\n",
                   searchedLength(f.radius, units, step, false), f.plan.pieces.size(),
                   humanLengthWithUnit(f.plan.waste, units), 100 * f.plan.waste / total,
                   sticksText(f.plan, cl));
    }
    if (a.apply) {
        if (a.out.empty()) {
            throw Error(ErrorCode::InvalidInput, "--apply builds the best radius: give -o DIR");
        }
        fitRadiusText = fmt::format("{:.12g}{}", fits.front().radius, unitName(units));
        fmt::print("building the best, radius {}, in {}\n",
                   searchedLength(fits.front().radius, units, step, false), a.out);
    }
}

} // namespace

std::string fitAppliedRadius() {
    return fitRadiusText;
}

std::string fitAppliedOffset() {
    return fitOffsetText;
}

Command addFitCommand(CLI::App& app) {
    auto a = std::make_shared<FitArgs>();
    CLI::App* cmd = app.add_subcommand(
        "fit", "find the radius, in a range, at which the struts waste least of their --stock "
               "(where a set of struts fills a stick exactly, less the kerf)");
    Declarations d(cmd);
    a->poly.addTo(d, true, [a](Declarations& own) {
        own.value<Searched>("--radius,-r", a->radius, readRadii, ValueShape::Length,
                            "the range of radii to search, LO..HI, like 2m..3m or 7ft..9ft; or "
                            "one radius, with a --hub-offset range",
                            "1");
    });
    a->fab.addTo(d, [a](Declarations& own) {
        own.value<Searched>("--hub-offset", a->hubOffset, readOffsets, ValueShape::Length,
                            "plate hubs: with one --radius, the range of offsets to search, "
                            "LO..HI, like 20mm..60mm (mm if bare)",
                            "0");
    });
    cmd->add_option("--best", a->best,
                    "how many radii to list, the fewest sticks first, then the least waste")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    d.domeLength("--step", a->step, ranges::kStep,
                 "radii are rounded down to a multiple of this (default 0.1 mm, or 1/64 in)");
    cmd->add_flag("--apply", a->apply, "build the best radius into -o DIR, as geodome build");
    d.whereOrHow(
        cmd->add_option("-o,--output", a->out, "with --apply, the project folder to write"));
    return {cmd, [a] { runFit(*a); }};
}

} // namespace geodome::cli

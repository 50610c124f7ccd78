#include "args.hpp"

#include "fab/bolts.hpp"
#include "folder.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <iostream>
#include <string_view>
#include <tuple>

namespace geodome::cli {
namespace {

PolyhedronKind readKind(const std::string& text) {
    if (text == "gd" || text == "GD") {
        return PolyhedronKind::Geodesic;
    }
    if (text == "gp" || text == "GP") {
        return PolyhedronKind::Goldberg;
    }
    const std::string prefix = text.substr(0, 2);
    if (text.size() > 2 && (prefix == "gd" || prefix == "gp" || prefix == "GD" || prefix == "GP") &&
        text.find_first_not_of("0123456789", 2) == std::string::npos) {
        throw KindJoined(ErrorCode::InvalidInput, "the kind must be gd (geodesic) or gp "
                                                  "(Goldberg): got '" +
                                                      text + "'");
    }
    throw Error(ErrorCode::InvalidInput,
                "the kind must be gd (geodesic) or gp (Goldberg): got '" + text + "'");
}

} // namespace

void PolyhedronArgs::addTo(Declarations& d, bool required,
                           const std::function<void(Declarations&)>& ownRadius) {
    kindOption = d.value<PolyhedronKind>("kind", kind, readKind, ValueShape::Word,
                                         "gd (geodesic polyhedron) or gp (Goldberg polyhedron)")
                     ->option_text("gd|gp");
    CLI::Option* a = mOption = d.value<std::int64_t>(
        "m", m, [](const std::string& t) { return parseIndex("m", t); }, ValueShape::Number,
        "first index, a whole number >= 0");
    CLI::Option* b = nOption = d.value<std::int64_t>(
        "n", n, [](const std::string& t) { return parseIndex("n", t); }, ValueShape::Number,
        "second index, a whole number >= 0 (n > m mirrors GD(n,m))");
    if (required) {
        kindOption->required();
        a->required();
        b->required();
    }
    if (!ownRadius) {
        d.domeLength("--radius,-r", radius, ranges::kRadius,
                     "GD: sphere through every vertex; GP: sphere every face touches. A "
                     "length, with an optional unit: 2.5m, 1200mm, 96in",
                     "1");
    } else {
        radius = Length::dome("1", "--radius", ranges::kRadius);
        ownRadius(d);
    }
    d.choice<DualMode>("--dual", dual,
                       {{"planar", DualMode::Planar}, {"centroid", DualMode::Centroid}},
                       "GP only: planar (flat faces, polar reciprocal) or centroid "
                       "(vertices on the sphere)",
                       "planar");
    d.choice<Base>("--base", base,
                   {{"icosahedron", Base::Icosahedron},
                    {"octahedron", Base::Octahedron},
                    {"tetrahedron", Base::Tetrahedron}},
                   "the polyhedron whose faces are divided: icosahedron (20 faces), "
                   "octahedron (8; a level equator, four-fold) or tetrahedron (4)",
                   "icosahedron");
    d.choice<Subdivision>("--method", method,
                          {{"flat", Subdivision::Flat}, {"equal-arc", Subdivision::EqualArc}},
                          "how each base face is divided: flat (the lattice laid on the face, "
                          "then projected; Method 1) or equal-arc (each edge in equal angles, the "
                          "points inside where great circles cross; Method 2)",
                          "flat");
}

Polyhedron PolyhedronArgs::build(Unit units, std::int64_t mostT) const {
    checkIndices(m, n);
    if (const std::int64_t t = m * m + m * n + n * n; t > mostT) {
        throw Error(ErrorCode::TooLarge,
                    fmt::format("{}({},{}) is too large here: T = {}, past this command's limit "
                                "of T = {}; build writes a folder up to T = {} (GD(100,0)), "
                                "analyze checks up to T = {} (GD(200,0)), cutlist, info and fit "
                                "go to T = {} (GD(500,0)), export to T = {}",
                                kind == PolyhedronKind::Geodesic ? "GD" : "GP", m, n, t, mostT,
                                kMaxBuildTriangulationNumber, kMaxAnalysisTriangulationNumber,
                                kMaxPartsTriangulationNumber, kMaxTriangulationNumber));
    }
    const double r = radius.in(units);
    const int mi = static_cast<int>(m), ni = static_cast<int>(n);
    if (kind == PolyhedronKind::Geodesic) {
        return buildGeodesic(mi, ni, {r, method, base});
    }
    return buildGoldberg(mi, ni, {r, dual, method, base});
}

namespace {

double readAzimuth(const std::string& text) {
    double deg = 0;
    const auto* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, deg);
    if (ec != std::errc() || ptr != end || !std::isfinite(deg)) {
        throw Error(ErrorCode::InvalidInput,
                    "--door-azimuth must be an angle in degrees: got '" + text + "'");
    }
    return std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0);
}

} // namespace

void DomeArgs::addTo(Declarations& d) {
    upOption =
        d.choice<Up>("--up", up, {{"vertex", Up::Vertex}, {"face", Up::Face}, {"edge", Up::Edge}},
                     "on top: vertex (GD: a 5-valent hub, 4 or 3 on the octahedron or "
                     "tetrahedron; GP: a pentagon, square or triangle), face or edge",
                     "vertex");
    d.value<std::optional<double>>(
        "--cut", cut, [](const std::string& t) { return std::optional(parseFraction(t)); },
        ValueShape::Fraction,
        "keep this fraction of the sphere's height (5/8, 0.6), cut at the nearest "
        "ring of hubs with a clean base");
    d.plain(
        d.app()->add_flag("--flat-base", flatBase, "GD: move the base hubs onto one level plane"),
        ValueShape::Flag);
    d.value<std::optional<double>>(
        "--stretch", stretch,
        [](const std::string& t) {
            return std::optional(parseFraction(
                t, "--stretch", "a ratio of height to width in [0.25, 4], like 1.25, 0.8 or 5/4"));
        },
        ValueShape::Fraction,
        "height over width, c/a (1.25 taller, 0.8 flatter, 5/4): every vertex moves "
        "along its ray onto the spheroid whose equator has the radius");
    d.domeLength("--riser", riser, ranges::kWalkIn,
                 "a riser wall this high under the base: a vertical strut down from each "
                 "base hub to a level ground ring (needs --cut)");
    bracingOption =
        d.choice<bool>("--riser-bracing", riserBracing, {{"diagonal", true}, {"none", false}},
                       "diagonal (a brace across each bay) or none", "diagonal");
    d.domeLength("--door", door, ranges::kWalkIn,
                 "GD: raise the highest hub over the base until it stands this high above "
                 "the ground, and open the panel under it as a door (needs --cut)");
    d.value<Sizes>(
        "--door-clear", doorClear,
        [](const std::string& t) {
            return Sizes::read(t, "--door-clear", "WxH, like 800x1900 or 0.8x1.9m",
                               {"width", "height"});
        },
        ValueShape::Sheet,
        "instead of --door: raise the door hub as little as lets an upright "
        "rectangle WxH stand in the opening, in mm unless a unit follows (800x1900, "
        "0.8x1.9m)");
    d.value<std::optional<double>>(
        "--door-azimuth", doorAzimuth,
        [](const std::string& t) { return std::optional(readAzimuth(t)); }, ValueShape::Number,
        "degrees from +x, counter-clockwise from above: the door nearest it");
}

DomeOptions DomeArgs::options(Unit units) const {
    DomeOptions o;
    o.up = up;
    o.cut = cut;
    o.flatBase = flatBase;
    if (stretch) {
        o.stretch = *stretch;
    }
    o.units = units;
    if (riser.given()) {
        o.riser = riser.in(units);
    }
    o.riserBracing = riserBracing;
    if (bracingOption && bracingOption->count() > 0 && !riser.given()) {
        throw Error(ErrorCode::InvalidInput, "--riser-bracing needs a --riser");
    }
    if (door.given()) {
        o.door = door.in(units);
    }
    if (doorClear.given()) {
        const auto v = doorClear.in(units);
        o.doorClear = std::array<double, 2>{v[0], v[1]};
    }
    o.doorAzimuth = doorAzimuth;
    return o;
}

bool DomeArgs::given() const {
    return cut || flatBase || (upOption && upOption->count() > 0) || riser.given() ||
           door.given() || doorClear.given() || stretch;
}

namespace {

StrutSection readStrutSection(const std::string& text) {
    StrutSection s;
    if (text == "round") {
        return s;
    }
    if (text.rfind("rect:", 0) != 0) {
        throw Error(ErrorCode::InvalidInput,
                    "--strut-section must be round or rect:WxH: got '" + text + "'");
    }
    const std::string wh = text.substr(5);
    const auto x = wh.find_first_of("xX");
    if (x == std::string::npos) {
        throw Error(ErrorCode::InvalidInput,
                    "--strut-section rect takes WxH, as rect:38x89: got '" + text + "'");
    }
    s.timber = true;
    s.width = Length::part(wh.substr(0, x), "--strut-section width", ranges::kStrut);
    s.depth = Length::part(wh.substr(x + 1), "--strut-section depth", ranges::kStrut);
    return s;
}

Unit readUnits(const std::string& text) {
    const auto u = parseUnit(text);
    if (!u) {
        throw Error(ErrorCode::InvalidInput,
                    "--units must be mm, cm, m, in or ft: got '" + text + "'");
    }
    return *u;
}

} // namespace

void FabricationArgs::addTo(Declarations& d,
                            const std::function<void(Declarations&)>& ownHubOffset) {
    d.value<std::optional<Unit>>(
         "--units", units, [](const std::string& t) { return std::optional(readUnits(t)); },
         ValueShape::Word, "output units: mm, cm, m, in, ft (default: the radius's unit, else m)")
        ->option_text("mm|cm|m|in|ft");
    shape.addTo(d);
    hubStyleOption = d.choice<HubStyle>(
        "--hub-style", hubStyle,
        {{"socket", HubStyle::Socket},
         {"insert", HubStyle::Insert},
         {"plate", HubStyle::Plate},
         {"flat-plate", HubStyle::FlatPlate},
         {"none", HubStyle::None}},
        "socket (printed sockets, which set where each strut "
        "ends), insert (printed prongs inside tube struts, "
        "each with a stop collar: --strut-bore), plate (a printed bolted plate, flattened conduit: "
        "--hub-offset sets it; a --hub-offset alone means plate) "
        "or flat-plate (two plates cut from sheet, the strut ends "
        "between them, as close in as their angles allow), or "
        "none (panels, nets and the report alone: no struts or "
        "hubs)",
        "socket");
    frameOnly.clear();
    strutDiameterOption =
        d.partLength("--strut-diameter", strutDiameter, ranges::kStrut,
                     "outer diameter of the struts (a bare number is mm)", "21.3mm");
    frameOnly.emplace_back(strutDiameterOption, "--strut-diameter");
    frameOnly.emplace_back(d.partLength("--clearance", clearance, ranges::kFit,
                                        "added to each socket's radius (mm if bare)", "0.3mm"),
                           "--clearance");
    frameOnly.emplace_back(
        d.partLength("--wall", wall, ranges::kWall,
                     "socket wall thickness (mm if bare); default: whole perimeters, a loop from "
                     "each face per perimeter of the print profile meeting with no infill between "
                     "(2 x 2 x 0.45 = 1.8 mm on the generic profile; build --printer: that "
                     "printer's), more loops while under a twelfth of --strut-diameter"),
        "--wall");
    frameOnly.emplace_back(
        d.partLength("--socket-depth", socketDepth, ranges::kStrut,
                     "how far a strut goes into its socket: the insertion mark this far from each "
                     "end meets the socket's mouth (mm if bare); default: the strut's diameter "
                     "rounded up to half a millimetre, at least 10 mm"),
        "--socket-depth");
    strutBoreOption = d.partLength(
        "--strut-bore", strutBore, ranges::kStrut,
        "insert hubs: the tube struts' inner diameter, which each prong touches along four "
        "lines less --clearance (mm if bare); default: --strut-diameter less twice "
        "--strut-wall (given, a tube --section's, or the EMT or EN 10255 medium tube's)");
    frameOnly.emplace_back(
        d.partLength("--bolt-hole", boltHole, ranges::kFit,
                     "socket hubs: a bolt hole across each socket, 0 for none; plate hubs: the "
                     "bolt holes in the plates and the struts, 0 for 6.5 mm (mm if bare)",
                     "0"),
        "--bolt-hole");
    flatPlateOnly.clear();
    strutSectionOption =
        d.value<StrutSection>(
             "--strut-section", strutSection, readStrutSection, ValueShape::Text,
             "flat-plate hubs: round (a tube of --strut-diameter, flattened between the "
             "plates) or rect:WxH (timber, W across the plates and H between them; a "
             "bare number is mm; default: a rect --section's)")
            ->option_text("round|rect:WxH");
    flatPlateOnly.emplace_back(strutSectionOption, "--strut-section");
    flatPlateOnly.emplace_back(d.partLength("--plate-thickness", plateThickness, ranges::kWall,
                                            "flat-plate hubs: each plate's thickness (mm if bare)",
                                            "12mm"),
                               "--plate-thickness");
    flatPlateOnly.emplace_back(
        d.partLength("--screw", screw, ranges::kFit,
                     "flat-plate hubs on rect struts: the screws' diameter, two a plate at "
                     "each strut end, 0 for none (mm if bare)",
                     "5mm"),
        "--screw");
    strutWallOption = d.partLength(
        "--strut-wall", strutWall, ranges::kFit,
        "the struts' tube wall, for the length of the bolts through their flattened ends "
        "(mm if bare); default: a tube --section's, else the EMT or EN 10255 medium tube of "
        "--strut-diameter, if it is one",
        "0");
    frameOnly.emplace_back(strutWallOption, "--strut-wall");
    frameOnly.emplace_back(
        d.partLength("--merge-within", mergeWithin, ranges::kFit,
                     "socket hubs: cut strut types of one role whose cut lengths differ by less "
                     "than this to the shortest of them, the sockets reaching out to meet it (mm "
                     "if bare; 0: none)",
                     "0"),
        "--merge-within");
    boltCircleOption = d.partLength(
        "--bolt-circle", boltCircle, ranges::kWall,
        "plate hubs: the bolt holes' distance from the hub centre (mm if bare)", "45mm");
    frameOnly.emplace_back(boltCircleOption, "--bolt-circle");
    if (!ownHubOffset) {
        frameOnly.emplace_back(
            d.partLength("--hub-offset", hubOffset, ranges::kStrutEnd,
                         "plate hubs: length taken off each strut end (mm if bare)", "0"),
            "--hub-offset");
    } else {
        hubOffset = Length::part("0", "--hub-offset", ranges::kStrutEnd);
        ownHubOffset(d);
    }
    frameOnly.emplace_back(
        d.partLength("--overlap", overlap, ranges::kStrutEnd,
                     "length added at each strut end, flattened conduit (mm if bare)", "0"),
        "--overlap");
    d.partLength("--panel-thickness", panelThickness, ranges::kPanel,
                 "panel thickness, for edge bevels and inner outlines (mm if bare)", "3mm");
    frameOnly.emplace_back(
        d.domeLength("--stock", stock, ranges::kStock,
                     "stock length to plan strut cuts from (in the output units if bare, like "
                     "the radius)"),
        "--stock");
    d.partLength("--saw-kerf", sawKerf, ranges::kKerf,
                 "the saw's kerf per cut, in the cutting plan of --stock and in fit (mm if bare)",
                 "3mm");
    d.partLength("--kerf", kerf, ranges::kKerf,
                 "the laser's kerf on panel and plate sheets: each cut path moves out by half "
                 "of it (mm if bare)",
                 "0");
}

Unit FabricationArgs::outputUnits(const PolyhedronArgs& poly) const {
    return units ? *units : poly.radiusUnit().value_or(Unit::Metre);
}

bool FabricationArgs::plateHubs() const {
    const bool explicitStyle = hubStyleOption && hubStyleOption->count() > 0;
    return explicitStyle ? hubStyle == HubStyle::Plate : hubOffset.in(Unit::Millimetre) != 0;
}
void checkPartScale(const char* what, const std::string& typed, double value, double radius,
                    Unit u) {
    if (value <= radius) {
        return;
    }
    const auto at = typed.find_first_not_of("0123456789.+-eE");
    const std::string number = typed.substr(0, at);
    throw Error(ErrorCode::InvalidInput,
                std::string(what) + " " + formatLength(value, u) +
                    " is larger than the dome's radius (" + formatLength(radius, u) +
                    "): nothing can be built with it; " + what + " " + number + " (" + number +
                    " mm: a bare part length is millimetres) may be what was meant");
}

void FabricationArgs::flatPlateOptions(FabricationOptions& o, ScadOptions& so, const Dome& dome,
                                       Unit u, const StrutFrom& from) const {
    for (const auto& [given, what] :
         {std::pair{o.hubOffset > 0, "--hub-offset"},
          {o.overlap > 0, "--overlap"},
          {boltCircleOption && boltCircleOption->count() > 0, "--bolt-circle"}}) {
        if (given) {
            throw Error(ErrorCode::InvalidInput,
                        std::string(what) + " does not apply to flat-plate hubs: their struts "
                                            "end as close in as their angles allow, and are "
                                            "drilled from their ends");
        }
    }
    FlatPlateOptions fp;
    fp.units = u;
    fp.boltHole = so.boltHole > 0 ? so.boltHole : 6.5 / millimetresPer(u);
    fp.thickness = plateThickness.in(u);
    fp.gap = so.clearance;
    StrutSection strut = strutSection;
    if (from.sectionRect) { // one strut: the timber the analysis checks
        const double mm = millimetresPer(u);
        const double w = (*from.sectionRect)[0] * 1000 / mm, h = (*from.sectionRect)[1] * 1000 / mm;
        const bool given = strutSectionOption && strutSectionOption->count() > 0;
        if (given && (!strut.timber || std::abs(strut.width.in(u)-w) > 0.05 / mm ||
                      std::abs(strut.depth.in(u)-h) > 0.05 / mm)) {
            throw Error(ErrorCode::InvalidInput,
                        "--strut-section is not the --section's " + formatLength(w, u) + " x " +
                            formatLength(h, u) +
                            ": the plates are made for the strut the analysis checks; leave "
                            "--strut-section out or give the same");
        }
        strut.timber = true;
        strut.width = Length::of(w, u);
        strut.depth = Length::of(h, u);
    }
    if (!strut.timber) {
        fp.width = 3.14159265358979323846 * so.strutDiameter / 2; // flattened: half the girth
    } else {
        fp.timber = true;
        fp.width = strut.width.in(u);
        fp.depth = strut.depth.in(u);
        fp.screw = screw.in(u);
        if (fp.screw > 0 && fp.width < 6 * fp.screw) {
            throw Error(ErrorCode::InvalidInput,
                        "--screw " + formatLength(fp.screw, u) + " needs struts at least " +
                            formatLength(6 * fp.screw, u) +
                            " wide (3 diameters each side, EN 1995-1-1 Table 8.2); use a "
                            "thinner --screw, or 0 for none");
        }
    }
    o.strutDiameter = so.strutDiameter;
    o = withFlatPlates(o, dome, fp);
}

void FabricationArgs::plateHubOffset(FabricationOptions& o, const Dome& dome, const ScadOptions& so,
                                     Unit u) const {
    // Plate hubs' ends lie flat on the plate: at no offset they overlap at the centre.
    const double least = leastPlateHubOffset(dome, so.strutDiameter, so.clearance, u);
    // A part's length, in mm or inches (never a clearance in feet).
    const Unit part = u == Unit::Foot || u == Unit::Inch ? Unit::Inch : Unit::Millimetre;
    const auto shown = [&](double x) {
        return formatLength(x * millimetresPer(u) / millimetresPer(part), part);
    };
    if (o.hubOffset == 0) {
        o.hubOffset = least;
        o.leastHubOffset = true;
    } else if (o.hubOffset < least) {
        throw Error(ErrorCode::InvalidInput,
                    "--hub-offset " + shown(o.hubOffset) +
                        " lets the flattened strut ends overlap at the plate hubs: the least "
                        "that keeps every hub's ends " +
                        shown(so.clearance) + " (--clearance) apart is " + shown(least) +
                        " (leave --hub-offset out to get it)");
    }
}

void FabricationArgs::socketHubs(FabricationOptions& o, const Dome& dome, const ScadOptions& so,
                                 Unit u, const StrutFrom& from) const {
    if (o.hubOffset > 0) {
        throw Error(ErrorCode::InvalidInput, "--hub-offset does not apply to socket hubs, "
                                             "whose sockets set it; use --hub-style plate");
    }
    const double limit = largestSocketStrutDiameter(dome, so.socket(), o.overlap, u);
    if (so.strutDiameter < limit) {
        o.hubOffsets = socketHubOffsets(dome, so.socket(), u);
        return;
    }
    double widest = limit; // rounded down to 4 digits, so the number shown fits
    if (widest > 0) {
        const double step = std::pow(10.0, std::floor(std::log10(widest)) - 3);
        widest = std::floor(widest / step) * step;
    }
    const std::string fits = widest > 0 ? "at most " + formatLength(widest, u) + " fits"
                                        : "no diameter fits with this --wall and --clearance";
    const std::string tooThick = " is too thick for this dome's socket hubs: the shortest strut "
                                 "would have no length left between them; " +
                                 fits + " (or use a larger --radius)";
    const std::string refusal = "--strut-diameter " + formatLength(so.strutDiameter, u) + tooThick;
    const bool styled = hubStyleOption && hubStyleOption->count() > 0;
    const bool given = strutDiameterOption && strutDiameterOption->count() > 0;
    if (from.hubsOptional) {
        // An analysis checks the struts, not the hubs: none need fit to check them.
        o.frame = false;
        o.noFrame = "no socket hub fits a " + formatLength(so.strutDiameter, u) +
                    " strut on this dome (" + fits + "): the struts are checked alone";
        o.noFrameRefusal = refusal;
        return;
    }
    if (styled || given || from.sectionOuter) {
        throw Error(ErrorCode::InvalidInput, from.sectionOuter && !given
                                                 ? "the --section's " +
                                                       formatLength(so.strutDiameter, u) +
                                                       " strut" + tooThick
                                                 : refusal);
    }
    // Nobody asked for this strut: the panels are still wanted (a lamp, a model).
    o.frame = false;
    o.noFrame = "no struts or hubs: the default " + formatLength(so.strutDiameter, u) +
                " strut is too thick for this dome's socket hubs (" + fits +
                "); give --strut-diameter for them, or --hub-style none for panels alone";
    o.noFrameRefusal = refusal;
}

double FabricationArgs::insertBore(const ScadOptions& so, const FabricationOptions& o,
                                   Unit u) const {
    if (boltHole.in(u) > 0) {
        throw Error(ErrorCode::InvalidInput,
                    "--bolt-hole is for socket and plate hubs: an insert hub's strut stops at "
                    "its collar; leave --bolt-hole out, or use --hub-style socket");
    }
    const double d = so.strutDiameter;
    double bore = strutBore.given() ? strutBore.in(u) : 0;
    if (!(bore > 0) && o.strutWall > 0) {
        bore = d - 2 * o.strutWall;
    }
    if (!(bore > 0)) {
        throw Error(ErrorCode::InvalidInput,
                    "--hub-style insert needs the tubes' bore: give --strut-bore (no EMT or EN "
                    "10255 tube is " +
                        formatLength(d, u) + " across)");
    }
    if (bore >= d) {
        throw Error(ErrorCode::InvalidInput, "--strut-bore " + formatLength(bore, u) +
                                                 " must be less than --strut-diameter " +
                                                 formatLength(d, u));
    }
    if (bore / 2 - so.clearance < 1 / millimetresPer(u)) {
        throw Error(ErrorCode::InvalidInput,
                    "--strut-bore " + formatLength(bore, u) +
                        " leaves no prong inside it with this --clearance: at least 2 mm more "
                        "than twice the clearance");
    }
    return bore;
}

void FabricationArgs::panelsAlone(FabricationOptions& o, const Dome& dome, Unit u) const {
    for (const auto& [option, name] : frameOnly) {
        if (option && option->count() > 0) {
            throw Error(ErrorCode::InvalidInput,
                        std::string(name) +
                            " does not apply to --hub-style none, which makes no struts or hubs");
        }
    }
    o.frame = false;
    o.noFrame = "no struts or hubs (--hub-style none)";
    o.noFrameRefusal =
        "--hub-style none makes no struts or hubs: choose socket, plate or flat-plate hubs";
    checkPartScale("--panel-thickness", panelThickness.text(), o.panelThickness, dome.sphere.radius,
                   u);
}

FabricationOptions FabricationArgs::fabrication(Unit u, const Dome& dome, ScadOptions* scad,
                                                const StrutFrom& from,
                                                const PrintProfile& printer) const {
    FabricationOptions o;
    o.hubOffset = hubOffset.in(u);
    o.overlap = overlap.in(u);
    o.panelThickness = panelThickness.in(u);
    if (stock.given()) {
        o.stock = stock.in(u);
    }
    o.kerf = sawKerf.in(u);
    o.units = u;
    if (!flatPlates()) {
        for (const auto& [option, name] : flatPlateOnly) {
            if (option->count() > 0) {
                throw Error(ErrorCode::InvalidInput,
                            std::string(name) + " is for flat plates: add --hub-style flat-plate");
            }
        }
    }
    ScadOptions local; // the socket sizes go into scad, when given
    ScadOptions& so = scad ? *scad : local;
    so.strutDiameter = strutDiameter.in(u);
    if (from.sectionOuter) { // one strut: the one the analysis checks
        const double outer = *from.sectionOuter * 1000 / millimetresPer(u);
        if (strutDiameterOption && strutDiameterOption->count() > 0 &&
            std::abs(so.strutDiameter - outer) > 0.05 / millimetresPer(u)) {
            throw Error(ErrorCode::InvalidInput,
                        "--strut-diameter " + formatLength(so.strutDiameter, u) +
                            " is not the --section's " + formatLength(outer, u) +
                            ": the hubs are made for the strut the analysis checks; leave "
                            "--strut-diameter out or give the same");
        }
        so.strutDiameter = outer;
    }
    so.clearance = clearance.in(u);
    // Left out, the socket follows the strut and the printer (socketWallFor, socketDepthFor).
    const double mm = millimetresPer(u);
    so.wall = wall.given() ? wall.in(u) : socketWallFor(so.strutDiameter * mm, printer) / mm;
    so.plateHubs = plateHubs();
    so.panelThickness = o.panelThickness;
    so.boltHole = boltHole.in(u);
    so.boltCircle = boltCircle.in(u);
    so.socketDepth =
        socketDepth.given() ? socketDepth.in(u) : socketDepthFor(so.strutDiameter * mm) / mm;
    if (hubStyle == HubStyle::None) {
        panelsAlone(o, dome, u);
        return o;
    }
    o.strutWall = strutWall.in(u);
    o.strutWallFrom = "--strut-wall";
    if (!(o.strutWall > 0) && from.sectionWall) {
        o.strutWall = *from.sectionWall * 1000 / millimetresPer(u);
        o.strutWallFrom = "the --section tube";
    } else if (!(o.strutWall > 0)) {
        const std::optional<StockTube> tube = stockTube(so.strutDiameter * millimetresPer(u));
        o.strutWall = tube ? tube->wall / millimetresPer(u) : 0;
        o.strutWallFrom = tube ? tube->name : "";
    }
    o.mergeWithin = mergeWithin.in(u);
    if (o.mergeWithin > 0 && (so.plateHubs || flatPlates())) {
        throw Error(ErrorCode::InvalidInput,
                    "--merge-within is for socket hubs, which reach out to a shorter strut: on "
                    "plate and flat-plate hubs each chord's holes and bends are its own");
    }
    if (hubStyle == HubStyle::Insert) {
        so.strutBore = insertBore(so, o, u);
        o.insertBore = so.strutBore;
    } else if (strutBoreOption->count() > 0) {
        throw Error(ErrorCode::InvalidInput,
                    "--strut-bore is for insert hubs, whose prongs go inside the tubes: add "
                    "--hub-style insert");
    }
    if (!so.plateHubs && !flatPlates()) {
        o.socketDepth = so.socketDepth;
        o.boltHole = so.boltHole; // across each socket, through the strut at half the depth
    }
    if (so.plateHubs) {
        o.boltHole = so.boltHole > 0 ? so.boltHole : 6.5 / millimetresPer(u);
        o.boltCircle = so.boltCircle;
        o.strutDiameter = so.strutDiameter;
        plateHubOffset(o, dome, so, u);
    }
    const double radius = dome.sphere.radius;
    for (const auto& [what, typed, value] :
         {std::tuple{"--strut-diameter", &strutDiameter, so.strutDiameter},
          {"--clearance", &clearance, so.clearance},
          {"--wall", &wall, so.wall},
          {"--socket-depth", &socketDepth, so.socketDepth},
          {"--hub-offset", &hubOffset, o.hubOffset},
          {"--overlap", &overlap, o.overlap},
          {"--panel-thickness", &panelThickness, o.panelThickness},
          {"--saw-kerf", &sawKerf, o.kerf},
          {"--kerf", &kerf, kerf.in(u)},
          {"--bolt-hole", &boltHole, so.boltHole},
          {"--bolt-circle", &boltCircle, so.boltCircle}}) {
        checkPartScale(what, typed->text(), value, radius, u);
    }
    if (flatPlates()) {
        flatPlateOptions(o, so, dome, u, from);
    } else if (!so.plateHubs) {
        socketHubs(o, dome, so, u, from);
    }
    return o;
}

void SheetArgs::addTo(Declarations& d) {
    d.value<Sizes>("--sheet", sheet, readSheet, ValueShape::Sheet,
                   "sheet size WxH for panel sheets and nets, in mm unless a unit "
                   "follows (600x400, 24x12in), or a paper size: A0-A5, Letter, Legal, "
                   "Tabloid, portrait unless -landscape follows (default 600x400)");
    plateSheetOption = d.value<Sizes>(
        "--plate-sheet", plateSheet, readSheet, ValueShape::Sheet,
        "flat-plate hubs: the sheet the hub plates are cut from, as --sheet reads it "
        "(default: the panel sheet)");
    d.partLength("--margin", margin, ranges::kSheetSpace,
                 "no cut nearer the sheet's edge than this (mm if bare)", "10mm");
    d.partLength("--gap", gap, ranges::kSheetSpace, "space between panels on a sheet (mm if bare)",
                 "3mm");
}

namespace {

SheetOptions sheetIn(const Sizes& size, const SheetArgs& a, Unit units, double kerf) {
    SheetOptions s;
    const std::vector<double> side = size.in(units);
    s.width = side[0];
    s.height = side[1];
    s.margin = a.margin.in(units);
    s.gap = a.gap.in(units);
    s.kerf = kerf;
    s.units = units;
    return s;
}

} // namespace

SheetOptions SheetArgs::panels(Unit units, const std::string& fallback, double kerf) const {
    return sheetIn(sheet.given() ? sheet : readSheet(fallback), *this, units, kerf);
}

void SheetArgs::checkPlates(bool flatPlates) const {
    if (plateSheet.given() && !flatPlates) {
        throw Error(ErrorCode::InvalidInput,
                    "--plate-sheet is for flat plates: add --hub-style flat-plate");
    }
}

SheetOptions SheetArgs::plates(Unit units, const std::string& fallback, double kerf) const {
    return plateSheet.given() ? sheetIn(plateSheet, *this, units, kerf)
                              : panels(units, fallback, kerf);
}

namespace {

double readLayerHeight(const std::string& text) {
    double v = 0;
    const auto* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec != std::errc() || ptr != end) {
        throw Error(ErrorCode::InvalidInput,
                    "--layer-height must be from 0.05 to 0.6 mm: got '" + text + "'");
    }
    if (!(v >= 0.05 && v <= 0.6)) {
        throw Error(ErrorCode::InvalidInput,
                    fmt::format("--layer-height must be from 0.05 to 0.6 mm: got {}", v));
    }
    return v;
}

} // namespace

void RenderArgs::addTo(Declarations& d) {
    jobsOption = d.whereOrHow(d.app()->add_option(
        "-j,--jobs", jobs, "renders at once, 1 to 64 (default: the number of cores)"));
    d.whereOrHow(d.app()->add_option("--openscad", openscad,
                                     "the openscad binary (default: the one on PATH)"));
    d.choice<std::string>("--filament", filament,
                          {{"pla", "pla"}, {"petg", "petg"}, {"abs", "abs"}, {"asa", "asa"}},
                          "the filament, for each part's mass in print-list.csv: pla (1.24 g/cm3), "
                          "petg (1.27), abs (1.04) or asa (1.07)",
                          "pla");
    d.whereOrHow(d.app()->add_flag(
        "--slice", slice,
        "slice each hub with prusa-slicer (supports off) and put its print time and "
        "filament in print-list.csv"));
    d.value<double>("--layer-height", layerHeight, readLayerHeight, ValueShape::Number,
                    "layer height for --slice, in mm", "0.2")
        ->type_name("FLOAT");
    d.whereOrHow(
        d.app()
            ->add_option_function<std::string>(
                "--printer",
                [this](const std::string& name) {
                    if (name != "list") {
                        printer = name;
                        return;
                    }
                    for (const auto& [vendor, p] : slicerPrinters(kSlicerProfiles)) {
                        std::cout << vendor << ": " << p << "\n";
                    }
                    std::cout << std::flush;
                    throw CLI::Success();
                },
                "slice and estimate with a printer of PrusaSlicer's vendor bundles: its printer "
                "preset, its print preset of --layer-height and its filament preset of "
                "--filament, and its bed; 'list' lists the printers")
            ->trigger_on_parse()
            ->option_text("NAME|list"));
    printersOption =
        d.plain(d.app()
                    ->add_option("--printers", printers,
                                 "with --slice: how many printers share the plates, for the time "
                                 "they take together in print-list.csv and the report")
                    ->check(CLI::Range(1, 1000)),
                ValueShape::Number);
    bedOption = d.value<Sizes>(
        "--bed", bed,
        [](const std::string& t) {
            return Sizes::read(t, "--bed", "WxDxH, like 250x210x210 or 10x8x8in",
                               {"width", "depth", "height"});
        },
        ValueShape::Sheet,
        "the print bed WxDxH, in mm unless a unit follows: the print list holds the "
        "parts that fit it in their print orientation, and names the rest once",
        "250x210x210");
    d.whereOrHow(
        d.app()
            ->add_option("--only", only,
                         "render only these parts: hubs, panels, frame, or one part by name (H3)")
            ->option_text("hubs|panels|frame|NAME"));
    d.whereOrHow(d.app()->add_flag(
        "--wait", wait,
        "if another geodome is writing the folder, wait for it (else exit 7 at once)"));
    d.whereOrHow(d.app()->add_flag(
        "--no-sandbox", noSandbox,
        "run openscad and prusa-slicer unconfined, reading anything you can; only for "
        "a folder you trust, where bubblewrap cannot start"));
}

RenderOptions RenderArgs::options() const {
    if (jobsOption && jobsOption->count() > 0 && jobs < 1) {
        throw Error(ErrorCode::InvalidInput,
                    "-j must be a whole number from 1 to " + std::to_string(kMaxChildren) +
                        " (leave it out to use every core): got " + std::to_string(jobs));
    }
    if (jobs > kMaxChildren) {
        throw Error(ErrorCode::InvalidInput, "-j must be at most " + std::to_string(kMaxChildren) +
                                                 ": got " + std::to_string(jobs));
    }
    RenderOptions o;
    o.openscad = openscad;
    o.jobs = jobs;
    o.filament = filament;
    o.slice = slice;
    o.layerHeight = layerHeight;
    o.printers = printers;
    if (printersOption && printersOption->count() > 0 && !slice) {
        throw Error(ErrorCode::InvalidInput,
                    "--printers shares the sliced plates between printers: add --slice");
    }
    o.sandbox = !noSandbox;
    const auto bedSides = bed.in(Unit::Millimetre);
    o.bedWidth = bedSides[0];
    o.bedDepth = bedSides[1];
    o.bedHeight = bedSides[2];
    if (!printer.empty()) {
        o.profile = slicerProfile(kSlicerProfiles, printer, layerHeight, filament);
        if (bedOption && bedOption->count() > 0) {
            throw Error(ErrorCode::InvalidInput,
                        fmt::format("--bed and --printer both give the bed: leave --bed out "
                                    "(the {}'s is {:g}x{:g}x{:g} mm)",
                                    printer, o.profile->bedWidth, o.profile->bedDepth,
                                    o.profile->bedHeight));
        }
        o.bedWidth = o.profile->bedWidth;
        o.bedDepth = o.profile->bedDepth;
        o.bedHeight = o.profile->bedHeight;
    }
    return o;
}

} // namespace geodome::cli

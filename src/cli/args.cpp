#include "args.hpp"

#include "folder.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <string_view>
#include <tuple>

namespace geodome::cli {
namespace {

PolyhedronKind parseKind(const std::string& text) {
    if (text == "gd" || text == "GD") {
        return PolyhedronKind::Geodesic;
    }
    if (text == "gp" || text == "GP") {
        return PolyhedronKind::Goldberg;
    }
    throw Error(ErrorCode::InvalidInput,
                "the kind must be gd (geodesic) or gp (Goldberg): got '" + text + "'");
}

// One of two words for an option: the first's value, or the second's, or an error.
template <class T>
T parseEither(const std::string& text, const char* option, std::pair<const char*, T> a,
              std::pair<const char*, T> b) {
    if (text == a.first) {
        return a.second;
    }
    if (text == b.first) {
        return b.second;
    }
    throw Error(ErrorCode::InvalidInput, std::string(option) + " must be " + a.first + " or " +
                                             b.first + ": got '" + text + "'");
}

DualMode parseDual(const std::string& text) {
    return parseEither(text, "--dual", std::pair{"planar", DualMode::Planar},
                       std::pair{"centroid", DualMode::Centroid});
}

Subdivision parseMethod(const std::string& text) {
    return parseEither(text, "--method", std::pair{"flat", Subdivision::Flat},
                       std::pair{"equal-arc", Subdivision::EqualArc});
}

Base parseBase(const std::string& text) {
    for (const Base b : {Base::Icosahedron, Base::Octahedron, Base::Tetrahedron}) {
        if (text == baseName(b)) {
            return b;
        }
    }
    throw Error(ErrorCode::InvalidInput,
                "--base must be icosahedron, octahedron or tetrahedron: got '" + text + "'");
}

Up parseUp(const std::string& text) {
    if (text == "vertex") {
        return Up::Vertex;
    }
    if (text == "face") {
        return Up::Face;
    }
    if (text == "edge") {
        return Up::Edge;
    }
    throw Error(ErrorCode::InvalidInput, "--up must be vertex, face or edge: got '" + text + "'");
}

} // namespace

std::int64_t parseIndex(const std::string& name, const std::string& text) {
    std::int64_t v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec == std::errc::result_out_of_range) {
        throw Error(ErrorCode::TooLarge, name + " is far too large: got " + text);
    }
    if (ec != std::errc() || ptr != end) {
        throw Error(ErrorCode::InvalidInput,
                    "m and n must be whole numbers >= 0, not both 0: got " + name + "=" + text);
    }
    return v;
}

double parseFraction(const std::string& text, const std::string& option, const std::string& shape) {
    auto number = [&](std::string_view t) {
        double v = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
            throw Error(ErrorCode::InvalidInput,
                        option + " must be " + shape + ": got '" + text + "'");
        }
        return v;
    };
    const auto slash = text.find('/');
    if (slash == std::string::npos) {
        return number(text);
    }
    const double den = number(std::string_view(text).substr(slash + 1));
    if (den == 0) {
        throw Error(ErrorCode::InvalidInput,
                    option + " has a zero denominator: got '" + text + "'");
    }
    return number(std::string_view(text).substr(0, slash)) / den;
}

namespace {

// Sizes as makers write them, side x side (x side): lengths, each with its unit or bare; a
// bare side takes the last side's unit (24x12in), else mm. `shape` completes "OPTION must
// be ..." for a malformed one; `sides` name each side for a range error ("--sheet width").
std::vector<double> parseSizes(const std::string& text, Unit units, const std::string& option,
                               const std::string& shape, const std::vector<std::string>& sides) {
    std::vector<std::string> parts;
    for (std::size_t from = 0;;) {
        const std::size_t x = text.find_first_of("xX", from);
        parts.push_back(text.substr(from, x - from));
        if (x == std::string::npos) {
            break;
        }
        from = x + 1;
    }
    const auto malformed = [&] {
        return Error(ErrorCode::InvalidInput,
                     option + " must be " + shape + ": got '" + text + "'");
    };
    if (parts.size() != sides.size()) {
        throw malformed();
    }
    std::vector<LengthReading> read;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        try {
            read.push_back(readLength(parts[i], option + " " + sides[i]));
        } catch (const Error&) {
            throw malformed();
        }
    }
    const Unit shared = read.back().unit.value_or(Unit::Millimetre);
    std::vector<double> out;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const std::string side =
            read[i].unit ? parts[i] : parts[i] + " " + std::string(unitName(shared));
        out.push_back(parseLength(side, units, option + " " + sides[i], ranges::kSheetSide));
    }
    return out;
}

// Paper by name, portrait (W < H), in mm: ISO 216 A0-A5, and the North American sizes.
struct NamedSheet {
    const char* name;
    double width, height;
};
constexpr NamedSheet kNamedSheets[] = {
    {"A0", 841, 1189},        {"A1", 594, 841},        {"A2", 420, 594},
    {"A3", 297, 420},         {"A4", 210, 297},        {"A5", 148, 210},
    {"Letter", 215.9, 279.4}, {"Legal", 215.9, 355.6}, {"Tabloid", 279.4, 431.8}};

std::optional<std::pair<double, double>> namedSheet(std::string text) {
    for (char& c : text) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    bool landscape = false;
    for (const char* suffix : {"-landscape", " landscape", "-portrait", " portrait"}) {
        const std::string sfx(suffix);
        if (text.size() > sfx.size() &&
            text.compare(text.size() - sfx.size(), sfx.size(), sfx) == 0) {
            landscape = sfx.find("landscape") != std::string::npos;
            text.resize(text.size() - sfx.size());
            break;
        }
    }
    for (const NamedSheet& n : kNamedSheets) {
        std::string name(n.name);
        for (char& c : name) {
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
        if (name == text) {
            return landscape ? std::pair{n.height, n.width} : std::pair{n.width, n.height};
        }
    }
    return std::nullopt;
}

} // namespace

std::pair<double, double> parseSheet(const std::string& text, Unit units) {
    if (const auto named = namedSheet(text)) {
        const double per = millimetresPer(units);
        return {named->first / per, named->second / per};
    }
    const auto v = parseSizes(text, units, "--sheet",
                              "WxH, like 600x400 or 24x12in, or a paper size: A0-A5, Letter, "
                              "Legal, Tabloid (A4-landscape turns it)",
                              {"width", "height"});
    return {v[0], v[1]};
}

void PolyhedronArgs::addTo(CLI::App* cmd, bool required) {
    CLI::Option* k =
        cmd->add_option("kind", kind, "gd (geodesic polyhedron) or gp (Goldberg polyhedron)")
            ->option_text("gd|gp");
    CLI::Option* a = cmd->add_option("m", m, "first index, a whole number >= 0");
    CLI::Option* b =
        cmd->add_option("n", n, "second index, a whole number >= 0 (n > m mirrors GD(n,m))");
    if (required) {
        k->required();
        a->required();
        b->required();
    }
    cmd->add_option("--radius,-r", radius,
                    "GD: sphere through every vertex; GP: sphere every face touches. A "
                    "length, with an optional unit: 2.5m, 1200mm, 96in")
        ->capture_default_str();
    cmd->add_option("--dual", dual,
                    "GP only: planar (flat faces, polar reciprocal) or centroid "
                    "(vertices on the sphere)")
        ->option_text("planar|centroid")
        ->capture_default_str();
    cmd->add_option("--base", base,
                    "the polyhedron whose faces are divided: icosahedron (20 faces), "
                    "octahedron (8; a level equator, four-fold) or tetrahedron (4)")
        ->option_text("icosahedron|octahedron|tetrahedron")
        ->capture_default_str();
    cmd->add_option("--method", method,
                    "how each base face is divided: flat (the lattice laid on the face, "
                    "then projected; Method 1) or equal-arc (each edge in equal angles, the "
                    "points inside where great circles cross; Method 2)")
        ->option_text("flat|equal-arc")
        ->capture_default_str();
}

std::optional<Unit> PolyhedronArgs::radiusUnit() const {
    return typedUnit(radius);
}

Polyhedron PolyhedronArgs::build(Unit units, std::int64_t mostT) const {
    const PolyhedronKind k = parseKind(kind);
    const std::int64_t mi = parseIndex("m", m), ni = parseIndex("n", n);
    checkIndices(mi, ni);
    if (const std::int64_t t = mi * mi + mi * ni + ni * ni; t > mostT) {
        throw Error(ErrorCode::TooLarge,
                    fmt::format("{}({},{}) is too large here: T = {}, past this command's limit "
                                "of T = {}; build writes a folder up to T = {} (GD(100,0)), "
                                "analyze checks up to T = {} (GD(200,0)), cutlist, info and fit "
                                "go to T = {} (GD(500,0)), export to T = {}",
                                k == PolyhedronKind::Geodesic ? "GD" : "GP", mi, ni, t, mostT,
                                kMaxBuildTriangulationNumber, kMaxAnalysisTriangulationNumber,
                                kMaxPartsTriangulationNumber, kMaxTriangulationNumber));
    }
    const DualMode d = parseDual(dual);
    const Subdivision how = parseMethod(method);
    const Base on = parseBase(base);
    const double r = parseLength(radius, units, "--radius", ranges::kRadius);
    if (k == PolyhedronKind::Geodesic) {
        return buildGeodesic(static_cast<int>(mi), static_cast<int>(ni), {r, how, on});
    }
    return buildGoldberg(static_cast<int>(mi), static_cast<int>(ni), {r, d, how, on});
}

void DomeArgs::addTo(CLI::App* cmd) {
    upOption =
        cmd->add_option(
               "--up", up,
               "on top: vertex (GD: a 5-valent hub, 4 or 3 on the octahedron or tetrahedron; GP: "
               "a pentagon, square or triangle), face or edge")
            ->option_text("vertex|face|edge")
            ->capture_default_str();
    cmd->add_option("--cut", cut,
                    "keep this fraction of the sphere's height (5/8, 0.6), cut at the nearest "
                    "ring of hubs with a clean base");
    cmd->add_flag("--flat-base", flatBase, "GD: move the base hubs onto one level plane");
    cmd->add_option("--stretch", stretch,
                    "height over width, c/a (1.25 taller, 0.8 flatter, 5/4): every vertex moves "
                    "along its ray onto the spheroid whose equator has the radius");
    cmd->add_option("--riser", riser,
                    "a riser wall this high under the base: a vertical strut down from each "
                    "base hub to a level ground ring (needs --cut)");
    bracingOption = cmd->add_option("--riser-bracing", riserBracing,
                                    "diagonal (a brace across each bay) or none")
                        ->option_text("diagonal|none")
                        ->capture_default_str();
    cmd->add_option("--door", door,
                    "GD: raise the highest hub over the base until it stands this high above "
                    "the ground, and open the panel under it as a door (needs --cut)");
    cmd->add_option("--door-clear", doorClear,
                    "instead of --door: raise the door hub as little as lets an upright "
                    "rectangle WxH stand in the opening, in mm unless a unit follows (800x1900, "
                    "0.8x1.9m)");
    cmd->add_option("--door-azimuth", doorAzimuth,
                    "degrees from +x, counter-clockwise from above: the door nearest it");
}

DomeOptions DomeArgs::options(Unit units) const {
    DomeOptions o;
    o.up = parseUp(up);
    if (!cut.empty()) {
        o.cut = parseFraction(cut);
    }
    o.flatBase = flatBase;
    if (!stretch.empty()) {
        o.stretch = parseFraction(stretch, "--stretch",
                                  "a ratio of height to width in [0.25, 4], like 1.25, 0.8 or 5/4");
    }
    o.units = units;
    if (!riser.empty()) {
        o.riser = parseLength(riser, units, "--riser", ranges::kWalkIn);
    }
    if (riserBracing != "diagonal" && riserBracing != "none") {
        throw Error(ErrorCode::InvalidInput,
                    "--riser-bracing must be diagonal or none: got '" + riserBracing + "'");
    }
    o.riserBracing = riserBracing == "diagonal";
    if (bracingOption && bracingOption->count() > 0 && riser.empty()) {
        throw Error(ErrorCode::InvalidInput, "--riser-bracing needs a --riser");
    }
    if (!door.empty()) {
        o.door = parseLength(door, units, "--door", ranges::kWalkIn);
    }
    if (!doorClear.empty()) {
        const auto v = parseSizes(doorClear, units, "--door-clear",
                                  "WxH, like 800x1900 or 0.8x1.9m", {"width", "height"});
        o.doorClear = std::array<double, 2>{v[0], v[1]};
    }
    if (!doorAzimuth.empty()) {
        double deg = 0;
        const auto* end = doorAzimuth.data() + doorAzimuth.size();
        const auto [ptr, ec] = std::from_chars(doorAzimuth.data(), end, deg);
        if (ec != std::errc() || ptr != end || !std::isfinite(deg)) {
            throw Error(ErrorCode::InvalidInput,
                        "--door-azimuth must be an angle in degrees: got '" + doorAzimuth + "'");
        }
        o.doorAzimuth = std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0);
    }
    return o;
}

bool DomeArgs::given() const {
    return !cut.empty() || flatBase || (upOption && upOption->count() > 0) || !riser.empty() ||
           !door.empty() || !doorClear.empty() || !stretch.empty();
}

void FabricationArgs::addTo(CLI::App* cmd) {
    cmd->add_option("--units", units,
                    "output units: mm, cm, m, in, ft (default: the radius's unit, else m)")
        ->option_text("mm|cm|m|in|ft");
    shape.addTo(cmd);
    hubStyleOption = cmd->add_option("--hub-style", hubStyle,
                                     "socket (printed sockets, which set where each strut "
                                     "ends), plate (a printed bolted plate, flattened conduit: "
                                     "--hub-offset sets it; a --hub-offset alone means plate) "
                                     "or flat-plate (two plates cut from sheet, the strut ends "
                                     "between them, as close in as their angles allow)")
                         ->option_text("socket|plate|flat-plate")
                         ->capture_default_str();
    cmd->add_option("--strut-diameter", strutDiameter,
                    "outer diameter of the struts (a bare number is mm)")
        ->capture_default_str();
    cmd->add_option("--clearance", clearance, "added to each socket's radius (mm if bare)")
        ->capture_default_str();
    cmd->add_option("--wall", wall, "socket wall thickness (mm if bare)")->capture_default_str();
    cmd->add_option("--bolt-hole", boltHole,
                    "socket hubs: a bolt hole across each socket, 0 for none; plate hubs: the "
                    "bolt holes in the plates and the struts, 0 for 6.5 mm (mm if bare)")
        ->capture_default_str();
    cmd->add_option("--strut-section", strutSection,
                    "flat-plate hubs: round (a tube of --strut-diameter, flattened between the "
                    "plates) or rect:WxH (timber, W across the plates and H between them; a "
                    "bare number is mm)")
        ->option_text("round|rect:WxH");
    cmd->add_option("--plate-thickness", plateThickness,
                    "flat-plate hubs: each plate's thickness (mm if bare)")
        ->capture_default_str();
    cmd->add_option("--screw", screw,
                    "flat-plate hubs on rect struts: the screws' diameter, two a plate at "
                    "each strut end, 0 for none (mm if bare)")
        ->capture_default_str();
    boltCircleOption =
        cmd->add_option("--bolt-circle", boltCircle,
                        "plate hubs: the bolt holes' distance from the hub centre (mm if bare)")
            ->capture_default_str();
    cmd->add_option("--hub-offset", hubOffset,
                    "plate hubs: length taken off each strut end (mm if bare)")
        ->capture_default_str();
    cmd->add_option("--overlap", overlap,
                    "length added at each strut end, flattened conduit (mm if bare)")
        ->capture_default_str();
    cmd->add_option("--panel-thickness", panelThickness,
                    "panel thickness, for edge bevels and inner outlines (mm if bare)")
        ->capture_default_str();
    cmd->add_option("--stock", stock,
                    "stock length to plan strut cuts from (in the output units if bare, like "
                    "the radius)");
    cmd->add_option("--kerf", kerf, "saw kerf per cut (mm if bare)")->capture_default_str();
}

Unit FabricationArgs::outputUnits(const PolyhedronArgs& poly) const {
    if (units.empty()) {
        return poly.radiusUnit().value_or(Unit::Metre);
    }
    const auto u = parseUnit(units);
    if (!u) {
        throw Error(ErrorCode::InvalidInput,
                    "--units must be mm, cm, m, in or ft: got '" + units + "'");
    }
    return *u;
}

bool FabricationArgs::plateHubs() const {
    const bool explicitStyle = hubStyleOption && hubStyleOption->count() > 0;
    return explicitStyle ? hubStyle == "plate" : hubOffset != "0";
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
                                       Unit u) const {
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
    fp.thickness = parsePartLength(plateThickness, u, "--plate-thickness", ranges::kWall);
    fp.gap = so.clearance;
    if (strutSection.empty() || strutSection == "round") {
        fp.width = 3.14159265358979323846 * so.strutDiameter / 2; // flattened: half the girth
    } else if (strutSection.rfind("rect:", 0) == 0) {
        const std::string wh = strutSection.substr(5);
        const auto x = wh.find_first_of("xX");
        if (x == std::string::npos) {
            throw Error(ErrorCode::InvalidInput,
                        "--strut-section rect takes WxH, as rect:38x89: got '" + strutSection +
                            "'");
        }
        fp.timber = true;
        fp.width = parsePartLength(wh.substr(0, x), u, "--strut-section width", ranges::kStrut);
        fp.depth = parsePartLength(wh.substr(x + 1), u, "--strut-section depth", ranges::kStrut);
        fp.screw = parsePartLength(screw, u, "--screw", ranges::kFit);
        if (fp.screw > 0 && fp.width < 6 * fp.screw) {
            throw Error(ErrorCode::InvalidInput,
                        "--screw " + formatLength(fp.screw, u) + " needs struts at least " +
                            formatLength(6 * fp.screw, u) +
                            " wide (3 diameters each side, EN 1995-1-1 Table 8.2); use a "
                            "thinner --screw, or 0 for none");
        }
    } else {
        throw Error(ErrorCode::InvalidInput,
                    "--strut-section must be round or rect:WxH: got '" + strutSection + "'");
    }
    o.strutDiameter = so.strutDiameter;
    o = withFlatPlates(o, dome, fp);
}

FabricationOptions FabricationArgs::fabrication(Unit u, const Dome& dome, ScadOptions* scad) const {
    FabricationOptions o;
    o.hubOffset = parsePartLength(hubOffset, u, "--hub-offset", ranges::kStrutEnd);
    o.overlap = parsePartLength(overlap, u, "--overlap", ranges::kStrutEnd);
    o.panelThickness = parsePartLength(panelThickness, u, "--panel-thickness", ranges::kPanel);
    if (!stock.empty()) {
        o.stock = parseLength(stock, u, "--stock", ranges::kStock);
    }
    o.kerf = parsePartLength(kerf, u, "--kerf", ranges::kKerf);
    o.units = u;
    if (hubStyle != "socket" && hubStyle != "plate" && hubStyle != "flat-plate") {
        throw Error(ErrorCode::InvalidInput,
                    "--hub-style must be socket, plate or flat-plate: got '" + hubStyle + "'");
    }
    if (!flatPlates() && (!strutSection.empty() || plateThickness != "12mm" || screw != "5mm")) {
        throw Error(ErrorCode::InvalidInput,
                    std::string(!strutSection.empty()      ? "--strut-section"
                                : plateThickness != "12mm" ? "--plate-thickness"
                                                           : "--screw") +
                        " is for flat plates: add --hub-style flat-plate");
    }
    ScadOptions local; // the socket sizes go into scad, when given
    ScadOptions& so = scad ? *scad : local;
    so.strutDiameter = parsePartLength(strutDiameter, u, "--strut-diameter", ranges::kStrut);
    so.clearance = parsePartLength(clearance, u, "--clearance", ranges::kFit);
    so.wall = parsePartLength(wall, u, "--wall", ranges::kWall);
    so.plateHubs = plateHubs();
    so.panelThickness = o.panelThickness;
    so.boltHole = parsePartLength(boltHole, u, "--bolt-hole", ranges::kFit);
    so.boltCircle = parsePartLength(boltCircle, u, "--bolt-circle", ranges::kWall);
    if (so.plateHubs) {
        o.boltHole = so.boltHole > 0 ? so.boltHole : 6.5 / millimetresPer(u);
        o.boltCircle = so.boltCircle;
        o.strutDiameter = so.strutDiameter;
    }
    const double radius = dome.sphere.radius;
    for (const auto& [what, typed, value] :
         {std::tuple{"--strut-diameter", strutDiameter, so.strutDiameter},
          {"--clearance", clearance, so.clearance},
          {"--wall", wall, so.wall},
          {"--hub-offset", hubOffset, o.hubOffset},
          {"--overlap", overlap, o.overlap},
          {"--panel-thickness", panelThickness, o.panelThickness},
          {"--kerf", kerf, o.kerf},
          {"--bolt-hole", boltHole, so.boltHole},
          {"--bolt-circle", boltCircle, so.boltCircle}}) {
        checkPartScale(what, typed, value, radius, u);
    }
    if (flatPlates()) {
        flatPlateOptions(o, so, dome, u);
    } else if (!so.plateHubs) {
        if (o.hubOffset > 0) {
            throw Error(ErrorCode::InvalidInput, "--hub-offset does not apply to socket hubs, "
                                                 "whose sockets set it; use --hub-style plate");
        }
        o.hubOffsets = socketHubOffsets(dome, so, u);
        const double limit = largestSocketStrutDiameter(dome, so, o.overlap, u);
        if (so.strutDiameter >= limit) {
            double widest = limit; // rounded down to 4 digits, so the number shown fits
            if (widest > 0) {
                const double step = std::pow(10.0, std::floor(std::log10(widest)) - 3);
                widest = std::floor(widest / step) * step;
            }
            throw Error(ErrorCode::InvalidInput,
                        "--strut-diameter " + formatLength(so.strutDiameter, u) +
                            " is too thick for this dome's socket hubs: the shortest strut would "
                            "have no length left between them; " +
                            (widest > 0 ? "at most " + formatLength(widest, u) + " fits"
                                        : "no diameter fits with this --wall and --clearance") +
                            " (or use a larger --radius)");
        }
    }
    return o;
}

void RenderArgs::addTo(CLI::App* cmd) {
    jobsOption = cmd->add_option("-j,--jobs", jobs,
                                 "renders at once, 1 to 64 (default: the number of cores)");
    cmd->add_option("--openscad", openscad, "the openscad binary (default: the one on PATH)");
    cmd->add_option("--filament", filament,
                    "the filament, for each part's mass in print-list.csv: pla (1.24 g/cm3), "
                    "petg (1.27), abs (1.04) or asa (1.07)")
        ->option_text("pla|petg|abs|asa")
        ->capture_default_str();
    cmd->add_flag("--slice", slice,
                  "slice each hub with prusa-slicer (supports off) and put its print time and "
                  "filament in print-list.csv");
    cmd->add_option("--layer-height", layerHeight, "layer height for --slice, in mm")
        ->capture_default_str();
    cmd->add_option("--bed", bed,
                    "the print bed WxDxH, in mm unless a unit follows: the print list holds the "
                    "parts that fit it in their print orientation, and names the rest once")
        ->capture_default_str();
    cmd->add_option("--only", only,
                    "render only these parts: hubs, panels, frame, or one part by name (H3)")
        ->option_text("hubs|panels|frame|NAME");
    cmd->add_flag("--wait", wait,
                  "if another geodome is writing the folder, wait for it (else exit 7 at once)");
    cmd->add_flag("--no-sandbox", noSandbox,
                  "run openscad and prusa-slicer unconfined, reading anything you can; only for "
                  "a folder you trust, where bubblewrap cannot start");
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
    if (filamentDensity(filament) == 0) {
        throw Error(ErrorCode::InvalidInput,
                    "--filament must be pla, petg, abs or asa: got '" + filament + "'");
    }
    if (!(layerHeight >= 0.05 && layerHeight <= 0.6)) {
        throw Error(ErrorCode::InvalidInput,
                    fmt::format("--layer-height must be from 0.05 to 0.6 mm: got {}", layerHeight));
    }
    RenderOptions o{openscad, jobs, filament, slice, layerHeight, !noSandbox};
    const auto bedSides =
        parseSizes(bed, Unit::Millimetre, "--bed", "WxDxH, like 250x210x210 or 10x8x8in",
                   {"width", "depth", "height"});
    const double w = bedSides[0], d = bedSides[1], h = bedSides[2];
    o.bedWidth = w;
    o.bedDepth = d;
    o.bedHeight = h;
    return o;
}

} // namespace geodome::cli

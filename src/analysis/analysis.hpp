// Will it stand? A linear static analysis of the dome as built: a space truss (pinned hubs,
// struts in axial force) or a space frame (rigid hubs, Euler-Bernoulli beams), supported at
// the ground hubs, under self-weight, snow, a simplified wind pressure and a point load.
// Everything here is in SI units: m, N, Pa, kg/m^3. The sparse solve is Eigen's.
#pragma once

#include "fab/fab.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace geodome {

constexpr double kGravity = 9.80665; // m/s^2

/// A strut's cross-section. Local axes: x along the strut, z in the plane of the strut and
/// the dome's radius (outward), y = z x x. Iy bends in the x-z plane, Iz in the x-y plane.
struct Section {
    std::string text;         // as given: "emt-3/4", "tube:25mm,1.5mm", ...
    std::string shape;        // "tube", "rod", "rect"
    std::vector<double> dims; // m: tube {OD, wall}; rod {D}; rect {W (along y), H (along z)}
    double area = 0, Iy = 0, Iz = 0, J = 0;
    double Wy = 0, Wz = 0; // elastic section moduli, Iy / (H/2), Iz / (W/2)
    double minI() const { return Iy < Iz ? Iy : Iz; }
};
/// tube:OD,WALL, rod:D, rect:W,H (lengths with a unit, bare numbers in mm), or a preset:
/// emt-1/2, emt-3/4, emt-1 (ANSI C80.3 EMT), 2x2, 2x3, 2x4 (dressed timber). Throws
/// Error(InvalidInput) for anything else, a size <= 0, or a wall of half the OD or more.
Section parseSection(std::string_view text);

struct Material {
    std::string name; // the preset, or "custom"
    double E = 0, G = 0, fy = 0, density = 0;
    double fu = 0; // the ultimate strength, for a bolted metal end (0: not a metal, or not given)
};
/// steel, aluminium, wood, pvc, or E=..,G=..,fy=..,density=..[,fu=..] (Pa, kPa, MPa, GPa;
/// kg/m3).
Material parseMaterial(std::string_view text);

struct LoadPart {
    /// Self: the struts' weight (and the panels', with a panel weight). Snow: EN 1991-1-3,
    /// mu1(slope) Ce Ct sk on each panel's plan area; SnowHalf: the same, full on the half
    /// toward the azimuth and half on the other; SnowUniform: value x plan area on every
    /// panel that faces up, whatever its slope. Wind: value on each windward panel, along
    /// its normal. Point: value down at the top hub. DomeWindA, DomeWindB: EN 1991-1-4
    /// §7.2.8's dome procedure (the same as ASCE 7's domed roofs), Cases A and B: each panel
    /// takes qp(h + f) (cpe - cpi), with cpe interpolated from --wind-cp A,B,C (windward
    /// springline, crown, leeward springline) along arcs parallel to the wind and constant
    /// across it; value is qp in Pa, or with `speed` the basic wind speed vb in m/s.
    enum Kind { Self, Snow, SnowHalf, SnowUniform, Wind, Point, DomeWindA, DomeWindB } kind = Self;
    bool speed = false;
    double value = 0;   // Pa for snow and wind (sk for snow), N for a point load
    double azimuth = 0; // wind: from this azimuth; snow-half: the full half's, degrees
    double factor = 1;  // a combination's partial factor: 1.35*self
    std::string text;   // the part as typed, without its factor: "snow=1kPa"
};
/// What a case is checked for: strength (the struts, the joints, buckling, the anchors)
/// under design loads, deflection under characteristic ones, or both (a case as given).
enum class CaseUse : std::uint8_t { Both, Strength, Deflection };
struct LoadCase {
    std::string name; // as given: "self+snow=1kPa"; a combination: "1.35*self+1.5*snow=1kPa"
    std::vector<LoadPart> parts;
    CaseUse use = CaseUse::Both;
    std::string basis; // where a case made from another comes from, in words; empty as given
};
/// Parts joined by '+': self, snow=SK, snow-half=SK@AZ, snow-uniform=P, wind=Q@AZ, point=F,
/// each optionally after a factor and '*' (1.35*self+1.5*snow=1kPa); pressures in Pa, kPa or
/// psf, forces in N, kN or lbf. Throws Error(InvalidInput) for anything else, a negative
/// load or factor.
LoadCase parseLoadCase(std::string_view text);

/// A force with its unit (N, kN, lbf; a bare number in N); none for anything else, or one
/// that is not finite.
std::optional<double> parseForce(std::string_view text);

/// EN 1990's combination factor psi0 of a variable part (Table A1.1): snow 0.5 (sites up to
/// 1000 m), wind 0.6, a point load 0 (category H, roofs: not combined with snow or wind).
double combinationFactor(LoadPart::Kind kind);
/// The design combinations of a characteristic case by EN 1990 (6.10) for strength (STR),
/// with Table A1.2(B)'s factors: 1.35 on the permanent parts, 1.5 on the leading variable
/// part and 1.5 psi0 on each other, one combination with each variable part leading; and
/// with a wind part leading, also 1.0 on the permanent parts (where they hold the dome down)
/// and nothing else. Each is named as --combine would take it, its basis saying which part
/// leads; a case of permanent parts alone gives 1.35 on them. Every combination is
/// CaseUse::Strength.
std::vector<LoadCase> designCombinations(const LoadCase& characteristic);

enum class Joints { Pinned, Rigid };

/// The dome as built, in metres: nodes and members numbered as `geodome export` writes them.
struct StructuralModel {
    std::vector<Vec3> nodes;
    std::vector<std::array<std::uint32_t, 2>> members;
    std::vector<std::string> memberTypes, nodeTypes;
    std::vector<std::vector<std::uint32_t>> panels;
    std::vector<std::uint32_t> supports; // ascending
    std::vector<std::uint8_t> doorNodes; // per node, 1 where the door changed the hub
    /// For the dome wind procedure: the sphere (centred at the origin), the ground's and
    /// the springline's heights (the springline is the dome's base, the riser's top) and the
    /// springline's diameter, m.
    double sphereRadius = 0, ground = 0, springline = 0, baseDiameter = 0;
};

/// EN 1991-1-4 terrain categories 0, I, II, III, IV (Table 4.1): roughness length z0 and
/// minimum height zmin, m.
struct Terrain {
    double z0 = 0.05, zmin = 2;
};
/// Terrain 0-4 (0, I, II, III, IV). Throws Error(InvalidInput) for another.
Terrain terrainCategory(int category);
/// The peak velocity pressure qp(z) in Pa of EN 1991-1-4 (4.8) for the basic wind speed vb
/// (m/s) over flat terrain (c0 = 1): cr = kr ln(z/z0) with kr = 0.19 (z0/0.05)^0.07,
/// Iv = 1 / ln(z/z0), qp = (1 + 7 Iv) rho vm^2 / 2 with rho = 1.25 kg/m3; z below zmin is
/// taken at zmin.
double peakVelocityPressure(double vb, double z, const Terrain& t);

/// The dome's shape for the wind procedure: rise f over the springline, riser h under it
/// and base diameter d, m.
struct DomeShape {
    double f = 0, h = 0, d = 0;
};
DomeShape domeShape(const StructuralModel& m);
/// Whether EN 1991-1-4 Figure 7.12 covers the shape: f/d up to 0.5 and h/d up to 1.
inline bool windInRange(const DomeShape& s) {
    return s.f / s.d <= 0.5 + 1e-9 && s.h / s.d <= 1 + 1e-9;
}
/// The external coefficient at a point of the dome (Case A, or B with its 25 degrees of A)
/// from A, B, C: u is the point's distance downwind of the axis, m.
double domeWindCoefficient(const StructuralModel& m, const std::array<double, 3>& abc, double u,
                           bool caseB);
/// Throws Error(InvalidInput) for a dome without ground hubs (a whole sphere).
StructuralModel structuralModel(const Dome& dome, const CutList& cutList);

/// EN 1995-1-1's load-duration classes (Table 2.1), for a timber joint's kmod: a case takes
/// its shortest part's (self weight permanent, snow and a point load short-term, wind
/// instantaneous; EN 1995-1-1 3.1.3(2)).
enum class LoadDuration : std::uint8_t { Permanent, Long, Medium, Short, Instantaneous };
LoadDuration loadDuration(const LoadCase& c);

struct CaseResult {
    std::string name;
    LoadDuration duration = LoadDuration::Permanent;
    std::vector<Vec3> loads;         // per node, N
    std::vector<Vec3> displacements; // per node, m
    std::vector<Vec3> rotations;     // per node, radians (rigid joints; zero for a truss)
    std::vector<Vec3> reactions;     // per support, N: with the loads there, they balance
    std::vector<double> forces;      // per member, N, tension positive
    std::vector<double> moments;     // per member, the largest end moment, N m (rigid)
    std::vector<double> utilization; // per member, times the safety factor
    std::vector<std::string> modes;  // per member: what governs it
    CaseUse use = CaseUse::Both;     // and where it came from, as its LoadCase
    std::string basis;
    Vec3 loadSum, reactionSum;
    double equilibrium = 0; // |loads + reactions| / |loads|
    /// Linear buckling: the factor on this case's loads at which the frame loses its
    /// stiffness (INFINITY: nothing in compression can buckle it; 0: not computed).
    double buckling = 0;
};

/// The stiffness matrix has free motions: the frame is a mechanism under these joints.
struct Mechanism : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// How the joints are checked (joints.cpp).
struct JointOptions {
    std::string boltGrade = "8.8"; // ISO 898-1: 4.6, 5.6, 8.8, 10.9
    int serviceClass = 2;          // EN 1995-1-1 2.3.1.3: 1, 2 or 3
    /// A printed hub's tested capacity: the least force one of its sockets (or a plate's arm)
    /// held in a pull test, N; none: not tested, and the printed hubs are not checked.
    std::optional<double> hubCapacity;
};

struct AnalysisOptions {
    Section section;
    JointOptions jointOptions;
    Material material;
    Joints joints = Joints::Pinned;
    double safety = 1.0;
    std::string loadBasis; // how the loads are factored, in words ("" : as given)
    /// The largest deflection that passes, m; 0: the floor diameter / 200.
    double deflectionLimit = 0;
    double snowExposure = 1, snowThermal = 1; // EN 1991-1-3's Ce and Ct
    double panelWeight = 0;                   // kg/m^2 of cladding, carried with self
    /// --section auto: the catalogue to size from, lightest first (empty: section is fixed),
    /// and, once sized, what the sizing found ("emt-3/4, the lightest of auto:emt that ...").
    std::vector<Section> candidates;
    std::string sizing;
    /// Global (linear) buckling of each case, and the factor it must reach. 5 by default: a
    /// lattice shell's real capacity is well below the linear value (imperfections of a few
    /// thousandths of the span halve it or worse, and JGJ 7-2010 asks 4.2 even of an analysis
    /// that models them), so the linear factor needs room over that.
    bool buckling = true;
    double requiredBuckling = 5;
    /// The dome wind procedure: cpe at A, B and C read from EN 1991-1-4 Figure 7.12 (or
    /// ASCE 7 Fig. 27.3-2) at the dome's f/d and h/d, the internal coefficient cpi, and the
    /// terrain for qp from a wind speed.
    std::optional<std::array<double, 3>> windCp;
    double windCpi = 0;
    Terrain terrain;
};

/// The catalogue of --section auto (the EMT presets and the EN 10219 circular hollow
/// sections 21.3 x 2.0 to 60.3 x 3.2 mm), auto:emt, auto:tube or auto:timber (2x2, 2x3,
/// 2x4), each lightest first (by area). Throws Error(InvalidInput) for another name.
std::vector<Section> sectionCatalogue(std::string_view text);

/// EN 1991-1-3 Table 5.2, the snow load shape coefficient mu1 of a roof pitched alpha
/// degrees: 0.8 up to 30, falling linearly to 0 at 60, 0 beyond.
double snowShape(double alphaDegrees);

/// The floor's diameter: the largest distance between two supports, m.
double floorDiameter(const StructuralModel& m);
/// The deflection limit the options give: deflectionLimit, or floorDiameter / 200.
double deflectionLimit(const StructuralModel& m, const AnalysisOptions& o);

/// How firmly the frame holds a hub: the least force that moves it a unit distance, in any
/// direction (1 / the largest eigenvalue of its 3 x 3 block of K^-1), over the median hub's.
/// A hub whose struts are nearly coplanar, with nothing to brace it across them, has almost
/// none, and the frame is close to a mechanism there.
struct HubStiffness {
    std::uint32_t node = 0;
    double ratio = 0;
};
/// Measured at the hubs weakest by their own struts (the 8 lowest smallest eigenvalues of
/// sum EA/L e e^T) and at up to 24 spread over the dome, which give the median; weakest
/// first. Throws Mechanism as solveLoads does.
std::vector<HubStiffness> hubStiffness(const StructuralModel& m, const AnalysisOptions& o);
/// Below this share of the median hub's stiffness, a hub fails the check.
inline constexpr double kWeakHubRatio = 0.01;

/// Nodal loads of one case, N.
std::vector<Vec3> caseLoads(const StructuralModel& m, const AnalysisOptions& o, const LoadCase& c);
/// Solves one case. Throws Mechanism when the frame can move without straining.
CaseResult solveCase(const StructuralModel& m, const AnalysisOptions& o, const LoadCase& c);
/// The same for given nodal loads (N, per node).
CaseResult solveLoads(const StructuralModel& m, const AnalysisOptions& o, const std::string& name,
                      std::vector<Vec3> loads);

/// The lowest positive lambda at which K + lambda K_G(N) is singular, for the member forces N
/// of a case (K_G: each member's (N / L)(I - e e^T) on its ends' translations, the string
/// stiffness, so a beam's own bending between hubs is left to each strut's Euler check);
/// INFINITY when no load factor buckles it. Lanczos finds the largest mu of -K_G x = mu K x,
/// lambda = 1 / mu, on CHOLMOD's factor of K (buckling.cpp).
double bucklingFactor(const StructuralModel& m, const AnalysisOptions& o,
                      const std::vector<double>& forces);

// ---- the verdict and sizing (verdict.cpp) ----------------------------------------------

/// Over every case: the worst member, the largest deflection against its limit, and the
/// hub whose own struts hold it least (against the median hub). The verdict fails on any.
struct AnalysisSummary {
    std::size_t worstCase = 0, worstMember = 0;
    double worstUtilization = 0;
    std::size_t deflectionCase = 0, deflectionNode = 0;
    double deflection = 0, deflectionLimit = 0, floorDiameter = 0;
    std::optional<HubStiffness> weakestHub; // the weakest free hub
    double buckling = INFINITY;             // the lowest case's linear buckling factor
    std::size_t bucklingCase = 0;
    std::optional<std::size_t> worstJoint; // index into JointCheck::results
    bool ok = true;
    /// "OK: worst utilization 0.41 (strut C at hubs 12-31, compression, buckling); largest
    /// deflection 3.1 mm, within 27.4 mm (the floor diameter / 200)", or "FAILS: " and each
    /// reason.
    std::string verdict;
};
/// A case's name, and where it comes from when it was made from another: "1.35*self+1.5*
/// snow=1kPa (EN 1990 (6.10), snow leading)".
std::string caseTitle(const CaseResult& c);
struct JointCheck;
/// joints: the joints' check too, failing the verdict on any over 1, and what it did not
/// check said in it.
AnalysisSummary summarize(const StructuralModel& model, const AnalysisOptions& options,
                          const std::vector<CaseResult>& cases,
                          const std::vector<HubStiffness>& hubs,
                          const JointCheck* joints = nullptr);

// ---- the joints (joints.cpp) -------------------------------------------------------------

/// A printed part's partial factor: its layer bond varies from print to print and printer to
/// printer, and no standard gives one, so a tested hub must hold twice the design force.
inline constexpr double kPrintedFactor = 2.0;
/// EN 1993-1-8 Table 2.1's gamma_M2 (bolts, bearing, net section), EN 1995-1-1 Table 2.3's
/// gamma_M for connections.
inline constexpr double kGammaM2 = 1.25, kGammaTimberJoint = 1.3;

/// One way a strut end can fail where its hub holds it, with its design resistance to the
/// strut's tension and to its compression (N; INFINITY: not loaded that way) and the inputs
/// it was worked from, in words. A timber mode's resistances are at kmod = 1: a case's own
/// kmod multiplies them.
struct JointMode {
    std::string mode; // "bolt shear", "bearing, flattened end", ...
    double tension = INFINITY, compression = INFINITY;
    bool timber = false;
    std::string inputs;
};

/// The joints as built, read from the cut list: per hub type and strut type that meet, the
/// modes of each strut end there; and what is not checked, and why.
struct JointPlan {
    std::string kind; // "printed sockets", "printed plates, flattened ends bolted", ...
    /// Keyed by hub type name, then strut type name.
    std::vector<std::pair<std::pair<std::string, std::string>, std::vector<JointMode>>> ends;
    std::vector<std::string> notChecked;
    bool printed = false; // the hubs are printed: proof loads per hub type
};
/// Throws Error(InvalidInput) for a --bolt-grade it does not know.
void checkBoltGrade(const std::string& grade);
/// Throws as checkBoltGrade.
JointPlan jointPlan(const CutList& cutList, const AnalysisOptions& options);
/// kmod, EN 1995-1-1 Table 3.1, for solid timber and plywood (EN 636-2 in service classes 1
/// and 2, EN 636-3 in 3).
double kmod(int serviceClass, LoadDuration d);

/// The worst of a mode at one hub type and strut type, over the strength cases.
struct JointResult {
    std::string hub, strut, mode;
    double force = 0;    // N, the design force it takes (tension or compression, as it governs)
    bool tension = true; // which
    double resistance = 0, utilization = 0;
    std::size_t caseIndex = 0;
    std::string inputs;
};
/// A printed hub type's test: the largest design tension and compression in its struts, and
/// the proof load one printed hub must hold (kPrintedFactor times the larger).
struct ProofLoad {
    std::string hub;
    double tension = 0, compression = 0, proof = 0;
};
struct JointCheck {
    std::string kind;
    std::vector<JointResult> results; // per hub type, strut type and mode: worst first
    std::vector<ProofLoad> proofs;    // printed hubs, in hub type order
    std::vector<std::string> notChecked;
};
JointCheck checkJoints(const JointPlan& plan, const StructuralModel& model,
                       const AnalysisOptions& options, const std::vector<CaseResult>& cases);

/// The analysis of a dome as built: one result per load case.
struct Analysis {
    StructuralModel model;
    AnalysisOptions options;
    std::vector<CaseResult> cases;
    std::vector<HubStiffness> hubs; // the frame's stiffness at its weakest hubs
    JointCheck joints;
};
/// Every case solved on the dome's frame, and its hubs' stiffness. With candidates (--section
/// auto), the lightest section whose verdict passes every case, options.sizing saying what
/// governs it and what failed the one before; Error(InvalidInput) when none passes. Throws
/// Mechanism.
Analysis analyze(const Dome& dome, const CutList& cutList, const AnalysisOptions& options,
                 const std::vector<LoadCase>& cases);

} // namespace geodome

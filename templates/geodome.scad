// geodome OpenSCAD library: printable hubs, struts, the frame and the panels of a geodesic
// dome. A generated project folder carries a copy of this file and needs nothing else.
//
//   hub(name)        printable connector: one socket per strut, along its exact direction, or
//                    (hub_style = "insert") a prong inside each tube strut
//   hub_plate(name)  flat bolted plate with a bolt hole at each strut's azimuth
//   strut(name)      a strut at its cut length, with an end mark near each end
//   frame()          the whole dome, hubs and struts, one closed solid
//   panel(name)      a panel with its thickness and bevelled edges
//   shell()          every panel in place
//
// The dome's numbers are in dome_data.scad, which each part file includes after this one,
// so its build options win over the defaults below, and `openscad -D name=value` wins over
// both. Lengths are in mm, angles in degrees. A hub's frame: z is its radius line, outward;
// a socket at azimuth a (counter-clockwise seen from outside) and elevation e (below the
// tangent plane) points along [cos e cos a, cos e sin a, -sin e].

/* [Struts and sockets] */
// Outer diameter of the struts
strut_diameter = 21.3; // [5:0.1:60]
// Added to the socket's radius so a strut slides in
clearance = 0.3; // [0:0.05:2]
// How far each strut goes into its socket: geodome sets the strut's diameter, rounded up
socket_depth = 21.5; // [5:0.5:100]
// Socket wall thickness: geodome sets whole perimeters, a loop from each face per perimeter
wall = 1.8; // [0.4:0.1:10]
// Bolt hole across each socket, diameter; 0 for none
bolt_hole = 0; // [0:0.5:12]

/* [Insert hubs] */
// socket: each strut end in a socket; insert: a prong inside each tube strut, with a stop
// collar (hub_style is geodome's --hub-style)
hub_style = "socket"; // [socket, insert]
// The tube struts' inner diameter: each prong touches it at four lines
strut_bore = 16.1; // [2:0.1:60]

/* [Core] */
core = "sphere"; // [sphere, cylinder]
// Facets around the core sphere; fewer renders faster (the sockets keep $fn)
core_fn = 24; // [8:4:96]
// Engrave the hub type on the core and each strut's letter on its socket (slower)
labels = false;
label_size = 6; // [3:0.5:15]
label_depth = 0.8; // [0.2:0.1:3]

/* [Printing] */
// Print without support: teardrop bores, each socket hulled straight down to the bed, a
// flat-bottomed core, and the hub written standing on z = 0 in its print orientation
// (hub_print_matrix). false: the round shapes, in the hub's own frame.
support_free = true;

/* [Bolted plate hubs] */
plate_thickness = 5; // [2:0.5:20]
plate_bolt = 6.5; // [2:0.5:16]
// Distance of the bolt holes from the hub centre
plate_bolt_circle = 45; // [10:1:200]

/* [Frame] */
// mesh: the fused frame geodome computed, one polyhedron (fast); csg: union of spheres and
// cylinders from the parameters below (fully parametric, slow)
frame_mode = "mesh"; // [mesh, csg]
frame_strut_diameter = 21.3; // [1:0.1:100]
frame_node_diameter = 50; // [1:0.5:200]

/* [Panels] */
panel_thickness = 3; // [0.5:0.5:30]

$fn = 32;

// The data a project's dome_data.scad replaces; empty here so the library parses alone.
strut_types = [];   // [name, chord: hub centre to hub centre]
hub_types = [];     // [name, count, base, [[azimuth, elevation, strut, end], ...], offset]
panel_types = [];   // [name, count, outline [[x, y], ...], bevels [...], struts [...]]
panel_places = [];  // [name, 4x4 matrix from the panel's plane to the dome]
frame_hubs = [];    // hub centres
frame_struts = [];  // [hub, hub]
frame_points = [];  // the fused frame mesh
frame_faces = [];

function geodome_find(list, name) =
    let(i = search([name], list, 1, 0)[0])
    assert(is_num(i), str("geodome: no part named ", name))
    list[i];
function hub_type(name) = geodome_find(hub_types, name);
function strut_type(name) = geodome_find(strut_types, name);
function panel_type(name) = geodome_find(panel_types, name);

function socket_dir(s) = [cos(s[1]) * cos(s[0]), cos(s[1]) * sin(s[0]), -sin(s[1])];
function hub_dirs(h) = [for (s = h[3]) socket_dir(s)];
function angle_between(a, b) = acos(max(-1, min(1, a * b)));
function smallest_angle(dirs) =
    min([for (i = [0:len(dirs) - 1]) for (j = [0:len(dirs) - 1]) if (j > i) angle_between(dirs[i], dirs[j])]);

socket_radius = strut_diameter / 2 + clearance;
socket_outer = socket_radius + wall;
// Where a hub's struts end: far enough out that its neighbouring sockets keep half a wall
// apart, at least. geodome writes each hub's own (h[4], rounded up to half a millimetre),
// where each socket's strut ends (at least that), and each strut type's one cut length; a -D
// that makes the sockets too big for the written offset stops here rather than print hubs
// whose sockets collide.
// An insert hub's struts are the tubes themselves, so their ends need only keep a clearance
// apart, as their collars, no wider than the tube, do.
function socket_offset_needed(h) = (hub_style == "insert" ? strut_diameter / 2 + clearance
                                                          : socket_radius + wall / 2)
    / sin(smallest_angle(hub_dirs(h)) / 2);
function hub_offset_of(h) =
    assert(socket_offset_needed(h) <= h[4] + 1e-6,
           str("geodome: hub ", h[0], "'s sockets need an offset of ", socket_offset_needed(h),
               " mm, more than the ", h[4], " mm its struts are cut for; run geodome again"))
    h[4];
function strut_cut_length(name) = strut_type(name)[2];
// Where a socket's strut ends: its type's end, which one cut length a type sets from the
// type's furthest-out hub, so this hub's socket may start past its own offset.
function socket_end(s) = len(s) > 3 ? s[3] : $hub_offset;
// The hub being made: hub() sets it, and the modules and functions below it read it.
$hub_offset = 0;

module along(d) rotate([0, acos(d[2] / norm(d)), atan2(d[1], d[0])]) children();

// The core: a ball as far out as the struts end, but never over core_most outer socket
// radii, so a hub whose struts meet at a shallow angle (a riser's brace and post, whose ends
// are far out) does not balloon: its sockets reach out from the smaller core as solid tubes
// to where their bores start.
core_most = 2.5; // [1.5:0.1:10]
function core_radius() = min($hub_offset, core_most * socket_outer);
// A socket's tube starts just inside the core, where its surface meets the sphere, so the
// tubes need not be unioned with each other near the centre (a third of the render time).
function socket_start() = core == "sphere" && core_radius() > socket_outer
    ? 0.9 * sqrt(pow(core_radius(), 2) - pow(socket_outer, 2)) : 0;

module hub_core() {
    if (core == "cylinder")
        cylinder(r = core_radius(), h = 2 * socket_outer, center = true);
    else
        sphere(r = core_radius(), $fn = core_fn);
}

// Printing without support. A surface may lean out at most 45 degrees from vertical; the
// shapes below keep 5 degrees in hand, so facets never cross the line.
print_roof = 40;  // a bore's roof, from vertical
core_cut = 35;    // the core's flat bottom, at this latitude below its equator
// Outside up (the hub frame) or turned over about x: whichever puts the sockets' ends lower,
// so that less has to be built up under them.
function hub_flip(h) = let(dirs = hub_dirs(h)) sum_z(dirs, 0) > 0;
function sum_z(dirs, i) = i >= len(dirs) ? 0 : dirs[i][2] + sum_z(dirs, i + 1);
function flipped(d, flip) = flip ? [d[0], -d[1], -d[2]] : d;
// The lowest point of a socket's tube along d, and of the core.
function tube_low(d, at) = min(socket_start() * d[2], (at + socket_depth) * d[2])
    - socket_outer * sqrt(max(0, 1 - d[2] * d[2]));
function core_low() = core == "cylinder" ? -socket_outer : -core_radius() * sin(core_cut);
function hub_bed(h) = let(f = hub_flip(h))
    min(concat([core_low()], [for (s = h[3]) tube_low(flipped(socket_dir(s), f), socket_end(s))]));
// From the hub frame (the cut list's) to the print frame: turned, then lifted onto z = 0.
function hub_print_matrix(h) = let(f = hub_flip(h), s = f ? -1 : 1)
    [[1, 0, 0, 0], [0, s, 0, 0], [0, 0, s, -hub_bed(h)], [0, 0, 0, 1]];

// Everything below flattened onto the plane z: hull() with it builds a part straight down.
module onto(z) multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, z], [0, 0, 0, 1]]) children();
// A circle with a roof: its upper side (toward local -x, where along() puts the up
// direction) rises in two straight lines print_roof from vertical.
module teardrop(r) hull() {
    circle(r = r);
    translate([-r / sin(print_roof), 0]) square(0.001, center = true);
}

module hub(name) {
    h = hub_type(name);
    $hub_offset = hub_offset_of(h);
    // geodome render reads this into print-list.csv: where each socket went
    echo(print_matrix = hub_style == "insert" ? insert_print_matrix(h)
                        : support_free ? hub_print_matrix(h)
                                       : [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
    if (hub_style == "insert") hub_insert_printed(h);
    else if (support_free) multmatrix(hub_print_matrix(h)) hub_support_free(h);
    else hub_round(h);
}

// Insert hubs: a prong inside each tube strut, along its exact axis, from where the strut
// ends to socket_depth inside it, and a stop collar the strut's end bears on, joined by an
// arm to the hub's centre. Below each axis every section is a diamond, its corners up, down
// and to the sides, so that no surface leans out more than 45 degrees from vertical (above
// it, a roof needs no support): the prong's four corners touch the bore (less the clearance)
// along four lines, and it is hollow, its walls one --wall across (whole perimeters, which
// the slicer lays with no infill between); the collar, one wall thick, reaches the tube's
// outer radius at its corners and is the tube's round above the axis, so it is nowhere wider
// than the tube; a gusset backs it, sloping in to the arm, a solid diamond the size of the
// prong's hollow. Printed turned so the prongs rise from the centre, on a post under it.
function insert_prong() = strut_bore / 2 - clearance;
// A prong too thin for a hollow a wall across stays solid.
function insert_hollow() = insert_prong() - wall > wall;
function insert_arm() = insert_hollow() ? insert_prong() - wall : insert_prong();
function insert_collar() = strut_diameter / 2;
// The gusset's length along the axis: half the collar's reach beyond the arm.
function insert_gusset() = (insert_collar() - insert_arm()) / 2;
function insert_flip(h) = sum_z(hub_dirs(h), 0) < 0;
// The lowest point of a diamond prism of half-diagonal r along d from a to b.
function diamond_low(d, a, b, r) = min(a * d[2], b * d[2]) - r * sqrt(max(0, 1 - d[2] * d[2]));
function insert_low(h) = let(f = insert_flip(h))
    min([for (s = h[3]) let(d = flipped(socket_dir(s), f), at = socket_end(s))
            min(diamond_low(d, 0, at + socket_depth, insert_prong()),
                diamond_low(d, at - wall, at, insert_collar()))]);
// The flat bottom: this far above the lowest point, so the bed holds the lowest collars'
// corners as small feet; a post under the centre stands on it too.
function insert_cut() = 1;
function insert_print_matrix(h) = let(f = insert_flip(h), s = f ? -1 : 1)
    [[1, 0, 0, 0], [0, s, 0, 0], [0, 0, s, -insert_low(h) - insert_cut()], [0, 0, 0, 1]];

module diamond(r) polygon([[r, 0], [0, r], [-r, 0], [0, -r]]);
// The collar's outline: the diamond below the axis, the round tube above it. along() puts the
// hub frame's up toward local -x, which the print frame turns down when it flips the hub.
module insert_collar_outline(flip) {
    r = insert_collar();
    diamond(r);
    intersection() {
        circle(r = r, $fn = 48);
        translate([flip ? 0 : -r, -r]) square([r, 2 * r]);
    }
}

module hub_insert(h) {
    f = insert_flip(h);
    for (s = h[3]) along(socket_dir(s)) {
        at = socket_end(s);
        back = at - wall - insert_gusset();
        linear_extrude(back + 0.01) diamond(insert_arm());
        hull() {
            translate([0, 0, back]) linear_extrude(0.01) diamond(insert_arm());
            translate([0, 0, at - wall]) linear_extrude(wall) insert_collar_outline(f);
        }
        translate([0, 0, at - 0.01]) linear_extrude(socket_depth + 0.01) difference() {
            diamond(insert_prong());
            if (insert_hollow()) diamond(insert_prong() - wall);
        }
    }
}

module hub_insert_printed(h) {
    m = insert_print_matrix(h);
    intersection() {
        union() {
            multmatrix(m) hub_insert(h);
            // the post: from the bed up into the arms, where they all meet
            cylinder(r = 0.8 * insert_arm(), h = m[2][3] + 1);
        }
        translate([-500, -500, 0]) cube(1000);
    }
}

// A hub that prints without support, built in its hub frame: turned over about x when the
// print matrix turns it, so that its shapes are made for the print frame's up.
module hub_support_free(h) {
    f = hub_flip(h);
    // The print frame's up, in the hub frame.
    up = [0, 0, f ? -1 : 1];
    bed = hub_bed(h);
    dirs = hub_dirs(h);
    // Below the bed, in the hub frame: onto the print bed, which is z = bed after the turn.
    module down() multmatrix(f ? [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, -bed], [0, 0, 0, 1]]
                               : [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, bed], [0, 0, 0, 1]]) children();
    module core_part() {
        if (core == "cylinder")
            cylinder(r = core_radius(), h = 2 * socket_outer, center = true);
        else
            intersection() {
                sphere(r = core_radius(), $fn = core_fn);
                // the core's half toward the bed ends at core_cut below its equator
                translate([0, 0, f ? -2 * core_radius() - 1 : -core_radius() * sin(core_cut)])
                    cylinder(r = core_radius() + 1, h = 2 * core_radius() + 1 + core_radius() * sin(core_cut));
            }
    }
    difference() {
        union() {
            hull() {
                core_part();
                // its shadow: the flat bottom's disk (flattening a CSG result would empty it)
                down() cylinder(r = core == "cylinder" ? core_radius() : core_radius() * cos(core_cut), h = 1);
            }
            // Each socket's tube has the bore's roof too, a wall higher, so the roof keeps
            // its wall; hulled with its shadow on the bed, its underside is walls straight down.
            // The shadow is cast by the tube shortened so that, for a tube that points down,
            // it reaches no further out than the bottom of the mouth: the whole tube's would
            // reach out in front of the mouth and wall the bore in.
            for (s = h[3]) let(d = socket_dir(s), at = socket_end(s)) hull() {
                along(d) tube_support_free(f, 0, at);
                down() along(d) tube_support_free(f, shadow_short(flipped(d, f)), at);
            }
        }
        for (s = h[3]) along(socket_dir(s)) {
            // along() puts the hub frame's +z at local -x; the print frame's up is +-z.
            translate([0, 0, socket_end(s)]) linear_extrude(socket_depth + 1)
                rotate(f ? 180 : 0) teardrop(socket_radius);
        }
        if (bolt_hole > 0)
            for (s = h[3]) along(socket_dir(s)) translate([0, 0, socket_end(s) + socket_depth / 2])
                rotate([90, 0, 0]) linear_extrude(2 * socket_outer + 2, center = true)
                    rotate(f ? 180 : 0) teardrop(bolt_hole / 2);
        if (labels) {
            top = core == "cylinder" ? socket_outer : core_radius();
            // on the core's top in print, readable from above
            rotate([f ? 180 : 0, 0, 0]) translate([0, 0, top - label_depth]) linear_extrude(label_depth + 1)
                text(h[0], size = label_size, halign = "center", valign = "center");
        }
    }
}

// A socket's tube, short of its mouth by `short`.
module tube_support_free(f, short, at) translate([0, 0, socket_start()])
    linear_extrude(max(1, at + socket_depth - socket_start() - short))
        rotate(f ? 180 : 0) teardrop(socket_outer);
// How much shorter a tube along d (print frame) casts its shadow: its mouth, from the roof's
// ridge to its bottom, leans out by this much over the bed when d points down.
function shadow_short(d) = d[2] >= 0 ? 0
    : 0.9 * (socket_outer / sin(print_roof) + socket_outer) * -d[2] / sqrt(1 - d[2] * d[2]);

module hub_round(h) {
    name = h[0];
    dirs = hub_dirs(h);
    difference() {
        union() {
            hub_core();
            for (s = h[3]) along(socket_dir(s)) translate([0, 0, socket_start()])
                cylinder(r = socket_outer, h = socket_end(s) + socket_depth - socket_start());
        }
        for (s = h[3]) along(socket_dir(s)) translate([0, 0, socket_end(s)])
            cylinder(r = socket_radius, h = socket_depth + 1);
        if (bolt_hole > 0)
            for (s = h[3]) along(socket_dir(s)) translate([0, 0, socket_end(s) + socket_depth / 2])
                rotate([90, 0, 0]) cylinder(d = bolt_hole, h = 2 * socket_outer + 2, center = true);
        if (labels) {
            top = core == "cylinder" ? socket_outer : core_radius();
            translate([0, 0, top - label_depth]) linear_extrude(label_depth + 1)
                text(name, size = label_size, halign = "center", valign = "center");
            for (i = [0:len(dirs) - 1]) along(dirs[i])
                translate([-socket_outer + label_depth, 0, socket_end(h[3][i]) + socket_depth / 2]) rotate([0, -90, 0])
                    linear_extrude(label_depth + 1)
                        text(h[3][i][2], size = min(label_size, socket_outer), halign = "center", valign = "center");
        }
    }
}

module hub_plate(name) {
    h = hub_type(name);
    difference() {
        hull() {
            cylinder(r = 2 * plate_bolt, h = plate_thickness);
            for (s = h[3]) rotate(s[0]) translate([plate_bolt_circle, 0, 0]) cylinder(r = 1.5 * plate_bolt, h = plate_thickness);
        }
        for (s = h[3]) rotate(s[0]) translate([plate_bolt_circle, 0, -1]) cylinder(d = plate_bolt, h = plate_thickness + 2);
    }
}

module strut(name) {
    length = strut_cut_length(name);
    assert(length > 0, str("geodome: strut ", name, " is shorter than its two sockets"));
    difference() {
        cylinder(d = strut_diameter, h = length);
        for (z = [min(5, length / 4), length - min(5, length / 4)]) translate([0, 0, z])
            difference() {
                cylinder(d = strut_diameter + 1, h = 1, center = true);
                cylinder(d = strut_diameter - 1, h = 2, center = true);
            }
    }
}

module strut_between(a, b, d) {
    v = b - a;
    translate(a) along(v) cylinder(d = d, h = norm(v));
}

module frame() {
    if (frame_mode == "csg")
        union() {
            for (p = frame_hubs) translate(p) sphere(d = frame_node_diameter);
            for (e = frame_struts) strut_between(frame_hubs[e[0]], frame_hubs[e[1]], frame_strut_diameter);
        }
    else
        polyhedron(points = frame_points, faces = frame_faces);
}

// Edge i of outline o, moved inward (to the left of a counter-clockwise outline) by d.
function offset_line(o, i, d) =
    let(n = len(o), a = o[i], b = o[(i + 1) % n], t = (b - a) / norm(b - a)) [a + d * [-t[1], t[0]], t];
function meet(l1, l2) =
    let(den = l1[1][0] * l2[1][1] - l1[1][1] * l2[1][0], w = l2[0] - l1[0],
        s = (w[0] * l2[1][1] - w[1] * l2[1][0]) / den) l1[0] + s * l1[1];
// The inside face: each edge cut at its bevel, so it sits thickness * tan(bevel) inward.
function inner_outline(o, bevels, t) =
    let(n = len(o)) [for (i = [0:n - 1]) let(j = (i + n - 1) % n)
        meet(offset_line(o, j, t * tan(bevels[j])), offset_line(o, i, t * tan(bevels[i])))];

module panel(name) {
    p = panel_type(name);
    o = p[2];
    n = len(o);
    inner = inner_outline(o, p[3], panel_thickness);
    polyhedron(
        points = concat([for (q = o) [q[0], q[1], 0]], [for (q = inner) [q[0], q[1], -panel_thickness]]),
        faces = concat([[for (i = [n - 1:-1:0]) i]], [[for (i = [0:n - 1]) n + i]],
                       [for (i = [0:n - 1]) [i, (i + 1) % n, n + (i + 1) % n, n + i]]));
}

module shell() {
    for (p = panel_places) multmatrix(p[1]) panel(p[0]);
}

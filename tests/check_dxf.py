#!/usr/bin/python3
"""Every DXF of a build folder, read by Debian's ezdxf against the SVG beside it.

  /usr/bin/python3 tests/check_dxf.py FOLDER...

For each NAME.dxf: ezdxf.readfile (strict), then audit() with no errors and no fixes;
AutoCAD 2000 (AC1015), $INSUNITS 4 (mm); layers CUT ACI 1, SCORE ACI 5, LABEL ACI 7; every
path of NAME.svg (outside <defs>) is one LWPOLYLINE with the same points (y turned up, to
1e-6 mm), closed where the path is, on CUT inside the SVG's cut group, SCORE inside score;
every <circle> (a hub plate's hole) is a CIRCLE on its layer with the same centre and
radius; every <text> is a TEXT on LABEL with the same string. Exits 1 naming the first difference.
"""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

import ezdxf

SVG = "{http://www.w3.org/2000/svg}"


def fail(msg):
    print("check_dxf: " + msg)
    sys.exit(1)


def svg_shapes(path):
    root = ET.parse(path).getroot()
    box = [float(v) for v in root.get("viewBox").split()]
    height = box[3]
    paths, texts, circles = [], [], []

    def walk(node, layer):
        for child in node:
            tag = child.tag.replace(SVG, "")
            if tag in ("defs", "title", "desc"):
                continue
            if tag == "g":
                gid = child.get("id", "")
                walk(child, "CUT" if gid == "cut" else "SCORE" if gid == "score" else layer)
            elif tag == "path":
                for sub in re.findall(r"M[^M]*", child.get("d")):
                    pts = [(float(x), height - float(y))
                           for x, y in re.findall(r"(-?[0-9.]+),(-?[0-9.]+)", sub)]
                    if len(pts) >= 2:
                        paths.append((layer, sub.strip().endswith("Z"), pts))
            elif tag == "circle":
                circles.append((layer, float(child.get("cx")), height - float(child.get("cy")),
                                float(child.get("r"))))
            elif tag == "text":
                texts.append("".join(child.itertext()))
    walk(root, "LABEL")
    return paths, texts, circles


def check(dxf_path):
    svg_path = dxf_path[:-4] + ".svg"
    if not os.path.exists(svg_path):
        fail(dxf_path + " has no SVG beside it")
    try:
        doc = ezdxf.readfile(dxf_path)
    except Exception as e:  # a strict read that fails
        fail("ezdxf cannot read %s: %s" % (dxf_path, e))
    auditor = doc.audit()
    if auditor.errors or auditor.fixes:
        fail("%s: audit finds %d errors and %d fixes: %s" % (
            dxf_path, len(auditor.errors), len(auditor.fixes),
            "; ".join(x.message for x in (auditor.errors + auditor.fixes)[:3])))
    if doc.dxfversion != "AC1015":
        fail("%s is %s, not AC1015" % (dxf_path, doc.dxfversion))
    if doc.header.get("$INSUNITS") != 4:
        fail("%s: $INSUNITS is %s, not 4 (mm)" % (dxf_path, doc.header.get("$INSUNITS")))
    for name, colour in (("CUT", 1), ("SCORE", 5), ("LABEL", 7)):
        if not doc.layers.has_entry(name) or doc.layers.get(name).color != colour:
            fail("%s: layer %s is not ACI %d" % (dxf_path, name, colour))
    msp = doc.modelspace()
    polylines = [(e.dxf.layer, e.closed, [(p[0], p[1]) for p in e.get_points("xy")])
                 for e in msp.query("LWPOLYLINE")]
    texts = [e.dxf.text for e in msp.query("TEXT")]
    paths, svg_texts, svg_circles = svg_shapes(svg_path)
    dxf_circles = [(e.dxf.layer, e.dxf.center[0], e.dxf.center[1], e.dxf.radius)
                   for e in msp.query("CIRCLE")]
    if len(dxf_circles) < len(svg_circles):
        fail("%s: %d CIRCLEs for the SVG's %d circles" % (
            dxf_path, len(dxf_circles), len(svg_circles)))
    for want in svg_circles:
        if not any(got[0] == want[0] and all(abs(a - b) < 1e-6 for a, b in zip(got[1:], want[1:]))
                   for got in dxf_circles):
            fail("%s: no CIRCLE on %s at (%.3f, %.3f) r %.3f, as the SVG has" % ((dxf_path,) +
                                                                                 want))
    # Our paths in order; the DXF may add rectangles (legend swatches), after or among them.
    it = iter(polylines)
    for layer, closed, pts in paths:
        for got in it:
            if len(got[2]) == len(pts) and all(abs(a[0] - b[0]) < 1e-6 and abs(a[1] - b[1]) < 1e-6
                                               for a, b in zip(got[2], pts)):
                if got[0] != layer or got[1] != closed:
                    fail("%s: a polyline on %s (closed %s), its SVG path on %s (closed %s)" % (
                        dxf_path, got[0], got[1], layer, closed))
                break
        else:
            fail("%s: no LWPOLYLINE has the points of the SVG path at %s" % (dxf_path, pts[:2]))
    plain = [re.sub(r"\\U\+([0-9A-F]{4})", lambda m: chr(int(m.group(1), 16)), t) for t in texts]
    if [t for t in svg_texts if t] != plain:
        fail("%s: its TEXT differs from the SVG's text: %s against %s" % (
            dxf_path, plain[:3], svg_texts[:3]))
    return len(polylines), len(texts)


folders = sys.argv[1:]
total = 0
for folder in folders:
    files = sorted(glob.glob(os.path.join(folder, "*.dxf")))
    svgs = sorted(glob.glob(os.path.join(folder, "*.svg")))
    if len(files) != len(svgs):
        fail("%s has %d SVG drawings and %d DXF" % (folder, len(svgs), len(files)))
    for f in files:
        check(f)
        total += 1
print("check_dxf: %d DXF files read and matched" % total)

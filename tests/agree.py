#!/usr/bin/env python3
"""Every file of a build folder describes the same dome (issue 22).

For each example dome and a walk-in greenhouse: `build` into a folder, `cutlist` and
`info --csv` with the same dome and part options, then every number that stands in more than
one place is compared: the cut list against the cutlist command's (byte for byte), the CSVs,
parts.csv, dome_data.scad, the report page's data, dome.glb's names, the schematic's labels,
info's own summary and, where there is one, analysis.json.

    agree.py GEODOME SCRATCH
"""
import json
import re
import shutil
import struct
import subprocess
import sys
from pathlib import Path

GEODOME, SCRATCH = sys.argv[1], Path(sys.argv[2])

# (name, dome and part options, build-only options, analysis options for build and info)
DOMES = [
    ("hub-dome-3v", "gd 3 0 --cut 5/8 --radius 2m --strut-diameter 21.3mm", "", ""),
    ("lamp-gp21", "gp 2 1 --radius 150mm --hub-style none --panel-thickness 3mm --kerf 0.15mm",
     "--tabs", ""),
    ("paper-gd52", "gd 5 2 --radius 120mm --hub-style none", "--sheet 8.5x11in --tabs", ""),
    ("plate-conduit", "gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate --bolt-hole 6mm "
     "--stock 3m --saw-kerf 3mm", "", ""),
    ("shelter", "gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --door 2m --strut-diameter 29.54mm", "",
     "--section emt-1 --material steel --load self+snow=1kPa --combine 1.35*self+1.5*snow=1kPa"),
    ("greenhouse", "gd 4 0 --cut 5/8 --radius 3m --riser 0.8m --door 2m", "", ""),
    ("timber-plates", "gd 3 0 --cut 5/8 --radius 4m --hub-style flat-plate "
     "--strut-section rect:38x89", "--plate-sheet 2440x1220mm", ""),
    ("merged-5v", "gd 5 0 --cut 5/8 --radius 3m --merge-within 5mm", "", ""),
]

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def run(args):
    r = subprocess.run([GEODOME] + args.split(), capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"geodome {args}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def close(a, b, rel=1e-6):
    return abs(a - b) <= rel * max(1.0, abs(a), abs(b))


def csv_rows(path):
    lines = path.read_text().splitlines()
    head = lines[0].split(",")
    return [dict(zip(head, line.split(","))) for line in lines[1:]]


for name, dome, extra, loads in DOMES:
    where = SCRATCH / name
    shutil.rmtree(where, ignore_errors=True)
    build, csvs = where / "build", where / "csv"
    run(f"build {dome} {extra} {loads} -o {build}")
    info = run(f"info {dome} {loads} --csv {csvs}")
    cut_cmd = run(f"cutlist {dome}")
    cutlist_text = (build / "cutlist.json").read_text()
    j = json.loads(cutlist_text)
    tag = lambda what: f"{name}: {what}"

    # The cut list: build's and the cutlist command's are one.
    check(cutlist_text == cut_cmd, tag("cutlist.json differs from `geodome cutlist`"))
    struts = {s["type"]: s for s in j["struts"]}
    hubs = {h["type"]: h for h in j["hubs"]}
    panels = {p["type"]: p for p in j["panels"]}

    # struts.csv: type, count, length and cut length of each strut.
    seen = set()
    for row in csv_rows(csvs / "struts.csv"):
        s = struts.get(row["type"])
        check(s is not None, tag(f"struts.csv has {row['type']}, the cut list has not"))
        if s is None:
            continue
        seen.add(row["type"])
        check(int(row["count"]) == s["count"], tag(f"strut {row['type']} count"))
        check(close(float(row["length"]), s["length"]), tag(f"strut {row['type']} length"))
        if s.get("plateEnd"):
            check(close(float(row["hole_from_end"]), s["plateEnd"]["holeFromEnd"]) and
                  close(float(row["flat_length"]), s["plateEnd"]["flatLength"]),
                  tag(f"strut {row['type']}: where to drill and flatten"))
            saw = s.get("saw")
            check((row["long_point"] == "") == (saw is None) and
                  (saw is None or (close(float(row["long_point"]), saw["longPoint"]) and
                                   close(float(row["short_point"]), saw["shortPoint"]) and
                                   abs(float(row["mitre_a"]) - saw["mitre"][0]) < 1e-4)),
                  tag(f"strut {row['type']}: the saw's settings"))
            check(close(float(row["hole_diameter"]), s["plateEnd"]["boltHole"]),
                  tag(f"strut {row['type']}: the drill's size"))
            check(close(float(row["hole_to_hole"]), s["plateEnd"]["holeToHole"]) and
                  close(s["plateEnd"]["holeToHole"],
                        s["cutLength"] - 2 * s["plateEnd"]["holeFromEnd"]),
                  tag(f"strut {row['type']}: hole to hole"))
        else:
            check((row["insertion_mark"] == "") == (s.get("insertionMark") is None) and
                  (s.get("insertionMark") is None or close(float(row["insertion_mark"]), s["insertionMark"])),
                  tag(f"strut {row['type']}: the insertion mark"))
            check(row["hole_from_end"] == "" and row["flat_length"] == "",
                  tag(f"strut {row['type']}: a hole to drill for a socket hub"))
        want = " ".join(f"{m['count']}x{m['length']:.6f}" for m in s["merged"])
        check(row["merged"] == want, tag(f"strut {row['type']}: struts.csv merges {row['merged']!r}, "
                                         f"cutlist.json {want!r}"))
        check(close(float(row["cut_length"]), s["cutLength"]),
              tag(f"strut {row['type']} cut length: {row['cut_length']} in struts.csv, "
                  f"{s['cutLength']} in cutlist.json"))
        check(close(float(row["hub_offset_a"]), s["hubOffsets"][0]) and
              close(float(row["hub_offset_b"]), s["hubOffsets"][1]),
              tag(f"strut {row['type']}: the hub offsets at its ends"))
    check(seen == set(struts), tag("struts.csv and cutlist.json list other strut types"))

    # hubs.csv: a row per socket; type, valence, count, base, ground, door.
    by_hub = {}
    for row in csv_rows(csvs / "hubs.csv"):
        by_hub.setdefault(row["type"], []).append(row)
    check(set(by_hub) == set(hubs), tag("hubs.csv and cutlist.json list other hub types"))
    for t, rows in by_hub.items():
        h = hubs.get(t, {})
        check(len(rows) == h.get("valence"), tag(f"hub {t}: sockets"))
        check(int(rows[0]["count"]) == h.get("count"), tag(f"hub {t}: count"))
        for key in ("base", "ground", "door"):
            check((rows[0][key] == "yes") == bool(h.get(key)), tag(f"hub {t}: {key}"))
        check(close(float(rows[0]["hub_offset"]), h.get("hubOffset", -1)), tag(f"hub {t}: offset"))
        check(all(r["mirror_of"] == (h.get("mirrorOf") or "") for r in rows), tag(f"hub {t}: its mirror"))
        if h.get("mirrorOf"):
            check(f"mirror of {h['mirrorOf']}" in info, tag(f"info: hub {t} is not called a mirror"))
        check([r["strut"] for r in rows] == [x["strut"] for x in h.get("struts", [])],
              tag(f"hub {t}: its struts"))
        check(all(close(float(r["strut_end"]), x["end"])
                  for r, x in zip(rows, h.get("struts", []))), tag(f"hub {t}: where its struts end"))
        # One cut length a type: a socket starts where its type ends, at or past the hub's
        # own offset, and the hub grows by the most it reaches past.
        ends = [x["end"] for x in h.get("struts", [])]
        check(min(ends) >= h["hubOffset"] - 1e-12 and close(max(ends) - h["hubOffset"], h["growth"]),
              tag(f"hub {t}: its growth"))
        if j.get("plates") is None:
            def at_type_end(x):
                # Its own chord's ends, or a merged chord's (moved out to the type's cut).
                s = struts[x["strut"]]
                for a, b in [s["hubOffsets"]] + [m["hubOffsets"] for m in s["merged"]]:
                    if any(close(x["end"], e) for e in (a, b, (a + b) / 2)):
                        return True
                return False
            check(all(at_type_end(x) for x in h["struts"]),
                  tag(f"hub {t}: a socket that does not start where its strut type ends"))

    # panels.csv: a row per edge; type, sides, count.
    by_panel = {}
    for row in csv_rows(csvs / "panels.csv"):
        by_panel.setdefault(row["type"], []).append(row)
    check(set(by_panel) == set(panels), tag("panels.csv and cutlist.json list other panel types"))
    for t, rows in by_panel.items():
        p = panels.get(t, {})
        check(len(rows) == p.get("sides") and int(rows[0]["count"]) == p.get("count"),
              tag(f"panel {t}: sides or count"))

    # info's bench table (mm on a metric dome): each plate strut's hole from its end, the
    # hole-to-hole length and the flat, as cutlist.json has them.
    if j["units"] in ("m", "mm", "cm") and re.search(r"STRUT ENDS on (plate hubs|flat plates)", info):
        bench = info.split("STRUT ENDS on", 1)[1].split("\n\n", 1)[0]
        rows_seen = 0
        for typ, hole, apart, flat in re.findall(
                r"^(\w+)\s+([0-9.]+) mm\s+([0-9.]+) mm\s+([0-9.]+) mm", bench, re.M):
            e = struts[typ]["plateEnd"]
            to_mm = {"mm": 1, "cm": 10, "m": 1000}[j["units"]]
            check(all(abs(float(x) - y * to_mm) <= 0.051 for x, y in
                      ((hole, e["holeFromEnd"]), (apart, e["holeToHole"]), (flat, e["flatLength"]))),
                  tag(f"info's bench row for {typ}"))
            rows_seen += 1
        check(rows_seen == len(struts), tag("info's bench table lists other strut types"))

    # The bolt at each strut end (plate hubs, round flat plates): cutlist.json's size and
    # length in struts.csv, info's bench line, the bill and the report alike.
    bolt = j["bolt"]
    if bolt is not None and bolt["size"] is not None:
        said = f"bolt {bolt['size']}" + (f" x {bolt['length']}" if bolt["length"] else "")
        check(all(r["bolt"] == said for r in csv_rows(csvs / "struts.csv")),
              tag("struts.csv's bolt column differs from cutlist.json's bolt"))
        check(f"at each end, {said}:" in info, tag("info's bench line names another bolt"))
        bom_items = [r["item"] for r in csv_rows(build / "bom.csv")]
        check(said in bom_items, tag(f"bom.csv has no line for {said}"))
        check(f"; {said}</td>" in (build / "index.html").read_text(),
              tag(f"the report's strut table does not name {said}"))
    else:
        check(all(r["bolt"] in ("", "bolt") for r in csv_rows(csvs / "struts.csv")),
              tag("struts.csv names a bolt the cut list has not"))

    # footing.csv: the same file from info and from build.
    if (build / "footing.csv").exists():
        check((build / "footing.csv").read_text() == (csvs / "footing.csv").read_text(),
              tag("footing.csv differs between info and build"))

    # info's summary line: "N struts, M hubs, K panels".
    m = re.search(r"(\d+) struts, (\d+) hubs, (\d+) panels", info)
    if "noFrame" in j:
        # Panels alone: info says so, and why, and the cut list has no strut or hub.
        check(f"{j['counts']['panels']} panels; {j['noFrame']}" in info,
              tag("info does not say the dome has no struts or hubs"))
        check(not struts and not hubs and j["counts"]["struts"] == 0 and j["counts"]["hubs"] == 0,
              tag("a cut list without a frame lists struts or hubs"))
        check(not (build / "frame.scad").exists() and not list(build.glob("hub_*.scad")),
              tag("a build without a frame writes frame or hub parts"))
    check(m is not None or "noFrame" in j, tag("info prints no count line"))
    if m:
        check([int(g) for g in m.groups()] ==
              [j["counts"]["struts"], j["counts"]["hubs"], j["counts"]["panels"]],
              tag(f"info's counts {m.groups()} against the cut list's {j['counts']}"))

    # parts.csv: a part per hub and panel type, with its count (struts are cut, not printed).
    parts = {(r["kind"], r["name"]): int(r["count"]) for r in csv_rows(build / "parts.csv")}
    check(sum(1 for k in parts if k[0] == "strut") == 0, tag("parts.csv lists a strut to print"))
    for kind, types in (("hub", hubs), ("panel", panels)):
        for t, x in types.items():
            if kind == "panel" and x.get("door"):
                continue
            if kind == "hub" and j.get("plates") is not None:
                continue  # flat plates are cut from sheet (plates-N.svg), not printed
            check(parts.get((kind, t)) == x["count"], tag(f"parts.csv: {kind} {t}"))

    # dome_data.scad: each strut type's chord and cut length in mm, each hub type's count
    # and offset (the arrays are JSON).
    scad = (build / "dome_data.scad").read_text()
    mm = {"mm": 1, "cm": 10, "m": 1000, "in": 25.4, "ft": 304.8}[j["units"]]
    scad_struts = json.loads(scad.split("strut_types = ")[1].split(";")[0])
    check({s[0] for s in scad_struts} == set(struts), tag("dome_data.scad's strut types"))
    for t, chord, cut in scad_struts:
        check(close(chord, struts[t]["length"] * mm), tag(f"dome_data.scad: chord of {t}"))
        check(close(cut, struts[t]["cutLength"] * mm), tag(f"dome_data.scad: cut length of {t}"))
    for h in json.loads(scad.split("hub_types = ")[1].split(";")[0]):
        check(h[1] == hubs[h[0]]["count"], tag(f"dome_data.scad: count of {h[0]}"))
        check(close(h[4], hubs[h[0]]["hubOffset"] * mm), tag(f"dome_data.scad: offset of {h[0]}"))
        check(all(close(s[3], x["end"] * mm) for s, x in zip(h[3], hubs[h[0]]["struts"])),
              tag(f"dome_data.scad: where {h[0]}'s sockets start"))

    # The report page's data: every type with its count, length and cut length.
    page = (build / "index.html").read_text()
    # Its anchor plan: footing.csv's anchors, hubs and heights, row for row.
    anchors = re.search(r'<table id="anchors">(.*?)</table>', page, re.S)
    if (build / "footing.csv").exists() and anchors:
        cells = re.findall(r"<tr><td>(\d+)</td><td>(H\d+)</td><td>[^<]*</td><td>[^<]*</td>"
                           r"<td>([^<]*)</td>", anchors.group(1))
        footing_rows = csv_rows(build / "footing.csv")
        check(len(cells) == len(footing_rows), tag("the report's anchor plan and footing.csv"))
        for (number, hub, height), row in zip(cells, footing_rows):
            check(number == row["number"] and hub == row["hub_type"], tag(f"anchor {number}"))
            if j["units"] in ("m", "mm", "cm"):
                check(abs(float(height) - float(row["height"])) < 1e-3,
                      tag(f"anchor {number}'s height: {height} in the report, {row['height']}"))
    door = re.search(r"door clear opening: (.*)", info)
    check((door is None) == (j["door"] is None), tag("info's door clear opening"))
    if door:
        check(door.group(1) in page, tag("the report's door clear opening is not info's"))
    island = json.loads(re.search(r'<script type="application/json" id="geodome-data"[^>]*>'
                                  r'(.*?)</script>', page, re.S).group(1))
    for s in island["strutTypes"]:
        c = struts[s["name"]]
        check(s["count"] == c["count"] and close(s["length"], c["length"]) and
              close(s["cutLength"], c["cutLength"]), tag(f"report: strut {s['name']}"))
    check({h["name"]: h["count"] for h in island["hubTypes"]} ==
          {t: h["count"] for t, h in hubs.items()}, tag("report: hub types"))
    for h in island["hubTypes"]:
        check(close(h["hubOffset"], hubs[h["name"]]["hubOffset"]), tag(f"report: offset of {h['name']}"))
        check(close(h["growth"], hubs[h["name"]]["growth"]), tag(f"report: growth of {h['name']}"))
        check(h["mirrorOf"] == hubs[h["name"]]["mirrorOf"], tag(f"report: mirror of {h['name']}"))
    check({p["name"]: p["count"] for p in island["panelTypes"]} ==
          {t: p["count"] for t, p in panels.items()}, tag("report: panel types"))
    check(island["totals"] == {k: j["counts"][k] for k in ("struts", "hubs", "panels")},
          tag("report: totals"))

    # dome.glb: one node per strut, named by its type.
    glb = (build / "dome.glb").read_bytes()
    gltf = json.loads(glb[20:20 + struct.unpack("<I", glb[12:16])[0]])
    nodes = {}
    for n in gltf["nodes"]:
        if n.get("name", "").startswith("strut "):
            t = n["name"][6:]
            nodes[t] = nodes.get(t, 0) + 1
    check(nodes == {t: s["count"] for t, s in struts.items()},
          tag(f"dome.glb's strut nodes {nodes}"))

    # schematic.svg: its labels name only the cut list's types.
    svg = (build / "schematic.svg").read_text()
    for label in set(re.findall(r">([A-Z]{1,2}|H[0-9]+)<", svg)):
        check(label in struts or label in hubs, tag(f"schematic.svg labels {label}"))

    # analysis.json: one member per strut, of its type; one node per hub, of its type.
    if (build / "analysis.json").exists():
        a = json.loads((build / "analysis.json").read_text())
        check(len(a["members"]) == j["counts"]["struts"], tag("analysis.json: members"))
        check(len(a["nodes"]) == j["counts"]["hubs"], tag("analysis.json: nodes"))
        member_types = {}
        for t in a["strutTypes"]:
            member_types[t] = member_types.get(t, 0) + 1
        check(member_types == {t: s["count"] for t, s in struts.items()},
              tag("analysis.json: the members' strut types"))
        node_types = {}
        for t in a["hubTypes"]:
            node_types[t] = node_types.get(t, 0) + 1
        check(node_types == {t: h["count"] for t, h in hubs.items()},
              tag("analysis.json: the nodes' hub types"))
        # What the analysis found is on the report, by the same hub numbers as footing.csv
        # and the schematic.
        worst = a["maxDisplacement"]
        check(f"Largest deflection {worst['value'] * 1000:.3f} mm at hub {worst['node']}" in page,
              tag("the report's largest deflection"))
        check(f">{worst['node']}<" in svg, tag("the schematic does not number the hub"))
        first = re.search(r'<table id="worst">.*?<tbody>\s*<tr><td>([^<]*)</td><td>(\d+)-(\d+)<',
                          page, re.S)
        check(first is not None and [int(first.group(2)), int(first.group(3))] ==
              a["worst"]["hubs"] and first.group(1) == a["worst"]["type"],
              tag("the report's most used strut is not analysis.json's"))
        table = re.search(r'<table id="reactions">(.*?)</table>', page, re.S).group(1)
        rows = re.findall(r"<tr><td>(\d+)</td><td>(\d+)</td><td>[^<]*</td><td>([0-9.]+)</td>"
                          r"<td>([0-9.]+)</td><td>([0-9.]+)</td></tr>", table)
        footing = {int(r["number"]): int(r["hub"]) for r in csv_rows(build / "footing.csv")}
        check(len(rows) == len(a["supports"]) == len(footing), tag("the report's anchors"))
        for number, hub, down, up, side in rows:
            check(footing[int(number)] == int(hub), tag(f"anchor {number}'s hub"))
            k = a["supports"].index(int(hub))
            fz = [c["reactions"][k][2] for c in a["cases"]]
            fxy = [(c["reactions"][k][0] ** 2 + c["reactions"][k][1] ** 2) ** 0.5
                   for c in a["cases"]]
            check(abs(float(down) - max(0, max(fz))) < 0.06 and
                  abs(float(up) - max(0, -min(fz))) < 0.06 and
                  abs(float(side) - max(fxy)) < 0.06, tag(f"anchor {number}'s reactions"))
        # footing.csv: each case's up, down and shear per anchor, and the most over all;
        # per case, what the anchors bear less what they hold up is the load (equilibrium).
        feet = csv_rows(build / "footing.csv")
        # An up column is empty where a case without suction found no pull: not checked,
        # never a zero; the uplift column says whether any case checked it.
        def upN(r, key):
            return float(r[key]) if r[key] != "" else 0.0
        for r in feet:
            check(r["uplift"].startswith("checked") or r["uplift"].startswith("not checked"),
                  tag(f"footing.csv: anchor {r['number']} does not say whether uplift was checked"))
            check(r["most_up_N"] != "" or r["uplift"].startswith("not checked"),
                  tag(f"footing.csv: anchor {r['number']}: an empty uplift said to be checked"))
        for i, c in enumerate(a["cases"], 1):
            net = 0.0
            for r in feet:
                k = a["supports"].index(int(r["hub"]))
                fx, fy, fz = c["reactions"][k]
                check((r[f"up_N_{i}"] != "" or max(0, -fz) < 0.05) and
                      abs(upN(r, f"up_N_{i}") - max(0, -fz)) < 0.06 and
                      abs(float(r[f"down_N_{i}"]) - max(0, fz)) < 0.06 and
                      abs(float(r[f"shear_N_{i}"]) - (fx * fx + fy * fy) ** 0.5) < 0.06,
                      tag(f"footing.csv: anchor {r['number']} in case {i}"))
                net += float(r[f"down_N_{i}"]) - upN(r, f"up_N_{i}")
            check(abs(net + c["loadSum"][2]) < 0.06 * len(feet),
                  tag(f"footing.csv: case {i}'s anchors carry {net} N of {-c['loadSum'][2]}"))
        for r in feet:
            for what in ("up", "down", "shear"):
                check(abs(upN(r, f"most_{what}_N") -
                          max(upN(r, f"{what}_N_{i}") for i in range(1, len(a["cases"]) + 1)))
                      < 1e-9, tag(f"footing.csv: anchor {r['number']}'s most {what}"))
        demand = re.search(r"anchors: each anchor must hold ([0-9.]+) kN up .*? and ([0-9.]+) kN "
                           r"sideways", info)
        check(demand is not None and
              abs(float(demand.group(1)) - max(upN(r, "most_up_N") for r in feet) / 1000) < 0.006
              and abs(float(demand.group(2)) -
                      max(float(r["most_shear_N"]) for r in feet) / 1000) < 0.006,
              tag("info's anchor line is not footing.csv's worst"))
        check(demand is not None and demand.group(0) in page, tag("the report's anchor line"))

    print(f"{name}: {len(struts)} strut, {len(hubs)} hub, {len(panels)} panel types agree"
          if not failures else f"{name}: checked")

for f in failures:
    print("DISAGREE:", f)
sys.exit(1 if failures else 0)

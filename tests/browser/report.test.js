// The report page in a real browser: Debian's chromium, headless, through puppeteer-core,
// with WebGL on SwiftShader; and dome.glb through the Khronos glTF validator.
//   node report.test.js FOLDER...      each a geodome build folder
// Each folder is first copied elsewhere, so the page must work moved. Exits 1 on a failure.
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const puppeteer = require("puppeteer-core");
const validator = require("gltf-validator");

let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures++;
    console.log("FAIL: " + what);
  }
}

async function checkGlb(dir, cut) {
  const bytes = fs.readFileSync(path.join(dir, "dome.glb"));
  const report = await validator.validateBytes(new Uint8Array(bytes));
  check(report.issues.numErrors === 0,
        "dome.glb has " + report.issues.numErrors + " validator errors: " +
        JSON.stringify(report.issues.messages.slice(0, 3)));
  // The JSON chunk: nodes per mesh name against the cut list's counts.
  const length = bytes.readUInt32LE(12);
  const gltf = JSON.parse(bytes.subarray(20, 20 + length).toString("utf8"));
  const instances = {};
  gltf.nodes.forEach(function (n) {
    const name = gltf.meshes[n.mesh].name;
    instances[name] = (instances[name] || 0) + 1;
  });
  [["strut", cut.struts], ["hub", cut.hubs], ["panel", cut.panels]].forEach(function (kind) {
    kind[1].forEach(function (t) {
      check(instances[kind[0] + " " + t.type] === t.count,
            "dome.glb has " + instances[kind[0] + " " + t.type] + " instances of " + kind[0] + " " +
            t.type + ", the cut list " + t.count);
    });
  });
  return report.issues.numWarnings;
}

async function checkPage(browser, dir, cut) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1200, height: 900 });
  const errors = [], failed = [];
  page.on("console", function (m) { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", function (e) { errors.push(String(e)); });
  page.on("requestfailed", function (r) { failed.push(r.url()); });
  const started = Date.now();
  await page.goto("file://" + path.join(dir, "index.html"), { waitUntil: "load" });
  await page.waitForFunction("window.geodomeReady === true", { timeout: 20000 });
  const loadMs = Date.now() - started;
  check(errors.length === 0, "console errors: " + errors.join(" | "));
  check(failed.length === 0, "failed requests: " + failed.join(" "));

  // The canvas shows at least two strut colours (chromaticity, as lighting scales them).
  await page.click("#show-panels");
  const colours = await page.evaluate(function () {
    const c = document.getElementById("dome");
    const copy = document.createElement("canvas");
    copy.width = c.width; copy.height = c.height;
    const g = copy.getContext("2d");
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, copy.width, copy.height).data;
    const palette = window.geodome.data.strutTypes.map(function (t) {
      const v = parseInt(t.colour.slice(1), 16);
      return [(v >> 16) & 255, (v >> 8) & 255, v & 255];
    });
    const norm = function (r, g, b) { const s = r + g + b + 1e-9; return [r / s, g / s, b / s]; };
    const hits = palette.map(function () { return 0; });
    for (let i = 0; i < px.length; i += 4) {
      const n = norm(px[i], px[i + 1], px[i + 2]);
      if (Math.max(px[i], px[i + 1], px[i + 2]) - Math.min(px[i], px[i + 1], px[i + 2]) < 40) continue;
      palette.forEach(function (p, t) {
        const q = norm(p[0], p[1], p[2]);
        if (Math.abs(n[0] - q[0]) + Math.abs(n[1] - q[1]) + Math.abs(n[2] - q[2]) < 0.06) hits[t]++;
      });
    }
    return hits;
  });
  const shown = colours.filter(function (n) { return n > 50; }).length;
  check(shown >= Math.min(2, cut.struts.length),
        "the 3D view shows " + shown + " strut colours (pixels per type: " + colours.join(",") + ")");

  // Without struts (--hub-style none) there is no strut to click.
  if (cut.struts.length > 0) {
    // Click the strut nearest the eye: the page names its type and length, as the cut list.
    await page.click("#show-hubs");
    const target = await page.evaluate(function () {
      // Of the struts whose middle is on the canvas and in the window, the nearest the eye.
      const r = document.getElementById("dome").getBoundingClientRect();
      const bottom = Math.min(r.bottom, window.innerHeight) - 5, right = Math.min(r.right, window.innerWidth) - 5;
      let best = null;
      window.geodome.data.struts.forEach(function (s, i) {
        const p = window.geodome.screen("strut", i);
        const inside = p.x > r.left + 5 && p.x < right && p.y > r.top + 5 && p.y < bottom;
        if (inside && (!best || p.depth < best.depth)) best = { x: p.x, y: p.y, depth: p.depth, index: i };
      });
      return best;
    });
    await page.mouse.click(target.x, target.y);
    const picked = await page.evaluate(function () {
      const info = document.getElementById("info");
      return { text: info.textContent, kind: info.dataset.kind, type: Number(info.dataset.type) };
    });
    check(picked.kind === "strut", "clicking a strut shows '" + picked.text + "'");
    if (picked.kind === "strut") {
      const t = cut.struts[picked.type];
      check(picked.text.indexOf("strut " + t.type + ":") === 0, "the clicked strut's type: " + picked.text);
      check(picked.text.indexOf(t.length.toFixed(4)) > 0, "the clicked strut's length " +
            t.length.toFixed(4) + ": " + picked.text);
    }
    // A type's row lights its parts.
    await page.click("#struts tbody tr");
    const lit = await page.evaluate(function () { return document.getElementById("info").textContent; });
    check(lit.indexOf(cut.struts[0].count + " parts of strut type " + cut.struts[0].type) === 0,
          "clicking strut type " + cut.struts[0].type + " lights its parts: " + lit);
  }

  // The tables add up to the cut list's totals.
  const sums = await page.evaluate(function () {
    const sum = function (id) {
      let s = 0;
      document.querySelectorAll("#" + id + " td.count").forEach(function (td) { s += Number(td.textContent); });
      return s;
    };
    const printed = function (kind) {
      let s = 0;
      document.querySelectorAll("#print tbody tr").forEach(function (tr) {
        if (tr.cells[0].textContent === kind) s += Number(tr.querySelector("td.parts").textContent);
      });
      return s;
    };
    const anchors = document.querySelectorAll("#anchors tbody tr").length;
    return { struts: sum("struts"), hubs: sum("hubs"), panels: sum("panels"),
             printedHubs: printed("hub"), printedPanels: printed("panel"), anchors: anchors };
  });
  ["struts", "hubs", "panels"].forEach(function (k) {
    check(sums[k] === cut.counts[k], "the " + k + " table adds up to " + sums[k] + ", the cut list " + cut.counts[k]);
  });
  check(sums.printedHubs === cut.counts.hubs, "the print list has " + sums.printedHubs + " hubs, the cut list " + cut.counts.hubs);
  check(sums.printedPanels === cut.counts.panels, "the print list has " + sums.printedPanels + " panels, the cut list " + cut.counts.panels);
  check(sums.anchors === cut.anchors.length, "the anchor table has " + sums.anchors + " rows, the cut list " + cut.anchors.length);

  // What a render measured, from print-list.js: in a rendered and sliced folder every hub row
  // has its print time and filament, and the total line adds the hubs' filament up (the
  // CSV beside it is the independent record); in a folder not rendered, nothing.
  const csvPath = path.join(dir, "print-list.csv");
  const measured = await page.evaluate(function () {
    const rows = [];
    document.querySelectorAll("#print tbody tr").forEach(function (tr) {
      rows.push({ kind: tr.cells[0].textContent, stl: tr.dataset.stl,
                  count: Number(tr.querySelector("td.parts").textContent),
                  time: tr.querySelector("td.time").textContent,
                  filament: tr.querySelector("td.filament").textContent });
    });
    return { rows: rows, total: document.getElementById("print-total").textContent };
  });
  if (fs.existsSync(csvPath)) {
    const csv = {};
    fs.readFileSync(csvPath, "utf8").trim().split("\n").slice(1).forEach(function (line) {
      const f = line.split(",");
      csv[f[0]] = { time: f[6], filament: f[8] };
    });
    let grams = 0;
    measured.rows.filter(function (r) { return r.kind === "hub"; }).forEach(function (r) {
      check(r.time !== "" && r.time === csv[r.stl].time, "hub " + r.stl + " shows print time '" + r.time + "'");
      check(Math.abs(parseFloat(r.filament) - Number(csv[r.stl].filament)) < 0.051 &&
            / sliced$/.test(r.filament), "hub " + r.stl + " shows filament " + r.filament);
      grams += r.count * Number(csv[r.stl].filament) * 1.24;
    });
    const kg = measured.total.match(/([0-9.]+) kg of PLA/);
    check(kg !== null && Math.abs(Number(kg[1]) - grams / 1000) < 0.011,
          "the print total '" + measured.total + "' is the hubs' " + (grams / 1000).toFixed(2) + " kg");
    check(/of printing/.test(measured.total), "the print total names the print time: " + measured.total);
    // And the profile the figures are for, as print-list.csv's total row names it.
    const lines = fs.readFileSync(csvPath, "utf8").trim().split("\n");
    const totalRow = lines.find(function (l) { return l.startsWith("total,"); });
    const profile = totalRow.split(",").slice(13).join(",").replace(/^"|"$/g, "");
    // The plates: the page's table is print-list.csv's plate rows, every hub of the cut list
    // on one of them as often as the dome needs it, and the total says how many days.
    // Each links its G-code, a file beside the page.
    const plateRows = lines.filter(function (l) { return l.split(",")[1] === "plate"; }).map(function (l) {
      const f = l.split(",");
      return { gcode: f[0], hubs: f[2], times: Number(f[3]), time: f[6] };
    });
    const shownPlates = await page.evaluate(function () {
      const t = document.getElementById("plates");
      return { hidden: t.hidden, rows: Array.from(t.querySelectorAll("tbody tr")).map(function (tr) {
        const a = tr.cells[0].querySelector("a");
        return [a ? a.getAttribute("href") : "", tr.cells[1].textContent, tr.cells[2].textContent,
                tr.cells[3].textContent]; }) };
    });
    check(plateRows.length > 0 && !shownPlates.hidden && shownPlates.rows.length === plateRows.length,
          "the page shows " + shownPlates.rows.length + " plates, print-list.csv has " + plateRows.length);
    const onPlates = {};
    plateRows.forEach(function (p, i) {
      const row = shownPlates.rows[i] || [];
      check(row[0] === p.gcode && row[1] === p.hubs && parseInt(row[2], 10) === p.times && row[3] === p.time,
            "plate " + (i + 1) + " shows " + JSON.stringify(row) + ", print-list.csv " + JSON.stringify(p));
      check(/^plate-[0-9]+\.gcode$/.test(p.gcode) && fs.existsSync(path.join(path.dirname(csvPath), p.gcode)),
            "plate " + (i + 1) + "'s G-code " + p.gcode + " is beside the page");
      p.hubs.split(" + ").forEach(function (item) {
        const m = item.match(/^([0-9]+) x (.+)$/);
        onPlates[m[2]] = (onPlates[m[2]] || 0) + Number(m[1]) * p.times;
      });
    });
    cut.hubs.forEach(function (h) {
      check(onPlates[h.type] === h.count, "hub " + h.type + ": " + onPlates[h.type] + " on the plates, the dome needs " + h.count);
    });
    check(/ days in [0-9]+ prints of [0-9]+ plates; [0-9.]+ days \(.*\) on 1 printer/.test(measured.total),
          "the print total gives the days and the plates: " + measured.total);
    check(profile !== "" && measured.total.indexOf(" Profile: " + profile + ".") >= 0,
          "the print total names the profile '" + profile + "': " + measured.total);
    // The bill of materials' filament line: render wrote it into bom.csv, and the page shows
    // the same figure from print-list.js.
    const bomLine = fs.readFileSync(path.join(dir, "bom.csv"), "utf8").split("\n")
      .find(function (l) { return l.startsWith("filament,filament,"); });
    const shown = await page.evaluate(function () {
      const tr = document.querySelector('#bom tr[data-kind="filament"]');
      return tr ? [tr.cells[1].textContent, tr.cells[2].textContent, tr.cells[4].textContent] : null;
    });
    check(bomLine && shown && bomLine.split(",")[2] === shown[0] && shown[1] === "cm3" &&
          / sliced by prusa-slicer/.test(bomLine) && / sliced by prusa-slicer/.test(shown[2]),
          "the bill's filament line '" + bomLine + "' is the page's " + JSON.stringify(shown));
  } else {
    measured.rows.forEach(function (r) { check(r.time === "", "an unrendered part shows no print time"); });
    check(measured.total === "", "an unrendered folder shows no print total");
  }

  if (cut.hubs.length === 0) {
    // Panels alone: the search says there are no hubs, and lights nothing.
    const said = await page.evaluate(function () {
      window.geodome.find("H1");
      return [document.getElementById("info").textContent, window.geodome.lit().length];
    });
    check(/^This dome has no hubs/.test(said[0]) && said[1] === 0, "a hub search without hubs: " + said[0]);
  } else {
    // Hub labels are on by default; the hub search finds a hub by number and a type by name.
    const found = await page.evaluate(function () {
      const g = window.geodome;
      const out = { labels: document.getElementById("show-labels").checked };
      g.find("3");
      out.one = g.lit();
      out.oneText = document.getElementById("info").textContent;
      g.find(g.data.hubTypes[0].name.toLowerCase());
      out.type = g.lit().length;
      g.find("999999");
      out.none = document.getElementById("info").textContent;
      return out;
    });
    check(found.labels, "hub labels are off by default");
    check(found.one.length === 1 && found.one[0] === 3 && /\(hub 3\)/.test(found.oneText),
          "finding hub 3 lights " + JSON.stringify(found.one) + ": " + found.oneText);
    check(found.type === cut.hubs[0].count,
          "finding hub type " + cut.hubs[0].type + " lights " + found.type + " hubs, the cut list " + cut.hubs[0].count);
    check(/^No hub 999999/.test(found.none), "a hub that is not there: " + found.none);
  }

  // Every thumbnail is legible: the drawing inline, with strokes a pixel wide at least, so
  // that a hairline panel sheet or anchor plan shows ink (dark pixels) at thumbnail size.
  const thumbs = await page.evaluate(function () {
    return Array.from(document.querySelectorAll("figure.thumb")).map(function (f) {
      f.scrollIntoView();
      const r = f.querySelector("svg").getBoundingClientRect();
      return { name: f.querySelector("figcaption").textContent,
               box: { x: r.left + window.scrollX, y: r.top + window.scrollY, width: r.width, height: r.height } };
    });
  });
  check(thumbs.length > 0, "the report shows no drawing thumbnails");
  for (const t of thumbs) {
    const shot = await page.screenshot({ clip: t.box, encoding: "base64", captureBeyondViewport: true });
    const ink = await page.evaluate(async function (b64) {
      const img = new Image();
      img.src = "data:image/png;base64," + b64;
      await img.decode();
      const c = document.createElement("canvas");
      c.width = img.width; c.height = img.height;
      const g = c.getContext("2d");
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] < 500) n++;
      return n / (c.width * c.height);
    }, shot);
    check(ink > 0.004, "the thumbnail of " + t.name + " is nearly blank: " + (ink * 100).toFixed(2) + "% ink");
  }

  // Every link and source is a relative path to a file in the folder.
  const links = await page.evaluate(function () {
    return Array.from(document.querySelectorAll("a[href], img[src], script[src]")).map(function (e) {
      return e.getAttribute("href") || e.getAttribute("src");
    });
  });
  links.forEach(function (l) {
    check(!/^(\/|[a-z]+:)/i.test(l), "an absolute link: " + l);
    check(fs.existsSync(path.join(dir, decodeURIComponent(l))), "a link to a missing file: " + l);
  });
  await page.close();
  let weight = 0;
  ["index.html", "report.js", "three.min.js", "OrbitControls.js"].forEach(function (f) {
    weight += fs.statSync(path.join(dir, f)).size;
  });
  return { loadMs: loadMs, weight: weight, links: links.length };
}

(async function main() {
  const folders = process.argv.slice(2);
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
           "--disable-dev-shm-usage"],
  });
  try {
    for (const original of folders) {
      // Moved elsewhere: nothing may point back to where it was built.
      const dir = fs.mkdtempSync(path.join(os.tmpdir(), "geodome-report-"));
      fs.cpSync(original, dir, { recursive: true });
      const cut = JSON.parse(fs.readFileSync(path.join(dir, "cutlist.json"), "utf8"));
      const warnings = await checkGlb(dir, cut);
      const m = await checkPage(browser, dir, cut);
      console.log(path.basename(original) + ": page " + m.weight + " bytes with its scripts, ready in " +
                  m.loadMs + " ms, " + m.links + " links; dome.glb valid, " + warnings + " warnings");
      fs.rmSync(dir, { recursive: true, force: true });
    }
  } finally {
    await browser.close();
  }
  console.log(failures === 0 ? "report: all checks passed" : "report: " + failures + " failed");
  process.exit(failures === 0 ? 0 : 1);
})().catch(function (e) {
  console.log("FAIL: " + (e && e.stack ? e.stack : e));
  process.exit(1);
});

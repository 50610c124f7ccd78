// The report page's 3D view and its links to the tables. Written by geodome; the data is
// the page's JSON island (#geodome-data), three.js the copy beside this file.
(function () {
  "use strict";
  // What a render measured (print-list.js): each part's volume, filament and mass (geodome's
  // estimate, or with --slice PrusaSlicer's figure and print time); the hubs' total under it.
  const printed = window.geodomePrintList;
  if (printed) {
    document.querySelectorAll("#print tbody tr").forEach(function (tr) {
      const p = printed.parts[tr.dataset.stl];
      if (!p) return;
      tr.querySelector("td.volume").textContent = p.volume_cm3.toFixed(1);
      tr.querySelector("td.mass").textContent = p.mass_g.toFixed(1);
      tr.querySelector("td.time").textContent = p.print_time || "";
      // sliced by PrusaSlicer, or geodome's estimate for the same profile
      tr.querySelector("td.filament").textContent = p.filament_cm3.toFixed(1) + " " + p.mass_from;
    });
    // What does not fit the bed is a model to look at, named once with its size.
    const big = printed.tooBig || [];
    big.forEach(function (b) {
      const tr = document.querySelector('#print tbody tr[data-stl="' + b.stl + '"]');
      if (tr) tr.querySelector("td.mass").textContent = "too big for the bed";
    });
    const t = printed.total;
    // The bill of materials' filament line, as bom.csv has it after the render.
    const fil = document.querySelector('#bom tr[data-kind="filament"]');
    if (fil) {
      const td = fil.querySelectorAll("td");
      td[1].textContent = String(Number(t.filament_cm3.toPrecision(4)));
      td[2].textContent = "cm3";
      if (fil.dataset.price) {
        td[3].textContent = (Number(fil.dataset.price) * t.filament_cm3).toFixed(2);
        // The total, as bom.csv's: the sum of the costs the lines show.
        let sum = 0;
        document.querySelectorAll("#bom tbody tr[data-price]").forEach(function (tr) {
          sum += Number(tr.querySelectorAll("td")[3].textContent);
        });
        const total = document.querySelector('#bom tr[data-kind="total"]');
        if (total) total.querySelectorAll("td")[3].textContent = sum.toFixed(2);
      }
      td[4].textContent = Math.round(t.mass_g) + " g of " + printed.filament + ", " +
        (t.print_time ? "sliced by prusa-slicer" : "estimated") + " for the hubs as print-list.csv counts them";
    }
    // The full beds (--slice): each plate once, with how often to print it.
    const plates = printed.plates || [];
    const plateTable = document.getElementById("plates");
    if (plateTable) {
      plates.forEach(function (p) {
        const tr = document.createElement("tr");
        // the plate's G-code, beside the page: the file to print
        const file = document.createElement("td");
        const link = document.createElement("a");
        link.href = p.gcode;
        link.textContent = p.gcode;
        file.appendChild(link);
        tr.appendChild(file);
        [p.hubs, p.times + (p.times > 1 ? " times" : " time"), p.print_time,
         p.filament_cm3.toFixed(1), p.mass_g.toFixed(1)].forEach(function (v) {
          const td = document.createElement("td");
          td.textContent = v;
          tr.appendChild(td);
        });
        plateTable.querySelector("tbody").appendChild(tr);
      });
      plateTable.hidden = plates.length === 0;
    }
    let prints = 0;
    plates.forEach(function (p) { prints += p.times; });
    const onPrinters = printed.printers;
    document.getElementById("print-total").textContent = "The hubs: " + t.count + " parts, " +
      (t.mass_g / 1000).toFixed(2) + " kg of " + printed.filament.toUpperCase() +
      (t.print_time ? ", " + t.print_time + " of printing (PrusaSlicer's estimate), " +
                      t.days.toFixed(1) + " days" +
                      (plates.length ? " in " + prints + " prints of " + plates.length + " plates" : "") +
                      (onPrinters ? "; " + onPrinters.days.toFixed(1) + " days (" + onPrinters.print_time +
                                    ") on " + onPrinters.printers + " printer" + (onPrinters.printers > 1 ? "s" : "") : "")
                    : " as geodome estimates it for the slicing profile (slice with --slice for PrusaSlicer's figure and print time)") + "." +
      (big.length ? " Too big for the " + printed.bed.join(" x ") + " mm bed: " +
        big.map(function (b) { return b.stl + " (" + b.size_mm + " mm)"; }).join(", ") + "." : "") +
      // The slicing profile the figures are for: --printer's presets, or the generic one.
      (printed.profile ? " Profile: " + printed.profile + "." : "");
  }
  const data = JSON.parse(document.getElementById("geodome-data").textContent);
  const canvas = document.getElementById("dome");
  const info = document.getElementById("info");
  const renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  const camera = new THREE.PerspectiveCamera(40, 1.5, 0.01, 1000);
  // The dome's z is up; three.js looks along -z with y up: turn the world.
  const world = new THREE.Group();
  world.rotation.x = -Math.PI / 2;
  scene.add(world);
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(1, 2, 3);
  scene.add(sun);

  const at = data.hubs.map(function (h) { return new THREE.Vector3(h[0], h[1], h[2]); });
  let span = 0;
  at.forEach(function (p) { span = Math.max(span, p.length()); });
  const radius = span * 0.012;
  const groups = { frame: new THREE.Group(), panels: new THREE.Group(), hubs: new THREE.Group(),
                   labels: new THREE.Group() };
  Object.keys(groups).forEach(function (k) { world.add(groups[k]); });
  groups.labels.visible = document.getElementById("show-labels").checked;
  const parts = []; // every pickable mesh

  const up = new THREE.Vector3(0, 1, 0);
  const strutMaterials = data.strutTypes.map(function (t) {
    return new THREE.MeshLambertMaterial({ color: new THREE.Color(t.colour) });
  });
  data.struts.forEach(function (s, i) {
    const a = at[s[0]], b = at[s[1]];
    const length = a.distanceTo(b);
    const mesh = new THREE.Mesh(new THREE.CylinderBufferGeometry(radius, radius, length, 8),
                                strutMaterials[s[2]].clone());
    mesh.position.copy(a).add(b).multiplyScalar(0.5);
    mesh.quaternion.setFromUnitVectors(up, b.clone().sub(a).normalize());
    mesh.userData = { kind: "strut", index: i, type: s[2] };
    groups.frame.add(mesh);
    parts.push(mesh);
  });
  const hubGeometry = new THREE.SphereBufferGeometry(radius * 1.8, 12, 8);
  // Hubs coloured by type (light, so that the struts stand out), as in dome.glb.
  const hubColour = function (t) { return new THREE.Color(data.hubTypes[t].colour); };
  // Without a frame (--hub-style none) the hubs are only the panels' corners: type -1.
  data.hubs.forEach(function (h, i) {
    if (h[3] < 0) { return; }
    const mesh = new THREE.Mesh(hubGeometry, new THREE.MeshLambertMaterial({ color: hubColour(h[3]) }));
    mesh.position.copy(at[i]);
    mesh.userData = { kind: "hub", index: i, type: h[3] };
    groups.hubs.add(mesh);
    parts.push(mesh);
  });
  data.panels.forEach(function (p, i) {
    const positions = [];
    for (let k = 1; k + 1 < p.corners.length; ++k) {
      [p.corners[0], p.corners[k], p.corners[k + 1]].forEach(function (c) {
        positions.push(at[c].x, at[c].y, at[c].z);
      });
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.Float32BufferAttribute(positions, 3));
    geometry.computeVertexNormals();
    const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({
      color: 0x9ec5e8, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false }));
    mesh.userData = { kind: "panel", index: i, type: p.type };
    groups.panels.add(mesh);
    parts.push(mesh);
  });
  // Hub labels: their type names, as sprites.
  data.hubs.forEach(function (h, i) {
    if (h[3] < 0) { return; }
    const c = document.createElement("canvas");
    c.width = 128; c.height = 48;
    const g = c.getContext("2d");
    g.font = "28px sans-serif"; g.fillStyle = "#000"; g.textAlign = "center";
    g.fillText(data.hubTypes[h[3]].name, 64, 34);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false }));
    sprite.scale.set(span * 0.08, span * 0.03, 1);
    sprite.position.copy(at[i]).multiplyScalar(1.05);
    groups.labels.add(sprite);
  });

  // OrbitControls focuses the canvas on each press; focusing scrolls a canvas that runs past
  // the window's edge, so that the click would land elsewhere. Focus without scrolling.
  canvas.focus = function () { HTMLElement.prototype.focus.call(canvas, { preventScroll: true }); };
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  // From the front, or with a door, facing the door (the dome's x, y is three's x, -z).
  let face = [0, 1];
  if (data.door) {
    const d = at[data.door.hub], r = Math.hypot(d.x, d.y) || 1;
    face = [d.x / r, -d.y / r];
  }
  function fit() {
    camera.position.set(face[0] * span * 3.2, span * 1.2, face[1] * span * 3.2);
    controls.target.set(0, span * 0.1, 0);
    controls.update();
  }
  function resize() {
    const w = canvas.clientWidth || 900, h = canvas.clientHeight || 600;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  function render() { renderer.render(scene, camera); }
  controls.addEventListener("change", render);
  window.addEventListener("resize", function () { resize(); render(); });
  [["show-frame", "frame"], ["show-panels", "panels"], ["show-hubs", "hubs"], ["show-labels", "labels"]]
    .forEach(function (t) {
      document.getElementById(t[0]).addEventListener("change", function (e) {
        groups[t[1]].visible = e.target.checked;
        render();
      });
    });
  document.getElementById("fit").addEventListener("click", function () { fit(); render(); });

  function describe(u) {
    if (u.kind === "strut") {
      const t = data.strutTypes[u.type], s = data.struts[u.index];
      return "strut " + t.name + ": " + t.count + " of this type, cut to " +
        t.cutLength.toFixed(4) + " " + data.units + " (" + t.length.toFixed(4) +
        " hub to hub, " + t.role + "), between hubs " + s[0] + " and " + s[1];
    }
    if (u.kind === "hub") {
      const t = data.hubTypes[u.type];
      const sockets = t.sockets.map(function (s) { return s[0] + " " + s[1].toFixed(1) + "/" + s[2].toFixed(1); });
      return "hub " + t.name + " (hub " + u.index + "): " + t.count + " of this type, " + t.valence +
        " struts; sockets (type azimuth/elevation): " + sockets.join(", ");
    }
    const t = data.panelTypes[u.type];
    return "panel " + t.name + ": " + t.count + " of this type, " + t.sides + " sides, " +
      t.area.toPrecision(4) + " " + data.units + "\u00b2";
  }
  let lit = [];
  function highlight(kind, type) {
    lit.forEach(function (m) { m.material.emissive.setHex(0x000000); });
    lit = parts.filter(function (m) { return m.userData.kind === kind && m.userData.type === type; });
    lit.forEach(function (m) { m.material.emissive.setHex(0xaa6600); });
    render();
  }
  // Find a hub by its number (the analysis's, footing.csv's anchors are ground hubs) or all
  // hubs of a type by its name.
  const finder = document.getElementById("find-hub");
  function findHub(text) {
    text = text.trim();
    if (!text) return;
    lit.forEach(function (m) { m.material.emissive.setHex(0x000000); });
    if (/^[0-9]+$/.test(text)) {
      const i = Number(text);
      const m = parts.find(function (x) { return x.userData.kind === "hub" && x.userData.index === i; });
      if (!m) {
        lit = [];
        info.textContent = "No hub " + text + ": the hubs are numbered 0 to " + (data.hubs.length - 1) + ".";
        render();
        return;
      }
      lit = [m];
      m.material.emissive.setHex(0xaa6600);
      info.textContent = describe(m.userData);
      info.dataset.kind = "hub";
      info.dataset.index = String(i);
      info.dataset.type = String(m.userData.type);
      render();
      return;
    }
    const type = data.hubTypes.findIndex(function (t) { return t.name.toLowerCase() === text.toLowerCase(); });
    if (data.hubTypes.length === 0) {
      lit = [];
      info.textContent = "This dome has no hubs: its panels alone were made.";
      render();
      return;
    }
    if (type < 0) {
      lit = [];
      info.textContent = "No hub " + text + ": type a hub's number (0 to " + (data.hubs.length - 1) +
        ") or a hub type (" + data.hubTypes[0].name + " to " + data.hubTypes[data.hubTypes.length - 1].name + ").";
      render();
      return;
    }
    highlight("hub", type);
    info.textContent = lit.length + " hubs of type " + data.hubTypes[type].name + " lit: hubs " +
      lit.map(function (m) { return m.userData.index; }).join(", ") + ".";
  }
  finder.addEventListener("input", function () { findHub(finder.value); });
  finder.addEventListener("search", function () { findHub(finder.value); });

  const ray = new THREE.Raycaster();
  canvas.addEventListener("click", function (e) {
    const r = canvas.getBoundingClientRect();
    const p = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(p, camera);
    const visible = parts.filter(function (m) { return m.parent.visible; });
    const hits = ray.intersectObjects(visible);
    if (hits.length === 0) {
      info.textContent = "Nothing there; click a strut, hub or panel.";
      return;
    }
    const u = hits[0].object.userData;
    info.textContent = describe(u);
    info.dataset.kind = u.kind;
    info.dataset.type = String(u.type);
    info.dataset.index = String(u.index);
    highlight(u.kind, u.type);
  });
  document.querySelectorAll("tr[data-kind]").forEach(function (row) {
    row.addEventListener("click", function () {
      document.querySelectorAll("tr.selected").forEach(function (x) { x.classList.remove("selected"); });
      row.classList.add("selected");
      const kind = row.dataset.kind, name = row.dataset.type;
      const types = kind === "strut" ? data.strutTypes : kind === "hub" ? data.hubTypes : data.panelTypes;
      const type = types.findIndex(function (t) { return t.name === name; });
      highlight(kind, type);
      info.textContent = lit.length + " parts of " + kind + " type " + name + " lit.";
    });
  });

  // For the page's test: where a part is on the canvas, in CSS pixels.
  window.geodome = {
    data: data,
    show: function (name, on) { groups[name].visible = on; render(); },
    find: findHub,
    lit: function () { return lit.map(function (m) { return m.userData.index; }); },
    screen: function (kind, index) {
      const m = parts.find(function (x) { return x.userData.kind === kind && x.userData.index === index; });
      const p = m.getWorldPosition(new THREE.Vector3());
      const depth = p.distanceTo(camera.position);
      p.project(camera);
      const r = canvas.getBoundingClientRect();
      return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height, depth: depth };
    },
  };
  resize();
  fit();
  render();
  window.geodomeReady = true;
})();

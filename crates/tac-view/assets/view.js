// The view of one run (tac-view). Everything drawn is in the frames the page was given: the
// poses come from the project's kinematics (tac-view's scene.rs); this script only places the
// bodies, in {n} (NED: x north, y east, z down; the camera's up is -z).
(function () {
  'use strict';
  var marks = { script: performance.now() };
  var D = JSON.parse(document.getElementById('tac-data').textContent);
  marks.json = performance.now();

  function bytes(b64) {
    var s = atob(b64), n = s.length, u = new Uint8Array(n);
    for (var i = 0; i < n; i++) u[i] = s.charCodeAt(i);
    return u.buffer;
  }
  var FR = new Float32Array(bytes(D.frames));
  var T = new Float64Array(bytes(D.t));
  var EC = new Float64Array(bytes(D.e_c));
  var ES = new Float64Array(bytes(D.e_s));
  var PK = new Float32Array(bytes(D.peaks));
  var MODE = new Uint8Array(bytes(D.mode));
  var FAULTS = new Uint16Array(bytes(D.faults));
  var SAT = new Uint8Array(bytes(D.saturated));
  var N = D.count, F = D.frame_len, L = D.layout;
  marks.decoded = performance.now();
  var dtFrame = N > 1 ? (T[N - 1] - T[0]) / (N - 1) : 1;

  function v3(i, at, k) { var o = i * F + at + 3 * (k || 0); return new THREE.Vector3(FR[o], FR[o + 1], FR[o + 2]); }
  function q4(i, at) { var o = i * F + at; return new THREE.Quaternion(FR[o], FR[o + 1], FR[o + 2], FR[o + 3]); }
  function arr3(a) { return new THREE.Vector3(a[0], a[1], a[2]); }

  // --- renderer, camera, lights -----------------------------------------------------------
  var canvas = document.getElementById('canvas');
  var renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1b2a3a);
  var camera = new THREE.PerspectiveCamera(45, 1, 0.3, 4000);
  camera.up.set(0, 0, -1);
  scene.add(new THREE.HemisphereLight(0xdfe8f2, 0x223344, 0.85));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(-40, 30, -80);
  scene.add(sun);

  // The mean sea surface (z = 0 in {n}).
  var sea = new THREE.Mesh(new THREE.PlaneBufferGeometry(1200, 1200),
    new THREE.MeshLambertMaterial({ color: 0x1f5f8b, transparent: true, opacity: 0.55, side: THREE.DoubleSide, depthWrite: false }));
  scene.add(sea);
  // The wave surface from the run's components (zeta up, so z = -zeta in {n}).
  var waves = null, SEA = D.sea ? D.sea.components : [];
  if (D.sea) {
    waves = new THREE.Mesh(new THREE.PlaneBufferGeometry(300, 300, 48, 48),
      new THREE.MeshLambertMaterial({ color: 0x2a77a8, transparent: true, opacity: 0.7, side: THREE.DoubleSide }));
    waves.frustumCulled = false;
    scene.add(waves);
  }
  function zeta(x, y, t) {
    var z = 0;
    for (var c = 0; c < SEA.length; c++) {
      var w = SEA[c];
      z += w[0] * Math.cos(w[1] * t - w[2] * x - w[3] * y + w[4]);
    }
    return z;
  }
  function placeWaves(t) {
    var a = waves.geometry.attributes.position;
    for (var k = 0; k < a.count; k++) a.setZ(k, -zeta(a.getX(k), a.getY(k), t));
    a.needsUpdate = true;
    waves.geometry.computeVertexNormals();
  }
  var grid = new THREE.GridHelper(400, 40, 0x4f7fa3, 0x2f5573);
  grid.rotation.x = Math.PI / 2; // GridHelper lies in x-z; {n}'s surface is x-y.
  scene.add(grid);

  function mat(color, extra) {
    var m = { color: color };
    for (var k in extra || {}) m[k] = extra[k];
    return new THREE.MeshLambertMaterial(m);
  }
  var UNIT_CYL = new THREE.CylinderBufferGeometry(1, 1, 1, 14);
  var Y = new THREE.Vector3(0, 1, 0);
  function cylinder(color, parent) {
    var m = new THREE.Mesh(UNIT_CYL, mat(color));
    parent.add(m);
    return m;
  }
  function placeCylinder(m, a, b, r) {
    var d = new THREE.Vector3().subVectors(b, a), len = d.length();
    m.position.copy(a).add(b).multiplyScalar(0.5);
    if (len > 1e-9) m.quaternion.setFromUnitVectors(Y, d.multiplyScalar(1 / len));
    m.scale.set(r, Math.max(len, 1e-6), r);
  }
  function sphere(color, r, parent) {
    var m = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 18, 12), mat(color));
    parent.add(m);
    return m;
  }

  // --- the vessel: a hull of its main dimensions in {b} (x forward, y starboard, z down) ----
  var vessel = new THREE.Group();
  scene.add(vessel);
  (function hull() {
    var H = D.hull, Lh = H.lpp, B = H.breadth, Tk = H.draught, Fb = H.freeboard;
    // Half-breadth at the deck: fine forward, full aft with a transom (u = 2x / L).
    function hb(u) { var p = u > 0 ? 2.2 : 8; return 0.5 * B * Math.max(1 - Math.pow(Math.abs(u), p), 0.03); }
    var profile = [[1, -Fb], [1, 0], [0.98, 0.45 * Tk], [0.9, 0.8 * Tk], [0.7, Tk], [0, Tk]];
    var us = [];
    for (var k = 0; k <= 60; k++) us.push(-0.97 + 1.97 * k / 60);
    var pos = [];
    function tri(a, b, c) { pos.push(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]); }
    function pt(u, j, side) { var w = hb(u); return [u * Lh / 2, side * profile[j][0] * w, profile[j][1]]; }
    for (var s = -1; s <= 1; s += 2) {
      for (var k2 = 0; k2 < us.length - 1; k2++) {
        for (var j = 0; j < profile.length - 1; j++) {
          var a = pt(us[k2], j, s), b = pt(us[k2 + 1], j, s), c = pt(us[k2 + 1], j + 1, s), d = pt(us[k2], j + 1, s);
          tri(a, b, c); tri(a, c, d);
        }
        // The deck between the edges.
        tri(pt(us[k2], 0, s), pt(us[k2 + 1], 0, s), [us[k2 + 1] * Lh / 2, 0, -Fb]);
        tri(pt(us[k2], 0, s), [us[k2 + 1] * Lh / 2, 0, -Fb], [us[k2] * Lh / 2, 0, -Fb]);
      }
      // The transom.
      for (var j2 = 0; j2 < profile.length - 1; j2++) {
        tri(pt(us[0], j2, s), pt(us[0], j2 + 1, s), [us[0] * Lh / 2, 0, profile[j2][1]]);
        tri(pt(us[0], j2 + 1, s), [us[0] * Lh / 2, 0, profile[j2 + 1][1]], [us[0] * Lh / 2, 0, profile[j2][1]]);
      }
    }
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
    g.computeVertexNormals();
    vessel.add(new THREE.Mesh(g, mat(0xb8c2cc, { side: THREE.DoubleSide })));
    var bridge = new THREE.Mesh(new THREE.BoxBufferGeometry(10, 0.8 * B, 6), mat(0xe9eef2));
    bridge.position.set(0.28 * Lh, 0, -Fb - 3);
    vessel.add(bridge);
  })();
  var pedestal = cylinder(0xf2b134, vessel), boom = cylinder(0xf2b134, vessel), jib = cylinder(0xf2b134, vessel);

  // --- the TAC in {t} ------------------------------------------------------------------------
  var tac = new THREE.Group();
  scene.add(tac);
  var pivots = D.tac.pivots_t.map(arr3), rodOff = D.tac.rod_offsets_t.map(arr3), axes = D.tac.axes_t.map(arr3);
  var baseGeo = new THREE.BufferGeometry().setFromPoints(pivots);
  baseGeo.setIndex([0, 1, 2]);
  baseGeo.computeVertexNormals();
  tac.add(new THREE.Mesh(baseGeo, mat(0x8a96a3, { side: THREE.DoubleSide })));
  var arms = [], rods = [], i3;
  for (i3 = 0; i3 < 3; i3++) {
    arms.push(cylinder(0x2f7de1, tac));
    rods.push([cylinder(0xc9d3dd, tac), cylinder(0xc9d3dd, tac)]);
  }
  var plateGeo = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(), new THREE.Vector3()]);
  plateGeo.setIndex([0, 1, 2]);
  var plate = new THREE.Mesh(plateGeo, mat(0x3ddc84, { side: THREE.DoubleSide }));
  tac.add(plate);
  var tcpMark = sphere(0x3ddc84, 0.12, tac);
  var ws = (function () {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute([].concat.apply([], D.workspace_t.vertices), 3));
    g.setIndex([].concat.apply([], D.workspace_t.triangles));
    var grp = new THREE.Group();
    grp.add(new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: 0x7fb2ff, transparent: true, opacity: 0.12, side: THREE.DoubleSide, depthWrite: false })));
    grp.add(new THREE.LineSegments(new THREE.EdgesGeometry(g, 1), new THREE.LineBasicMaterial({ color: 0x7fb2ff, transparent: true, opacity: 0.45 })));
    tac.add(grp);
    return grp;
  })();
  var wsEdges = ws.children[1];

  marks.built = performance.now();
  // --- world items ---------------------------------------------------------------------------
  var target = sphere(0xff4d5e, 0.2, scene);
  var TRAIL = Math.max(2, Math.min(N, Math.round(10 / dtFrame) + 1));
  function trailLine(color) {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * TRAIL), 3));
    var l = new THREE.Line(g, new THREE.LineBasicMaterial({ color: color }));
    l.frustumCulled = false;
    scene.add(l);
    return l;
  }
  var trailC = trailLine(0x3ddc84), trailS = trailLine(0xff9d3d);
  var load = null, wire = null;
  if (D.load) {
    load = sphere(0xd9d9d9, 1.0, scene);
    var wg = new THREE.BufferGeometry();
    wg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3));
    wire = new THREE.Line(wg, new THREE.LineBasicMaterial({ color: 0xeeeeee }));
    wire.frustumCulled = false;
    scene.add(wire);
  }

  // --- camera and controls ----------------------------------------------------------------
  var controls = new THREE.OrbitControls(camera, canvas);
  var p0 = v3(D.start, L.p_d_n);
  controls.target.copy(p0);
  camera.position.set(p0.x - 22, p0.y + 30, p0.z - 9);
  controls.update();
  controls.addEventListener('change', render);

  // --- the readout and the plots ------------------------------------------------------------
  var el = function (id) { return document.getElementById(id); };
  el('name').textContent = D.name;
  el('figures').innerHTML = D.figures.map(function (f) {
    return '<span class="fig">' + f[0] + ' <b>' + f[1] + '</b></span>';
  }).join(' ');
  el('frames-info').textContent = N + ' frames, every ' + D.stride + ' series row(s) (' +
    (1 / dtFrame).toFixed(1) + ' Hz) of ' + D.duration + ' s; settle ' + D.settle + ' s. Hull: ' + D.hull.source + '. Sea: ' +
    (D.sea ? 'the ' + SEA.length + ' largest of the run\'s ' + D.sea.of + ' wave components (' +
      (100 * D.sea.variance_share).toFixed(1) + ' % of the variance).' : 'a recorded motion, no waves drawn.');
  el('notes').textContent = D.notes.join('\n');
  function faultNames(bits) {
    if (!bits) return 'none';
    return D.fault_names.filter(function (f) { return bits & f[0]; }).map(function (f) { return f[1]; }).join(', ');
  }
  function setRo(id, text, value) { var e = el(id); e.textContent = text; e.setAttribute('data-value', String(value)); }

  var plot = el('plot'), pctx = plot.getContext('2d'), plotBg = null;
  var PAD = { l: 62, r: 12, t: 8, b: 18 };
  function plotLayout() {
    var w = plot.clientWidth, h = plot.clientHeight, ph = (h - PAD.t - PAD.b - 10) / 2;
    return { w: w, h: h, panels: [{ y0: PAD.t, h: ph, data: 1, scale: 1, unit: 'e_s (m)', color: '#ff9d3d' },
      { y0: PAD.t + ph + 10, h: ph, data: 0, scale: 1e3, unit: 'e_c (mm)', color: '#3ddc84' }] };
  }
  function xOf(t, lay) { return PAD.l + (t - T[0]) / Math.max(T[N - 1] - T[0], 1e-9) * (lay.w - PAD.l - PAD.r); }
  // The series' envelope per pixel column (the largest peak in each), drawn once into a
  // canvas of its own; the cursor is drawn over a copy of it.
  function drawPlotBg() {
    var dpr = window.devicePixelRatio || 1, lay = plotLayout();
    plot.width = lay.w * dpr; plot.height = lay.h * dpr;
    var bg = document.createElement('canvas');
    bg.width = plot.width; bg.height = plot.height;
    var c = bg.getContext('2d');
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    c.fillStyle = '#0b1118'; c.fillRect(0, 0, lay.w, lay.h);
    c.font = '11px system-ui, sans-serif';
    var settled = T[N - 1] >= D.settle ? D.settle : T[0];
    var x0 = PAD.l, cols = Math.max(1, Math.round(lay.w - PAD.l - PAD.r));
    // Per pixel column: saturated (red), a sensor fault (purple), not compensating (grey),
    // as the command line's figures shade them.
    var shade = new Uint8Array(cols), compensating = D.mode_names.indexOf('compensating');
    for (var j = 0; j < N; j++) {
      var cj = Math.min(cols - 1, Math.max(0, Math.floor(xOf(T[j], lay) - x0)));
      var kind = SAT[j] ? 3 : FAULTS[j] ? 2 : (T[j] >= settled && MODE[j] !== compensating) ? 1 : 0;
      if (kind > shade[cj]) shade[cj] = kind;
    }
    var SHADES = [null, 'rgba(110,110,110,0.35)', 'rgba(148,103,189,0.45)', 'rgba(214,39,40,0.55)'];
    lay.panels.forEach(function (p) {
      // Scaled to the largest value from the settle time on (the engage blend before it is
      // clipped at the top), the settling span shaded.
      var env = new Float32Array(cols), max = 0;
      for (var i = 0; i < N; i++) {
        var v = PK[2 * i + p.data] * p.scale, col = Math.min(cols - 1, Math.max(0, Math.floor(xOf(T[i], lay) - x0)));
        if (v > env[col]) env[col] = v;
        if (T[i] >= settled && v > max) max = v;
      }
      p.max = max > 0 ? max * 1.05 : 1;
      c.fillStyle = '#141c25';
      c.fillRect(PAD.l, p.y0, xOf(settled, lay) - PAD.l, p.h);
      for (var q = 0; q < cols; q++) {
        if (shade[q]) { c.fillStyle = SHADES[shade[q]]; c.fillRect(x0 + q, p.y0, 1, p.h); }
      }
      c.strokeStyle = '#2a3948'; c.strokeRect(PAD.l, p.y0, lay.w - PAD.l - PAD.r, p.h);
      c.fillStyle = '#9fb3c8';
      c.fillText(p.unit, 4, p.y0 + 12);
      c.fillText(p.max.toPrecision(3), 4, p.y0 + 26);
      c.fillText('0', 4, p.y0 + p.h);
      c.strokeStyle = p.color; c.beginPath();
      for (var k = 0; k < cols; k++) {
        var y = p.y0 + p.h * Math.max(0, 1 - env[k] / p.max);
        if (k === 0) c.moveTo(x0 + k, y); else c.lineTo(x0 + k, y);
      }
      c.stroke();
    });
    c.fillStyle = '#9fb3c8';
    if (settled > T[0]) c.fillText('settling', PAD.l + 4, lay.h - PAD.b - 4);
    for (var s = 0; s < 6; s++) {
      var tt = T[0] + (T[N - 1] - T[0]) * s / 5;
      c.fillText(tt.toFixed(0) + ' s', xOf(tt, lay) - (s === 5 ? 30 : 0), lay.h - 4);
    }
    plotBg = { lay: lay, canvas: bg };
  }
  function drawCursor(i) {
    if (!plotBg) drawPlotBg();
    var lay = plotBg.lay, dpr = window.devicePixelRatio || 1;
    pctx.setTransform(1, 0, 0, 1, 0, 0);
    pctx.drawImage(plotBg.canvas, 0, 0);
    pctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    var x = xOf(T[i], lay);
    pctx.strokeStyle = '#ffffff'; pctx.beginPath(); pctx.moveTo(x, PAD.t); pctx.lineTo(x, lay.h - PAD.b); pctx.stroke();
    lay.panels.forEach(function (p) {
      var v = (p.data === 0 ? EC[i] : ES[i]) * p.scale;
      pctx.fillStyle = '#ffffff';
      pctx.beginPath(); pctx.arc(x, p.y0 + p.h * Math.max(0, 1 - v / p.max), 3, 0, 2 * Math.PI); pctx.fill();
    });
  }
  function seekPlot(ev) {
    if (!plotBg) return;
    var r = plot.getBoundingClientRect(), lay = plotBg.lay;
    var t = T[0] + (ev.clientX - r.left - PAD.l) / (lay.w - PAD.l - PAD.r) * (T[N - 1] - T[0]);
    setPlaying(false);
    show(indexAt(t));
  }
  plot.addEventListener('mousedown', function (ev) { seekPlot(ev); plot.onmousemove = seekPlot; });
  window.addEventListener('mouseup', function () { plot.onmousemove = null; });

  // --- placing a frame ---------------------------------------------------------------------
  var current = -1, lastTcp = null;
  function indexAt(t) {
    var lo = 0, hi = N - 1;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (T[mid] < t) lo = mid + 1; else hi = mid; }
    if (lo > 0 && t - T[lo - 1] < T[lo] - t) lo--;
    return lo;
  }
  function fillTrail(line, at, i) {
    var a = line.geometry.attributes.position, first = Math.max(0, i - TRAIL + 1), n = i - first + 1;
    for (var k = 0; k < TRAIL; k++) {
      var j = first + Math.min(k, n - 1), o = j * F + at;
      a.array[3 * k] = FR[o]; a.array[3 * k + 1] = FR[o + 1]; a.array[3 * k + 2] = FR[o + 2];
    }
    a.needsUpdate = true;
  }
  function show(i) {
    i = Math.max(0, Math.min(N - 1, i | 0));
    current = i;
    vessel.position.copy(v3(i, L.o_b_n));
    vessel.quaternion.copy(q4(i, L.q_b_n));
    var c = [0, 1, 2, 3].map(function (k) { return v3(i, L.crane_b, k); });
    placeCylinder(pedestal, c[0], c[1], 1.0);
    placeCylinder(boom, c[1], c[2], 0.55);
    placeCylinder(jib, c[2], c[3], 0.4);
    tac.position.copy(v3(i, L.o_t_n));
    tac.quaternion.copy(q4(i, L.q_t_n));
    var pc = v3(i, L.p_c_t), joints = [];
    for (var a = 0; a < 3; a++) {
      var knee = v3(i, L.knees_t, a), joint = pc.clone().add(rodOff[a]);
      joints.push(joint);
      placeCylinder(arms[a], pivots[a], knee, 0.12);
      var w = axes[a].clone().multiplyScalar(0.18);
      placeCylinder(rods[a][0], knee.clone().add(w), joint.clone().add(w), 0.05);
      placeCylinder(rods[a][1], knee.clone().sub(w), joint.clone().sub(w), 0.05);
      plateGeo.attributes.position.setXYZ(a, joint.x, joint.y, joint.z);
    }
    plateGeo.attributes.position.needsUpdate = true;
    plateGeo.computeVertexNormals();
    plateGeo.computeBoundingSphere();
    tcpMark.position.copy(pc);
    var pcn = v3(i, L.p_c_n);
    target.position.copy(v3(i, L.p_d_n));
    fillTrail(trailC, L.p_c_n, i);
    fillTrail(trailS, L.p_s_n, i);
    if (load) {
      var ln = v3(i, L.load_n);
      load.position.copy(ln);
      var wp = wire.geometry.attributes.position;
      wp.setXYZ(0, pcn.x, pcn.y, pcn.z); wp.setXYZ(1, ln.x, ln.y, ln.z); wp.needsUpdate = true;
    }
    if (el('follow').checked && lastTcp) {
      var d = pcn.clone().sub(lastTcp);
      camera.position.add(d); controls.target.add(d); controls.update();
    }
    lastTcp = pcn;
    if (waves && waves.visible) placeWaves(T[i]);
    setRo('ro-t', T[i].toFixed(3) + ' s', T[i]);
    setRo('ro-mode', D.mode_names[MODE[i]], D.mode_names[MODE[i]]);
    setRo('ro-faults', faultNames(FAULTS[i]), FAULTS[i]);
    el('ro-faults').className = 'v' + (FAULTS[i] ? ' faulty' : '');
    setRo('ro-sat', SAT[i] ? 'yes' : 'no', SAT[i]);
    el('ro-sat').className = 'v' + (SAT[i] ? ' faulty' : '');
    wsEdges.material.color.setHex(SAT[i] ? 0xff6a3d : 0x7fb2ff);
    setRo('ro-ec', (EC[i] * 1e3).toFixed(3) + ' mm', EC[i]);
    setRo('ro-es', (ES[i] * 1e3).toFixed(1) + ' mm', ES[i]);
    var slider = el('slider');
    if (+slider.value !== i) slider.value = String(i);
    drawCursor(i);
    if (!marks.cursor) marks.cursor = performance.now();
    render();
  }

  function resize() {
    var r = canvas.parentElement.getBoundingClientRect();
    renderer.setSize(r.width, r.height, false);
    camera.aspect = r.width / Math.max(r.height, 1);
    camera.updateProjectionMatrix();
    plotBg = null;
    if (current >= 0) { drawCursor(current); render(); }
  }
  function render() { renderer.render(scene, camera); }
  window.addEventListener('resize', resize);

  // --- playing --------------------------------------------------------------------------
  var playing = false, playT = 0, lastWall = 0;
  function setPlaying(on) {
    playing = on;
    el('play').innerHTML = on ? '&#10074;&#10074; pause' : '&#9654; play';
    if (on) { playT = T[current]; lastWall = performance.now(); if (current >= N - 1) playT = T[0]; requestAnimationFrame(tick); }
  }
  function tick(now) {
    if (!playing) return;
    playT += (now - lastWall) / 1000 * parseFloat(el('speed').value);
    lastWall = now;
    if (playT >= T[N - 1]) { show(N - 1); setPlaying(false); return; }
    show(indexAt(playT));
    requestAnimationFrame(tick);
  }
  el('play').addEventListener('click', function () { setPlaying(!playing); });
  var slider = el('slider');
  slider.max = String(N - 1);
  slider.addEventListener('input', function () { setPlaying(false); show(+slider.value); });
  el('workspace').addEventListener('change', function () { ws.visible = el('workspace').checked; render(); });
  el('trail').addEventListener('change', function () { trailC.visible = trailS.visible = el('trail').checked; render(); });
  function showWaves() {
    var on = !!waves && el('waves').checked;
    if (waves) waves.visible = on;
    sea.visible = !on;
    if (on) placeWaves(T[current]);
    render();
  }
  el('waves').disabled = !waves;
  el('waves').checked = !!waves;
  el('waves').addEventListener('change', showWaves);
  if (waves) sea.visible = false;
  window.addEventListener('keydown', function (ev) {
    if (ev.target.tagName === 'SELECT') return;
    if (ev.key === ' ') { ev.preventDefault(); setPlaying(!playing); }
    if (ev.key === 'ArrowRight') show(current + 1);
    if (ev.key === 'ArrowLeft') show(current - 1);
  });

  // --- start: at #t=SECONDS if the address asks, else where the page was made to open -----
  function hashTime() {
    var m = /[#&]t=([0-9.eE+-]+)/.exec(location.hash);
    return m && isFinite(parseFloat(m[1])) ? parseFloat(m[1]) : null;
  }
  var start = hashTime() === null ? D.start : indexAt(hashTime());
  window.addEventListener('hashchange', function () {
    if (hashTime() !== null) { setPlaying(false); show(indexAt(hashTime())); }
  });
  resize();
  marks.resized = performance.now();
  show(start);
  marks.shown = performance.now();

  // For tests and scripts: the state and where things are drawn (never used by the page).
  function worldOf(obj, p) { obj.updateMatrixWorld(true); return p.clone().applyMatrix4(obj.matrixWorld); }
  window.tacView = {
    count: N,
    times: T,
    index: function () { return current; },
    show: show,
    showTime: function (t) { show(indexAt(t)); },
    // The drawn sea's elevation zeta (m, up) at (x, y) in {n} at the cursor's time.
    seaHeight: function (x, y) { return zeta(x, y, T[current]); },
    // The drawn TCP (the plate mark's centre) in {n}, m.
    tcp: function () { var p = worldOf(tcpMark, new THREE.Vector3()); return [p.x, p.y, p.z]; },
    // The drawn knees in {n}, m (the arms' ends away from the pivots).
    knees: function () {
      return arms.map(function (a) { var p = worldOf(a, new THREE.Vector3(0, 0.5, 0)); return [p.x, p.y, p.z]; });
    },
    // The canvas box (CSS px) around the arms, rods and plate as drawn.
    armsBox: function () {
      var box = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity }, r = canvas.getBoundingClientRect();
      tac.updateMatrixWorld(true);
      [].concat(arms, rods[0], rods[1], rods[2], [plate]).forEach(function (o) {
        var g = o.geometry; g.computeBoundingBox();
        var b = g.boundingBox;
        for (var k = 0; k < 8; k++) {
          var p = new THREE.Vector3(k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y, k & 4 ? b.max.z : b.min.z)
            .applyMatrix4(o.matrixWorld).project(camera);
          var x = (p.x + 1) / 2 * r.width, y = (1 - p.y) / 2 * r.height;
          box.x0 = Math.min(box.x0, x); box.y0 = Math.min(box.y0, y); box.x1 = Math.max(box.x1, x); box.y1 = Math.max(box.y1, y);
        }
      });
      return box;
    },
    loadedMs: performance.now(),
    // Milliseconds since the navigation started at each stage of the load.
    marks: marks
  };
  document.body.setAttribute('data-ready', '1');
})();

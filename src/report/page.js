/*
 * page.js - report.html's script (inlined by html_page.c after three.js
 * and its OrbitControls).  Reads the page's data (the JSON block
 * #iso-data) and draws:
 *   - the 3D view: the body as a box (body.size, centred on the CG, or the
 *     mounts' bounding box), the CG, each isolator as three springs along
 *     its local axes (x red, y green, z blue) with its name, the boxes the
 *     design's bounds let each position take; orbit, pan, zoom and the
 *     three standard views;
 *   - the mode animation: the body displaced rigidly by phi_j sin(w t),
 *     scaled so that its largest point moves `amplitude` x 15 % of the
 *     model's size (one cycle per 1.5 s on screen, whatever the mode's
 *     frequency), the springs stretching with it; frequency, assigned DOF
 *     and KED shares beside it;
 *   - |T| of the six CG DOFs for base input along x, y, z, the band goals
 *     shaded, the modes marked, the values under the pointer; under it the
 *     transmitted force per G (|F| and its components), the same way;
 *   - each environment's curves (response), a sweep's frequency histograms
 *     and frequencies against each parameter (sweep, tolerance).
 * The location hash sets the state: #mode=2&t=0.1&paused&amp=0.5&view=top
 * (t: seconds on the animation clock).  #selftest runs the checks of
 * tests/html_check.sh and writes their results into #selftest-result.
 * Names are put in the page as text nodes only, never as markup.
 */
(function () {
  'use strict';
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message)); });
  var data = JSON.parse(document.getElementById('iso-data').textContent);
  var hash = {};
  location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
    if (!kv) return;
    var i = kv.indexOf('=');
    hash[decodeURIComponent(i < 0 ? kv : kv.slice(0, i))] = i < 0 ? '' : decodeURIComponent(kv.slice(i + 1));
  });
  document.body.className += ' has-js';
  var DOF = ['x', 'y', 'z', 'rx', 'ry', 'rz'];
  var COLORS = ['#d62728', '#2ca02c', '#1f77b4', '#ff7f0e', '#9467bd', '#8c564b'];
  var state = {
    mode: Math.min(6, Math.max(1, parseInt(hash.mode || '1', 10) || 1)),
    t: parseFloat(hash.t || '0') || 0,
    playing: !('paused' in hash),
    amp: hash.amp !== undefined ? Math.min(1, Math.max(0, parseFloat(hash.amp) || 0)) : 0.5,
    input: 'z'
  };
  var PERIOD = 1.5; /* seconds per cycle on screen */
  function el(id) { return document.getElementById(id); }
  function text(node, s) { node.textContent = s; return node; }

  /* ---- geometry --------------------------------------------------------- */
  var isos = data.isolators || [];
  var cg = data.cg;
  function bodyBox() {
    if (data.body_size) {
      var h = data.body_size.map(function (v) { return v / 2; });
      return { lo: [cg[0] - h[0], cg[1] - h[1], cg[2] - h[2]], hi: [cg[0] + h[0], cg[1] + h[1], cg[2] + h[2]] };
    }
    var lo = cg.slice(), hi = cg.slice();
    isos.forEach(function (m) {
      for (var a = 0; a < 3; a++) { lo[a] = Math.min(lo[a], m.position[a]); hi[a] = Math.max(hi[a], m.position[a]); }
    });
    return { lo: lo, hi: hi };
  }
  var box = bodyBox();
  var size = Math.max(box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]) || 1;
  (function padFlat() { /* a flat mount pattern still gets a body of some height */
    for (var a = 0; a < 3; a++)
      if (box.hi[a] - box.lo[a] < 0.1 * size) { box.lo[a] -= 0.05 * size; box.hi[a] += 0.05 * size; }
  })();
  var center = [0, 1, 2].map(function (a) { return (box.lo[a] + box.hi[a]) / 2; });

  /* rigid-body motion of point p for mode shape s scaled by k: t + theta x (p - cg) */
  function pointMotion(s, k, p) {
    var r = [p[0] - cg[0], p[1] - cg[1], p[2] - cg[2]];
    return [k * (s[0] + s[4] * r[2] - s[5] * r[1]),
            k * (s[1] + s[5] * r[0] - s[3] * r[2]),
            k * (s[2] + s[3] * r[1] - s[4] * r[0])];
  }
  /* the scale that moves the farthest point (mounts, box corners) amp x 15 % of size */
  function modeScale(s) {
    var pts = isos.map(function (m) { return m.position; });
    for (var c = 0; c < 8; c++)
      pts.push([c & 1 ? box.hi[0] : box.lo[0], c & 2 ? box.hi[1] : box.lo[1], c & 4 ? box.hi[2] : box.lo[2]]);
    var big = 0;
    pts.forEach(function (p) { var u = pointMotion(s, 1, p); big = Math.max(big, Math.hypot(u[0], u[1], u[2])); });
    return big > 0 ? 0.15 * size / big : 0;
  }

  /* ---- mode panel ------------------------------------------------------- */
  var modes = data.modes || [];
  function showMode() {
    var m = modes[state.mode - 1];
    if (!m) return;
    text(el('mode-number'), String(state.mode));
    text(el('mode-frequency'), m.frequency_text);
    text(el('mode-dof'), m.dof);
    var bars = el('ked-bars');
    bars.textContent = '';
    for (var k = 0; k < 6; k++) {
      var row = document.createElement('div'), track = document.createElement('div'), fill = document.createElement('div');
      row.className = 'bar';
      track.className = 'track';
      fill.className = 'fill' + (DOF[k] === m.dof ? ' assigned' : '');
      fill.style.width = (100 * Math.max(0, Math.min(1, m.ked[k]))).toFixed(1) + '%';
      track.appendChild(fill);
      row.appendChild(text(document.createElement('span'), DOF[k]));
      row.appendChild(track);
      row.appendChild(text(document.createElement('em'), (100 * m.ked[k]).toFixed(1) + ' %'));
      bars.appendChild(row);
    }
    var bs = el('mode-buttons').children;
    for (var i = 0; i < bs.length; i++) bs[i].className = i + 1 === state.mode ? 'on' : '';
  }
  function buildModeButtons() {
    var span = el('mode-buttons');
    modes.forEach(function (m, j) {
      var b = text(document.createElement('button'), String(j + 1));
      b.title = m.frequency_text + ' Hz';
      b.addEventListener('click', function () { selectMode(j + 1); });
      span.appendChild(b);
    });
  }
  function selectMode(j) { state.mode = j; state.t = 0; showMode(); render(); }

  /* ---- 3D view ---------------------------------------------------------- */
  var three = typeof THREE !== 'undefined' && THREE.WebGLRenderer;
  var renderer, scene, camera, controls, bodyGroup, springs = [];
  function v3(p) { return new THREE.Vector3(p[0], p[1], p[2]); }
  function label(name, p) {
    var c = document.createElement('canvas'), g = c.getContext('2d');
    c.width = 256; c.height = 64;
    g.font = '28px sans-serif'; g.fillStyle = '#222';
    g.fillText(name, 4, 40);
    var s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false }));
    s.scale.set(0.28 * size, 0.07 * size, 1);
    s.position.copy(v3(p));
    s.center.set(0, 0.5);
    return s;
  }
  function boxMesh(lo, hi, color, opacity) {
    var d = [0, 1, 2].map(function (a) { return Math.max(hi[a] - lo[a], 0.01 * size); });
    var geo = new THREE.BoxGeometry(d[0], d[1], d[2]);
    var g = new THREE.Group();
    var mesh = new THREE.Mesh(geo, new THREE.MeshLambertMaterial({ color: color, transparent: true, opacity: opacity, depthWrite: false }));
    g.add(mesh);
    g.add(new THREE.LineSegments(new THREE.EdgesGeometry(geo), new THREE.LineBasicMaterial({ color: color })));
    g.position.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
    return g;
  }
  var COILS = 6, SPRING_PTS = 2 * COILS + 3;
  /* a zigzag from a to b (model frame) with its width across the axis */
  function springPoints(a, b, side, out) {
    for (var i = 0; i < SPRING_PTS; i++) {
      var f = i / (SPRING_PTS - 1), w = (i === 0 || i === SPRING_PTS - 1) ? 0 : (i % 2 ? 1 : -1) * 0.02 * size;
      for (var c = 0; c < 3; c++) out[3 * i + c] = a[c] + (b[c] - a[c]) * f + side[c] * w;
    }
  }
  function buildSprings() {
    isos.forEach(function (m) {
      for (var k = 0; k < 3; k++) {
        var ax = m.axes[k], side = m.axes[(k + 1) % 3], L = 0.12 * size;
        var anchor = [m.position[0] - L * ax[0], m.position[1] - L * ax[1], m.position[2] - L * ax[2]];
        var pos = new Float32Array(3 * SPRING_PTS);
        var geo = new THREE.BufferGeometry();
        geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
        var line = new THREE.Line(geo, new THREE.LineBasicMaterial({ color: COLORS[k] }));
        scene.add(line);
        springs.push({ anchor: anchor, at: m.position, side: side, pos: pos, geo: geo });
        var foot = new THREE.Mesh(new THREE.BoxGeometry(0.02 * size, 0.02 * size, 0.02 * size), new THREE.MeshBasicMaterial({ color: 0x555555 }));
        foot.position.copy(v3(anchor));
        scene.add(foot);
      }
      scene.add(label(m.name, [m.position[0], m.position[1], m.position[2] + 0.05 * size]));
    });
  }
  function axisLine(pair, color, name, end) { /* [point, direction]: the crank axis, the TRA; its label at end +1 or -1 */
    if (!pair) return;
    var p = pair[0], d = pair[1], n = Math.hypot(d[0], d[1], d[2]) || 1, h = size / n;
    var geo = new THREE.BufferGeometry().setFromPoints([v3([p[0] - h * d[0], p[1] - h * d[1], p[2] - h * d[2]]), v3([p[0] + h * d[0], p[1] + h * d[1], p[2] + h * d[2]])]);
    scene.add(new THREE.Line(geo, new THREE.LineDashedMaterial({ color: color, dashSize: 0.03 * size, gapSize: 0.02 * size })).computeLineDistances());
    var e = 1.05 * end * h;
    scene.add(label(name, [p[0] + e * d[0], p[1] + e * d[1], p[2] + e * d[2]]));
  }
  function buildScene() {
    var host = el('scene');
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(host.clientWidth, host.clientHeight);
    renderer.setClearColor(0xfafafa);
    host.appendChild(renderer.domElement);
    scene = new THREE.Scene();
    scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    var sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(1, -2, 3);
    scene.add(sun);
    camera = new THREE.PerspectiveCamera(35, host.clientWidth / host.clientHeight, size / 100, size * 100);
    camera.up.set(0, 0, 1);
    controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.addEventListener('change', function () { if (!state.playing) render(); });
    bodyGroup = new THREE.Group();
    var inner = new THREE.Group(); /* the body in coordinates about the CG */
    inner.add(boxMesh(box.lo, box.hi, 0x4682b4, 0.25));
    var cgBall = new THREE.Mesh(new THREE.SphereGeometry(0.025 * size, 16, 12), new THREE.MeshLambertMaterial({ color: 0xcc2222 }));
    cgBall.position.copy(v3(cg));
    inner.add(cgBall);
    inner.position.set(-cg[0], -cg[1], -cg[2]);
    bodyGroup.add(inner);
    bodyGroup.position.copy(v3(cg));
    scene.add(bodyGroup);
    scene.add(label('CG', [cg[0] + 0.03 * size, cg[1], cg[2]]));
    (data.bounds || []).forEach(function (b) { scene.add(boxMesh(b.lo, b.hi, 0xe6a117, 0.18)); });
    buildSprings();
    axisLine(data.crank_axis, 0x7f3fbf, 'crank axis', 1);
    axisLine(data.tra, 0x3f7f3f, 'TRA', -1);
    var axes = new THREE.AxesHelper(0.25 * size);
    axes.position.set(box.lo[0] - 0.15 * size, box.lo[1] - 0.15 * size, box.lo[2] - 0.15 * size);
    scene.add(axes);
    setView(hash.view || 'iso');
  }
  function setView(name) {
    var d = 2.2 * size, dirs = { front: [0, -1, 0], side: [1, 0, 0], top: [0, 0, 1], iso: [0.9, -1.3, 0.8] };
    var v = dirs[name] || dirs.iso, n = Math.hypot(v[0], v[1], v[2]);
    if (name === 'top') camera.up.set(0, 1, 0); else camera.up.set(0, 0, 1);
    camera.position.set(center[0] + d * v[0] / n, center[1] + d * v[1] / n, center[2] + d * v[2] / n);
    controls.target.copy(v3(center));
    controls.update();
    render();
  }
  /* the body and springs at the state's time */
  function pose() {
    var m = modes[state.mode - 1];
    var s = m ? m.shape : [0, 0, 0, 0, 0, 0];
    var k = state.amp * modeScale(s) * Math.sin(2 * Math.PI * state.t / PERIOD);
    bodyGroup.position.set(cg[0] + k * s[0], cg[1] + k * s[1], cg[2] + k * s[2]);
    var th = new THREE.Vector3(k * s[3], k * s[4], k * s[5]), ang = th.length();
    bodyGroup.quaternion.setFromAxisAngle(ang > 0 ? th.clone().divideScalar(ang) : new THREE.Vector3(1, 0, 0), ang);
    bodyGroup.updateMatrixWorld(true);
    springs.forEach(function (sp) {
      /* the mount point moves with the body: the same rigid transform */
      var p = v3([sp.at[0] - cg[0], sp.at[1] - cg[1], sp.at[2] - cg[2]]).applyQuaternion(bodyGroup.quaternion).add(bodyGroup.position);
      springPoints(sp.anchor, [p.x, p.y, p.z], sp.side, sp.pos);
      sp.geo.attributes.position.needsUpdate = true;
      sp.geo.computeBoundingSphere();
    });
  }
  function render() {
    if (!three) return;
    pose();
    renderer.render(scene, camera);
  }
  var last = null;
  function tick(now) {
    if (state.playing) {
      if (last !== null) state.t += (now - last) / 1000;
      render();
    }
    last = now;
    requestAnimationFrame(tick);
  }

  /* ---- curves ------------------------------------------------------------ */
  var SVGNS = 'http://www.w3.org/2000/svg';
  function svgEl(name, attrs, parent) {
    var e = document.createElementNS(SVGNS, name);
    for (var a in attrs) e.setAttribute(a, attrs[a]);
    if (parent) parent.appendChild(e);
    return e;
  }
  /* A plot into host: x (ascending), series [{y, name, color}], o: logx,
   * logy, bands [{lo, hi, label}], marks [{x, label}], xlabel.  Hover shows
   * every series' value at the nearest x. */
  function plot(host, x, series, o) {
    host.textContent = '';
    var W = 1000, H = 380, L = 70, R = 130, T = 14, B = 40;
    var svg = svgEl('svg', { viewBox: '0 0 ' + W + ' ' + H, preserveAspectRatio: 'none' }, host);
    var n = x.length, ymin = Infinity, ymax = -Infinity;
    series.forEach(function (sr) { sr.y.forEach(function (v) { if (v !== null && (!o.logy || v > 0)) { ymin = Math.min(ymin, v); ymax = Math.max(ymax, v); } }); });
    if (!(ymax >= ymin)) { ymin = o.logy ? 1e-3 : -1; ymax = 1; }
    var fx = o.logx ? Math.log10 : function (v) { return v; }, fy = o.logy ? Math.log10 : function (v) { return v; };
    var x0 = fx(x[0]), x1 = fx(x[n - 1]), y0, y1;
    if (o.logy) { y1 = Math.ceil(Math.log10(ymax)); y0 = Math.max(Math.floor(Math.log10(ymin)), y1 - 6); }
    else { var pad = 0.05 * (ymax - ymin || 1); y0 = ymin - pad; y1 = ymax + pad; }
    if (!(x1 > x0)) x1 = x0 + 1;
    function X(v) { return L + (W - L - R) * (fx(v) - x0) / (x1 - x0); }
    function Y(v) { var t = fy(o.logy ? Math.max(v, Math.pow(10, y0)) : v); return T + (H - T - B) * (y1 - t) / (y1 - y0); }
    (o.bands || []).forEach(function (b) {
      var a0 = X(Math.max(b.lo, x[0])), a1 = X(Math.min(b.hi, x[n - 1]));
      if (a1 > a0) text(svgEl('title', {}, svgEl('rect', { x: a0, y: T, width: a1 - a0, height: H - T - B, fill: '#9fd49f', 'fill-opacity': 0.35 }, svg)), b.label);
    });
    function ticks(lo, hi, log) {
      var out = [];
      if (log) { for (var d = Math.ceil(lo); d <= hi; d++) out.push(Math.pow(10, d)); return out; }
      var step = Math.pow(10, Math.floor(Math.log10((hi - lo) / 5))), k = (hi - lo) / step;
      step *= k > 25 ? 5 : k > 10 ? 2 : 1;
      for (var v = Math.ceil(lo / step) * step; v <= hi; v += step) out.push(Math.abs(v) < step / 1e6 ? 0 : v);
      return out;
    }
    ticks(x0, x1, o.logx).forEach(function (v) {
      svgEl('line', { x1: X(v), x2: X(v), y1: T, y2: H - B, stroke: '#ddd' }, svg);
      text(svgEl('text', { x: X(v), y: H - B + 16, 'text-anchor': 'middle', 'font-size': 12 }, svg), String(+v.toPrecision(6)));
    });
    ticks(y0, y1, o.logy).forEach(function (v) {
      svgEl('line', { x1: L, x2: W - R, y1: Y(v), y2: Y(v), stroke: '#ddd' }, svg);
      text(svgEl('text', { x: L - 6, y: Y(v) + 4, 'text-anchor': 'end', 'font-size': 12 }, svg), o.logy ? '1e' + Math.round(Math.log10(v)) : String(+v.toPrecision(6)));
    });
    (o.marks || []).forEach(function (m) {
      if (m.x > x[0] && m.x < x[n - 1]) {
        svgEl('line', { x1: X(m.x), x2: X(m.x), y1: T, y2: H - B, stroke: '#888', 'stroke-dasharray': '4 3' }, svg);
        text(svgEl('text', { x: X(m.x) + 2, y: T + 12, 'font-size': 11, fill: '#555' }, svg), m.label);
      }
    });
    series.forEach(function (sr, k) {
      var d = '';
      sr.y.forEach(function (v, i) {
        if (v === null || (o.logy && v <= 0)) return;
        var px = X(x[i]).toFixed(1) + ' ' + Y(v).toFixed(1);
        d += o.points ? 'M' + px + 'h0.1' : (d ? 'L' : 'M') + px;
      });
      svgEl('path', { d: d, fill: 'none', stroke: sr.color, 'stroke-width': o.points ? 4 : 1.6, 'stroke-linecap': 'round' }, svg);
      svgEl('line', { x1: W - R + 10, x2: W - R + 34, y1: T + 16 * k + 8, y2: T + 16 * k + 8, stroke: sr.color, 'stroke-width': 2 }, svg);
      text(svgEl('text', { x: W - R + 40, y: T + 16 * k + 12, 'font-size': 12 }, svg), sr.name);
    });
    svgEl('rect', { x: L, y: T, width: W - L - R, height: H - T - B, fill: 'none', stroke: '#333' }, svg);
    text(svgEl('text', { x: (L + W - R) / 2, y: H - 6, 'text-anchor': 'middle', 'font-size': 12 }, svg), o.xlabel);
    var cursor = svgEl('line', { y1: T, y2: H - B, stroke: '#000', visibility: 'hidden' }, svg);
    var hover = document.createElement('div');
    hover.className = 'hover';
    host.appendChild(hover);
    svg.addEventListener('mousemove', function (ev) {
      var r = svg.getBoundingClientRect(), px = (ev.clientX - r.left) * W / r.width, best = -1, bd = Infinity;
      for (var i = 0; i < n; i++) { var dd = Math.abs(X(x[i]) - px); if (dd < bd) { bd = dd; best = i; } }
      if (best < 0) return;
      cursor.setAttribute('x1', X(x[best])); cursor.setAttribute('x2', X(x[best])); cursor.setAttribute('visibility', 'visible');
      text(hover, x[best].toPrecision(4) + ': ' + series.map(function (sr) { return sr.name + ' ' + (sr.y[best] === null ? '-' : sr.y[best].toPrecision(4)); }).join(', '));
    });
  }
  function drawCurves() {
    var host = el('plot'), cv = data.curves;
    if (!cv) { host.textContent = ''; host.appendChild(text(document.createElement('p'), 'No damping section: no transmissibility curves.')); hideForce(); return; }
    plot(host, cv.f, cv[state.input].map(function (y, k) { return { y: y, name: DOF[k], color: COLORS[k] }; }), {
      logx: true, logy: true, bands: data.bands,
      marks: modes.map(function (m, j) { return { x: m.frequency_hz, label: String(j + 1) }; }),
      xlabel: 'frequency (Hz); |T| of the CG DOFs, base input along ' + state.input
    });
    var fc = cv.force, fh = el('force-plot');
    if (!fc) { hideForce(); return; }
    el('force-heading').hidden = false; fh.hidden = false;
    plot(fh, cv.f, fc[state.input].map(function (y, k) { return { y: y, name: FORCE[k], color: k ? COLORS[k - 1] : '#000' }; }), {
      logx: true, logy: true, bands: data.bands,
      marks: modes.map(function (m, j) { return { x: m.frequency_hz, label: String(j + 1) }; }),
      xlabel: 'frequency (Hz); transmitted force (' + fc.unit + ') into the structure per G of base input along ' + state.input
    });
  }
  var FORCE = ['|F|', 'Fx', 'Fy', 'Fz'];
  /* nothing to draw (no damping, or no force curves): no empty heading */
  function hideForce() { el('force-plot').textContent = ''; el('force-plot').hidden = true; el('force-heading').hidden = true; }
  /* each environment's curves (response): the input and the CG DOFs */
  function drawEnvironments() {
    var envs = data.environments || [], host = el('env-plots');
    if (!envs.length || !host) return;
    el('environments').hidden = false;
    envs.forEach(function (e) {
      host.appendChild(text(document.createElement('h3'), e.name + ' (' + e.kind + ')'));
      var div = document.createElement('div');
      div.className = 'plot';
      host.appendChild(div);
      if (!e.x) { div.appendChild(text(document.createElement('p'), 'No curve (static).')); return; }
      var series = e.cg.map(function (y, k) { return { y: y, name: DOF[k], color: COLORS[k] }; });
      series.push({ y: e.input, name: 'input', color: '#000' });
      plot(div, e.x, series, { logx: e.log, logy: e.log, xlabel: e.xlabel, marks: e.log ? modes.map(function (m, j) { return { x: m.frequency_hz, label: String(j + 1) }; }) : [] });
    });
  }

  /* a sweep's cases: a histogram per frequency, the frequencies against each parameter */
  function drawSweep() {
    var sw = data.sweep, host = el('sweep-plots');
    if (!sw || !host) return;
    el('sweep').hidden = false;
    var note = sw.shown_every > 1 ? ' (' + Math.ceil(sw.cases / sw.shown_every) + ' of ' + sw.cases + ' cases shown: one in ' + sw.shown_every + ')' : ' (' + sw.cases + ' cases)';
    var lo = Infinity, hi = -Infinity, NB = 40;
    sw.f.forEach(function (col) { col.forEach(function (v) { if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }); });
    if (!(hi >= lo)) return;
    if (hi === lo) { lo -= 0.5; hi += 0.5; }
    var xs = [], w = (hi - lo) / NB;
    for (var b = 0; b < NB; b++) xs.push(lo + (b + 0.5) * w);
    var hist = sw.f.map(function (col, j) {
      var c = xs.map(function () { return 0; });
      col.forEach(function (v) { if (v !== null) c[Math.min(NB - 1, Math.floor((v - lo) / w))]++; });
      return { y: c, name: 'f' + (j + 1), color: COLORS[j] };
    });
    host.appendChild(text(document.createElement('h3'), 'Natural frequencies' + note));
    var div = document.createElement('div');
    div.className = 'plot';
    host.appendChild(div);
    plot(div, xs, hist, { xlabel: 'frequency (Hz); cases per bin of ' + w.toPrecision(3) + ' Hz' });
    sw.parameters.forEach(function (p) {
      var idx = p.values.map(function (v, i) { return i; }).filter(function (i) { return p.values[i] !== null; });
      idx.sort(function (a, b) { return p.values[a] - p.values[b]; });
      host.appendChild(text(document.createElement('h3'), 'Frequencies against ' + p.name + note));
      var d2 = document.createElement('div');
      d2.className = 'plot';
      host.appendChild(d2);
      plot(d2, idx.map(function (i) { return p.values[i]; }), sw.f.map(function (col, j) {
        return { y: idx.map(function (i) { return col[i]; }), name: 'f' + (j + 1), color: COLORS[j] };
      }), { points: true, xlabel: p.name + '; frequencies (Hz)' });
    });
  }

  /* a trade-off's points (pareto): objective 2 against objective 1, the
   * front joined by a line, dominated points apart */
  function drawTradeoff() {
    var pa = data.pareto, host = el('tradeoff-plot');
    if (!pa || !host) return;
    el('tradeoff').hidden = false;
    var pts = pa.points.filter(function (p) { return p.a !== null && p.b !== null; });
    pts.sort(function (p, q) { return p.a - q.a; });
    if (!pts.length) return;
    plot(host, pts.map(function (p) { return p.a; }), [
      { y: pts.map(function (p) { return p.front ? p.b : null; }), name: 'front', color: COLORS[2] },
      { y: pts.map(function (p) { return p.front ? null : p.b; }), name: 'dominated', color: '#999' }
    ], { points: true, xlabel: pa.names[0] + '; vertical: ' + pa.names[1] });
  }

  /* ---- controls and start -------------------------------------------------- */
  function wire() {
    Array.prototype.forEach.call(document.querySelectorAll('button[data-view]'), function (b) {
      b.addEventListener('click', function () { if (three) setView(b.getAttribute('data-view')); });
    });
    Array.prototype.forEach.call(document.querySelectorAll('button[data-input]'), function (b) {
      b.addEventListener('click', function () { state.input = b.getAttribute('data-input'); drawCurves(); });
    });
    var play = el('play'), amp = el('amplitude');
    text(play, state.playing ? 'pause' : 'play');
    play.addEventListener('click', function () { state.playing = !state.playing; text(play, state.playing ? 'pause' : 'play'); render(); });
    amp.value = String(state.amp);
    amp.addEventListener('input', function () { state.amp = parseFloat(amp.value); render(); });
  }
  /* #selftest: the checks tests/html_check.sh reads back from the DOM */
  function pixels() {
    var gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var px = new Uint8Array(4 * w * h), seen = {}, n = 0, hsh = 0;
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    for (var i = 0; i < px.length; i += 4) {
      var c = (px[i] << 16) | (px[i + 1] << 8) | px[i + 2];
      if (!seen[c]) { seen[c] = 1; n++; }
      hsh = (Math.imul(hsh, 31) + c) | 0;
    }
    return { colours: n, hash: hsh };
  }
  function selftest() {
    var out = [];
    state.playing = false;
    for (var j = 1; j <= modes.length; j++) {
      selectMode(j);
      out.push('mode ' + j + ' ' + el('mode-frequency').textContent);
    }
    if (three) {
      state.mode = 2; state.amp = 1;
      state.t = 0.1; render(); var a = pixels();
      state.t = 0.1; render(); var b = pixels();
      state.t = 0.45; render(); var c = pixels();
      out.push('colours ' + a.colours);
      out.push('paused_same ' + (a.hash === b.hash ? 1 : 0));
      if (modes.length) out.push('animated_differs ' + (a.hash !== c.hash ? 1 : 0));
    } else {
      out.push('no_webgl 1');
    }
    Array.prototype.forEach.call(document.querySelectorAll('#report table'), function (t) {
      var sec = t.getAttribute('data-section');
      Array.prototype.forEach.call(t.querySelectorAll('tbody tr, tr'), function (tr) {
        if (tr.parentNode.tagName === 'THEAD') return;
        var cells = Array.prototype.map.call(tr.children, function (td) { return td.textContent.replace(/\s+/g, '_') || '-'; });
        out.push('row ' + sec.replace(/\s+/g, '_') + ' ' + cells.join(' '));
      });
    });
    if (data.curves && data.curves.force) {
      var fz = data.curves.force[state.input][0][0];
      out.push('force_plot ' + el('force-plot').querySelectorAll('path').length + ' ' + fz + ' ' + data.curves.force.weight);
    }
    out.push('force_heading ' + (el('force-heading').hidden || el('curves').hidden ? 'hidden' : 'shown'));
    if (data.pareto) out.push('tradeoff ' + data.pareto.points.length + ' ' + (el('tradeoff').hidden ? 'hidden' : 'shown') + ' ' + el('tradeoff-plot').querySelectorAll('path').length);
    errors.forEach(function (e) { out.push('error ' + e); });
    out.push('done');
    var res = el('selftest-result');
    res.textContent = out.join('\n');
    res.hidden = false;
  }
  try {
    buildModeButtons();
    wire();
    showMode();
    if (modes.length) drawCurves();
    else { el('curves').hidden = true; el('mode-info').hidden = true; el('play').parentNode.hidden = true; el('mode-buttons').parentNode.hidden = true; }
    drawEnvironments();
    drawSweep();
    drawTradeoff();
    if (three) buildScene();
    else text(el('scene'), 'The 3D view was not built in (no three.js when isolayout was built).');
  } catch (e) {
    errors.push(String(e && e.message));
    throw e;
  }
  if ('selftest' in hash) selftest();
  else { render(); requestAnimationFrame(tick); }
})();

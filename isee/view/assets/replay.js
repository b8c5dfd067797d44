// isee replay viewer: plays back one recorded episode ("isee.replay" version 1 data, see
// docs/viewing.md) as a three.js scene with a timeline, charts of the recorded series with a time
// cursor, and the network drawing shaded by every neuron's output at the shown tick.
//
// Needs the globals THREE (r111) with THREE.OrbitControls and Chart (3.x); errors.js (optional)
// collects errors into #isee-errors. Public API, window.IseeReplay:
//   mount(rootElement, data[, options]) builds a viewer inside rootElement and returns it;
//     options: {t: seconds (start paused there; otherwise it plays from 0 unless autoplay: false),
//     view: 'follow'|'orbit'|'side'|'top', header: false (no title line), url: false (ignore the
//     page's ?t= and &view=)}. The returned object has seek/play/pause/tick/time/is_playing/
//     set_view/set_speed/scene_body_count/frames for that viewer.
//   seek(seconds), play(), pause(), tick(), is_playing(), set_view(name), set_speed(factor),
//   scene_body_count(), viewers: act on the page's first viewer (the one #isee-state follows).
//   seek pauses and shows tick round(seconds / control period), clamped to the recording.
//   ready: true (and document.body.dataset.iseeReady = "1") once every mounted viewer has rendered.
// Every element with a data-isee-replay attribute is mounted at DOMContentLoaded with the JSON of
// the element whose id is the attribute's value.
//
// Inlined into a <script> element: this file never contains a less-than sign followed by a slash.
(function () {
  'use strict';

  const SPEEDS = [0.25, 0.5, 1, 2, 4];
  const VIEWS = ['follow', 'orbit', 'side', 'top'];
  const VIEW_NAMES = {follow: 'follow', orbit: 'orbit (free)', side: 'side', top: 'top'};
  const PALETTE = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f',
                   '#bcbd22', '#17becf'];
  // Role hues of the network drawing (thesis Fig. 2.2: input red, hidden blue, output green).
  const ROLE_RGB = {INPUT: [220, 38, 38], HIDDEN: [37, 99, 235], OUTPUT: [22, 153, 70]};
  const NAMED_RGB = {red: ROLE_RGB.INPUT, blue: ROLE_RGB.HIDDEN, green: ROLE_RGB.OUTPUT};
  const LOW_RGB = [250, 250, 250];  // fill at output -1; the role hue at +1
  const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, "Noto Sans", sans-serif';
  const PAW_ON_COLOUR = 0xff8a1f;

  const viewers = [];
  let stateElement = null;
  let activeViewer = null;
  let mountCount = 0;

  // ---------------------------------------------------------------- helpers

  function reportError(message) {
    if (window.IseeErrors && typeof window.IseeErrors.report === 'function') window.IseeErrors.report(message);
    else if (window.console) window.console.error(message);
  }

  function make(tag, className, parent, text) {
    const e = document.createElement(tag);
    if (className) e.className = className;
    if (text !== undefined && text !== null) e.textContent = String(text);
    if (parent) parent.appendChild(e);
    return e;
  }

  const LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

  function decodeBytes(text, what) {
    if (typeof text !== 'string') throw new Error(what + ': expected a base64 string');
    let binary;
    try {
      binary = atob(text);
    } catch (e) {
      throw new Error(what + ': not valid base64');
    }
    const n = binary.length;
    const bytes = new Uint8Array(n);
    for (let i = 0; i < n; i++) bytes[i] = binary.charCodeAt(i);
    return bytes;
  }

  function decodeFloats(text, width, what) {
    const bytes = decodeBytes(text, what);
    if (bytes.length % width) throw new Error(what + ': ' + bytes.length + ' bytes is not a whole number of float' + (width * 8));
    const n = bytes.length / width;
    if (LITTLE_ENDIAN) return width === 8 ? new Float64Array(bytes.buffer) : new Float32Array(bytes.buffer);
    const view = new DataView(bytes.buffer);
    const out = width === 8 ? new Float64Array(n) : new Float32Array(n);
    for (let i = 0; i < n; i++) out[i] = width === 8 ? view.getFloat64(i * 8, true) : view.getFloat32(i * 4, true);
    return out;
  }

  function finite(x, fallback) {
    return typeof x === 'number' && isFinite(x) ? x : fallback;
  }

  function vec3(a, fallback) {
    return Array.isArray(a) && a.length >= 3 ? [finite(a[0], 0), finite(a[1], 0), finite(a[2], 0)] : fallback;
  }

  function formatSeconds(t) {
    return t.toFixed(3) + ' s';
  }

  function seriesColour(i, n) {
    if (n <= PALETTE.length) return PALETTE[i];
    return 'hsl(' + Math.round((i * 360) / n) + ', 62%, 45%)';
  }

  function rgbText(c) {
    return 'rgb(' + Math.round(c[0]) + ',' + Math.round(c[1]) + ',' + Math.round(c[2]) + ')';
  }

  function mix(a, b, s) {
    return [a[0] + (b[0] - a[0]) * s, a[1] + (b[1] - a[1]) * s, a[2] + (b[2] - a[2]) * s];
  }

  function luminance(c) {
    return (0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]) / 255;
  }

  let colourContext = null;
  function parseColour(text) {
    if (!text) return null;
    const key = String(text).trim().toLowerCase();
    if (NAMED_RGB[key]) return NAMED_RGB[key];
    if (!colourContext) colourContext = document.createElement('canvas').getContext('2d');
    if (!colourContext) return null;
    colourContext.fillStyle = '#000000';
    colourContext.fillStyle = key;
    const hex = colourContext.fillStyle;
    const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(hex);
    return m ? [parseInt(m[1], 16), parseInt(m[2], 16), parseInt(m[3], 16)] : null;
  }

  function urlOptions() {
    const out = {};
    let params;
    try {
      params = new URLSearchParams(window.location.search);
    } catch (e) {
      return out;
    }
    if (params.has('t')) {
      const t = parseFloat(params.get('t'));
      if (isFinite(t)) out.t = t;
      else reportError('URL parameter t=' + params.get('t') + ' is not a number of seconds');
    }
    if (params.has('view')) {
      const v = params.get('view');
      if (VIEWS.indexOf(v) >= 0) out.view = v;
      else reportError('URL parameter view=' + v + ' is not one of ' + VIEWS.join(', '));
    }
    return out;
  }

  function updateReady() {
    const ready = viewers.length > 0 && viewers.every(function (v) { return v.rendered; });
    if (ready && !api.ready && window.performance && performance.mark) {
      try { performance.mark('isee-ready'); } catch (e) { /* old browsers */ }
    }
    api.ready = ready;
    if (ready && document.body) document.body.dataset.iseeReady = '1';
  }

  function ensureStateElement() {
    if (stateElement && stateElement.isConnected) return stateElement;
    stateElement = document.getElementById('isee-state');
    if (!stateElement) {
      stateElement = document.createElement('script');
      stateElement.type = 'application/json';
      stateElement.id = 'isee-state';
      document.body.appendChild(stateElement);
    }
    return stateElement;
  }

  // ---------------------------------------------------------------- the data

  function decodeReplay(data) {
    if (!data || typeof data !== 'object') throw new Error('replay data is not a JSON object');
    if (data.format !== 'isee.replay') throw new Error('replay data has format ' + JSON.stringify(data.format) + ', expected "isee.replay"');
    if (data.version !== 1) reportError('replay data has version ' + JSON.stringify(data.version) + '; this viewer reads version 1');
    const period = data.control_period_s;
    if (!(typeof period === 'number' && period > 0)) throw new Error('replay data: control_period_s must be a positive number');
    const ticks = data.ticks;
    if (!(Number.isInteger(ticks) && ticks >= 1)) throw new Error('replay data: ticks must be a positive integer');
    const bodies = Array.isArray(data.bodies) ? data.bodies : [];
    if (!bodies.length) throw new Error('replay data has no bodies');
    const nb = bodies.length;
    if (!data.poses) throw new Error('replay data has no poses');
    const pos = decodeFloats(data.poses.pos, 8, 'poses.pos');
    const quat = decodeFloats(data.poses.quat, 4, 'poses.quat');
    if (pos.length !== ticks * nb * 3)
      throw new Error('poses.pos has ' + pos.length + ' numbers, expected ticks x bodies x 3 = ' + ticks * nb * 3);
    if (quat.length !== ticks * nb * 4)
      throw new Error('poses.quat has ' + quat.length + ' numbers, expected ticks x bodies x 4 = ' + ticks * nb * 4);

    const contacts = {};
    (Array.isArray(data.contacts) ? data.contacts : []).forEach(function (c, i) {
      try {
        const on = decodeBytes(c.on, 'contacts[' + i + '].on');
        if (on.length !== ticks) throw new Error('contacts[' + i + '] (' + c.paw + ') has ' + on.length + ' ticks, expected ' + ticks);
        contacts[c.paw] = on;
      } catch (e) {
        reportError(e.message);
      }
    });

    const charts = [];
    (Array.isArray(data.charts) ? data.charts : []).forEach(function (c, ci) {
      const series = [];
      (Array.isArray(c.series) ? c.series : []).forEach(function (s, si) {
        const what = 'charts[' + ci + '].series[' + si + '] (' + s.name + ')';
        try {
          const v = decodeFloats(s.data, 4, what);
          if (v.length !== ticks) throw new Error(what + ' has ' + v.length + ' values, expected ' + ticks);
          series.push({name: String(s.name), values: v});
        } catch (e) {
          reportError(e.message);
        }
      });
      charts.push({title: String(c.title || 'Chart ' + (ci + 1)), unit: c.unit ? String(c.unit) : '', series: series});
    });

    let network = null;
    if (data.network && typeof data.network.svg === 'string') {
      const neurons = [];
      (Array.isArray(data.network.neurons) ? data.network.neurons : []).forEach(function (n, i) {
        const what = 'network.neurons[' + i + '] (n' + n.id + ')';
        try {
          const v = decodeFloats(n.data, 4, what);
          if (v.length !== ticks) throw new Error(what + ' has ' + v.length + ' values, expected ' + ticks);
          neurons.push({id: n.id, name: n.name || '', role: String(n.role || '').toUpperCase(), values: v});
        } catch (e) {
          reportError(e.message);
        }
      });
      network = {svg: data.network.svg, neurons: neurons};
    }

    return {
      raw: data, period: period, ticks: ticks, bodies: bodies, nb: nb, pos: pos, quat: quat, contacts: contacts,
      charts: charts, network: network, barriers: Array.isArray(data.barriers) ? data.barriers : []
    };
  }

  // ---------------------------------------------------------------- the 3-D scene

  function geometryClass(name) {
    return THREE[name + 'BufferGeometry'] || THREE[name + 'Geometry'];
  }

  function capsuleGeometry(radius, length) {
    // A lathe profile: bottom half sphere, straight part, top half sphere, around Y.
    const points = [];
    const n = 10;
    for (let i = 0; i <= n; i++) {
      const a = -Math.PI / 2 + (i / n) * (Math.PI / 2);
      points.push(new THREE.Vector2(Math.max(1e-6, radius * Math.cos(a)), -length / 2 + radius * Math.sin(a)));
    }
    for (let i = 0; i <= n; i++) {
      const a = (i / n) * (Math.PI / 2);
      points.push(new THREE.Vector2(Math.max(1e-6, radius * Math.cos(a)), length / 2 + radius * Math.sin(a)));
    }
    const Lathe = geometryClass('Lathe');
    return new Lathe(points, 24);
  }

  // The three.js geometry of an isee geom, in the geom's own frame (cylinder/capsule axis = local Z).
  function geomGeometry(g) {
    const size = Array.isArray(g.size) ? g.size : [];
    let geometry;
    switch (g.type) {
      case 'box':
        geometry = new (geometryClass('Box'))(finite(size[0], 0.01), finite(size[1], 0.01), finite(size[2], 0.01));
        break;
      case 'sphere':
        geometry = new (geometryClass('Sphere'))(finite(size[0], 0.01), 24, 16);
        break;
      case 'capsule':
        geometry = capsuleGeometry(finite(size[0], 0.01), finite(size[1], 0));
        geometry.rotateX(Math.PI / 2);
        break;
      case 'cylinder':
        geometry = new (geometryClass('Cylinder'))(finite(size[0], 0.01), finite(size[0], 0.01), finite(size[1], 0.01), 24);
        geometry.rotateX(Math.PI / 2);
        break;
      default:
        return null;
    }
    return geometry;
  }

  // One metre of floor: 10 cm lines and the 1 m line on the tile's border.
  function gridTexture() {
    const n = 512;
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = n;
    const g = canvas.getContext('2d');
    if (!g) return null;
    g.fillStyle = '#c9cecb';
    g.fillRect(0, 0, n, n);
    g.fillStyle = '#aeb5b2';
    for (let i = 1; i < 10; i++) {
      const p = Math.round((i * n) / 10);
      g.fillRect(p - 1, 0, 2, n);
      g.fillRect(0, p - 1, n, 2);
    }
    g.fillStyle = '#7f888e';
    const w = 2;
    g.fillRect(0, 0, w, n);
    g.fillRect(n - w, 0, w, n);
    g.fillRect(0, 0, n, w);
    g.fillRect(0, n - w, n, w);
    const texture = new THREE.CanvasTexture(canvas);
    texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
    return texture;
  }

  // ---------------------------------------------------------------- the viewer

  function Viewer(root, data, options) {
    this.root = root;
    this.options = options || {};
    this.d = decodeReplay(data);
    this.tick = -1;
    this.playing = false;
    this.playTime = 0;
    this.lastNow = null;
    this.speed = 1;
    this.loop = false;
    this.view = 'follow';
    this.rendered = false;
    this.frameRequest = 0;
    this.frames = 0;
    this.quality = 'full';
    this.index = mountCount++;
    this.isPrimary = viewers.length === 0 && this.options.state !== false;
    this.charts = [];
    this.nodes = [];
    this.pawMeshes = {};
    this.pawChips = {};
    this.hovered = null;
    this.three = null;
    this.duration = (this.d.ticks - 1) * this.d.period;
    this.build();
  }

  Viewer.prototype.build = function () {
    const d = this.d;
    const root = this.root;
    root.textContent = '';
    root.classList.add('isee-replay');

    if (this.options.header !== false) {
      const head = make('header', 'isee-head', root);
      make('h1', 'isee-title', head, d.raw.title || 'isee replay');
      const meta = make('div', 'isee-meta', head);
      const items = [];
      if (d.raw.robot !== undefined) items.push(['robot', d.raw.robot]);
      if (d.raw.seed !== undefined) items.push(['seed', d.raw.seed]);
      if (d.raw.env !== undefined) items.push(['env', d.raw.env]);
      if (d.raw.status !== undefined) items.push(['status', d.raw.status]);
      items.push(['duration', this.duration.toFixed(3) + ' s (' + d.ticks + ' ticks at ' +
                  +(1 / d.period).toFixed(2) + ' Hz)']);
      items.forEach(function (kv) {
        const item = make('span', 'isee-meta-item', meta);
        make('span', 'isee-meta-key', item, kv[0]);
        const value = make('span', 'isee-meta-value', item, kv[1]);
        if (kv[0] === 'status') value.classList.add(kv[1] === 'ok' ? 'isee-status-ok' : 'isee-status-bad');
      });
    }

    this.sceneBox = make('div', 'isee-scene', root);
    this.sceneBox.setAttribute('data-body-count', '0');
    this.overlay = make('div', 'isee-overlay', this.sceneBox);
    this.clock = make('div', 'isee-clock', this.overlay);
    const pawNames = Object.keys(d.contacts);
    if (pawNames.length) {
      const chips = make('div', 'isee-paws', this.overlay);
      make('span', 'isee-paws-label', chips, 'paw contact');
      pawNames.forEach((p) => { this.pawChips[p] = make('span', 'isee-paw', chips, p); });
    }
    this.hint = make('div', 'isee-hint', this.sceneBox, '');

    this.buildControls();

    const lower = make('div', 'isee-lower', root);
    this.chartGrid = make('div', 'isee-charts', lower);
    if (d.network) {
      lower.classList.add('isee-has-network');
      this.netBox = make('aside', 'isee-network', lower);
    }

    this.buildScene();
    this.buildCharts();
    if (d.network) this.buildNetwork();

    const self = this;
    root.addEventListener('pointerdown', function () { activeViewer = self; }, true);
    root.addEventListener('focusin', function () { activeViewer = self; });
  };

  Viewer.prototype.buildControls = function () {
    const d = this.d;
    const self = this;
    const bar = make('div', 'isee-controls', this.root);

    this.playButton = make('button', 'isee-button isee-play', bar);
    this.playButton.type = 'button';
    this.playButton.addEventListener('click', function () { self.toggle(); });

    const back = make('button', 'isee-button isee-step', bar, '\u2039');
    back.type = 'button';
    back.title = 'previous tick (\u2190)';
    back.addEventListener('click', function () { self.step(-1); });
    const forward = make('button', 'isee-button isee-step', bar, '\u203a');
    forward.type = 'button';
    forward.title = 'next tick (\u2192)';
    forward.addEventListener('click', function () { self.step(1); });

    this.scrubber = make('input', 'isee-scrubber', bar);
    this.scrubber.type = 'range';
    this.scrubber.min = '0';
    this.scrubber.max = String(d.ticks - 1);
    this.scrubber.step = '1';
    this.scrubber.value = '0';
    this.scrubber.setAttribute('aria-label', 'timeline');
    this.scrubber.addEventListener('input', function () {
      self.pause();
      self.showTick(parseInt(self.scrubber.value, 10), true);
    });

    this.timeText = make('span', 'isee-time', bar);

    const speedLabel = make('label', 'isee-field', bar, 'speed ');
    this.speedSelect = make('select', 'isee-select', speedLabel);
    SPEEDS.forEach(function (s) {
      const o = make('option', null, self.speedSelect, s + '\u00d7');
      o.value = String(s);
    });
    this.speedSelect.value = '1';
    this.speedSelect.addEventListener('change', function () { self.setSpeed(parseFloat(self.speedSelect.value)); });

    const viewLabel = make('label', 'isee-field', bar, 'camera ');
    this.viewSelect = make('select', 'isee-select', viewLabel);
    VIEWS.forEach(function (v) {
      const o = make('option', null, self.viewSelect, VIEW_NAMES[v]);
      o.value = v;
    });
    this.viewSelect.addEventListener('change', function () { self.setView(self.viewSelect.value); });

    const loopLabel = make('label', 'isee-field isee-loop', bar);
    this.loopBox = make('input', null, loopLabel);
    this.loopBox.type = 'checkbox';
    loopLabel.appendChild(document.createTextNode(' loop'));
    this.loopBox.addEventListener('change', function () { self.loop = self.loopBox.checked; });
    this.updatePlayButton();
  };

  Viewer.prototype.buildScene = function () {
    const d = this.d;
    if (typeof THREE === 'undefined' || !THREE.WebGLRenderer) {
      this.sceneMessage('3-D view unavailable: three.js did not load.');
      reportError('three.js (global THREE) is missing: the 3-D scene is disabled');
      return;
    }
    const t = {};
    this.three = t;
    t.scene = new THREE.Scene();
    const background = new THREE.Color(0xdfe5eb);
    t.scene.background = background;

    // Bodies, posed at tick 0 for the size estimate.
    t.groups = [];
    const warned = {};
    d.bodies.forEach((body, bi) => {
      const group = new THREE.Group();
      group.name = String(body.name || 'body ' + bi);
      group.userData.iseeBody = bi;
      (Array.isArray(body.geoms) ? body.geoms : []).forEach((g) => {
        const geometry = geomGeometry(g);
        if (!geometry) {
          if (!warned[g.type]) reportError('body ' + group.name + ': unknown geom type ' + JSON.stringify(g.type));
          warned[g.type] = true;
          return;
        }
        const rgba = Array.isArray(g.rgba) ? g.rgba : [0.6, 0.6, 0.6, 1];
        const colour = new THREE.Color(finite(rgba[0], 0.6), finite(rgba[1], 0.6), finite(rgba[2], 0.6));
        const opacity = finite(rgba[3], 1);
        const material = new THREE.MeshStandardMaterial({
          color: colour, roughness: 0.62, metalness: 0.05, transparent: opacity < 1, opacity: opacity
        });
        const mesh = new THREE.Mesh(geometry, material);
        const p = vec3(g.pos, [0, 0, 0]);
        mesh.position.set(p[0], p[1], p[2]);
        const q = Array.isArray(g.quat) && g.quat.length === 4 ? g.quat : [1, 0, 0, 0];
        mesh.quaternion.set(finite(q[1], 0), finite(q[2], 0), finite(q[3], 0), finite(q[0], 1)).normalize();
        mesh.castShadow = true;
        mesh.receiveShadow = true;
        if (g.paw) {
          mesh.userData.baseColour = colour.clone();
          (this.pawMeshes[g.paw] = this.pawMeshes[g.paw] || []).push(mesh);
        }
        group.add(mesh);
      });
      t.groups.push(group);
      t.scene.add(group);
    });
    this.sceneBox.setAttribute('data-body-count', String(t.groups.length));
    this.poseBodies(0);

    // Robot size and trunk path.
    const box = new THREE.Box3();
    t.groups.forEach(function (g) { g.updateMatrixWorld(true); box.expandByObject(g); });
    const extent = box.isEmpty() ? new THREE.Vector3(0.3, 0.3, 0.3) : box.getSize(new THREE.Vector3());
    const R = Math.max(0.05, 0.5 * Math.max(extent.x, extent.y, extent.z));
    t.R = R;
    t.targetZ = box.isEmpty() ? 0.1 : Math.max(0, 0.5 * (box.min.z + box.max.z));
    let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
    const trail = new Float32Array(d.ticks * 3);
    const ground = new Float32Array(d.ticks * 3);
    for (let k = 0; k < d.ticks; k++) {
      const i = k * d.nb * 3;
      const x = d.pos[i], y = d.pos[i + 1], z = d.pos[i + 2];
      trail[3 * k] = x; trail[3 * k + 1] = y; trail[3 * k + 2] = z;
      ground[3 * k] = x; ground[3 * k + 1] = y; ground[3 * k + 2] = 0.0015;
      if (isFinite(x) && isFinite(y)) {
        minX = Math.min(minX, x); maxX = Math.max(maxX, x); minY = Math.min(minY, y); maxY = Math.max(maxY, y);
      }
    }
    d.barriers.forEach(function (b) {
      const p = vec3(b.pos, null), s = vec3(b.size, null);
      if (!p || !s) return;
      minX = Math.min(minX, p[0] - s[0] / 2); maxX = Math.max(maxX, p[0] + s[0] / 2);
      minY = Math.min(minY, p[1] - s[1] / 2); maxY = Math.max(maxY, p[1] + s[1] / 2);
    });
    if (!isFinite(minX)) { minX = maxX = minY = maxY = 0; }

    t.scene.fog = new THREE.Fog(background, 25 * R, 90 * R);

    // Ground with a 1 m grid and 10 cm lines. The grid is a texture, not lines: a line with one end
    // behind the camera is dropped by some rasterisers (SwiftShader), and a texture fades with
    // distance through its mipmaps.
    const margin = Math.max(2, 12 * R);
    const cx = Math.round((minX + maxX) / 2), cy = Math.round((minY + maxY) / 2);
    const half = Math.max(maxX - cx, cx - minX, maxY - cy, cy - minY) + margin;
    const size = Math.min(2000, 2 * Math.ceil(half) * 3);  // even, so the tiles start at whole metres
    const Plane = geometryClass('Plane');
    const floorMaterial = new THREE.MeshStandardMaterial({color: 0xffffff, roughness: 1, metalness: 0});
    t.floorTexture = gridTexture();
    if (t.floorTexture) {
      t.floorTexture.repeat.set(size, size);
      floorMaterial.map = t.floorTexture;
    } else {
      floorMaterial.color.setHex(0xd3d7d4);
    }
    const floor = new THREE.Mesh(new Plane(size, size), floorMaterial);
    floor.position.set(cx, cy, 0);
    floor.receiveShadow = true;
    t.scene.add(floor);
    const axes = new THREE.AxesHelper(Math.max(0.1, R));
    axes.position.set(0, 0, 0.002);
    t.scene.add(axes);

    // Barriers.
    const barrierMaterial = new THREE.MeshStandardMaterial({color: 0xb5835a, roughness: 0.8, metalness: 0});
    d.barriers.forEach(function (b) {
      const p = vec3(b.pos, null), s = vec3(b.size, null);
      if (!p || !s) return;
      const mesh = new THREE.Mesh(new (geometryClass('Box'))(s[0], s[1], s[2]), barrierMaterial);
      mesh.position.set(p[0], p[1], p[2]);
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      t.scene.add(mesh);
    });

    // Trunk trail (3-D) and its trace on the ground.
    function line(points, colour, opacity) {
      const geometry = new THREE.BufferGeometry();
      const attribute = new THREE.BufferAttribute(points, 3);
      if (geometry.setAttribute) geometry.setAttribute('position', attribute);
      else geometry.addAttribute('position', attribute);
      geometry.setDrawRange(0, 1);
      const object = new THREE.Line(geometry, new THREE.LineBasicMaterial({color: colour, transparent: opacity < 1, opacity: opacity}));
      object.frustumCulled = false;
      t.scene.add(object);
      return object;
    }
    t.trail = line(trail, 0xe8590c, 1);
    t.trace = line(ground, 0xa34a12, 0.5);

    // Lights.
    t.scene.add(new THREE.AmbientLight(0xffffff, 0.2));
    const hemi = new THREE.HemisphereLight(0xffffff, 0x8a8a80, 0.45);
    hemi.position.set(0, 0, 1);
    t.scene.add(hemi);
    t.sun = new THREE.DirectionalLight(0xffffff, 0.6);
    t.sunOffset = new THREE.Vector3(1.5, -4, 5).normalize().multiplyScalar(15 * R);
    t.sun.castShadow = true;
    t.sun.shadow.mapSize.set(1024, 1024);
    const s = 4 * R;
    Object.assign(t.sun.shadow.camera, {left: -s, right: s, top: s, bottom: -s, near: 3 * R, far: 30 * R});
    t.sun.shadow.camera.updateProjectionMatrix();
    t.sun.shadow.bias = -0.0005;
    t.scene.add(t.sun);
    t.scene.add(t.sun.target);

    // Camera.
    t.camera = new THREE.PerspectiveCamera(45, 16 / 9, Math.max(0.002, R / 50), 400);
    t.camera.up.set(0, 0, 1);

    // Renderer: WebGL may be missing (old GPU, blocked, headless without software GL).
    const canvas = document.createElement('canvas');
    canvas.className = 'isee-canvas';
    let gl = null;
    try {
      gl = canvas.getContext('webgl', {antialias: true}) || canvas.getContext('experimental-webgl', {antialias: true}) ||
           canvas.getContext('webgl');
    } catch (e) {
      gl = null;
    }
    if (!gl) {
      this.sceneMessage('3-D view unavailable: this browser could not start WebGL. ' +
                        'The timeline, charts and network drawing still work.');
      reportError('WebGL is not available: the 3-D scene is disabled');
      t.renderer = null;
      this.sceneBox.setAttribute('data-webgl', '0');
      return;
    }
    try {
      t.renderer = new THREE.WebGLRenderer({canvas: canvas, context: gl, antialias: true});
    } catch (e) {
      this.sceneMessage('3-D view unavailable: ' + e.message);
      reportError('three.js could not start WebGL: ' + e.message);
      t.renderer = null;
      this.sceneBox.setAttribute('data-webgl', '0');
      return;
    }
    this.sceneBox.setAttribute('data-webgl', '1');
    t.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    if (t.floorTexture) t.floorTexture.anisotropy = Math.min(8, t.renderer.capabilities.getMaxAnisotropy());
    t.renderer.shadowMap.enabled = true;
    t.renderer.shadowMap.type = THREE.PCFSoftShadowMap;
    this.sceneBox.insertBefore(canvas, this.sceneBox.firstChild);
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      reportError('the WebGL context was lost');
      this.sceneMessage('3-D view stopped: the WebGL context was lost. Reload the page.');
    });

    if (THREE.OrbitControls) {
      t.controls = new THREE.OrbitControls(t.camera, canvas);
      t.controls.enableDamping = false;
      t.controls.enableKeys = false;
      t.controls.minDistance = R / 2;
      t.controls.maxDistance = 200 * R;
      t.controls.addEventListener('change', () => { if (!this.inFrame) this.requestFrame(); });
    } else {
      reportError('THREE.OrbitControls is missing: the camera cannot be moved with the mouse');
    }

    this.resize();
    if (typeof ResizeObserver !== 'undefined') {
      new ResizeObserver(() => { this.resize(); this.requestFrame(); }).observe(this.sceneBox);
    } else {
      window.addEventListener('resize', () => { this.resize(); this.requestFrame(); });
    }
  };

  Viewer.prototype.sceneMessage = function (text) {
    let m = this.sceneBox.querySelector('.isee-scene-message');
    if (!m) m = make('div', 'isee-scene-message', this.sceneBox);
    m.textContent = text;
  };

  Viewer.prototype.resize = function () {
    const t = this.three;
    if (!t || !t.renderer) return;
    const w = Math.max(1, this.sceneBox.clientWidth), h = Math.max(1, this.sceneBox.clientHeight);
    if (w === t.width && h === t.height) return;
    t.width = w;
    t.height = h;
    t.renderer.setSize(w, h, false);
    t.camera.aspect = w / h;
    t.camera.updateProjectionMatrix();
  };

  Viewer.prototype.poseBodies = function (k) {
    const d = this.d, t = this.three;
    if (!t) return;
    const nb = d.nb;
    for (let b = 0; b < nb; b++) {
      const i = (k * nb + b) * 3, j = (k * nb + b) * 4;
      const g = t.groups[b];
      g.position.set(d.pos[i], d.pos[i + 1], d.pos[i + 2]);
      g.quaternion.set(d.quat[j + 1], d.quat[j + 2], d.quat[j + 3], d.quat[j]);
    }
  };

  Viewer.prototype.trunkXY = function (k) {
    const i = k * this.d.nb * 3;
    return [this.d.pos[i], this.d.pos[i + 1]];
  };

  // Camera for the view mode at the shown tick; `reset` places it at the mode's default.
  Viewer.prototype.placeCamera = function (reset) {
    const t = this.three;
    if (!t || !t.renderer) return;
    const cam = t.camera, R = t.R;
    const target = t.controls ? t.controls.target : (t.target = t.target || new THREE.Vector3());
    const xy = this.trunkXY(Math.max(0, this.tick));
    const x = isFinite(xy[0]) ? xy[0] : 0, y = isFinite(xy[1]) ? xy[1] : 0;
    if (reset) {
      target.set(x, y, t.targetZ);
      if (this.view === 'follow' || this.view === 'orbit') cam.position.set(x + 1.9 * R, y - 3.2 * R, t.targetZ + 1.5 * R);
      else if (this.view === 'side') cam.position.set(x, y - 4.5 * R, t.targetZ + 0.5 * R);
      else cam.position.set(x, y - 0.05 * R, t.targetZ + 6 * R);
      t.track = [x, y];
    } else if (this.view === 'follow') {
      const dx = x - t.track[0], dy = y - t.track[1];
      cam.position.x += dx; cam.position.y += dy;
      target.x += dx; target.y += dy;
      t.track = [x, y];
    } else if (this.view === 'side' || this.view === 'top') {
      const distance = cam.position.distanceTo(target);
      const dir = this.view === 'side' ? new THREE.Vector3(0, -1, 0.11) : new THREE.Vector3(0, -0.008, 1);
      target.set(x, y, t.targetZ);
      cam.position.copy(target).addScaledVector(dir.normalize(), distance);
      t.track = [x, y];
    }
    if (t.controls) {
      const free = this.view === 'follow' || this.view === 'orbit';
      t.controls.enableRotate = free;
      t.controls.enablePan = this.view === 'orbit';
      t.controls.update();
    } else {
      cam.lookAt(target);
    }
    // The sun (and its shadow box) stays over the robot.
    t.sun.target.position.set(x, y, 0);
    t.sun.position.set(x + t.sunOffset.x, y + t.sunOffset.y, t.sunOffset.z);
    t.sun.target.updateMatrixWorld();
  };

  Viewer.prototype.render = function () {
    const t = this.three;
    if (t && t.renderer) {
      this.inFrame = true;
      try {
        this.placeCamera(false);
      } finally {
        this.inFrame = false;
      }
      t.renderer.render(t.scene, t.camera);
    }
    this.frames++;
    if (!this.rendered) {
      this.rendered = true;
      updateReady();
    }
  };

  Viewer.prototype.requestFrame = function () {
    if (this.frameRequest) return;
    this.frameRequest = window.requestAnimationFrame((now) => {
      this.frameRequest = 0;
      try {
        this.frame(now);
      } catch (e) {
        this.playing = false;
        this.updatePlayButton();
        reportError('replay viewer: ' + (e && e.stack ? String(e.stack).split('\n').slice(0, 2).join(' ') : e));
      }
    });
  };

  Viewer.prototype.frame = function (now) {
    if (this.playing) {
      if (this.lastNow === null) this.lastNow = now;
      else this.measureFrame(now - this.lastNow);
      // Real-time playback even at a low frame rate (ticks are skipped); a long gap (hidden tab)
      // only advances by 1 s.
      const dt = Math.min(1, Math.max(0, (now - this.lastNow) / 1000));
      this.lastNow = now;
      this.playTime += dt * this.speed;
      const last = this.d.ticks - 1;
      let k = Math.floor(this.playTime / this.d.period + 1e-7);
      if (k >= last) {
        if (this.loop && last > 0) {
          this.playTime = this.playTime - (last + 1) * this.d.period;
          if (this.playTime < 0 || this.playTime >= last * this.d.period) this.playTime = 0;
          k = Math.floor(this.playTime / this.d.period + 1e-7);
        } else {
          k = last;
          this.playTime = last * this.d.period;
          this.playing = false;
          this.updatePlayButton();
        }
      }
      this.showTick(k, false);
    }
    this.render();
    if (this.playing) this.requestFrame();
  };

  // Slow playback (software WebGL, weak GPU): drop the shadows, the costliest part of a frame.
  Viewer.prototype.measureFrame = function (interval) {
    const t = this.three;
    if (!t || !t.renderer || !t.renderer.shadowMap.enabled) return;
    const samples = this.frameSamples || (this.frameSamples = []);
    samples.push(interval);
    if (samples.length < 30) return;
    const sorted = samples.slice().sort(function (a, b) { return a - b; });
    this.frameSamples = [];
    if (sorted[15] > 70) {
      t.renderer.shadowMap.enabled = false;
      t.scene.traverse(function (o) { if (o.material) o.material.needsUpdate = true; });
      this.quality = 'no shadows (slow rendering: median frame ' + Math.round(sorted[15]) + ' ms)';
      this.sceneBox.setAttribute('data-quality', 'low');
    }
  };

  // Shows recorded tick k (clamped): bodies, paws, trail, timeline, charts, network, #isee-state.
  Viewer.prototype.showTick = function (k, renderNow) {
    const d = this.d;
    k = Math.max(0, Math.min(d.ticks - 1, Math.round(k) || 0));
    if (k !== this.tick) {
      this.tick = k;
      if (!this.playing) this.playTime = k * d.period;
      this.poseBodies(k);
      const t = this.three;
      if (t) {
        t.trail.geometry.setDrawRange(0, k + 1);
        t.trace.geometry.setDrawRange(0, k + 1);
      }
      Object.keys(d.contacts).forEach((paw) => {
        const on = d.contacts[paw][k] === 1;
        (this.pawMeshes[paw] || []).forEach(function (mesh) {
          if (mesh.userData.on === on) return;
          mesh.userData.on = on;
          mesh.material.color.copy(on ? new THREE.Color(PAW_ON_COLOUR) : mesh.userData.baseColour);
          mesh.material.emissive.setHex(on ? PAW_ON_COLOUR : 0x000000);
          mesh.material.emissiveIntensity = on ? 0.85 : 1;
        });
        const chip = this.pawChips[paw];
        if (chip) chip.classList.toggle('isee-on', on);
      });
      const seconds = k * d.period;
      this.scrubber.value = String(k);
      this.timeText.textContent = formatSeconds(seconds) + ' / ' + formatSeconds(this.duration) + '  \u00b7  tick ' + k;
      this.clock.textContent = 't = ' + formatSeconds(seconds);
      this.placeCursors();
      this.shadeNetwork();
      this.root.setAttribute('data-tick', String(k));
      if (this.isPrimary) this.writeState();
    }
    if (renderNow) {
      this.render();
    }
  };

  Viewer.prototype.writeState = function () {
    const d = this.d, k = this.tick, nb = d.nb;
    const bodies = new Array(nb);
    for (let b = 0; b < nb; b++) {
      const i = (k * nb + b) * 3, j = (k * nb + b) * 4;
      bodies[b] = {
        name: d.bodies[b].name,
        pos: [d.pos[i], d.pos[i + 1], d.pos[i + 2]],
        quat: [d.quat[j], d.quat[j + 1], d.quat[j + 2], d.quat[j + 3]]
      };
    }
    ensureStateElement().textContent = JSON.stringify({t: k * d.period, tick: k, bodies: bodies});
  };

  // ---------------------------------------------------------------- playback API

  Viewer.prototype.play = function () {
    if (this.playing) return;
    if (this.tick >= this.d.ticks - 1) this.showTick(0, false);
    this.playing = true;
    this.playTime = this.tick * this.d.period;
    this.lastNow = null;
    this.updatePlayButton();
    this.requestFrame();
  };

  Viewer.prototype.pause = function () {
    if (!this.playing) return;
    this.playing = false;
    this.playTime = this.tick * this.d.period;
    this.updatePlayButton();
  };

  Viewer.prototype.toggle = function () {
    if (this.playing) this.pause();
    else this.play();
  };

  // Pauses and shows tick round(seconds / control period), clamped.
  Viewer.prototype.seek = function (seconds) {
    this.pause();
    const s = Number(seconds);
    this.showTick(isFinite(s) ? Math.round(s / this.d.period) : 0, true);
  };

  Viewer.prototype.step = function (n) {
    this.pause();
    this.showTick(this.tick + n, true);
  };

  Viewer.prototype.setSpeed = function (factor) {
    const f = Number(factor);
    if (!(f > 0 && isFinite(f))) return;
    this.speed = f;
    if (this.speedSelect.value !== String(f)) {
      if (SPEEDS.indexOf(f) < 0) make('option', null, this.speedSelect, f + '\u00d7').value = String(f);
      this.speedSelect.value = String(f);
    }
  };

  Viewer.prototype.setView = function (name) {
    if (VIEWS.indexOf(name) < 0) return;
    const previous = this.view;
    this.view = name;
    this.viewSelect.value = name;
    this.hint.textContent = name === 'orbit' ? 'drag: rotate \u00b7 right-drag: pan \u00b7 wheel: zoom'
                          : name === 'follow' ? 'drag: rotate \u00b7 wheel: zoom' : 'wheel: zoom';
    // Orbit starts from wherever the camera is; the other views start from their default.
    if (this.three && this.three.renderer && !(name === 'orbit' && previous === 'follow' && this.rendered)) {
      this.inFrame = true;
      try {
        this.placeCamera(true);
      } finally {
        this.inFrame = false;
      }
    }
    if (this.rendered) this.render();
  };

  Viewer.prototype.updatePlayButton = function () {
    this.playButton.textContent = this.playing ? '\u275a\u275a Pause' : '\u25b6 Play';
    this.playButton.setAttribute('aria-pressed', this.playing ? 'true' : 'false');
    this.playButton.title = (this.playing ? 'pause' : 'play') + ' (space)';
    this.root.setAttribute('data-playing', this.playing ? '1' : '0');
  };

  // ---------------------------------------------------------------- charts

  Viewer.prototype.buildCharts = function () {
    const d = this.d;
    if (!d.charts.length) return;
    if (typeof Chart === 'undefined') {
      make('p', 'isee-note', this.chartGrid, 'Charts unavailable: Chart.js did not load.');
      reportError('Chart.js (global Chart) is missing: the charts are disabled');
      return;
    }
    if (Chart.defaults && Chart.defaults.font && /Helvetica Neue/.test(Chart.defaults.font.family)) Chart.defaults.font.family = FONT;
    const self = this;
    const period = d.period;
    d.charts.forEach((spec) => {
      const card = make('section', 'isee-chart', this.chartGrid);
      const head = make('h3', 'isee-chart-title', card, spec.title);
      if (spec.unit) make('span', 'isee-chart-unit', head, spec.unit);
      const box = make('div', 'isee-chart-box', card);
      const canvas = make('canvas', null, box);
      canvas.setAttribute('role', 'img');
      canvas.setAttribute('aria-label', spec.title + ' over time');
      const cursor = make('div', 'isee-cursor', box);
      const n = spec.series.length;
      const datasets = spec.series.map(function (s, si) {
        const values = s.values;
        const points = new Array(values.length);
        for (let k = 0; k < values.length; k++) {
          const v = values[k];
          points[k] = {x: k * period, y: isFinite(v) ? v : null};
        }
        const colour = seriesColour(si, n);
        return {
          label: s.name, data: points, borderColor: colour, backgroundColor: colour, borderWidth: 1.3,
          pointRadius: 0, pointHoverRadius: 2, pointHitRadius: 4, tension: 0, fill: false, spanGaps: false
        };
      });
      const entry = {chart: null, cursor: cursor, canvas: canvas};
      const cursorPlugin = {id: 'iseeCursor', afterLayout: function (chart) { self.placeCursor(entry, chart); }};
      const many = n > 10;
      entry.chart = new Chart(canvas, {
        type: 'line',
        data: {datasets: datasets},
        options: {
          animation: false, parsing: false, normalized: true, responsive: true, maintainAspectRatio: false,
          interaction: {mode: many ? 'nearest' : 'index', intersect: false, axis: 'x'},
          elements: {line: {borderWidth: 1.3}, point: {radius: 0}},
          layout: {padding: {right: 8}},
          scales: {
            x: {type: 'linear', min: 0, max: Math.max(this.duration, period), title: {display: true, text: 'time (s)'},
                ticks: {maxTicksLimit: 11}, grid: {color: 'rgba(0,0,0,0.07)'}},
            y: {title: {display: !!spec.unit, text: spec.unit}, grid: {color: 'rgba(0,0,0,0.07)'}, ticks: {maxTicksLimit: 7}}
          },
          plugins: {
            legend: {position: 'top', align: 'start', labels: {boxWidth: 12, boxHeight: 3, padding: 8, font: {size: 11}}},
            tooltip: {
              animation: false,
              callbacks: {
                title: function (items) { return items.length ? 't = ' + formatSeconds(items[0].parsed.x) : ''; },
                label: function (item) {
                  const y = item.parsed.y;
                  return item.dataset.label + ': ' + (y === null || y === undefined ? '\u2013' : (+y.toPrecision(4)));
                }
              }
            },
            decimation: {enabled: true, algorithm: 'min-max'}  // only acts on long replays
          }
        },
        plugins: [cursorPlugin]
      });
      this.charts.push(entry);

      // Clicking (or dragging) in the plot area seeks there and pauses.
      let dragging = false;
      const seekAt = function (event) {
        const chart = entry.chart;
        const rect = canvas.getBoundingClientRect();
        const x = event.clientX - rect.left, y = event.clientY - rect.top;
        const area = chart.chartArea;
        if (!area) return false;
        if (!dragging && (x < area.left || x > area.right || y < area.top || y > area.bottom)) return false;
        const seconds = chart.scales.x.getValueForPixel(Math.max(area.left, Math.min(area.right, x)));
        self.seek(seconds);
        return true;
      };
      canvas.addEventListener('pointerdown', function (event) {
        if (event.button !== 0) return;
        if (seekAt(event)) {
          dragging = true;
          if (canvas.setPointerCapture) {
            try { canvas.setPointerCapture(event.pointerId); } catch (e) { /* synthetic events */ }
          }
        }
      });
      canvas.addEventListener('pointermove', function (event) { if (dragging) seekAt(event); });
      const stop = function () { dragging = false; };
      canvas.addEventListener('pointerup', stop);
      canvas.addEventListener('pointercancel', stop);
    });
  };

  Viewer.prototype.placeCursor = function (entry, chart) {
    chart = chart || entry.chart;
    if (!chart || !chart.chartArea || !chart.scales || !chart.scales.x) return;
    const area = chart.chartArea;
    const x = chart.scales.x.getPixelForValue(Math.max(0, this.tick) * this.d.period);
    const style = entry.cursor.style;
    style.top = area.top + 'px';
    style.height = Math.max(0, area.bottom - area.top) + 'px';
    style.transform = 'translateX(' + x.toFixed(1) + 'px)';
    style.display = x >= area.left - 0.5 && x <= area.right + 0.5 ? 'block' : 'none';
  };

  Viewer.prototype.placeCursors = function () {
    for (let i = 0; i < this.charts.length; i++) this.placeCursor(this.charts[i]);
  };

  // ---------------------------------------------------------------- network drawing

  Viewer.prototype.buildNetwork = function () {
    const d = this.d;
    const aside = this.netBox;
    const head = make('h3', 'isee-chart-title isee-net-head', aside, 'Network');
    make('span', 'isee-chart-unit', head, 'fill = output at this tick');
    const lower = aside.parentNode;
    const wide = make('button', 'isee-button isee-net-wide-button', head, 'enlarge');
    wide.type = 'button';
    wide.title = 'show the network drawing across the page';
    wide.addEventListener('click', function () {
      const on = lower.classList.toggle('isee-net-wide');
      wide.textContent = on ? 'shrink' : 'enlarge';
      wide.setAttribute('aria-pressed', on ? 'true' : 'false');
    });
    const holder = make('div', 'isee-net-svg', aside);
    let text = d.network.svg;
    const at = text.indexOf('<svg');
    if (at < 0) {
      make('p', 'isee-note', holder, 'The network drawing is not SVG.');
      reportError('network.svg does not contain an svg element');
      return;
    }
    text = text.slice(at);
    holder.innerHTML = text;
    const svg = holder.querySelector('svg');
    if (!svg) {
      reportError('network.svg could not be parsed');
      return;
    }
    svg.removeAttribute('width');
    svg.removeAttribute('height');
    svg.setAttribute('preserveAspectRatio', 'xMidYMid meet');
    svg.classList.add('isee-net');
    this.uniqueIds(svg);

    const byKey = {};
    d.network.neurons.forEach(function (n) {
      byKey['n' + n.id] = n;
      byKey[String(n.id)] = byKey[String(n.id)] || n;
    });
    const roles = {};
    const tooltip = make('div', 'isee-net-tip', aside);
    const self = this;
    Array.prototype.forEach.call(svg.querySelectorAll('g.node'), (g) => {
      const title = g.querySelector('title');
      const key = title ? title.textContent.trim() : '';
      const neuron = byKey[key];
      if (!neuron) return;
      const shape = g.querySelector('ellipse, circle, polygon, path');
      if (!shape) return;
      let extra = '';
      Array.prototype.forEach.call(g.querySelectorAll('a'), function (a) {
        extra = a.getAttribute('xlink:title') || a.getAttributeNS('http://www.w3.org/1999/xlink', 'title') || extra;
        a.removeAttribute('xlink:title');
        a.removeAttributeNS('http://www.w3.org/1999/xlink', 'title');
      });
      if (title) title.parentNode.removeChild(title);  // the custom tip replaces the browser's
      const role = ROLE_RGB[neuron.role] ? neuron.role : '';
      const hue = ROLE_RGB[neuron.role] || parseColour(shape.getAttribute('fill')) || [120, 120, 120];
      roles[role || 'OTHER'] = hue;
      shape.setAttribute('stroke', rgbText(mix(hue, [0, 0, 0], 0.25)));
      shape.setAttribute('stroke-width', '2.5');
      g.setAttribute('data-neuron-id', String(neuron.id));
      const node = {g: g, shape: shape, texts: g.querySelectorAll('text'), neuron: neuron, hue: hue, level: null,
                    label: key + (neuron.name ? ' ' + neuron.name : '') + (extra ? ' \u2014 ' + extra : (role ? ' \u2014 ' + role : ''))};
      this.nodes.push(node);
      g.addEventListener('mouseenter', function () { self.hovered = node; self.showTip(); });
      g.addEventListener('mousemove', function (event) { self.moveTip(event); });
      g.addEventListener('mouseleave', function () { if (self.hovered === node) self.hovered = null; self.showTip(); });
    });
    this.tooltip = tooltip;

    const legend = make('div', 'isee-legend', aside);
    ['INPUT', 'HIDDEN', 'OUTPUT', 'OTHER'].forEach(function (role) {
      if (!roles[role]) return;
      const row = make('div', 'isee-legend-row', legend);
      make('span', 'isee-legend-name', row, role === 'OTHER' ? 'other' : role.toLowerCase());
      make('span', 'isee-legend-end', row, '\u22121');
      const bar = make('span', 'isee-legend-bar', row);
      bar.style.background = 'linear-gradient(to right, ' + rgbText(LOW_RGB) + ', ' + rgbText(roles[role]) + ')';
      bar.style.borderColor = rgbText(mix(roles[role], [0, 0, 0], 0.25));
      make('span', 'isee-legend-end', row, '+1');
    });
    if (!this.nodes.length && d.network.neurons.length) reportError('network.svg has no node whose title matches a neuron (n<id>)');
  };

  // Graphviz numbers its elements graph0, node1, edge1...: with two drawings on a page (a report),
  // give the later one's ids a prefix, and its references too.
  Viewer.prototype.uniqueIds = function (svg) {
    const elements = svg.querySelectorAll('[id]');
    let clash = false;
    for (let i = 0; i < elements.length && !clash; i++) {
      const found = document.getElementById(elements[i].id);
      clash = found !== null && found !== elements[i];
    }
    if (!clash) return;
    const prefix = 'isee' + this.index + '-';
    const renamed = {};
    Array.prototype.forEach.call(elements, function (e) {
      renamed[e.id] = prefix + e.id;
      e.id = prefix + e.id;
    });
    Array.prototype.forEach.call(svg.querySelectorAll('*'), function (e) {
      Array.prototype.forEach.call(e.attributes, function (a) {
        if (a.value.indexOf('#') < 0) return;
        const value = a.value.replace(/url\(#([^)]+)\)/g, function (m, id) { return renamed[id] ? 'url(#' + renamed[id] + ')' : m; })
                             .replace(/^#(.+)$/, function (m, id) { return renamed[id] ? '#' + renamed[id] : m; });
        if (value !== a.value) a.value = value;
      });
    });
  };

  Viewer.prototype.shadeNetwork = function () {
    const k = this.tick;
    for (let i = 0; i < this.nodes.length; i++) {
      const node = this.nodes[i];
      const v = node.neuron.values[k];
      let level = isFinite(v) ? Math.round(((Math.max(-1, Math.min(1, v)) + 1) / 2) * 100) : -1;
      if (level === node.level) continue;
      node.level = level;
      const fill = level < 0 ? [170, 170, 170] : mix(LOW_RGB, node.hue, level / 100);
      node.shape.setAttribute('fill', rgbText(fill));
      const ink = luminance(fill) < 0.55 ? '#ffffff' : '#111111';
      for (let j = 0; j < node.texts.length; j++) node.texts[j].setAttribute('fill', ink);
    }
    if (this.hovered) this.showTip();
  };

  Viewer.prototype.showTip = function () {
    const tip = this.tooltip;
    if (!tip) return;
    const node = this.hovered;
    if (!node) {
      tip.style.display = 'none';
      return;
    }
    const v = node.neuron.values[Math.max(0, this.tick)];
    tip.textContent = node.label + '\noutput ' + (isFinite(v) ? v.toFixed(4) : String(v)) + ' at ' +
                      formatSeconds(Math.max(0, this.tick) * this.d.period);
    tip.style.display = 'block';
  };

  Viewer.prototype.moveTip = function (event) {
    const tip = this.tooltip;
    if (!tip) return;
    const rect = this.netBox.getBoundingClientRect();
    const x = event.clientX - rect.left, y = event.clientY - rect.top;
    tip.style.left = Math.min(Math.max(0, rect.width - 230), x + 12) + 'px';
    tip.style.top = (y + 14) + 'px';
  };

  // ---------------------------------------------------------------- mounting

  function showFailure(root, message) {
    root.classList.add('isee-replay');
    root.textContent = '';
    make('div', 'isee-failure', root, 'The replay cannot be shown: ' + message);
  }

  function mount(root, data, options) {
    if (!root || root.nodeType !== 1) throw new Error('IseeReplay.mount: the first argument must be an element');
    if (root.__iseeViewer) return root.__iseeViewer.api;
    options = Object.assign({}, options || {});
    if (options.url !== false) {
      const fromUrl = urlOptions();
      if (options.t === undefined && fromUrl.t !== undefined) options.t = fromUrl.t;
      if (options.view === undefined && fromUrl.view !== undefined) options.view = fromUrl.view;
    }
    let viewer;
    try {
      viewer = new Viewer(root, data, options);
    } catch (e) {
      reportError('replay viewer: ' + (e && e.message ? e.message : e));
      showFailure(root, e && e.message ? e.message : String(e));
      return null;
    }
    root.__iseeViewer = viewer;
    viewers.push(viewer);
    if (!activeViewer) activeViewer = viewer;
    if (viewer.isPrimary) ensureStateElement();

    const start = options.t !== undefined ? Math.round(Number(options.t) / viewer.d.period) : 0;
    viewer.view = VIEWS.indexOf(options.view) >= 0 ? options.view : 'follow';
    viewer.showTick(isFinite(start) ? start : 0, false);
    viewer.setView(viewer.view);
    viewer.render();  // first frame, synchronously: #isee-state and ready are set before mount returns
    if (options.t === undefined && options.autoplay !== false) viewer.play();

    viewer.api = {
      element: root,
      seek: function (s) { viewer.seek(s); },
      play: function () { viewer.play(); },
      pause: function () { viewer.pause(); },
      tick: function () { return viewer.tick; },
      time: function () { return viewer.tick * viewer.d.period; },
      is_playing: function () { return viewer.playing; },
      set_view: function (v) { viewer.setView(v); },
      set_speed: function (f) { viewer.setSpeed(f); },
      scene_body_count: function () {
        return viewer.three ? viewer.three.groups.filter(function (g) { return g.parent === viewer.three.scene; }).length : 0;
      },
      frames: function () { return viewer.frames; }
    };
    return viewer.api;
  }

  function autoMount() {
    Array.prototype.forEach.call(document.querySelectorAll('[data-isee-replay]'), function (root) {
      if (root.__iseeViewer || root.__iseeTried) return;
      root.__iseeTried = true;
      const id = root.getAttribute('data-isee-replay');
      const source = document.getElementById(id);
      if (!source) {
        reportError('replay viewer: no element #' + id + ' with the replay data');
        showFailure(root, 'no replay data (#' + id + ')');
        return;
      }
      let data;
      try {
        data = JSON.parse(source.textContent);
      } catch (e) {
        reportError('replay viewer: #' + id + ' is not valid JSON: ' + e.message);
        showFailure(root, 'the replay data is not valid JSON');
        return;
      }
      mount(root, data);
    });
  }

  function isTyping(target) {
    if (!target || !target.tagName) return false;
    const tag = target.tagName.toLowerCase();
    if (tag === 'select' || tag === 'textarea' || target.isContentEditable) return true;
    return tag === 'input' && ['range', 'checkbox', 'button'].indexOf(target.type) < 0;
  }

  document.addEventListener('keydown', function (event) {
    const v = activeViewer;
    if (!v || event.defaultPrevented || event.altKey || event.ctrlKey || event.metaKey || isTyping(event.target)) return;
    const onControl = event.target && (event.target.tagName === 'BUTTON' || event.target.tagName === 'INPUT');
    if (event.key === ' ' || event.code === 'Space') {
      event.preventDefault();
      if (onControl) {
        // Keep the focused button or checkbox from also acting on key-up.
        const target = event.target;
        const block = function (e) { e.preventDefault(); target.removeEventListener('keyup', block); };
        target.addEventListener('keyup', block);
      }
      v.toggle();
    } else if ((event.key === 'ArrowLeft' || event.key === 'ArrowRight') && !(event.target && event.target.type === 'range')) {
      event.preventDefault();
      v.step(event.key === 'ArrowLeft' ? -1 : 1);
    } else if (event.key === 'Home' && !(event.target && event.target.type === 'range')) {
      event.preventDefault();
      v.seek(0);
    } else if (event.key === 'End' && !(event.target && event.target.type === 'range')) {
      event.preventDefault();
      v.seek(v.duration);
    }
  });

  function primary() {
    return viewers.length ? viewers[0] : null;
  }

  const api = {
    mount: mount,
    ready: false,
    viewers: viewers,
    seek: function (seconds) { const v = primary(); if (v) v.seek(seconds); },
    play: function () { const v = primary(); if (v) v.play(); },
    pause: function () { const v = primary(); if (v) v.pause(); },
    tick: function () { const v = primary(); return v ? v.tick : -1; },
    is_playing: function () { const v = primary(); return v ? v.playing : false; },
    set_view: function (name) { const v = primary(); if (v) v.setView(name); },
    set_speed: function (factor) { const v = primary(); if (v) v.setSpeed(factor); },
    scene_body_count: function () { const v = primary(); return v && v.api ? v.api.scene_body_count() : 0; }
  };
  window.IseeReplay = api;

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', autoMount);
  else autoMount();
  window.addEventListener('load', autoMount);
})();

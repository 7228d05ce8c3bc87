// The figure's browser view (SPEC §8). Plain JS, no build step: it follows the figure's state
// through the /events stream, draws frames from /frame at the page's device-pixel size and
// changes the same parameters the window and scripts change. The gestures are those of the
// window's ui.Navigation, computed the same way (same formulas, same order of operations).
'use strict';
(() => {
  const $ = (id) => document.getElementById(id);
  const canvas = $('frame');
  const view = $('view');
  const g2d = canvas.getContext('2d');

  // ---- the token -------------------------------------------------------------------------------
  // Opened once as /?token=…: kept in this tab's sessionStorage (per port, as every figure has its
  // own), sent as Authorization: Bearer, and taken out of the address (and so out of the history,
  // later URLs and referrers) at once.
  const TOKEN_KEY = 'leversc-token:' + location.port;
  let token = null;
  {
    const q = new URLSearchParams(location.search);
    if (q.has('token')) {
      token = q.get('token');
      q.delete('token');
      const rest = q.toString();
      history.replaceState(null, '', location.pathname + (rest ? '?' + rest : '') + location.hash);
      try { sessionStorage.setItem(TOKEN_KEY, token); } catch (e) { /* storage refused: kept here */ }
    } else {
      try { token = sessionStorage.getItem(TOKEN_KEY); } catch (e) { token = null; }
    }
  }

  // ---- state -----------------------------------------------------------------------------------
  const S = {
    version: -1, // the state version last pushed
    image: null,
    view: null,
    render: [],
    ui: null,
    figure: null,
    live: false,
    denied: null, // the message of a 401/403: the page then asks for nothing more
    interacting: false, // a gesture is under way: previews
    following: false, // changes from elsewhere come faster than full frames: previews
    pushedAt: -Infinity, // when the last push of a newer state arrived (performance.now())
    postedAt: -Infinity, // when the page's own last parameter POST was answered
    dragging: null,
    inFlight: false, // at most one frame request at a time
    shown: null, // {version, preview, width, height} of the frame on the canvas
    frames: 0, // frames drawn (tests and the benchmark read these)
    previews: 0,
    frameMs: [], // the last frames' times from request to drawn
    gestures: [], // the rotations applied: [x0, y0, x1, y1, w, h] in CSS pixels (tests)
    pans: [], // the pans applied: [dx, dy, w, h]
    zooms: [], // the wheel zooms applied, in clicks
    posting: 0, // parameter POSTs in flight
    lastError: null,
  };
  window.leversc = S;

  class ApiError extends Error {
    constructor(status, message) { super(message); this.status = status; }
  }

  function headers(extra) {
    const h = Object.assign({}, extra || {});
    if (token) h.Authorization = 'Bearer ' + token;
    return h;
  }

  async function api(method, path, body, accept) {
    const extra = body === undefined ? {} : { 'Content-Type': 'application/json' };
    if (accept) extra.Accept = accept;
    const init = { method, headers: headers(extra),
      cache: 'no-store', credentials: 'omit' };
    if (body !== undefined) init.body = JSON.stringify(body);
    const r = await fetch(path, init);
    if (!r.ok) {
      let message = r.statusText;
      try { message = (await r.json()).error || message; } catch (e) { /* not JSON */ }
      throw new ApiError(r.status, message);
    }
    return r;
  }

  function deny(e) {
    if (e instanceof ApiError && (e.status === 401 || e.status === 403)) {
      S.denied = e.message;
      message(e.status === 401
        ? 'This viewer requires its token: open this page once as /?token=<LEVERSC_TOKEN>.'
        : 'Refused: ' + e.message);
      return true;
    }
    return false;
  }

  function message(text) { $('message').textContent = text || ''; }
  function status(text) { $('status').textContent = text; }

  // ---- the push channel --------------------------------------------------------------------------
  // A fetch-based event stream rather than EventSource, which cannot send the token.
  async function stream() {
    while (!S.denied) {
      try {
        const r = await api('GET', '/events', undefined, 'text/event-stream');
        S.live = true;
        status('live');
        const reader = r.body.pipeThrough(new TextDecoderStream()).getReader();
        let buffer = '';
        let block = [];
        for (;;) {
          const { value, done } = await reader.read();
          if (done) break;
          buffer += value;
          let end;
          while ((end = buffer.indexOf('\n')) >= 0) {
            const line = buffer.slice(0, end).replace(/\r$/, '');
            buffer = buffer.slice(end + 1);
            if (line === '') {
              if (block.length) event(block);
              block = [];
            } else if (!line.startsWith(':')) { // ':' lines are the idle stream's heartbeat
              block.push(line);
            }
          }
        }
      } catch (e) {
        if (deny(e)) return;
      }
      S.live = false;
      status('reconnecting…');
      await new Promise((ok) => setTimeout(ok, 1000));
    }
  }

  function event(lines) {
    let name = 'message';
    const data = [];
    for (const line of lines) {
      const colon = line.indexOf(':');
      const field = colon < 0 ? line : line.slice(0, colon);
      const value = colon < 0 ? '' : line.slice(colon + 1).replace(/^ /, '');
      if (field === 'event') name = value;
      else if (field === 'data') data.push(value);
    }
    if (name === 'state' && data.length) pushed(JSON.parse(data.join('\n')));
  }

  function pushed(st) {
    if (st.version < S.version) return;
    if (st.version > S.version) follow();
    const imageChanged = JSON.stringify(st.image) !== JSON.stringify(S.image);
    S.version = st.version;
    S.figure = st.figure;
    S.image = st.image;
    // While a gesture or its POSTs are under way, the page's own view leads: a push then still
    // carries the view before its last POST, and would undo the deltas since.
    if (!S.view || (!S.dragging && S.posting === 0 && !viewPoster.pending)) {
      S.view = st.viewParams;
    } else {
      const keep = { worldRot: S.view.worldRot, pan: S.view.pan, zoom: S.view.zoom,
        planeCenter: S.view.planeCenter };
      S.view = Object.assign({}, st.viewParams, keep);
    }
    S.render = st.renderParams;
    S.ui = st.uiParams;
    if (imageChanged) channelPanels();
    refresh();
    wantFrame();
  }

  // A script animating the view sends changes faster than full frames are drawn: each full frame
  // would be outdated before it arrived, and would take the renderer from the script's own
  // frames. A newer state pushed while a frame is in flight, or within REFINE_DELAY_MS of the
  // last, is followed with previews, as a drag is; the full frame comes once the pushes rest.
  // The page's own changes come back as pushes too: those are the gesture's, not followed.
  let followTimer = 0;
  function follow() {
    const now = performance.now();
    const own = S.interacting || S.dragging || S.posting > 0 || viewPoster.pending !== null
        || renderPoster.pending !== null || uiPoster.pending !== null
        || now - S.postedAt < REFINE_DELAY_MS;
    if (!own && (S.inFlight || now - S.pushedAt < REFINE_DELAY_MS)) {
      S.following = true;
      clearTimeout(followTimer);
      followTimer = setTimeout(rested, REFINE_DELAY_MS);
    }
    S.pushedAt = now;
  }
  function rested() {
    S.following = false;
    wantFrame();
  }

  // ---- frames ------------------------------------------------------------------------------------
  function frameSize() {
    const dpr = window.devicePixelRatio || 1;
    return {
      width: Math.max(1, Math.round(view.clientWidth * dpr)),
      height: Math.max(1, Math.round(view.clientHeight * dpr)),
    };
  }

  function stale() {
    if (!S.image) return false;
    const z = frameSize();
    const s = S.shown;
    return !s || s.version < S.version || s.width !== z.width || s.height !== z.height
        || (s.preview && !S.interacting && !S.following);
  }

  // Asks for a frame only when one is needed, one at a time, and never for a hidden page.
  function wantFrame() {
    if (S.denied || S.inFlight || document.visibilityState !== 'visible' || !stale()) return;
    fetchFrame();
  }

  async function fetchFrame() {
    S.inFlight = true;
    const z = frameSize();
    const preview = S.interacting || S.following;
    const asked = performance.now();
    try {
      const r = await api('GET', `/frame?width=${z.width}&height=${z.height}` + (preview ? '&preview=1' : ''));
      const version = Number(r.headers.get('X-Leversc-Version'));
      const bitmap = await createImageBitmap(await r.blob(),
        { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
      if (canvas.width !== z.width || canvas.height !== z.height) {
        canvas.width = z.width;
        canvas.height = z.height;
      }
      g2d.imageSmoothingEnabled = preview;
      g2d.imageSmoothingQuality = 'high';
      g2d.drawImage(bitmap, 0, 0, z.width, z.height);
      bitmap.close();
      S.shown = { version, preview, width: z.width, height: z.height };
      S.frames++;
      if (preview) S.previews++;
      S.frameMs.push(performance.now() - asked); // request to drawn (the benchmark reads these)
      if (S.frameMs.length > 100) S.frameMs.shift();
      message('');
    } catch (e) {
      if (!deny(e)) {
        S.lastError = String(e.message || e);
        if (e.status === 409) message('No image yet: show one from a script or the window.');
        else status('frame failed: ' + S.lastError);
        S.shown = { version: S.version, preview: false, width: z.width, height: z.height };
      }
    } finally {
      S.inFlight = false;
    }
    wantFrame();
  }

  document.addEventListener('visibilitychange', wantFrame);
  new ResizeObserver(() => { wantFrame(); }).observe(view);

  // ---- parameter POSTs ---------------------------------------------------------------------------
  // One POST in flight per parameter set; what changes meanwhile is merged and sent next.
  function poster(kind, merge) {
    const p = { pending: null, busy: false };
    p.send = (change) => {
      p.pending = p.pending === null ? change : merge(p.pending, change);
      if (!p.busy) flush();
    };
    async function flush() {
      if (p.pending === null) return;
      const body = p.pending;
      p.pending = null;
      p.busy = true;
      S.posting++;
      try {
        await api('POST', '/' + kind, body);
      } catch (e) {
        if (!deny(e)) status(kind + ': ' + e.message);
      } finally {
        p.busy = false;
        S.posting--;
        S.postedAt = performance.now();
      }
      flush();
    }
    return p;
  }
  const viewPoster = poster('viewParams', (a, b) => Object.assign({}, a, b));
  const renderPoster = poster('renderParams', (a, b) => {
    const out = [];
    for (let i = 0; i < Math.max(a.length, b.length); i++) out.push(Object.assign({}, a[i] || {}, b[i] || {}));
    return out;
  });
  const uiPoster = poster('uiParams', (a, b) => Object.assign({}, a, b));

  function setView(fields) {
    Object.assign(S.view, fields);
    viewPoster.send(fields);
  }

  function setChannel(c, fields) {
    Object.assign(S.render[c], fields);
    const list = [];
    for (let i = 0; i <= c; i++) list.push(i === c ? fields : {});
    renderPoster.send(list);
  }

  // ---- the window's navigation (ui.Navigation), step for step --------------------------------
  const TAN_HALF_FOV = Math.tan(15 * Math.PI / 180);
  const ZOOM_STEP = 1.1;
  const MIN_ZOOM = -10;
  const MAX_ZOOM = 0.99;
  const MAX_PAN = 1e3;

  // 3×3 matrices row-major, as math.Mat3.
  function fromColumnMajor4x4(m16) {
    const r = new Array(9);
    for (let row = 0; row < 3; row++) for (let col = 0; col < 3; col++) r[row * 3 + col] = m16[col * 4 + row];
    return r;
  }
  function toColumnMajor4x4(m) {
    const out = new Array(16).fill(0);
    for (let row = 0; row < 3; row++) for (let col = 0; col < 3; col++) out[col * 4 + row] = m[row * 3 + col];
    out[15] = 1;
    return out;
  }
  function times(a, b) {
    const r = new Array(9);
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        let s = 0;
        for (let k = 0; k < 3; k++) s += a[i * 3 + k] * b[k * 3 + j];
        r[i * 3 + j] = s;
      }
    }
    return r;
  }
  function timesVec(m, v) {
    return [m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
      m[6] * v[0] + m[7] * v[1] + m[8] * v[2]];
  }
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const length = (a) => Math.sqrt(dot(a, a));
  const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
  const normalized = (a) => { const l = length(a); return [a[0] / l, a[1] / l, a[2] / l]; };
  function rotation(ax, ay, az, radians) {
    const l = Math.sqrt(ax * ax + ay * ay + az * az);
    const x = ax / l, y = ay / l, z = az / l;
    const c = Math.cos(radians), s = Math.sin(radians), t = 1 - c;
    return [t * x * x + c, t * x * y - s * z, t * x * z + s * y,
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,
      t * x * z - s * y, t * y * z + s * x, t * z * z + c];
  }
  function orthonormalized(m) {
    const row = (r) => [m[r * 3], m[r * 3 + 1], m[r * 3 + 2]];
    const r0 = normalized(row(0));
    const r1 = normalized((() => { const b = row(1); const d = dot(r0, b); return [b[0] - r0[0] * d, b[1] - r0[1] * d, b[2] - r0[2] * d]; })());
    const r2 = cross(r0, r1);
    return [...r0, ...r1, ...r2];
  }
  function inverse(m) {
    const det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
        + m[2] * (m[3] * m[7] - m[4] * m[6]);
    return [(m[4] * m[8] - m[5] * m[7]) / det, (m[2] * m[7] - m[1] * m[8]) / det,
      (m[1] * m[5] - m[2] * m[4]) / det, (m[5] * m[6] - m[3] * m[8]) / det,
      (m[0] * m[8] - m[2] * m[6]) / det, (m[2] * m[3] - m[0] * m[5]) / det,
      (m[3] * m[7] - m[4] * m[6]) / det, (m[1] * m[6] - m[0] * m[7]) / det,
      (m[0] * m[4] - m[1] * m[3]) / det];
  }

  function ballPoint(px, py, w, h) {
    const s = Math.min(w, h) / 2.0;
    let x = (px - w / 2.0) / s;
    let y = (py - h / 2.0) / s;
    let r2 = x * x + y * y;
    if (r2 > 1) {
      const r = Math.sqrt(r2);
      x /= r;
      y /= r;
      r2 = 1;
    }
    return [x, y, -Math.sqrt(1 - r2)];
  }

  /** Navigation.rotate: the point under (x0, y0) follows the pointer to (x1, y1). */
  function rotate(worldRot, x0, y0, x1, y1, w, h) {
    const a = ballPoint(x0, y0, w, h);
    const b = ballPoint(x1, y1, w, h);
    const axis = cross(a, b);
    const len = length(axis);
    if (len < 1e-12) return worldRot;
    const angle = Math.atan2(len, dot(a, b));
    const delta = rotation(axis[0], axis[1], axis[2], angle);
    return toColumnMajor4x4(orthonormalized(times(delta, fromColumnMajor4x4(worldRot))));
  }

  // The image's world placement (math.VolumeGeometry, SPEC §3), in the source grid.
  function geometry() {
    const dims = S.image.Dimensions;
    const vs = S.image.PixelPhysicalSize;
    const extent = Math.max(dims[0] * vs[0], dims[1] * vs[1], dims[2] * vs[2]);
    const half = [0, 1, 2].map((i) => dims[i] * vs[i] / extent);
    return {
      dims, vs, extent,
      boundingRadius: length(half),
      finestSpacingWorld: Math.min(vs[0], vs[1], vs[2]) * 2 / extent,
      toWorld: (v) => [0, 1, 2].map((i) => (v[i] + 0.5 - dims[i] / 2.0) * vs[i] * 2 / extent),
      toVoxel: (w) => [0, 1, 2].map((i) => w[i] * extent / (2 * vs[i]) + dims[i] / 2.0 - 0.5),
      centre: [0, 1, 2].map((i) => (dims[i] - 1) / 2.0),
    };
  }

  function fitDistance(g, w, h) {
    const theta = w < h ? Math.atan(w / h * TAN_HALF_FOV) : 15 * Math.PI / 180;
    return g.boundingRadius / Math.sin(theta);
  }

  function pan(v, g, dx, dy, w, h) {
    const d = fitDistance(g, w, h) * (1 - v.zoom);
    const perPixel = 2 * TAN_HALF_FOV * d / h;
    const clamp = (x) => Math.max(-MAX_PAN, Math.min(MAX_PAN, x));
    return [clamp(v.pan[0] + dx * perPixel), clamp(v.pan[1] + dy * perPixel)];
  }

  function zoom(v, clicks) {
    const z = 1 - (1 - v.zoom) * Math.pow(ZOOM_STEP, clicks);
    return Math.max(MIN_ZOOM, Math.min(MAX_ZOOM, z));
  }

  function viewDirection(v) {
    return normalized(timesVec(inverse(fromColumnMajor4x4(v.worldRot)), [0, 0, 1]));
  }
  function planeOffset(v, g) { return dot(g.toWorld(v.planeCenter), viewDirection(v)); }
  function withPlaneOffset(v, g, offset) { return g.toVoxel(scale(viewDirection(v), offset)); }
  function movePlane(v, g, steps) {
    const w = g.toWorld(v.planeCenter);
    const d = scale(viewDirection(v), steps * g.finestSpacingWorld);
    return g.toVoxel([w[0] + d[0], w[1] + d[1], w[2] + d[2]]);
  }

  // ---- gestures ----------------------------------------------------------------------------------
  const REFINE_DELAY_MS = 200; // as the window: the full frame once the pointer rests
  let refineTimer = 0;
  function interacting() {
    S.interacting = true;
    clearTimeout(refineTimer);
    refineTimer = setTimeout(refined, REFINE_DELAY_MS);
  }
  function refined() {
    clearTimeout(refineTimer);
    S.interacting = false;
    wantFrame();
  }

  function local(e) {
    const r = view.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  view.addEventListener('pointerdown', (e) => {
    if (!S.image || e.button > 2) return;
    try { view.setPointerCapture(e.pointerId); } catch (err) { /* a synthetic pointer */ }
    const [x, y] = local(e);
    S.dragging = { x, y, pan: e.shiftKey || e.button === 2 };
    view.classList.add('dragging');
    e.preventDefault();
  });
  view.addEventListener('pointermove', (e) => {
    const [x1, y1] = local(e);
    if (!S.dragging) {
      readout(x1, y1);
      return;
    }
    const d = S.dragging;
    const x0 = d.x, y0 = d.y;
    if (x0 === x1 && y0 === y1) return;
    const w = view.clientWidth, h = view.clientHeight;
    if (d.pan || e.shiftKey) {
      S.pans.push([x1 - x0, y1 - y0, w, h]);
      setView({ pan: pan(S.view, geometry(), x1 - x0, y1 - y0, w, h) });
    } else {
      S.gestures.push([x0, y0, x1, y1, w, h]);
      setView({ worldRot: rotate(S.view.worldRot, x0, y0, x1, y1, w, h) });
    }
    d.x = x1;
    d.y = y1;
    interacting();
    refresh(false);
  });
  function endDrag() {
    if (!S.dragging) return;
    S.dragging = null;
    view.classList.remove('dragging');
    refined(); // as the window on release: the full frame at once
  }
  view.addEventListener('pointerup', endDrag);
  view.addEventListener('pointercancel', endDrag);
  view.addEventListener('contextmenu', (e) => e.preventDefault());
  view.addEventListener('pointerleave', () => { if (!S.dragging) $('readout').textContent = ''; });
  view.addEventListener('wheel', (e) => {
    if (!S.image) return;
    e.preventDefault(); // not the page's zoom or scroll
    // Line and page modes are clicks; pixel mode is 100 pixels a click (one notch in Chromium).
    const clicks = e.deltaMode === 0 ? e.deltaY / 100 : e.deltaMode === 1 ? e.deltaY / 3 : e.deltaY;
    if (e.ctrlKey || e.altKey) setView({ planeCenter: movePlane(S.view, geometry(), clicks) });
    else {
      S.zooms.push(clicks);
      setView({ zoom: zoom(S.view, clicks) });
    }
    interacting();
    refresh(false);
  }, { passive: false });
  view.addEventListener('dblclick', resetView);
  $('reset').addEventListener('click', resetView);
  function resetView() {
    if (!S.image) return;
    setView({ worldRot: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], zoom: 0, pan: [0, 0],
      planeCenter: geometry().centre });
    refresh();
  }
  window.addEventListener('keydown', (e) => {
    if (!S.image || e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
    if (e.key === 'r' || e.key === 'R') resetView();
    else if (e.key === 'c' || e.key === 'C') setView({ clipMode: (S.view.clipMode + 1) % 3 });
    else if (e.key === 'PageUp') setView({ planeCenter: movePlane(S.view, geometry(), -1) });
    else if (e.key === 'PageDown') setView({ planeCenter: movePlane(S.view, geometry(), 1) });
    else return;
    e.preventDefault();
    refresh();
  });

  // ---- readout (/pick at the page's frame size) -----------------------------------------------
  let pickBusy = false;
  let pickNext = null;
  function readout(x, y) {
    if (!S.image || S.denied) return;
    pickNext = [x, y];
    if (!pickBusy) pick();
  }
  async function pick() {
    if (!pickNext) return;
    const [x, y] = pickNext;
    pickNext = null;
    pickBusy = true;
    const z = frameSize();
    const dpr = z.width / Math.max(1, view.clientWidth);
    const px = Math.min(z.width - 1, Math.max(0, x * dpr));
    const py = Math.min(z.height - 1, Math.max(0, y * dpr));
    try {
      const r = await api('GET', `/pick?x=${px}&y=${py}&width=${z.width}&height=${z.height}`);
      const p = await r.json();
      $('readout').textContent = readoutText(p);
    } catch (e) {
      deny(e);
    } finally {
      pickBusy = false;
    }
    pick();
  }
  function readoutText(p) {
    if (!p.inside || !p.voxel || !S.image) return '';
    const [x, y, z] = p.voxel;
    let s = `x ${x}  y ${y}  slice ${z + 1} (z ${z})`;
    if (S.image.NumberOfFrames > 1) s += `  frame ${p.time + 1} (t ${p.time})`;
    const names = S.image.ChannelNames || [];
    for (let c = 0; c < (p.values || []).length; c++) {
      s += `  ${names[c] || 'ch' + (c + 1)} ${formatRaw(p.raw[c])} (${p.values[c].toFixed(3)})`;
    }
    return s;
  }
  function formatRaw(v) {
    if (v === null || v === undefined) return '?';
    return Number.isInteger(v) ? String(v) : Number(v.toPrecision(5)).toString();
  }

  // ---- controls ----------------------------------------------------------------------------------
  const held = new Set(); // controls under the pointer's button: the page's value leads there
  function hold(el) {
    el.addEventListener('pointerdown', () => held.add(el));
    el.addEventListener('pointerup', () => held.delete(el));
    el.addEventListener('change', () => held.delete(el));
  }
  function show(el, value) { if (!held.has(el) && el.value !== String(value)) el.value = value; }

  $('clip').addEventListener('change', (e) => setView({ clipMode: Number(e.target.value) }));
  $('mode').addEventListener('change', (e) => setView({ renderMode: e.target.value }));
  hold($('plane'));
  $('plane').addEventListener('input', (e) => {
    setView({ planeCenter: withPlaneOffset(S.view, geometry(), Number(e.target.value)) });
    interacting();
  });
  hold($('time'));
  $('time').addEventListener('input', (e) => { setView({ time: Number(e.target.value) }); refresh(); });
  for (const key of ['planeGrid', 'scaleBar', 'axes']) {
    $('ui-' + key).addEventListener('change', (e) => {
      const value = e.target.checked ? 'block' : 'none';
      S.ui[key] = value;
      uiPoster.send({ [key]: value });
    });
  }

  // Play: the next time point once the frame of this one is shown, at most 10 a second.
  let playTimer = 0;
  $('play').addEventListener('click', () => {
    if (playTimer) {
      clearInterval(playTimer);
      playTimer = 0;
    } else {
      playTimer = setInterval(() => {
        if (!S.image || S.image.NumberOfFrames < 2 || stale() || S.posting) return;
        setView({ time: (S.view.time + 1) % S.image.NumberOfFrames });
        refresh();
      }, 100);
    }
    $('play').textContent = playTimer ? 'Stop' : 'Play';
  });

  $('snapshot').addEventListener('click', async () => {
    const z = frameSize();
    try {
      const r = await api('GET', `/frame?width=${z.width}&height=${z.height}`);
      const url = URL.createObjectURL(await r.blob());
      const a = document.createElement('a');
      a.href = url;
      a.download = `leversc-figure-${S.figure || ''}.png`;
      document.body.appendChild(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 10000);
    } catch (e) {
      if (!deny(e)) status('snapshot failed: ' + e.message);
    }
  });

  const hex = (c) => '#' + c.map((v) => Math.round(Math.max(0, Math.min(1, v)) * 255)
    .toString(16).padStart(2, '0')).join('');
  const unhex = (s) => [1, 3, 5].map((i) => parseInt(s.slice(i, i + 2), 16) / 255);

  function channelPanels() {
    const bar = $('sidebar');
    bar.textContent = '';
    if (!S.image) return;
    const names = S.image.ChannelNames || [];
    for (let c = 0; c < S.image.NumberOfChannels; c++) {
      const el = $('channelTemplate').content.firstElementChild.cloneNode(true);
      el.dataset.channel = c;
      el.querySelector('.name').textContent = names[c] || 'channel ' + (c + 1);
      el.querySelector('.visible').addEventListener('change', (e) => setChannel(c, { visible: e.target.checked }));
      el.querySelector('.color').addEventListener('input', (e) => { setChannel(c, { color_: unhex(e.target.value) }); plot(c); });
      for (const key of ['alpha', 'dark', 'medium', 'bright']) {
        const input = el.querySelector('.' + key);
        hold(input);
        input.addEventListener('input', (e) => {
          let v = Number(e.target.value);
          const ch = S.render[c];
          const change = { [key]: v };
          // dark ≤ bright: the other end moves along (SPEC §4).
          if (key === 'dark' && v > ch.bright) change.bright = v;
          if (key === 'bright' && v < ch.dark) change.dark = v;
          setChannel(c, change);
          refresh();
        });
      }
      bar.appendChild(el);
    }
  }

  /** The transfer function of SPEC §4, as the window's plot draws it. */
  function transfer(v, dark, medium, bright) {
    if (bright <= dark) return v >= dark ? 1 : 0;
    const u = (v - dark) / (bright - dark);
    if (u <= 0) return 0;
    if (u >= 1) return 1;
    return Math.max(0, Math.min(1, (2 - 4 * medium) * u * u + (4 * medium - 1) * u));
  }

  function plot(c) {
    const el = $('sidebar').querySelector(`[data-channel="${c}"]`);
    const ch = S.render[c];
    if (!el || !ch) return;
    const cv = el.querySelector('.tf');
    const g = cv.getContext('2d');
    const w = cv.width, h = cv.height;
    g.clearRect(0, 0, w, h);
    g.strokeStyle = '#444';
    g.strokeRect(0.5, 0.5, w - 1, h - 1);
    const color = hex(ch.color_ || [1, 1, 1]);
    g.strokeStyle = color;
    g.lineWidth = 2;
    g.beginPath();
    for (let i = 0; i <= w; i++) {
      const y = h - 2 - transfer(i / w, ch.dark, ch.medium, ch.bright) * (h - 4) * ch.alpha;
      if (i === 0) g.moveTo(i, y); else g.lineTo(i, y);
    }
    g.stroke();
    g.fillStyle = '#888';
    g.fillRect(ch.dark * w - 1, 0, 2, h);
    g.fillRect(ch.bright * w - 1, 0, 2, h);
    const range = (S.image.ValueRange || [])[c];
    const levels = el.querySelector('.levels');
    if (range) {
      const raw = (x) => formatRaw(range[0] + x * (range[1] - range[0]));
      levels.textContent = `dark ${raw(ch.dark)} · bright ${raw(ch.bright)} (raw ${raw(0)}…${raw(1)})`;
    }
  }

  /** Shows the state in the controls; a gesture leaves the channels' panels alone. */
  function refresh(channels = true) {
    const hasImage = !!S.image && !!S.view;
    if (!hasImage) {
      if (!S.denied) message(S.live ? 'No image yet: show one from a script or the window.' : '');
      return;
    }
    const v = S.view;
    const g = geometry();
    show($('clip'), v.clipMode);
    show($('mode'), v.renderMode);
    const plane = $('plane');
    plane.min = -g.boundingRadius;
    plane.max = g.boundingRadius;
    show(plane, planeOffset(v, g).toFixed(3));
    const frames = S.image.NumberOfFrames || 1;
    const time = $('time');
    time.max = frames - 1;
    show(time, v.time);
    $('timeText').textContent = `${v.time + 1}/${frames}`;
    const ui = S.ui || {};
    const shown = (k) => ui[k] !== 'none';
    $('sidebar').classList.toggle('hidden', !shown('sidebar'));
    $('toolbar').classList.toggle('hidden', !shown('webToolbar'));
    $('clock').classList.toggle('hidden', !shown('clockButton') || frames < 2);
    $('readout').classList.toggle('hidden', !shown('coordinates'));
    for (const key of ['planeGrid', 'scaleBar', 'axes']) $('ui-' + key).checked = shown(key);
    if (!channels) return;
    for (let c = 0; c < S.render.length; c++) {
      const el = $('sidebar').querySelector(`[data-channel="${c}"]`);
      if (!el) continue;
      const ch = S.render[c];
      el.querySelector('.visible').checked = ch.visible;
      const color = el.querySelector('.color');
      if (document.activeElement !== color) color.value = hex(ch.color_ || [1, 1, 1]);
      for (const key of ['alpha', 'dark', 'medium', 'bright']) show(el.querySelector('.' + key), ch[key]);
      plot(c);
    }
  }

  stream();
})();

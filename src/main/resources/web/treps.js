// The TRePS web viewer: the lit relief in WebGL 2 with the desktop's shaders (shaders.js, made by treps web from
// shaders/), the maps of maps.js and the view of scene.js. A classic script, no modules and no fetch, so the page
// opens from file:// as from any server. docs/web.md describes the page; docs/rendering.md the equations.
(function () {
  'use strict';
  var SHADERS = window.TREPS_SHADERS, SCENE = window.TREPS_SCENE, PREVIEW = window.TREPS_PREVIEW;
  var canvas = document.getElementById('treps');
  var statusLine = document.getElementById('status');
  var MODES = ['default', 'normals', 'specular-enhancement', 'diffuse-gain', 'raking', 'unsharp'];
  var MODELS = ['phong', 'blinn-phong', 'cook-torrance'];
  // white, the seed's warm orange, a cool daylight blue (render.viewer.LightControls)
  var COLOURS = [[1, 1, 1], [1.0, 0.72, 0.42], [0.75, 0.85, 1.0]];
  var Z_STEP = 0.05, MIN_Z = 0.02, MAX_ZOOM = 64;
  var W = SCENE.width, H = SCENE.height, ASPECT = H / W;
  var RELIEF = SCENE.relief;

  // ?embed (an <iframe> in a collection page): the canvas alone, without the status bar
  if (/(^|[?&])embed(=|&|$)/.test(location.search.slice(1))) document.body.classList.add('embedded');

  function say(text) { if (statusLine) statusLine.textContent = text; }

  function fail(text) {
    say(text);
    console.error('treps: ' + text);
  }

  // ---- the state: what the fragment holds; everything else comes from scene.js ----
  function initialState() {
    var l = SCENE.lights[0], m = SCENE.mode;
    return {
      light: [l.x, l.y, l.z], colour: l.colour.slice(), shader: SCENE.shader, mode: m.kind, zoom: 1, pan: [0, 0],
      shadows: !!(RELIEF && RELIEF.shadows), occlusion: !!(RELIEF && RELIEF.occlusion), linear: !!SCENE.linearLight,
      eye: RELIEF && RELIEF.eye ? RELIEF.eye.slice() : null,
      specular: SCENE.specular, shininess: SCENE.shininess, bump: SCENE.bump,
      varnish: SCENE.varnish.gloss, varnishRoughness: SCENE.varnish.roughness,
      seDiffuse: m.seDiffuse, seSpecular: m.seSpecular, seExponent: m.seExponent, gain: m.gain,
      rakingElevation: m.rakingElevation, rakingAzimuth: m.rakingAzimuth, unsharpGain: m.unsharpGain, unsharpRadius: m.unsharpRadius
    };
  }
  var initial = initialState();
  var linkNotice = '';   // what a link held that the page could not use, shown until the next change
  var state = initialState();

  function num(v) { return String(+(+v).toFixed(4)); }
  function list(a) { return a.map(num).join(','); }

  // The view as text, the URL fragment's and data-view's: the light, model, mode and zoom always, the rest where
  // they differ from the exported view.
  var OPTIONAL = [
    ['pan', 'pan', 'list'], ['shadows', 'shadows', 'onoff'], ['occlusion', 'occlusion', 'onoff'], ['linear', 'linear', 'onoff'],
    ['eye', 'eye', 'list'],
    ['colour', 'colour', 'list'], ['specular', 'specular', 'num'], ['shininess', 'shininess', 'num'], ['bump', 'bump', 'num'],
    ['varnish', 'varnish', 'num'], ['varnish-roughness', 'varnishRoughness', 'num'], ['se-diffuse', 'seDiffuse', 'num'],
    ['se-specular', 'seSpecular', 'num'], ['se-exponent', 'seExponent', 'num'], ['gain', 'gain', 'num'],
    ['raking-elevation', 'rakingElevation', 'num'], ['raking-azimuth', 'rakingAzimuth', 'num'],
    ['unsharp-gain', 'unsharpGain', 'num'], ['unsharp-radius', 'unsharpRadius', 'num']];

  function format(kind, v) { return kind === 'list' ? list(v) : kind === 'onoff' ? (v ? 'on' : 'off') : num(v); }

  function viewText() {
    var parts = ['light=' + list(state.light), 'shader=' + state.shader, 'mode=' + state.mode, 'zoom=' + num(state.zoom)];
    OPTIONAL.forEach(function (o) {
      var v = state[o[1]], w = initial[o[1]];
      if (v === null && w === null) return;
      if (v === null) { parts.push(o[0] + '=none'); return; }
      if (w !== null && format(o[2], v) === format(o[2], w)) return;
      parts.push(o[0] + '=' + format(o[2], v));
    });
    return parts.join('&');
  }

  function parseList(text, n) {
    var a = text.split(',').map(Number);
    if (a.length !== n || a.some(function (x) { return !isFinite(x); })) throw new Error('need ' + n + ' numbers');
    return a;
  }

  // Applies a fragment on top of the exported view; a bad entry is named in the status line and skipped.
  function applyView(text) {
    var next = initialState(), problems = [];
    text.replace(/^#/, '').split('&').forEach(function (pair) {
      if (!pair) return;
      var eq = pair.indexOf('='), key = decodeURIComponent(eq < 0 ? pair : pair.slice(0, eq)), value = eq < 0 ? '' : decodeURIComponent(pair.slice(eq + 1));
      try {
        if (key === 'light') {
          next.light = parseList(value, 3);
          if (!(next.light[2] > 0)) throw new Error('z must be above the canvas');
        } else if (key === 'shader') {
          if (MODELS.indexOf(value) < 0) throw new Error('need ' + MODELS.join(', '));
          next.shader = value;
        } else if (key === 'mode') {
          if (MODES.indexOf(value) < 0) throw new Error('need ' + MODES.join(', '));
          next.mode = value;
        } else if (key === 'zoom') {
          var z = Number(value);
          if (!(z >= 1 && z <= MAX_ZOOM)) throw new Error('need 1 to ' + MAX_ZOOM);
          next.zoom = z;
        } else {
          var o = OPTIONAL.filter(function (e) { return e[0] === key; })[0];
          if (!o) throw new Error('unknown');
          if (o[2] === 'onoff') {
            if (value !== 'on' && value !== 'off') throw new Error('need on or off');
            next[o[1]] = value === 'on';
          } else if (o[2] === 'list') {
            next[o[1]] = key === 'eye' && value === 'none' ? null : parseList(value, key === 'pan' ? 2 : 3);
            if (key === 'eye' && next.eye && !(next.eye[2] > 0)) throw new Error('z must be above the canvas');
          } else {
            var x = Number(value);
            if (!isFinite(x) || x < 0) throw new Error('need a number of 0 or more');
            next[o[1]] = x;
          }
        }
      } catch (e) {
        problems.push(key + '=' + value + ' (' + e.message + ')');
      }
    });
    state = next;
    linkNotice = problems.length ? 'ignored in the link: ' + problems.join('; ') : '';
    if (linkNotice) console.warn('treps: ' + linkNotice);
    return problems.length === 0;
  }

  // ---- GL ----
  var gl = canvas.getContext('webgl2', { antialias: false, alpha: false, depth: false, stencil: false, premultipliedAlpha: false });
  if (!gl) {
    fail('this browser gives no WebGL 2, which the lit relief needs');
    return;
  }

  function compile(type, source, name) {
    var s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(name + ': ' + gl.getShaderInfoLog(s));
    return s;
  }

  var vertexShader = compile(gl.VERTEX_SHADER, SHADERS.vertex, 'canvas.vert');

  // The compile-time switches of a frame, as render.ShaderVariant chooses them.
  function defines(s) {
    var mode = s.mode === 'raking' ? 'default' : s.mode;
    var shadows = !!RELIEF && s.shadows, occlusion = !!RELIEF && s.occlusion, parallax = !!RELIEF && s.eye !== null;
    var varnish = s.varnish > 0;
    if (mode === 'normals') shadows = occlusion = varnish = false;
    if (mode !== 'default') varnish = false;
    var d = ['LIGHT_SLOTS ' + SCENE.lights.length];
    if (mode !== 'default') d.push('MODE_' + mode.toUpperCase().replace(/-/g, '_'));
    if (shadows) d.push('SHADOWS');
    if (occlusion) d.push('OCCLUSION');
    if (parallax) d.push('PARALLAX');
    if (varnish) d.push('VARNISH');
    if (s.linear && mode !== 'normals') d.push('LINEAR_LIGHT');   // a capture's albedo (docs/rendering.md)
    return d;
  }

  var programs = {};
  function program(model, d) {
    var key = model + ' ' + d.join(' ');
    if (programs[key]) return programs[key];
    var src = SHADERS[model], firstLineEnd = src.indexOf('\n') + 1;   // #define may only follow #version
    var text = src.slice(0, firstLineEnd) + d.map(function (x) { return '#define ' + x + '\n'; }).join('') + src.slice(firstLineEnd);
    var p = gl.createProgram();
    gl.attachShader(p, vertexShader);
    gl.attachShader(p, compile(gl.FRAGMENT_SHADER, text, model + ' [' + d.join(', ') + ']'));
    gl.bindAttribLocation(p, 0, 'trepsVertex');
    gl.bindAttribLocation(p, 1, 'trepsTexCoord0');
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(key + ': ' + gl.getProgramInfoLog(p));
    var locations = {};
    var n = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
    for (var i = 0; i < n; i++) {
      var info = gl.getActiveUniform(p, i), name = info.name.replace(/\[0\]$/, '');
      locations[name] = gl.getUniformLocation(p, name);
    }
    programs[key] = { program: p, uniforms: locations, key: key };
    return programs[key];
  }

  // the quad: corners (u, v) in canvas units, 0..1 from the top-left, as position and texture coordinate alike
  var quad = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, quad);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([0, 0, 0, 1, 1, 0, 1, 1]), gl.STATIC_DRAW);
  var vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  [0, 1].forEach(function (loc) {
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, false, 0, 0);
  });

  // the parts drawn now, each a quad with its own textures: one for the whole canvas, or the tiles of a long one
  var parts = [], level = '';
  function base64Blob(dataUrl) {
    var b64 = dataUrl.slice(dataUrl.indexOf(',') + 1), bin = atob(b64), bytes = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return new Blob([bytes], { type: 'image/png' });
  }

  // Decoded with premultiplication and colour conversion off: the heights in alpha and the normals arrive as written.
  // Every map is at most 2048 a side (a small canvas's, the overview's, a tile's: WebPyramid), which WebGL 2 promises.
  function loadTexture(maps, name, unit, into) {
    return createImageBitmap(base64Blob(maps[name]), { premultiplyAlpha: 'none', colorSpaceConversion: 'none' }).then(function (bitmap) {
      var t = gl.createTexture();
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, t);
      gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);   // row 0 at t = 0, the painting's top (docs/rendering.md)
      gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
      gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, bitmap);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      into[name] = { texture: t, unit: unit, width: bitmap.width, height: bitmap.height };
      bitmap.close();
    });
  }

  // One part's textures; x, y, width, height: its extent in canvas texels, inner: the texels it draws
  function loadPart(maps, x, y, width, height, inner) {
    var part = { x: x, y: y, width: width, height: height, inner: inner, textures: {} };
    var loads = [loadTexture(maps, 'colour', 0, part.textures), loadTexture(maps, 'normal', 1, part.textures)];
    if (RELIEF) loads.push(loadTexture(maps, 'horizonLow', 2, part.textures), loadTexture(maps, 'horizonHigh', 3, part.textures));
    return Promise.all(loads).then(function () { return part; });
  }

  // One set of maps (the overview, or a small canvas's whole maps), swapped in once every texture is on the GPU.
  function loadLevel(maps, name) {
    return loadPart(maps, 0, 0, W, H, [0, 0, W, H]).then(function (part) {
      parts.forEach(freePart);
      parts = [part];
      if (name === 'preview') overview = part;
      level = name;
      canvas.dataset.level = name;
    });
  }

  function freePart(part) {
    Object.keys(part.textures).forEach(function (k) { gl.deleteTexture(part.textures[k].texture); });
  }

  // ---- a large canvas: the overview, then the tiles of the level of detail the view needs (maps.js lists them; WebPyramid) ----
  // Each tile's maps are a script of their own, added by a <script> element when the view first needs them (a page
  // from file:// may run a script, not fetch one); at most RESIDENT_TILES tiles keep their textures, the least
  // recently drawn going first, so a 16k painting needs a few tiles' textures (some 32 MB each), not its 4 GB.
  // ?tiles=N (1 to 64) sets the budget, for a host page that knows its devices: fewer on phones, more on big GPUs
  var RESIDENT_TILES = 16, LOADING_AT_ONCE = 2;
  var budgetQuery = /(^|[?&])tiles=(\d+)(&|$)/.exec(location.search.slice(1));
  if (budgetQuery) RESIDENT_TILES = Math.max(1, Math.min(64, Number(budgetQuery[2])));
  var overview = null, levels = null, tileById = {}, arrivals = {}, wanted = [], loading = 0, useClock = 0, tileScripts = 0;
  var tileLog = [];   // the tile scripts loaded, in order (window.treps.tiles())

  function indexLevels(index) {
    levels = index.levels.map(function (l) {
      var kx = W / l.width, ky = H / l.height;   // level texels to canvas texels (the last level texel may hold a part block)
      var level = { factor: l.factor, width: l.width, height: l.height, tiles: [] };
      l.tiles.forEach(function (t) {
        var tile = { id: t.id, src: t.src, level: level, part: null, loading: false, used: 0,
                     x: t.x * kx, y: t.y * ky, width: t.width * kx, height: t.height * ky,
                     inner: [t.inner[0] * kx, t.inner[1] * ky, t.inner[2] * kx, t.inner[3] * ky] };
        level.tiles.push(tile);
        tileById[t.id] = tile;
      });
      return level;
    });
  }

  // tile scripts call this with their maps
  window.trepsTile = function (id, maps) { arrivals[id] = maps; };

  // the coarsest level whose texels are no larger than the pixels they land on; null where the overview's are not
  function neededLevel(g) {
    if (g.pixelsPerTexel * W / overview.textures.colour.width <= 1 + 1e-9) return null;
    var best = levels[0];
    levels.forEach(function (l) { if (g.pixelsPerTexel * W / l.width <= 1 + 1e-9 && l.width < best.width) best = l; });
    return best;
  }

  // the canvas texels in view: [x0, y0, x1, y1]
  function viewTexels(g) {
    var cx = 0.5 + state.pan[0], cy = 0.5 + state.pan[1];
    return [(cx - 0.5 / g.sx) * W, (cy - 0.5 / g.sy) * H, (cx + 0.5 / g.sx) * W, (cy + 0.5 / g.sy) * H];
  }

  function inView(tile, v) {
    return tile.inner[0] < v[2] && tile.inner[2] > v[0] && tile.inner[1] < v[3] && tile.inner[3] > v[1];
  }

  // What a frame of a large canvas draws: the needed level's tiles in view once all are there; until then the
  // overview under whatever tiles in view are already there, coarse to fine. Asks for the missing ones, nearest first.
  function tiledParts(g) {
    var need = neededLevel(g);
    if (!need) { wanted = []; return { parts: [overview], complete: true }; }
    var v = viewTexels(g), visible = need.tiles.filter(function (t) { return inView(t, v); });
    var clock = ++useClock;
    visible.forEach(function (t) { t.used = clock; });
    var missing = visible.filter(function (t) { return !t.part; });
    var mx = (v[0] + v[2]) / 2, my = (v[1] + v[3]) / 2;
    function dist(t) { return Math.hypot((t.inner[0] + t.inner[2]) / 2 - mx, (t.inner[1] + t.inner[3]) / 2 - my); }
    wanted = missing.filter(function (t) { return !t.loading; }).sort(function (a, b) { return dist(a) - dist(b); });
    pump();
    if (!missing.length) {
      evict();   // the coarser tiles drawn while these loaded may go now
      return { parts: visible.map(function (t) { return t.part; }), complete: true };
    }
    var drawn = [overview];
    levels.slice().reverse().forEach(function (l) {
      if (l.width > need.width) return;
      l.tiles.forEach(function (t) { if (t.part && inView(t, v)) { t.used = clock; drawn.push(t.part); } });
    });
    return { parts: drawn, complete: false };
  }

  function pump() {
    while (loading < LOADING_AT_ONCE && wanted.length) {
      var t = wanted.shift();
      if (t.part || t.loading) continue;
      loadTile(t);
    }
  }

  function loadTile(tile) {
    tile.loading = true;
    loading++;
    var s = document.createElement('script');
    s.src = tile.src;
    s.onload = function () {
      var maps = arrivals[tile.id];
      delete arrivals[tile.id];
      s.remove();
      tileScripts++;
      tileLog.push(tile.id);
      canvas.dataset.tileScripts = String(tileScripts);
      if (!maps) { loading--; fail(tile.src + ' did not hold tile ' + tile.id); return; }
      loadPart(maps, tile.x, tile.y, tile.width, tile.height, tile.inner).then(function (part) {
        tile.part = part;
        tile.loading = false;
        loading--;
        evict();
        changed();
        pump();
      }).catch(function (e) { loading--; fail('cannot load ' + tile.src + ': ' + e.message); });
    };
    s.onerror = function () { loading--; s.remove(); fail(tile.src + ' is missing or broken'); };
    document.body.appendChild(s);
  }

  // past the budget, the tiles drawn longest ago give their textures back (never those of the frame just drawn)
  function evict() {
    var resident = Object.keys(tileById).map(function (id) { return tileById[id]; }).filter(function (t) { return t.part; });
    if (resident.length <= RESIDENT_TILES) return;
    resident.sort(function (a, b) { return a.used - b.used; });
    for (var i = 0; i < resident.length - RESIDENT_TILES && resident[i].used < useClock; i++) {
      freePart(resident[i].part);
      resident[i].part = null;
    }
  }

  function residentTiles() {
    return Object.keys(tileById).filter(function (id) { return tileById[id].part; });
  }

  // maps.js is loaded after the first frame is up, by a script element: a page from file:// may run a script, not fetch one
  function loadScript(src) {
    return new Promise(function (resolve, reject) {
      var s = document.createElement('script');
      s.src = src;
      s.onload = resolve;
      s.onerror = function () { reject(new Error(src + ' is missing or broken')); };
      document.body.appendChild(s);
    });
  }

  // ---- geometry: the painting fitted into the canvas, zoomed about the view centre and panned ----
  function layout() {
    var bw = canvas.width, bh = canvas.height;
    var fit = Math.min(bw / W, bh / H) * state.zoom;
    return { bw: bw, bh: bh, sx: W * fit / bw, sy: H * fit / bh, pixelsPerTexel: fit };
  }

  // the quad's corners (0..1) onto the part's extent in the canvas, then into the view
  function modelViewProjection(g, part) {
    var cx = 0.5 + state.pan[0], cy = 0.5 + state.pan[1];
    var a = part.x / W, b = part.width / W, c = part.y / H, d = part.height / H;
    return new Float32Array([2 * g.sx * b, 0, 0, 0, 0, -2 * g.sy * d, 0, 0, 0, 0, 1, 0, 2 * g.sx * (a - cx), 2 * g.sy * (cy - c), 0, 1]);
  }

  // The part's inner texels in drawing-buffer pixels (y up), for the scissor: neighbouring tiles round their common
  // edge alike, so they meet with no gap and no overlap.
  function scissorBox(g, part) {
    var cx = 0.5 + state.pan[0], cy = 0.5 + state.pan[1];
    function px(u) { return Math.round((g.sx * (u - cx) + 0.5) * g.bw); }
    function py(v) { return Math.round((g.sy * (cy - v) + 0.5) * g.bh); }
    var x0 = px(part.inner[0] / W), x1 = px(part.inner[2] / W), y0 = py(part.inner[3] / H), y1 = py(part.inner[1] / H);
    return [x0, y0, Math.max(0, x1 - x0), Math.max(0, y1 - y0)];
  }

  // the canvas point (canvas units, y down) under a client position
  function canvasPoint(clientX, clientY) {
    var r = canvas.getBoundingClientRect(), g = layout();
    var nx = (clientX - r.left) / r.width * 2 - 1, ny = 1 - (clientY - r.top) / r.height * 2;
    return [(nx + 2 * g.sx * (0.5 + state.pan[0])) / (2 * g.sx), (2 * g.sy * (0.5 + state.pan[1]) - ny) / (2 * g.sy)];
  }

  // ---- uniforms: the values render.Uniforms gives the desktop hosts ----
  function space(x, y, z) { return [x, (1 - y) * ASPECT, z]; }

  function shadedLights() {
    var lights = SCENE.lights.map(function (l) { return { x: l.x, y: l.y, z: l.z, colour: l.colour, directional: l.directional }; });
    lights[0] = { x: state.light[0], y: state.light[1], z: state.light[2], colour: state.colour, directional: false };
    if (state.mode !== 'raking') return lights;
    // raking: the first light becomes a directional one at the preset elevation and azimuth, the others go dark
    var e = state.rakingElevation * Math.PI / 180, a = state.rakingAzimuth * Math.PI / 180;
    return lights.map(function (l, i) {
      return i === 0 ? { x: Math.cos(e) * Math.cos(a), y: Math.cos(e) * Math.sin(a), z: Math.sin(e), colour: l.colour, directional: true }
                     : { x: l.x, y: l.y, z: l.z, colour: [0, 0, 0], directional: l.directional };
    });
  }

  function set(u, name, kind, value) {
    var loc = u[name];
    if (loc === undefined) return;   // the variant's program does not use it
    if (kind === '1i') gl.uniform1i(loc, value);
    else if (kind === '1f') gl.uniform1f(loc, value);
    else if (kind === '2f') gl.uniform2f(loc, value[0], value[1]);
    else if (kind === '3f') gl.uniform3f(loc, value[0], value[1], value[2]);
    else if (kind === '3fv') gl.uniform3fv(loc, value);
  }

  // A tile is lit in its own space: the canvas's shading space (canvas widths, y up) moved to the tile's corner and
  // scaled by its width, which the shaders take as the whole canvas; directions and the ratios of distances that
  // the lighting uses are unchanged by that, so the shared shaders light a tile as the canvas.
  function partSpace(part) {
    var k = W / part.width, ox = part.x / W, oy = (H - part.y - part.height) / W;
    return { scale: k, point: function (p) { return [(p[0] - ox) * k, (p[1] - oy) * k, p[2] * k]; } };
  }

  function setUniforms(u, g, part) {
    var ps = partSpace(part), TW = part.textures.colour.width, TH = part.textures.colour.height;
    gl.uniformMatrix4fv(u.trepsModelViewProjection, false, modelViewProjection(g, part));
    set(u, 'colourMap', '1i', 0);
    set(u, 'normalMap', '1i', 1);
    set(u, 'horizonLow', '1i', 2);
    set(u, 'horizonHigh', '1i', 3);
    set(u, 'bumpStrength', '1f', state.bump);
    set(u, 'aspect', '1f', part.height / part.width);
    var eye = RELIEF && state.eye ? ps.point(space(state.eye[0], state.eye[1], state.eye[2])) : null;
    var lights = shadedLights();
    if (RELIEF) {
      set(u, 'depth', '1f', RELIEF.depth * ps.scale);
      // a point light's penumbra is its size over its distance, both scaled; a light at infinity's is its size alone
      // (several lights share the one size: an extra light at infinity beside a point light gets a tile's scale wrong)
      set(u, 'lightSize', '1f', RELIEF.lightSize * (lights[0].directional ? 1 : ps.scale));
      set(u, 'texels', '2f', [TW, TH]);
      if (eye) set(u, 'eyePos', '3f', eye);
    }
    var pos = [], col = [], inf = [];
    lights.forEach(function (l) {
      var p = l.directional ? [l.x, l.y, l.z] : ps.point(space(l.x, l.y, l.z));
      if (l.directional) { var n = Math.hypot(p[0], p[1], p[2]); p = [p[0] / n, p[1] / n, p[2] / n]; }
      pos.push(p[0], p[1], p[2]);
      col.push(l.colour[0], l.colour[1], l.colour[2]);
      inf.push(l.directional ? 1 : 0, 0, 0);
    });
    set(u, 'lightCount', '1i', lights.length);
    set(u, 'lightPos', '3fv', pos);
    set(u, 'lightColour', '3fv', col);
    set(u, 'lightAtInfinity', '3fv', inf);
    set(u, 'ambient', '1f', SCENE.ambient);
    set(u, 'attenuationRadius', '1f', SCENE.attenuationRadius * ps.scale);
    // with a parallax eye the highlights are seen from that eye too, as on the desktop
    set(u, 'viewerPos', '3f', eye || ps.point(space(SCENE.viewer[0], SCENE.viewer[1], SCENE.viewer[2])));
    set(u, 'seDiffuse', '1f', state.seDiffuse);
    set(u, 'seSpecular', '1f', state.seSpecular);
    set(u, 'seExponent', '1f', state.seExponent);
    set(u, 'gain', '1f', state.gain);
    set(u, 'unsharpGain', '1f', state.unsharpGain);
    set(u, 'unsharpStep', '2f', [state.unsharpRadius / TW, state.unsharpRadius / TH]);
    set(u, 'diffuse', '1f', SCENE.diffuse);
    set(u, 'specular', '1f', state.specular);
    set(u, 'shininess', '1f', state.shininess);
    set(u, 'roughness', '1f', SCENE.roughness);
    set(u, 'f0', '1f', SCENE.f0);
    set(u, 'varnish', '1f', state.varnish);
    set(u, 'varnishRoughness', '1f', state.varnishRoughness);
    set(u, 'varnishStep', '2f', [SCENE.varnish.blurTexels / TW, SCENE.varnish.blurTexels / TH]);
  }

  // ---- drawing: on demand, one frame per change ----
  var frames = 0, pending = false, ready = false;

  function resize() {
    var dpr = window.devicePixelRatio || 1;
    var w = Math.max(1, Math.round(canvas.clientWidth * dpr)), h = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
  }

  function draw() {
    resize();
    var g = layout(), p = program(state.shader, defines(state));
    gl.viewport(0, 0, g.bw, g.bh);
    gl.disable(gl.SCISSOR_TEST);
    gl.clearColor(0.086, 0.086, 0.086, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.useProgram(p.program);
    gl.bindVertexArray(vao);
    var drawn = parts;
    if (levels) {
      var plan = tiledParts(g);
      drawn = plan.parts;
      level = plan.complete ? 'full' : 'preview';
      canvas.dataset.level = level;
      canvas.dataset.resident = String(residentTiles().length);
    }
    // a tile draws only its inner texels: its margins are there for the taps around its edge texels
    if (drawn.length > 1) gl.enable(gl.SCISSOR_TEST);
    drawn.forEach(function (part) {
      Object.keys(part.textures).forEach(function (name) {
        var t = part.textures[name];
        // one pixel per texel: sample the texel itself (as the OSMesa host does at the texture's size), else bilinear;
        // the horizon maps may be smaller than the others (WebMaps), and are then always interpolated
        var filter = Math.abs(g.pixelsPerTexel * part.width / t.width - 1) < 1e-9 ? gl.NEAREST : gl.LINEAR;
        gl.activeTexture(gl.TEXTURE0 + t.unit);
        gl.bindTexture(gl.TEXTURE_2D, t.texture);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
      });
      if (drawn.length > 1) { var box = scissorBox(g, part); gl.scissor(box[0], box[1], box[2], box[3]); }
      setUniforms(p.uniforms, g, part);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    });
    gl.disable(gl.SCISSOR_TEST);
    frames++;
    // performance.now() counts from the navigation's start: the first lit frame's time, for docs/performance.md
    if (frames === 1) {
      canvas.dataset.firstFrameMs = String(Math.round(performance.now()));
      canvas.dataset.firstLevel = level;
      canvas.dataset.firstFrameTileScripts = String(tileScripts);
    }
    if (level === 'full' && !canvas.dataset.fullFrameMs) canvas.dataset.fullFrameMs = String(Math.round(performance.now()));
    canvas.dataset.frames = String(frames);
  }

  function showView() {
    var text = viewText();
    canvas.dataset.view = text;
    if (location.hash.replace(/^#/, '') !== text) {
      try { history.replaceState(null, '', '#' + text); } catch (e) { /* a sandboxed frame may refuse; data-view still holds it */ }
    }
    if (linearButton) {
      linearButton.textContent = 'Linear light: ' + (state.linear ? 'on' : 'off');
      linearButton.setAttribute('aria-pressed', String(state.linear));
    }
    if (linkNotice) { say(linkNotice); linkNotice = ''; return; }
    if (camera.running) { say('camera on: the painting is a window for your eyes (frames stay in this browser) · eye ' + (state.eye ? list(state.eye) : 'not found yet')); return; }
    say(state.shader + ' · ' + state.mode + ' · light ' + list(state.light) + (RELIEF ? ' · shadows ' + (state.shadows ? 'on' : 'off') : '')
        + (state.zoom > 1 ? ' · zoom ' + num(state.zoom) : '') + ' — move the pointer to light it; M mode, H shadows, R reset');
  }

  function changed() {
    if (!ready) return;
    showView();
    if (pending) return;
    pending = true;
    requestAnimationFrame(function () {
      pending = false;
      try { draw(); } catch (e) { fail(e.message); }
    });
  }

  // ---- input: pointer light, drag, wheel zoom, keys as in the desktop viewer ----
  var drag = null;
  function lightTo(clientX, clientY) {
    var p = canvasPoint(clientX, clientY);
    state.light = [Math.max(-0.5, Math.min(1.5, p[0])), Math.max(-0.5, Math.min(1.5, p[1])), state.light[2]];
    changed();
  }

  canvas.addEventListener('pointerdown', function (e) {
    canvas.focus();
    var pan = e.shiftKey || e.button === 1 || e.button === 2;
    drag = { id: e.pointerId, pan: pan, x: e.clientX, y: e.clientY, start: state.pan.slice() };
    canvas.setPointerCapture(e.pointerId);
    if (!pan) lightTo(e.clientX, e.clientY);
  });
  canvas.addEventListener('pointermove', function (e) {
    if (drag && drag.id === e.pointerId && drag.pan) {
      var r = canvas.getBoundingClientRect(), g = layout();
      state.pan = [drag.start[0] - (e.clientX - drag.x) / r.width / g.sx, drag.start[1] - (e.clientY - drag.y) / r.height / g.sy];
      changed();
    } else if (drag || e.pointerType === 'mouse') {
      lightTo(e.clientX, e.clientY);   // a mouse lights where it hovers; touch and pen while they drag
    }
  });
  function endDrag(e) { if (drag && drag.id === e.pointerId) drag = null; }
  canvas.addEventListener('pointerup', endDrag);
  canvas.addEventListener('pointercancel', endDrag);
  canvas.addEventListener('contextmenu', function (e) { e.preventDefault(); });
  canvas.addEventListener('wheel', function (e) {
    e.preventDefault();
    var r = canvas.getBoundingClientRect(), before = canvasPoint(e.clientX, e.clientY);
    state.zoom = Math.max(1, Math.min(MAX_ZOOM, state.zoom * Math.pow(1.0015, -e.deltaY)));
    var g = layout(), nx = (e.clientX - r.left) / r.width * 2 - 1, ny = 1 - (e.clientY - r.top) / r.height * 2;
    // keep the canvas point under the pointer where it was
    state.pan = [before[0] - nx / (2 * g.sx) - 0.5, before[1] + ny / (2 * g.sy) - 0.5];
    if (state.zoom === 1) state.pan = [0, 0];
    changed();
  }, { passive: false });

  function colourIndex() {
    for (var i = 0; i < COLOURS.length; i++) if (COLOURS[i].every(function (c, k) { return Math.abs(c - state.colour[k]) < 1e-6; })) return i;
    return -1;
  }

  function adjustMode(step) {
    var first = Math.abs(step) === 1, sign = step > 0 ? 1 : -1;
    switch (state.mode) {
      case 'specular-enhancement':
        if (first) state.seSpecular = Math.max(0, state.seSpecular + 0.1 * sign); else state.seExponent = Math.max(1, state.seExponent * (sign > 0 ? 1.25 : 0.8));
        break;
      case 'diffuse-gain': if (first) state.gain = Math.max(0, state.gain + 0.5 * sign); break;
      case 'raking':
        if (first) state.rakingAzimuth += 15 * sign; else state.rakingElevation = Math.max(1, Math.min(89, state.rakingElevation + 5 * sign));
        break;
      case 'unsharp':
        if (first) state.unsharpGain = Math.max(0, state.unsharpGain + 0.5 * sign); else state.unsharpRadius = Math.max(1, Math.min(8, state.unsharpRadius + sign));
        break;
      default: break;
    }
  }

  canvas.addEventListener('keydown', function (e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    var k = e.key, l = state.light;
    switch (k) {
      case '+': case '=': case 'PageUp': state.light = [l[0], l[1], l[2] + Z_STEP]; break;
      case '-': case 'PageDown': state.light = [l[0], l[1], Math.max(MIN_Z, l[2] - Z_STEP)]; break;
      case 'c': case 'C': state.colour = COLOURS[(colourIndex() + 1) % COLOURS.length].slice(); break;
      case 'w': case 'W': state.specular += 0.1; break;
      case 's': case 'S': state.specular = Math.max(0, state.specular - 0.1); break;
      case 'q': case 'Q': state.shininess = Math.min(1000, state.shininess * 1.25); break;
      case 'a': case 'A': state.shininess = Math.max(1, state.shininess / 1.25); break;
      case 'e': case 'E': state.bump += 0.25; break;
      case 'd': case 'D': state.bump = Math.max(0, state.bump - 0.25); break;
      case 'h': case 'H': state.shadows = !state.shadows; break;
      case 'o': case 'O': state.occlusion = !state.occlusion; break;
      case 'l': case 'L': state.linear = !state.linear; break;
      case 'v': case 'V': state.varnish = Math.min(1, state.varnish + 0.1); break;
      case 'b': case 'B': state.varnish = Math.max(0, state.varnish - 0.1); break;
      case 'y': case 'Y': state.varnishRoughness = Math.max(0.01, state.varnishRoughness / 1.25); break;
      case 'u': case 'U': state.varnishRoughness = Math.min(1, state.varnishRoughness * 1.25); break;
      case 'm': case 'M': state.mode = MODES[(MODES.indexOf(state.mode) + 1) % MODES.length]; break;
      case 'n': case 'N': state.shader = MODELS[(MODELS.indexOf(state.shader) + 1) % MODELS.length]; break;
      case '[': adjustMode(-1); break;
      case ']': adjustMode(1); break;
      case ',': adjustMode(-2); break;
      case '.': adjustMode(2); break;
      case 'r': case 'R': state = initialState(); break;
      case 'ArrowLeft': state.pan = [state.pan[0] - 0.1 / state.zoom, state.pan[1]]; break;
      case 'ArrowRight': state.pan = [state.pan[0] + 0.1 / state.zoom, state.pan[1]]; break;
      case 'ArrowUp': state.pan = [state.pan[0], state.pan[1] - 0.1 / state.zoom]; break;
      case 'ArrowDown': state.pan = [state.pan[0], state.pan[1] + 0.1 / state.zoom]; break;
      default: return;
    }
    e.preventDefault();
    changed();
  });

  // linear light as a button too (the L key's switch), for a visitor without a keyboard: it says which way it shades
  var linearButton = document.getElementById('linear');
  if (linearButton) linearButton.addEventListener('click', function () {
    state.linear = !state.linear;
    changed();
    canvas.focus();   // the keys go on working after a click
  });

  window.addEventListener('resize', changed);
  canvas.addEventListener('webglcontextlost', function (e) {
    e.preventDefault();
    ready = false;
    say('the browser took the WebGL context back (memory or a GPU reset); reload the page to see the painting again');
  });
  window.addEventListener('hashchange', function () {
    if (location.hash.replace(/^#/, '') === canvas.dataset.view) return;
    applyView(location.hash);
    changed();
  });


  // ---- "Use camera": a head-coupled window, as the kiosk's off-axis view (track.WindowEye; docs/web.md) ----
  // The face is found in the page (camera.js), the eye placed in it and its distance taken from the face's width, as
  // the desktop tracker does without eyes; the eye then drives the parallax and the highlights, the canvas plane fixed
  // in the frame. Frames never leave the browser.
  var CAM = SCENE.camera, cameraButton = document.getElementById('camera');
  var camera = { running: false, frames: 0, faces: 0, face: null, eyePixel: null, smoothedPixel: null, viewPixel: null, eye: null,
                 distance: null, rawDistance: null, stream: null, video: null, smoother: null, distances: null, frameSize: null, trace: [] };
  // the last frames' (time, eye as found or null, eye drawn, state, distances), for tests to compare with the desktop's
  var TRACE_FRAMES = 1000;

  // The eye's frame pixel through the desktop's One Euro filter (track.OneEuroFilter, Casiez et al. 2012), with the
  // kiosk's default parameters (CameraSettings: cutoff at rest, its rise per px/s of speed; the speed's own 1 Hz
  // cutoff): a still head gives a still eye, a moving one little lag. Both axes share the cutoff, as on the desktop.
  function oneEuro(minCutoffHz, beta, derivativeCutoffHz) {
    var x, y, dx = 0, dy = 0, last = 0, primed = false;
    function alpha(cutoff, dt) { return 1 / (1 + 1 / (2 * Math.PI * cutoff) / dt); }
    return {
      reset: function (p, t) { x = p[0]; y = p[1]; dx = dy = 0; last = t; primed = true; return [x, y]; },
      filter: function (p, t) {
        if (!primed) return this.reset(p, t);
        var dt = t - last;
        if (!(dt > 0)) return [x, y];
        last = t;
        var aD = alpha(derivativeCutoffHz, dt);
        dx += aD * ((p[0] - x) / dt - dx);
        dy += aD * ((p[1] - y) / dt - dy);
        var a = alpha(minCutoffHz + beta * Math.hypot(dx, dy), dt);
        x += a * (p[0] - x);
        y += a * (p[1] - y);
        return [x, y];
      }
    };
  }

  // The desktop's track.PoseSmoother, line for line in behaviour: One Euro while the face is seen; lost, the last
  // point held for the hold time, then eased to the rest point (the calibrated centre) with a smoothstep; a gap under
  // a dropout is bridged; a face found after longer (or the very first) restarts the filter there and the output
  // glides from where it is to it, so the window never jumps. States are the desktop's TrackState, lower case.
  function smoothstep(t) { return t <= 0 ? 0 : t >= 1 ? 1 : t * t * (3 - 2 * t); }
  function towards(a, b, t) { return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]; }
  function poseSmoother(centre) {
    var filter = oneEuro(CAM.minCutoffHz, CAM.beta, CAM.derivativeCutoffHz);
    var me = { state: 'centred', output: centre, filtered: null }, lostSince = 0, held = null, glideFrom = null, glideStart = 0;
    function startGlide(p, t) {
      filter.reset(p, t);
      glideFrom = me.output;
      glideStart = t;
      me.state = 'recovering';
    }
    function found(p, t) {
      if (me.state === 'tracking') return (me.filtered = filter.filter(p, t));
      if (me.state === 'holding' && t - lostSince <= CAM.dropoutSeconds) {
        me.state = 'tracking';
        return (me.filtered = filter.filter(p, t));
      }
      if (me.state !== 'recovering') startGlide(p, t);
      me.filtered = filter.filter(p, t);
      var s = smoothstep((t - glideStart) / CAM.recoverSeconds);
      if (s >= 1) me.state = 'tracking';
      return towards(glideFrom, me.filtered, s);
    }
    function lost(t) {
      if (me.state === 'tracking' || me.state === 'recovering') {
        me.state = 'holding';
        lostSince = t;
        held = me.output;
      }
      if (me.state === 'centred') return centre;
      var gone = t - lostSince;
      if (gone < CAM.holdSeconds) return held;
      var s = CAM.easeSeconds > 0 ? smoothstep((gone - CAM.holdSeconds) / CAM.easeSeconds) : 1;
      if (s >= 1) {
        me.state = 'centred';
        return centre;
      }
      me.state = 'easing';
      return towards(held, centre, s);
    }
    /** The eye pixel for the frame at t seconds; p is null when no face was found in it. */
    me.update = function (p, t) { return (me.output = p ? found(p, t) : lost(t)); };
    return me;
  }

  // The desktop's track.DistanceEstimator.update: the face's distance low-passed with a time constant, so that a
  // one-pixel wobble of the face box does not shake the window's depth; held while the face is missing, started
  // afresh by a face seen again after the face-gone time (or a clock gone backwards). null until a first face.
  function distanceEstimator() {
    var smoothed = null, last = 0;
    return function (measured, t) {
      if (measured === null) return smoothed;
      var dt = t - last;
      if (smoothed === null || dt >= CAM.faceGoneSeconds || dt < 0) smoothed = measured;
      else smoothed += (measured - smoothed) * (1 - Math.exp(-dt / CAM.distanceSmoothingSeconds));
      last = t;
      return smoothed;
    };
  }

  // the depth of a face box w pixels wide in a frame fw wide, metres, calibrated (track.DistanceEstimator.measure)
  function focalPixels(fw) { return fw / 2 / Math.tan(CAM.fovDegrees * Math.PI / 360); }
  function measuredDistance(w, fw) { return focalPixels(fw) * CAM.faceBoxM / Math.max(1e-6, w) * CAM.distanceScale; }

  // the eye in the face box, frame pixels (the kiosk's eye point without eye keypoints)
  function eyePixelOf(face) {
    var box = { x: face.x + face.w / 2 - face.w * CAM.scaleFactor / 2, y: face.y + face.h / 2 - face.h * CAM.scaleFactor / 2,
                w: face.w * CAM.scaleFactor, h: face.h * CAM.scaleFactor };
    return [box.x + CAM.eyeX * box.w, box.y + CAM.eyeY * box.h];
  }

  // the eye at frame pixel (ex, ey), depth metres from the camera, before the window in canvas units
  function eyeInWindow(ex, ey, depth, fw, fh) {
    var f = focalPixels(fw);
    // a camera's own (unmirrored) frame: its right is the visitor's left
    var pe = [CAM.cameraXM - (ex - fw / 2) * depth / f, CAM.cameraYM - (ey - fh / 2) * depth / f, CAM.cameraZM + depth];
    // the page stands for the screen: a window of the settings' screen width, centred, the viewport's aspect
    var r = canvas.getBoundingClientRect(), ww = CAM.screenWidthM, wh = ww * r.height / r.width;
    var win = [(pe[0] + ww / 2) / ww, (wh / 2 - pe[1]) / ww, pe[2] / ww];
    // window widths from the viewport's top-left to canvas units of the painting as drawn
    var g = layout(), pw = g.sx * r.width, ph = g.sy * r.height;
    var left = r.width / 2 - pw * (0.5 + state.pan[0]), top = r.height / 2 - ph * (0.5 + state.pan[1]);
    return { eye: [(win[0] * r.width - left) / pw, (win[1] * r.width - top) / ph * ASPECT, win[2] * r.width / pw] };
  }

  var grabber = document.createElement('canvas'), grab = grabber.getContext('2d', { willReadFrequently: true });
  function track() {
    if (!camera.running) return;
    var v = camera.video, fw = v.videoWidth, fh = v.videoHeight;
    if (fw > 0 && fh > 0) {
      grabber.width = fw;
      grabber.height = fh;
      grab.drawImage(v, 0, 0, fw, fh);
      var px = grab.getImageData(0, 0, fw, fh).data, gray = new Float32Array(fw * fh);
      for (var i = 0; i < gray.length; i++) gray[i] = 0.299 * px[4 * i] + 0.587 * px[4 * i + 1] + 0.114 * px[4 * i + 2];
      var faces = window.TrepsFaces.detect(gray, fw, fh, fw / 8), now = performance.now() / 1000;
      camera.frames++;
      // a new frame size is a new camera: a fresh smoother at its rest point (FrameProcessor does the same)
      if (!camera.smoother || camera.frameSize[0] !== fw || camera.frameSize[1] !== fh) {
        camera.smoother = poseSmoother([CAM.centreX * fw, CAM.centreY * fh]);
        camera.frameSize = [fw, fh];
      }
      var raw = faces.length ? eyePixelOf(faces[0]) : null, out = camera.smoother.update(raw, now);
      var rawDistance = faces.length ? measuredDistance(faces[0].w, fw) : null, distance = camera.distances(rawDistance, now);
      if (faces.length) {
        camera.faces++;
        camera.face = [faces[0].x, faces[0].y, faces[0].w, faces[0].h];
        camera.eyePixel = raw;
        camera.smoothedPixel = camera.smoother.filtered;
        camera.rawDistance = rawDistance;
      }
      camera.viewPixel = out;
      camera.distance = distance;
      // before the first face there is no distance, and the view keeps the eye it opened with
      if (distance !== null) {
        var at = eyeInWindow(out[0], out[1], distance, fw, fh);
        camera.eye = at.eye;
        var shown = at.eye.map(function (c) { return +c.toFixed(4); });
        if (!state.eye || shown.some(function (c, k) { return c !== state.eye[k]; })) {
          state.eye = shown;
          changed();
        }
      }
      camera.trace.push({ t: now, raw: raw, out: out, state: camera.smoother.state, eye: camera.eye,
                          face: faces.length ? camera.face : null, rawDistance: rawDistance, distance: distance });
      if (camera.trace.length > TRACE_FRAMES) camera.trace.shift();
    }
    if (v.requestVideoFrameCallback) v.requestVideoFrameCallback(track); else requestAnimationFrame(track);
  }

  function stopCamera(line) {
    camera.running = false;
    if (camera.stream) camera.stream.getTracks().forEach(function (t) { t.stop(); });
    camera.stream = null;
    cameraButton.textContent = 'Use camera';
    if (line) say(line);
  }

  function startCamera() {
    if (!RELIEF) { say('no camera window: this page has no height field, so nothing to see through the window'); return; }
    if (!navigator.mediaDevices || !navigator.mediaDevices.getUserMedia) {
      say('no camera: this browser gives the page none (it needs https, localhost or a local file); the pointer still moves the light');
      return;
    }
    navigator.mediaDevices.getUserMedia({ video: { width: 320, height: 240 }, audio: false }).then(function (stream) {
      var v = camera.video || (camera.video = document.createElement('video'));
      v.muted = true;
      v.playsInline = true;
      v.srcObject = stream;
      camera.stream = stream;
      camera.running = true;
      camera.smoother = null;
      // a new stream is a new source: its distance starts afresh at its first face
      camera.distances = distanceEstimator();
      cameraButton.textContent = 'Stop camera';
      say('camera on: the painting is a window for your eyes (frames stay in this browser)');
      return v.play().then(track);
    }).catch(function (e) {
      var why = e && e.name === 'NotAllowedError' ? 'permission refused' : e && e.name === 'NotFoundError' ? 'none found' : (e && e.message) || String(e);
      stopCamera('no camera (' + why + '); the pointer still moves the light');
    });
  }

  if (cameraButton) cameraButton.addEventListener('click', function () { if (camera.running) stopCamera('camera off'); else startCamera(); });

  // ---- a handle for tests and host pages ----
  window.treps = {
    /** The view as the fragment writes it. */
    view: function () { return viewText(); },
    /**
     * The head tracking: whether it runs, frames seen, frames with a face, the last face box, its eye as found and as
     * One-Euro-smoothed (frame pixels), the smoother's state (tracking, recovering, holding, easing, centred) and the
     * eye pixel it gives (held, eased or glided), the last face's distance as measured and as smoothed (metres, null
     * before a first face), and the eye drawn (canvas units).
     */
    camera: function () {
      return { running: camera.running, frames: camera.frames, faces: camera.faces, face: camera.face, eyePixel: camera.eyePixel,
               smoothedPixel: camera.smoothedPixel, state: camera.smoother ? camera.smoother.state : 'centred', viewPixel: camera.viewPixel,
               rest: camera.frameSize ? [CAM.centreX * camera.frameSize[0], CAM.centreY * camera.frameSize[1]] : null, eye: camera.eye,
               rawDistance: camera.rawDistance, distance: camera.distance };
    },
    /**
     * The last frames the smoother saw, oldest first: time (s), eye as found (null: no face), eye pixel given, state,
     * eye drawn, face box (null: none), the face's distance as measured (null: no face) and as smoothed (metres).
     */
    cameraTrace: function () { return camera.trace.slice(); },
    /**
     * The page's distances smoothed afresh from measured ones [[metres or null, seconds], ...], as the camera's own
     * estimator does: for tests to try gaps a replay cannot give (a face back after 0.5-2.5 s, a clock gone back).
     */
    smoothDistances: function (measured) {
      var d = distanceEstimator();
      return measured.map(function (m) { return d(m[0], m[1]); });
    },
    /** A large canvas's tiles: the scripts loaded so far in order, those with textures now, the level the view needs (its factor; 0: the overview, or no tiles). */
    tiles: function () {
      var need = levels && overview ? neededLevel(layout()) : null;
      return { loaded: tileLog.slice(), resident: residentTiles(), need: need ? need.factor : 0, budget: RESIDENT_TILES };
    },
    /** Draws now and returns the frame, RGBA rows top first, as base64. */
    pixels: function () {
      draw();
      var w = canvas.width, h = canvas.height, px = new Uint8Array(w * h * 4), out = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      for (var y = 0; y < h; y++) out.set(px.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
      var s = '';
      for (var i = 0; i < out.length; i += 0x8000) s += String.fromCharCode.apply(null, out.subarray(i, i + 0x8000));
      return { width: w, height: h, rgba: btoa(s) };
    },
    /** Compiles every model in every mode with every relief and linear-light switch; returns the failures (none: an empty list). */
    compileAll: function () {
      var failures = [], saved = state;
      MODELS.forEach(function (model) {
        MODES.forEach(function (mode) {
          [[false, false, null, 0, false], [true, true, [0.3, 0.4, 1.5], 0.5, true], [true, false, null, 0.5, false], [false, true, [0.5, 0.5, 2], 0, true]].forEach(function (r) {
            state = Object.assign(initialState(), { shader: model, mode: mode, shadows: r[0], occlusion: r[1], eye: r[2], varnish: r[3], linear: r[4] });
            try { program(model, defines(state)); } catch (e) { failures.push(e.message); }
          });
        });
      });
      state = saved;
      return failures;
    }
  };

  canvas.dataset.scriptMs = String(Math.round(performance.now()));
  var started = performance.now();
  applyView(location.hash);
  // a large canvas shows its overview (at most 512 texels a side) first, then the tiles its view needs; a small one its maps
  var first = PREVIEW ? loadLevel(PREVIEW.maps, 'preview').then(function () {
    ready = true;
    changed();
    // let that frame be drawn and shown before maps.js's parse takes the main thread
    return new Promise(function (resolve) { requestAnimationFrame(function () { setTimeout(resolve, 0); }); });
  }) : Promise.resolve();
  first.then(function () { return loadScript('maps.js'); })
    .then(function () {
      if (window.TREPS_MAPS.levels) { indexLevels(window.TREPS_MAPS); return null; }
      return loadLevel(window.TREPS_MAPS, 'full');
    })
    .then(function () {
      ready = true;
      canvas.dataset.loadMs = String(Math.round(performance.now() - started));
      // the keys work at once on the page itself; inside a host page's frame the host keeps the focus
      if (window.self === window.top && document.activeElement === document.body) canvas.focus();
      changed();
    }).catch(function (e) { fail('cannot load the maps: ' + e.message); });
})();

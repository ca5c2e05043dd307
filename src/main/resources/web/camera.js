// The page's face detector: the Viola-Jones cascade the desktop tracker uses (cascade.js, from
// cascades/haarcascade_frontalface_default.xml), evaluated as OpenCV does (an image pyramid, 24x24 windows, the
// variance-normalised stump thresholds), then the detections grouped and the largest face taken, as the tracker
// picks its owner. Frames never leave the browser: this runs on the pixels of the <video> in the page.
(function () {
  'use strict';
  var C = window.TREPS_CASCADE;

  function integrals(gray, w, h) {
    var W = w + 1, sum = new Float64Array(W * (h + 1)), sq = new Float64Array(W * (h + 1));
    for (var y = 0; y < h; y++) {
      var row = 0, rowSq = 0;
      for (var x = 0; x < w; x++) {
        var v = gray[y * w + x];
        row += v;
        rowSq += v * v;
        sum[(y + 1) * W + x + 1] = sum[y * W + x + 1] + row;
        sq[(y + 1) * W + x + 1] = sq[y * W + x + 1] + rowSq;
      }
    }
    return { sum: sum, sq: sq, W: W };
  }

  function rect(t, W, x, y, w, h) { return t[(y + h) * W + x + w] - t[y * W + x + w] - t[(y + h) * W + x] + t[y * W + x]; }

  function windowPasses(ii, x, y) {
    var W = ii.W, cw = C.width, ch = C.height;
    // OpenCV normalises by the window shrunk by one pixel on each side
    var area = (cw - 2) * (ch - 2);
    var s = rect(ii.sum, W, x + 1, y + 1, cw - 2, ch - 2), q = rect(ii.sq, W, x + 1, y + 1, cw - 2, ch - 2);
    var nf = area * q - s * s;
    nf = nf > 0 ? Math.sqrt(nf) : 1;
    for (var k = 0; k < C.stages.length; k++) {
      var stage = C.stages[k], total = 0;
      for (var j = 0; j < stage.stumps.length; j++) {
        var st = stage.stumps[j], f = C.features[st[0]], value = 0;
        for (var r = 0; r < f.length; r++) value += f[r][4] * rect(ii.sum, W, x + f[r][0], y + f[r][1], f[r][2], f[r][3]);
        total += value < st[1] * nf ? st[2] : st[3];
      }
      if (total < stage.threshold) return false;
    }
    return true;
  }

  function resize(gray, w, h, nw, nh) {
    var out = new Float32Array(nw * nh), sx = w / nw, sy = h / nh;
    for (var y = 0; y < nh; y++) {
      var fy = Math.min(h - 1, (y + 0.5) * sy - 0.5), y0 = Math.max(0, Math.floor(fy)), y1 = Math.min(h - 1, y0 + 1), ty = Math.max(0, fy - y0);
      for (var x = 0; x < nw; x++) {
        var fx = Math.min(w - 1, (x + 0.5) * sx - 0.5), x0 = Math.max(0, Math.floor(fx)), x1 = Math.min(w - 1, x0 + 1), tx = Math.max(0, fx - x0);
        var a = gray[y0 * w + x0] * (1 - tx) + gray[y0 * w + x1] * tx, b = gray[y1 * w + x0] * (1 - tx) + gray[y1 * w + x1] * tx;
        out[y * nw + x] = a * (1 - ty) + b * ty;
      }
    }
    return out;
  }

  // detections that overlap by more than half the smaller one's side join a group; a group of at least minNeighbours
  // is a face, its box the members' mean (OpenCV's groupRectangles in spirit)
  function group(boxes, minNeighbours) {
    var groups = [];
    boxes.forEach(function (b) {
      for (var i = 0; i < groups.length; i++) {
        var g = groups[i], m = g.mean, d = 0.2 * Math.min(m.w, b.w);
        if (Math.abs(m.x - b.x) <= d && Math.abs(m.y - b.y) <= d && Math.abs(m.w - b.w) <= d * 1.5) {
          g.members.push(b);
          var n = g.members.length;
          g.mean = { x: m.x + (b.x - m.x) / n, y: m.y + (b.y - m.y) / n, w: m.w + (b.w - m.w) / n, h: m.h + (b.h - m.h) / n };
          return;
        }
      }
      groups.push({ members: [b], mean: { x: b.x, y: b.y, w: b.w, h: b.h } });
    });
    return groups.filter(function (g) { return g.members.length >= minNeighbours; }).map(function (g) { return g.mean; });
  }

  /** Faces in a grey image (0..255, rows top first) as boxes {x, y, w, h} in its pixels, largest first. */
  function detect(gray, w, h, minFace) {
    var found = [], cw = C.width, ch = C.height;
    for (var scale = Math.max(1, (minFace || cw) / cw); cw * scale <= w && ch * scale <= h; scale *= 1.1) {
      var nw = Math.floor(w / scale), nh = Math.floor(h / scale);
      var ii = integrals(scale === 1 ? gray : resize(gray, w, h, nw, nh), nw, nh);
      var step = scale > 2 ? 1 : 2;
      for (var y = 0; y + ch <= nh; y += step)
        for (var x = 0; x + cw <= nw; x += step)
          if (windowPasses(ii, x, y)) found.push({ x: x * scale, y: y * scale, w: cw * scale, h: ch * scale });
    }
    return group(found, 3).sort(function (a, b) { return b.w - a.w; });
  }

  window.TrepsFaces = { detect: detect };
})();

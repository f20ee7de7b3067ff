// Label placement for the replay page (arena view): the same greedy rule as `arena render`'s
// labels (arena/report/label_placement.h). Labels are placed in order, each at the first of its
// candidate positions around its anchor (right, left, above, below, the four diagonals, then
// the same ring farther out) that lies inside the bounds and overlaps no label placed before
// it and no obstacle; when every candidate is taken, the free place nearest the anchor on a
// grid over the bounds (covering obstacles as little as possible); only when the grid has no
// free place either, the candidate that overlaps least. Every box is inside the bounds.
// Boxes are {x, y, w, h}, y down.
"use strict";

const ReplayLabels = (() => {
  const RINGS = 3;

  function overlap(a, b) {
    const w = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
    const h = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
    return w > 0 && h > 0 ? w * h : 0;
  }

  function inside(box, bounds) {
    return box.x >= bounds.x && box.y >= bounds.y && box.x + box.w <= bounds.x + bounds.w &&
      box.y + box.h <= bounds.y + bounds.h;
  }

  function clamp(b, bounds) {
    return {
      x: Math.max(bounds.x, Math.min(b.x, bounds.x + bounds.w - b.w)),
      y: Math.max(bounds.y, Math.min(b.y, bounds.y + bounds.h - b.h)),
      w: b.w, h: b.h,
    };
  }

  function candidates(r) {
    const out = [];
    for (let k = 0; k < RINGS; ++k) {
      const d = r.radius + r.gap + k * (r.h + r.gap);
      const { x, y, w, h } = r;
      out.push({ x: x + d, y: y - h / 2 }, { x: x - d - w, y: y - h / 2 },
        { x: x - w / 2, y: y - d - h }, { x: x - w / 2, y: y + d },
        { x: x + d, y: y - d - h }, { x: x - d - w, y: y - d - h },
        { x: x + d, y: y + d }, { x: x - d - w, y: y + d });
    }
    return out.map((p) => ({ x: p.x, y: p.y, w: r.w, h: r.h }));
  }

  const labelCost = (b, placed) => placed.reduce((c, p) => c + overlap(b, p), 0);
  const obstacleCost = (b, obstacles) => obstacles.reduce((c, o) => c + overlap(b, o), 0);

  // The grid's free place (no label overlap) covering obstacles least, then nearest the anchor.
  function gridPlace(r, bounds, placed, obstacles) {
    let best = null;
    let bestCost = Infinity;
    const sx = Math.max(1, r.w / 4), sy = Math.max(1, r.h / 2);
    for (let y = bounds.y; y + r.h <= bounds.y + bounds.h + 1e-9; y += sy) {
      for (let x = bounds.x; x + r.w <= bounds.x + bounds.w + 1e-9; x += sx) {
        const b = { x, y, w: r.w, h: r.h };
        if (labelCost(b, placed) > 0) continue;
        const dx = x + r.w / 2 - r.x, dy = y + r.h / 2 - r.y;
        const cost = 1e6 * obstacleCost(b, obstacles) + Math.hypot(dx, dy);
        if (cost < bestCost) { best = b; bestCost = cost; }
      }
    }
    return best;
  }

  // requests: [{x, y, radius, w, h, gap}] (x, y: the anchor's centre). Returns one box each.
  function place(requests, bounds, obstacles) {
    const placed = [];
    for (const r of requests) {
      let best = null;
      let bestCost = Infinity;
      for (const c of candidates(r)) {
        const b = clamp(c, bounds);
        const moved = b.x !== c.x || b.y !== c.y;
        const cost = 4 * labelCost(b, placed) + obstacleCost(b, obstacles) + (moved ? 1e-3 : 0);
        if (cost < bestCost) { best = b; bestCost = cost; }
        if (cost === 0) break;
      }
      if (labelCost(best, placed) > 0) best = gridPlace(r, bounds, placed, obstacles) || best;
      placed.push(best);
    }
    return placed;
  }

  return { place, overlap, inside };
})();

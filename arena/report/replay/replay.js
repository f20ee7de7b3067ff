// The replay page's script (arena view; docs/replay-page.md): joins the page's data chunks into
// one typed array per column, then draws frame K on the field canvas at the screen's pixel
// density (the field of the log's config, the true robots and ball, each team's belief when
// switched on, and each acting robot's tactic and skill, path, aim line and target as in the
// paper's Fig. 5, with labels placed by labels.js), the plays and weights, the score and clock,
// and a timeline of referee events, goals and play starts and ends. The URL fragment holds the
// frame (#frame=K). window.replay is the small interface the browser test drives.
"use strict";

(() => {
  const startMs = performance.now();
  const TEAMS = ["yellow", "blue"];
  const FILL = ["#f5d90a", "#2f6fde"];
  const INK = ["#5c4a00", "#0a1f5c"];  // Fig. 5's dark debug lines, in each team's shade
  const BELIEF = ["#fff176", "#90caf9"];
  const OPPONENT_BELIEF = ["#ffb74d", "#ce93d8"];
  const PLAN_AIM = 1;
  const PLAN_TARGET = 2;
  const MARGIN_MM = 60;

  // ---- Data: the chunks joined into columns -----------------------------------------------

  const header = JSON.parse(document.getElementById("replay-header").textContent);
  const strings = JSON.parse(document.getElementById("replay-strings").textContent);
  const chunks = Array.from(document.querySelectorAll("script.replay-chunk"),
    (s) => JSON.parse(s.textContent));

  function join(get) {
    let total = 0;
    for (const c of chunks) total += get(c).length;
    const out = new Int32Array(total);
    let at = 0;
    for (const c of chunks) { out.set(get(c), at); at += get(c).length; }
    return out;
  }

  // starts[k] is the first item of frame (or parent item) k; starts[n] the item count.
  function starts(counts) {
    const out = new Int32Array(counts.length + 1);
    for (let i = 0; i < counts.length; ++i) out[i + 1] = out[i] + counts[i];
    return out;
  }

  const FRAME_COLUMNS = ["tick", "phase", "referee", "score_yellow", "score_blue", "ball_x",
    "ball_y", "robot_n", "event_n", "robot_key", "robot_x", "robot_y", "robot_theta",
    "event_kind", "event_team", "event_detail"];
  const TEAM_COLUMNS = ["ball_n", "own_n", "opp_n", "plan_n", "play", "weight_n", "started_n",
    "ended_n", "ball_x", "ball_y", "ball_seen", "own_id", "own_x", "own_y", "own_theta",
    "opp_x", "opp_y", "plan_id", "plan_tactic", "plan_skill", "plan_flags", "plan_aim_x",
    "plan_aim_y", "plan_target_x", "plan_target_y", "plan_path_n", "path_x", "path_y", "weight",
    "started_play", "started_entry", "ended_play", "ended_result"];

  // The count column of each item column (docs/replay-page.md); the others are per frame, but
  // for the path columns, which the page keeps as values.
  const COUNTS = { robot_key: "robot_n", robot_x: "robot_n", robot_y: "robot_n",
    robot_theta: "robot_n", event_kind: "event_n", event_team: "event_n", event_detail: "event_n" };
  const TEAM_COUNTS = { ball_x: "ball_n", ball_y: "ball_n", ball_seen: "ball_n", own_id: "own_n",
    own_x: "own_n", own_y: "own_n", own_theta: "own_n", opp_x: "opp_n", opp_y: "opp_n",
    plan_id: "plan_n", plan_tactic: "plan_n", plan_skill: "plan_n", plan_flags: "plan_n",
    plan_aim_x: "plan_n", plan_aim_y: "plan_n", plan_target_x: "plan_n", plan_target_y: "plan_n",
    plan_path_n: "plan_n", path_x: null, path_y: null, weight: "weight_n",
    started_play: "started_n", started_entry: "started_n", ended_play: "ended_n",
    ended_result: "ended_n" };

  // Undoes the chunk's differences from the previous frame, in place: per-frame columns first,
  // whose counts the item columns need.
  function undoDifferences(columns, counts, frames) {
    for (const name of Object.keys(columns)) {
      if (name in counts) continue;
      const v = columns[name];
      for (let f = 1; f < v.length; ++f) v[f] += v[f - 1];
    }
    for (const [name, countName] of Object.entries(counts)) {
      if (countName === null || !(name in columns)) continue;
      const v = columns[name], n = columns[countName];
      let start = 0, previous = 0;
      for (let f = 0; f < frames; ++f) {
        if (f > 0 && n[f] === n[f - 1]) for (let j = 0; j < n[f]; ++j) v[start + j] += v[previous + j];
        previous = start;
        start += n[f];
      }
    }
  }
  for (const c of chunks) {
    const frameColumns = {};
    for (const name of FRAME_COLUMNS) frameColumns[name] = c[name];
    undoDifferences(frameColumns, COUNTS, c.frames);
    for (const team of TEAMS) undoDifferences(c[team], TEAM_COUNTS, c.frames);
  }

  const D = {};
  for (const name of FRAME_COLUMNS) D[name] = join((c) => c[name]);
  D.robots = starts(D.robot_n);
  D.events = starts(D.event_n);
  D.teams = TEAMS.map((team) => {
    const t = {};
    for (const name of TEAM_COLUMNS) t[name] = join((c) => c[team][name]);
    t.balls = starts(t.ball_n);
    t.own = starts(t.own_n);
    t.opp = starts(t.opp_n);
    t.plans = starts(t.plan_n);
    t.paths = starts(t.plan_path_n);
    t.weights = starts(t.weight_n);
    t.started = starts(t.started_n);
    t.ended = starts(t.ended_n);
    return t;
  });
  chunks.length = 0;  // the columns hold everything now
  const FRAMES = D.tick.length;
  const text = (i) => (i >= 0 && i < strings.length ? strings[i] : "");

  // ---- Derived: marks, stops, weights --------------------------------------------------------

  const goals = [];      // frames with a goal event
  const stops = [];      // frames with any referee event (goals, stoppages, restarts)
  const eventMarks = []; // {frame, kind, team}
  for (let k = 0; k < FRAMES; ++k) {
    let goal = false;
    for (let e = D.events[k]; e < D.events[k + 1]; ++e) {
      const kind = text(D.event_kind[e]);
      eventMarks.push({ frame: k, kind, team: D.event_team[e] });
      if (kind === "goal") goal = true;
    }
    if (D.event_n[k] > 0) stops.push(k);
    if (goal) goals.push(k);
  }
  const playMarks = D.teams.map((t) => {
    const out = [];
    for (let k = 0; k < FRAMES; ++k) {
      if (t.started_n[k] > 0) out.push({ frame: k, start: true });
      if (t.ended_n[k] > 0) out.push({ frame: k, start: false });
    }
    return out;
  });
  // Per team: the frames whose line carries the weights, and each playbook entry's name.
  const weightFrames = D.teams.map((t) => {
    const out = [];
    for (let k = 0; k < FRAMES; ++k) if (t.weight_n[k] > 0) out.push(k);
    return out;
  });
  const entryNames = D.teams.map((t) => {
    const names = new Map();
    for (let i = 0; i < t.started_entry.length; ++i) {
      if (t.started_entry[i] >= 0) names.set(t.started_entry[i], text(t.started_play[i]));
    }
    return names;
  });

  // The last element of a sorted list at most k (or -1); the first above k (or -1).
  function lastAtMost(list, k) {
    let lo = 0, hi = list.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (list[mid] <= k) lo = mid + 1; else hi = mid; }
    return lo > 0 ? list[lo - 1] : -1;
  }
  function firstAbove(list, k) {
    let lo = 0, hi = list.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (list[mid] <= k) lo = mid + 1; else hi = mid; }
    return lo < list.length ? list[lo] : -1;
  }

  // ---- State ------------------------------------------------------------------------------------

  const state = { frame: 0, playing: false, speed: 1, belief: [false, false], plans: true };
  const $ = (id) => document.getElementById(id);
  const canvas = $("field");
  const ctx = canvas.getContext("2d");
  const marks = $("marks");
  const marksCtx = marks.getContext("2d");

  // ---- Geometry: world millimetres to canvas CSS pixels --------------------------------------

  const F = header.field;
  const extentX = F.length_mm / 2 + F.goal_depth_mm + F.goal_wall_thickness_mm + MARGIN_MM;
  const extentY = F.width_mm / 2 + F.wall_thickness_mm + MARGIN_MM;
  const view = { scale: 1, ox: 0, oy: 0, width: 0, height: 0 };

  function layout() {
    const dpr = window.devicePixelRatio || 1;
    const rect = canvas.getBoundingClientRect();
    const width = Math.max(1, rect.width), height = Math.max(1, rect.height);
    canvas.width = Math.round(width * dpr);
    canvas.height = Math.round(height * dpr);
    view.width = width;
    view.height = height;
    view.scale = Math.min(width / (2 * extentX), height / (2 * extentY));
    view.ox = width / 2;
    view.oy = height / 2;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const m = marks.getBoundingClientRect();
    marks.width = Math.round(Math.max(1, m.width) * dpr);
    marks.height = Math.round(Math.max(1, m.height) * dpr);
    marksCtx.setTransform(dpr, 0, 0, dpr, 0, 0);
  }
  const px = (x) => view.ox + x * view.scale;
  const py = (y) => view.oy - y * view.scale;
  const len = (mm) => mm * view.scale;

  // ---- Drawing the field ------------------------------------------------------------------------

  function rect(xMin, yMax, w, h, fill) {
    ctx.fillStyle = fill;
    ctx.fillRect(px(xMin), py(yMax), len(w), len(h));
  }

  function drawField() {
    const hl = F.length_mm / 2, hw = F.width_mm / 2, wall = F.wall_thickness_mm;
    ctx.fillStyle = "#1e1e1e";
    ctx.fillRect(0, 0, view.width, view.height);
    rect(-hl - wall, hw + wall, F.length_mm + 2 * wall, F.width_mm + 2 * wall, "#3a3a3a");
    rect(-hl, hw, F.length_mm, F.width_mm, "#2e7d32");
    const back = F.goal_depth_mm + F.goal_wall_thickness_mm;
    for (const sign of [-1, 1]) {
      rect(sign < 0 ? -hl - back : hl, F.goal_width_mm / 2 + F.goal_wall_thickness_mm, back,
        F.goal_width_mm + 2 * F.goal_wall_thickness_mm, "#3a3a3a");
      rect(sign < 0 ? -hl - F.goal_depth_mm : hl, F.goal_width_mm / 2, F.goal_depth_mm,
        F.goal_width_mm, "#bdbdbd");
    }
    const lw = F.line_width_mm;
    ctx.strokeStyle = "#ffffff";
    ctx.lineWidth = Math.max(1, len(lw));
    ctx.strokeRect(px(-hl + lw / 2), py(hw - lw / 2), len(F.length_mm - lw), len(F.width_mm - lw));
    ctx.beginPath();
    ctx.moveTo(px(0), py(hw));
    ctx.lineTo(px(0), py(-hw));
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(px(0), py(0), len(F.centre_circle_radius_mm), 0, 2 * Math.PI);
    ctx.stroke();
    for (const sign of [-1, 1]) {
      const xMin = sign < 0 ? -hl : hl - F.defense_area_depth_mm;
      ctx.strokeRect(px(xMin), py(F.defense_area_width_mm / 2), len(F.defense_area_depth_mm),
        len(F.defense_area_width_mm));
      ctx.beginPath();
      ctx.arc(px(sign * (hl - F.penalty_mark_distance_mm)), py(0), Math.max(1.5, len(1.5 * lw)),
        0, 2 * Math.PI);
      ctx.fillStyle = "#ffffff";
      ctx.fill();
    }
  }

  // ---- Drawing a frame --------------------------------------------------------------------------

  function robotsAt(k) {
    const out = [];
    for (let i = D.robots[k]; i < D.robots[k + 1]; ++i) {
      out.push({ team: D.robot_key[i] >> 4, id: D.robot_key[i] & 15, x: D.robot_x[i],
        y: D.robot_y[i], theta: D.robot_theta[i] / 1000 });
    }
    return out;
  }

  function drawRobot(r) {
    const radius = len(header.robot_radius_mm);
    const x = px(r.x), y = py(r.y);
    ctx.beginPath();
    ctx.arc(x, y, radius, 0, 2 * Math.PI);
    ctx.fillStyle = FILL[r.team];
    ctx.fill();
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = "#000000";
    ctx.stroke();
    // The heading mark runs from half the radius to the kicker, leaving the centre to the id.
    const c = Math.cos(r.theta), s = Math.sin(r.theta);
    ctx.beginPath();
    ctx.moveTo(x + 0.5 * radius * c, y - 0.5 * radius * s);
    ctx.lineTo(x + radius * c, y - radius * s);
    ctx.lineWidth = Math.max(1.5, radius / 6);
    ctx.stroke();
    ctx.fillStyle = "#000000";
    ctx.font = `bold ${Math.max(8, Math.round(radius * 0.8))}px sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText(String(r.id), x, y);
  }

  function drawBall(x, y, fill) {
    ctx.beginPath();
    ctx.arc(px(x), py(y), Math.max(2.5, len(header.ball_radius_mm)), 0, 2 * Math.PI);
    ctx.fillStyle = fill;
    ctx.fill();
    ctx.lineWidth = 1;
    ctx.strokeStyle = "#000000";
    ctx.stroke();
  }

  // A team's belief: its own robots and the ball as rings in its light shade, the opponents as
  // rings in another, so belief and truth can be told apart where they differ.
  function drawBelief(team, k) {
    const t = D.teams[team];
    const radius = len(header.robot_radius_mm);
    ctx.setLineDash([4, 3]);
    ctx.lineWidth = 2;
    ctx.strokeStyle = BELIEF[team];
    for (let i = t.own[k]; i < t.own[k + 1]; ++i) {
      const x = px(t.own_x[i]), y = py(t.own_y[i]), th = t.own_theta[i] / 1000;
      ctx.beginPath();
      ctx.arc(x, y, radius, 0, 2 * Math.PI);
      ctx.moveTo(x, y);
      ctx.lineTo(x + radius * Math.cos(th), y - radius * Math.sin(th));
      ctx.stroke();
    }
    ctx.strokeStyle = OPPONENT_BELIEF[team];
    for (let i = t.opp[k]; i < t.opp[k + 1]; ++i) {
      ctx.beginPath();
      ctx.arc(px(t.opp_x[i]), py(t.opp_y[i]), radius, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    for (let i = t.balls[k]; i < t.balls[k + 1]; ++i) {
      ctx.beginPath();
      ctx.arc(px(t.ball_x[i]), py(t.ball_y[i]), Math.max(4, len(2 * header.ball_radius_mm)), 0,
        2 * Math.PI);
      ctx.strokeStyle = BELIEF[team];
      ctx.lineWidth = t.ball_seen[i] ? 2 : 1;
      ctx.stroke();
    }
  }

  // What each acting robot of a team did (Fig. 5): path, aim line from the ball, target cross;
  // returns the label requests (anchored at the robot's true position).
  function drawPlans(team, k, robotAt) {
    const t = D.teams[team];
    const labels = [];
    ctx.strokeStyle = INK[team];
    ctx.lineWidth = 2;
    for (let p = t.plans[k]; p < t.plans[k + 1]; ++p) {
      const robot = robotAt.get(16 * team + t.plan_id[p]);
      const first = t.paths[p], last = t.paths[p + 1];
      if (last > first) {
        ctx.beginPath();
        if (last - first === 1 && robot) ctx.moveTo(px(robot.x), py(robot.y));
        else ctx.moveTo(px(t.path_x[first]), py(t.path_y[first]));
        for (let i = first; i < last; ++i) ctx.lineTo(px(t.path_x[i]), py(t.path_y[i]));
        ctx.stroke();
      }
      if (t.plan_flags[p] & PLAN_AIM) {
        ctx.setLineDash([8, 5]);
        ctx.beginPath();
        ctx.moveTo(px(D.ball_x[k]), py(D.ball_y[k]));
        ctx.lineTo(px(t.plan_aim_x[p]), py(t.plan_aim_y[p]));
        ctx.stroke();
        ctx.setLineDash([]);
      }
      if (t.plan_flags[p] & PLAN_TARGET) {
        const x = px(t.plan_target_x[p]), y = py(t.plan_target_y[p]), h = len(40);
        ctx.lineWidth = 3;
        ctx.beginPath();
        ctx.moveTo(x - h, y - h); ctx.lineTo(x + h, y + h);
        ctx.moveTo(x - h, y + h); ctx.lineTo(x + h, y - h);
        ctx.stroke();
        ctx.lineWidth = 2;
      }
      if (robot) {
        const skill = text(t.plan_skill[p]);
        labels.push({ team, robot, text: text(t.plan_tactic[p]) + (skill ? " / " + skill : "") });
      }
    }
    return labels;
  }

  const LABEL_FONT_PX = 11;
  const LABEL_HEIGHT = 15;
  const LABEL_PAD = 3;

  // Places and draws the labels inside the walls, clear of each other and of the robots.
  function drawLabels(labels, robots) {
    ctx.font = `${LABEL_FONT_PX}px sans-serif`;
    const radius = len(header.robot_radius_mm);
    const hl = F.length_mm / 2 + F.wall_thickness_mm, hw = F.width_mm / 2 + F.wall_thickness_mm;
    const bounds = { x: px(-hl), y: py(hw), w: len(2 * hl), h: len(2 * hw) };
    const obstacles = robots.map((r) => ({ x: px(r.x) - radius, y: py(r.y) - radius,
      w: 2 * radius, h: 2 * radius }));
    const requests = labels.map((l) => ({ x: px(l.robot.x), y: py(l.robot.y), radius, gap: 3,
      w: Math.min(bounds.w, ctx.measureText(l.text).width + 2 * LABEL_PAD), h: LABEL_HEIGHT }));
    const boxes = ReplayLabels.place(requests, bounds, obstacles);
    ctx.textAlign = "left";
    ctx.textBaseline = "middle";
    boxes.forEach((b, i) => {
      ctx.fillStyle = "rgba(255, 255, 255, 0.85)";
      ctx.fillRect(b.x, b.y, b.w, b.h);
      ctx.fillStyle = INK[labels[i].team];
      ctx.fillText(labels[i].text, b.x + LABEL_PAD, b.y + b.h / 2, b.w - 2 * LABEL_PAD);
    });
    lastLabelBoxes = { boxes, bounds };
  }
  let lastLabelBoxes = { boxes: [], bounds: null };

  function drawFrame() {
    const k = state.frame;
    drawField();
    const robots = robotsAt(k);
    const robotAt = new Map(robots.map((r) => [16 * r.team + r.id, r]));
    let labels = [];
    if (state.plans) for (const team of [0, 1]) labels = labels.concat(drawPlans(team, k, robotAt));
    for (const r of robots) drawRobot(r);
    drawBall(D.ball_x[k], D.ball_y[k], "#ff8c00");
    for (const team of [0, 1]) if (state.belief[team]) drawBelief(team, k);
    drawLabels(labels, robots);
  }

  // ---- The bar: score, clock, phase; the plays panel ------------------------------------------

  function clockText(k) {
    const s = D.tick[k] / header.physics_hz;
    const m = Math.floor(s / 60);
    return `${m}:${(s - 60 * m).toFixed(1).padStart(4, "0")}`;
  }

  function scoreText(k) {
    return `${D.score_yellow[k]} : ${D.score_blue[k]}`;
  }

  function drawBar() {
    const k = state.frame;
    $("score").textContent = scoreText(k);
    $("clock").textContent = clockText(k);
    const referee = text(D.referee[k]);
    $("phase").textContent = text(D.phase[k]) + (referee.trim() ? ` (referee '${referee}')` : "");
    $("frame-label").textContent = `frame ${k} / ${FRAMES - 1}, tick ${D.tick[k]}`;
  }

  function drawPlays() {
    const k = state.frame;
    TEAMS.forEach((name, team) => {
      const t = D.teams[team];
      const section = $(`plays-${name}`);
      const running = text(t.play[k]);
      const wf = lastAtMost(weightFrames[team], k);
      let html = `<h3>${escapeHtml(name)}: ${escapeHtml(header.teams[team])}</h3>`;
      html += `<div>play: <b class="running-play">${escapeHtml(running || "none")}</b></div>`;
      if (wf >= 0) {
        const n = t.weight_n[wf], first = t.weights[wf];
        let max = 0;
        for (let i = 0; i < n; ++i) max = Math.max(max, t.weight[first + i]);
        html += "<table>";
        for (let i = 0; i < n; ++i) {
          const w = t.weight[first + i] / 1000;
          const play = entryNames[team].get(i) || `#${i}`;
          const bar = max > 0 ? Math.round((60 * t.weight[first + i]) / max) : 0;
          html += `<tr${play === running ? ' class="running"' : ""}><td>${escapeHtml(play)}</td>` +
            `<td class="w">${w.toFixed(2)}</td><td><span class="bar" style="width:${bar}px">` +
            "</span></td></tr>";
        }
        html += "</table>";
      }
      section.innerHTML = html;
    });
  }

  function escapeHtml(s) {
    return String(s).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
  }

  // ---- The timeline -----------------------------------------------------------------------------

  const markX = (k, w) => (FRAMES > 1 ? (k / (FRAMES - 1)) * w : 0);

  function drawTimeline() {
    const rect = marks.getBoundingClientRect();
    const w = rect.width, h = rect.height;
    const g = marksCtx;
    g.fillStyle = "#2a2a2a";
    g.fillRect(0, 0, w, h);
    // Play starts and ends: yellow's above, blue's below the middle.
    playMarks.forEach((list, team) => {
      g.fillStyle = FILL[team];
      for (const m of list) {
        g.globalAlpha = m.start ? 0.8 : 0.4;
        g.fillRect(markX(m.frame, w), team === 0 ? 4 : h - 10, 1, 6);
      }
    });
    g.globalAlpha = 1;
    for (const m of eventMarks) {
      const goal = m.kind === "goal";
      g.fillStyle = goal ? (m.team >= 0 ? FILL[m.team] : "#ffffff") : "#9e9e9e";
      if (goal) g.fillRect(markX(m.frame, w) - 1.5, 0, 3, h);
      else g.fillRect(markX(m.frame, w), h / 2 - 6, 1, 12);
    }
    g.fillStyle = "#ff5252";
    g.fillRect(markX(state.frame, w) - 1, 0, 2, h);
  }

  // ---- Control ------------------------------------------------------------------------------------

  let hashTimer = 0;
  function writeHash() {
    const hash = `#frame=${state.frame}`;
    if (location.hash === hash) return;
    try {
      history.replaceState(null, "", hash);
    } catch (e) {
      location.hash = hash;
    }
  }

  function render() {
    drawFrame();
    drawBar();
    drawPlays();
    drawTimeline();
  }

  function seek(k) {
    state.frame = Math.max(0, Math.min(FRAMES - 1, Math.round(k)));
    render();
    if (!state.playing) writeHash();
    else if (!hashTimer) hashTimer = setTimeout(() => { hashTimer = 0; writeHash(); }, 500);
  }

  let clock = { wall: 0, frame: 0 };
  function tick(now) {
    if (!state.playing) return;
    const frames = ((now - clock.wall) / 1000) * header.frame_hz * state.speed;
    const k = Math.floor(clock.frame + frames);
    if (k >= FRAMES - 1) {
      setPlaying(false);
      seek(FRAMES - 1);
      return;
    }
    if (k !== state.frame) seek(k);
    requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    state.playing = on;
    $("play").innerHTML = on ? "&#x23F8;" : "&#x25B6;";
    if (on) {
      clock = { wall: performance.now(), frame: state.frame };
      requestAnimationFrame(tick);
    } else {
      writeHash();
    }
  }

  function jump(list, forward) {
    const k = forward ? firstAbove(list, state.frame) : lastAtMost(list, state.frame - 1);
    if (k >= 0) { if (state.playing) clock = { wall: performance.now(), frame: k }; seek(k); }
  }

  function step(delta) {
    setPlaying(false);
    seek(state.frame + delta);
  }

  function frameFromHash() {
    const m = /frame=(\d+)/.exec(location.hash);
    return m ? Number(m[1]) : null;
  }

  $("play").addEventListener("click", () => setPlaying(!state.playing));
  $("step-back").addEventListener("click", () => step(-1));
  $("step-forward").addEventListener("click", () => step(1));
  $("prev-stop").addEventListener("click", () => jump(stops, false));
  $("next-stop").addEventListener("click", () => jump(stops, true));
  $("prev-goal").addEventListener("click", () => jump(goals, false));
  $("next-goal").addEventListener("click", () => jump(goals, true));
  $("speed").addEventListener("change", (e) => {
    state.speed = Number(e.target.value);
    clock = { wall: performance.now(), frame: state.frame };
  });
  TEAMS.forEach((name, team) => {
    $(`belief-${name}`).addEventListener("change", (e) => {
      state.belief[team] = e.target.checked;
      drawFrame();
    });
  });
  $("plans").addEventListener("change", (e) => { state.plans = e.target.checked; drawFrame(); });
  function seekToPointer(e) {
    const r = marks.getBoundingClientRect();
    seek(((e.clientX - r.left) / Math.max(1, r.width)) * (FRAMES - 1));
  }
  marks.addEventListener("pointerdown", (e) => {
    seekToPointer(e);
    const move = (m) => seekToPointer(m);
    const up = () => { window.removeEventListener("pointermove", move);
      window.removeEventListener("pointerup", up); };
    window.addEventListener("pointermove", move);
    window.addEventListener("pointerup", up);
  });
  document.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLSelectElement) return;
    if (e.key === " ") { setPlaying(!state.playing); e.preventDefault(); }
    else if (e.key === "ArrowRight") { if (e.shiftKey) jump(stops, true); else step(1); e.preventDefault(); }
    else if (e.key === "ArrowLeft") { if (e.shiftKey) jump(stops, false); else step(-1); e.preventDefault(); }
    else if (e.key === "Home") { step(-FRAMES); }
    else if (e.key === "End") { step(FRAMES); }
  });
  window.addEventListener("hashchange", () => {
    const k = frameFromHash();
    if (k !== null && k !== state.frame) seek(k);
  });
  window.addEventListener("resize", () => { layout(); render(); });

  $("title").textContent = `${header.scenario || "match"} (seed ${header.seed}): ` +
    `${header.teams[0]} (yellow) vs ${header.teams[1]} (blue)`;
  layout();
  seek(frameFromHash() ?? 0);

  // The interface the browser test (tests/view/replay_page_test.py) drives.
  window.replay = {
    frames: FRAMES,
    startMs: Math.round(performance.now() - startMs),  // joining the data and the first frame
    goals,
    stops,
    frame: () => state.frame,
    seek,
    score: () => $("score").textContent,
    robots: (k) => robotsAt(k ?? state.frame),
    ball: (k) => [D.ball_x[k ?? state.frame], D.ball_y[k ?? state.frame]],
    tick: (k) => D.tick[k ?? state.frame],
    // World millimetres to the canvas's device pixels.
    devicePixel: (x, y) => {
      const dpr = window.devicePixelRatio || 1;
      return [Math.round(px(x) * dpr), Math.round(py(y) * dpr)];
    },
    robotRadiusPx: () => len(header.robot_radius_mm) * (window.devicePixelRatio || 1),
    labelBoxes: () => lastLabelBoxes,
    placeLabels: ReplayLabels.place,
  };
})();

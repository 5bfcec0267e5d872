// gisynth view: draws the data embedded in this page (no network, no library).
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("gisynth-data").textContent);
  const SVG = "http://www.w3.org/2000/svg";
  const CELL = 28;
  const byId = (id) => document.getElementById(id);
  const fmt = (n) => Number(n).toLocaleString("en-US");

  function el(tag, attrs, text) {
    const node = document.createElementNS(SVG, tag);
    for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
    if (text !== undefined) node.textContent = text;
    return node;
  }
  function html(tag, attrs, text) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
    if (text !== undefined) node.textContent = text;
    return node;
  }
  function label(s) { return "(" + [s.agent, s.environment, s.turn, s.task].join(", ") + ")"; }
  function startName(s) { return s.agent + "," + s.environment + "," + s.task; }
  function rankColour(rank, maxRank) {
    if (rank === null) return "#a5d6a7";
    const t = maxRank > 0 ? rank / maxRank : 0;
    const light = 35 + Math.round(45 * t);
    return "hsl(125, 45%, " + light + "%)";
  }

  // ---- the world -------------------------------------------------------------------------------
  const world = data.world;
  const worldSvg = byId("world-svg");
  let drawState = function () {};

  function drawGrid(svg, colours) {
    svg.replaceChildren();
    svg.setAttribute("viewBox", "0 0 " + world.cols * CELL + " " + world.rows * CELL);
    svg.setAttribute("width", world.cols * CELL);
    const free = new Set(world.free.map((rc) => rc.join(",")));
    const goal = new Set(world.goal.map((rc) => rc.join(",")));
    const avoid = new Set(world.avoid.map((rc) => rc.join(",")));
    const names = {};
    for (const [name, rc] of Object.entries(world.labels)) names[rc.join(",")] = name;
    for (let r = 0; r < world.rows; r++) {
      for (let c = 0; c < world.cols; c++) {
        const key = r + "," + c;
        const isFree = free.has(key);
        const fill = !isFree ? "var(--wall)" : (colours && key in colours ? colours[key] : "var(--free)");
        const cell = el("rect", {x: c * CELL, y: r * CELL, width: CELL, height: CELL, fill: fill,
                                 stroke: "#b0bec5", "stroke-width": 0.5, "class": isFree ? "cell free" : "cell wall",
                                 "data-cell": key});
        svg.appendChild(cell);
        if (goal.has(key)) svg.appendChild(el("rect", {x: c * CELL + 2, y: r * CELL + 2, width: CELL - 4,
          height: CELL - 4, fill: "none", stroke: "var(--goal)", "stroke-width": 3, "class": "goal"}));
        if (avoid.has(key)) svg.appendChild(el("path", {d: "M" + (c * CELL + 4) + " " + (r * CELL + 4) + "l" +
          (CELL - 8) + " " + (CELL - 8) + "M" + (c * CELL + CELL - 4) + " " + (r * CELL + 4) + "l" + (8 - CELL) +
          " " + (CELL - 8), stroke: "var(--avoid)", "stroke-width": 2.5, "class": "avoid"}));
        if (key in names) svg.appendChild(el("text", {x: c * CELL + CELL / 2, y: r * CELL + CELL / 2 + 4,
          "text-anchor": "middle", "font-size": 11, fill: "#263238"}, names[key]));
      }
    }
  }

  function gridMarkers(svg, state) {
    const agentCell = world.agent[state.agent];
    for (const rc of world.environment[state.environment] || []) {
      svg.appendChild(el("rect", {x: rc[1] * CELL + 5, y: rc[0] * CELL + 5, width: CELL - 10, height: CELL - 10,
        fill: "var(--env)", "class": "marker environment"}));
    }
    if (agentCell) svg.appendChild(el("circle", {cx: agentCell[1] * CELL + CELL / 2, cy: agentCell[0] * CELL + CELL / 2,
      r: CELL / 3, fill: "var(--agent)", "class": "marker agent"}));
  }

  function roomsScale() {
    const [x0, y0, x1, y1] = world.bounds;
    const s = 400 / Math.max(x1 - x0, y1 - y0, 1e-9);
    return {s: s, x: (x) => (x - x0) * s + 10, y: (y) => (y1 - y) * s + 10,
            w: (x1 - x0) * s + 20, h: (y1 - y0) * s + 20};
  }

  function drawRooms(svg, colours, state) {
    svg.replaceChildren();
    const k = roomsScale();
    svg.setAttribute("viewBox", "0 0 " + k.w + " " + k.h);
    svg.setAttribute("width", k.w);
    for (const room of world.rooms) {
      const points = room.polygon.map((p) => k.x(p[0]) + "," + k.y(p[1])).join(" ");
      const fill = colours && room.name in colours ? colours[room.name] : "var(--free)";
      svg.appendChild(el("polygon", {points: points, fill: fill, stroke: "var(--wall)", "stroke-width": 2,
        "class": "room", "data-room": room.name}));
      svg.appendChild(el("text", {x: k.x(room.centre[0]), y: k.y(room.centre[1]) - 8, "text-anchor": "middle",
        "font-size": 14}, room.name + (world.goal.includes(room.name) ? " (goal)" : "")));
    }
    const closed = new Set(state ? world.environment[state.environment] || [] : []);
    for (const door of world.doors) {
      const [a, b] = door.ends;
      const shut = closed.has(door.name);
      svg.appendChild(el("line", {x1: k.x(a[0]), y1: k.y(a[1]), x2: k.x(b[0]), y2: k.y(b[1]),
        stroke: shut ? "var(--lost)" : "var(--won)", "stroke-width": 6, "class": shut ? "door closed" : "door open"}));
      svg.appendChild(el("text", {x: (k.x(a[0]) + k.x(b[0])) / 2 + 6, y: (k.y(a[1]) + k.y(b[1])) / 2 - 6,
        "font-size": 12}, door.name));
    }
    if (state) {
      const room = world.rooms.find((r) => r.name === state.agent);
      if (room) svg.appendChild(el("circle", {cx: k.x(room.centre[0]), cy: k.y(room.centre[1]) + 10, r: 9,
        fill: "var(--agent)", "class": "marker agent"}));
    }
  }

  function drawGraph(svg, current) {
    svg.replaceChildren();
    const layers = {};
    world.nodes.forEach((n, i) => {
      const layer = n.rank === null ? (n.winning ? "won" : "lost") : n.rank;
      (layers[layer] = layers[layer] || []).push(i);
    });
    const keys = Object.keys(layers).sort((a, b) => (isNaN(a) ? 1e9 : +a) - (isNaN(b) ? 1e9 : +b));
    const pos = {};
    keys.forEach((key, col) => layers[key].forEach((i, row) => { pos[i] = [40 + col * 90, 30 + row * 26]; }));
    const height = 60 + 26 * Math.max(...keys.map((key) => layers[key].length));
    svg.setAttribute("viewBox", "0 0 " + (80 + keys.length * 90) + " " + height);
    svg.setAttribute("width", 80 + keys.length * 90);
    keys.forEach((key, col) => svg.appendChild(el("text", {x: 40 + col * 90, y: 14, "text-anchor": "middle",
      "font-size": 11}, isNaN(key) ? key : "rank " + key)));
    for (const [a, b] of world.edges) {
      svg.appendChild(el("line", {x1: pos[a][0], y1: pos[a][1], x2: pos[b][0], y2: pos[b][1], stroke: "#cfd8dc"}));
    }
    world.nodes.forEach((n, i) => {
      const shape = n.turn === 1 ? el("circle", {cx: pos[i][0], cy: pos[i][1], r: 7}) :
        el("rect", {x: pos[i][0] - 6, y: pos[i][1] - 6, width: 12, height: 12});
      shape.setAttribute("fill", n.winning ? "var(--won)" : "var(--lost)");
      shape.setAttribute("stroke", n.label === current ? "#ffb300" : (n.initial ? "#000" : "none"));
      shape.setAttribute("stroke-width", n.label === current ? 4 : 1.5);
      shape.setAttribute("class", "node");
      shape.appendChild(el("title", {}, n.label + (n.rank !== null ? " rank " + n.rank : "")));
      svg.appendChild(shape);
    });
  }

  if (world.kind === "grid") {
    drawState = (state) => { drawGrid(worldSvg); if (state) gridMarkers(worldSvg, state); };
  } else if (world.kind === "rooms") {
    drawState = (state) => drawRooms(worldSvg, null, state);
  } else {
    drawState = (state) => drawGraph(worldSvg, state ? label(state) : null);
    byId("world-note").textContent = "The game graph near the initial states, laid out by rank (circles: the " +
      "agent moves, squares: the environment; green: winning). " + (world.total > world.nodes.length ?
      "Showing " + fmt(world.nodes.length) + " of " + fmt(world.total) + " states." : "");
  }

  // ---- regions ---------------------------------------------------------------------------------
  const rows = data.initial_states;  // [agent, environment, task, winning, rank, by_dead_end]
  const maxRank = Math.max(0, ...rows.map((r) => (r[4] === null ? 0 : r[4])));
  const envSelect = byId("env-select");
  const envNames = [...new Set(rows.map((r) => r[1]))];
  envSelect.appendChild(html("option", {value: ""}, "every environment state"));
  for (const name of envNames) envSelect.appendChild(html("option", {value: name}, name));

  const positions = data.positions;
  const taskSelect = byId("task-select");
  for (const name of positions.task) taskSelect.appendChild(html("option", {value: name}, name));
  if (rows.length) taskSelect.value = rows[0][2];

  function colourMap(best) {
    const colours = {};
    for (const [agent, r] of Object.entries(best)) {
      const key = world.kind === "grid" ? (world.agent[agent] || []).join(",") : agent;
      colours[key] = r.won ? rankColour(r.rank, maxRank) : "#ef9a9a";
    }
    return colours;
  }

  function drawHeat(best, env) {
    const heat = byId("heatmap-svg");
    const colours = colourMap(best);
    if (world.kind === "grid") {
      drawGrid(heat, colours);
      if (env !== "") gridMarkers(heat, {agent: null, environment: env});
      for (const [agent, r] of Object.entries(best)) {
        const rc = world.agent[agent];
        if (rc && r.won && r.rank !== null) heat.appendChild(el("text", {x: rc[1] * CELL + CELL / 2, y: rc[0] * CELL + 12,
          "text-anchor": "middle", "font-size": 9, fill: "#000", "class": "rank"}, String(r.rank)));
      }
    } else if (world.kind === "rooms") {
      drawRooms(heat, colours, env === "" ? null : {agent: null, environment: env});
    } else {
      heat.replaceChildren();
      heat.style.display = "none";  // no map: the table says it all
    }
  }

  function drawRegions() {
    const env = envSelect.value;
    const task = taskSelect.value;
    taskSelect.disabled = env === "";
    const chosen = rows.filter((r) => env === "" || r[1] === env);
    const won = chosen.filter((r) => r[3]).length;
    byId("region-count").textContent = fmt(won) + " of " + fmt(chosen.length) + " initial states winning" +
      (env === "" ? "" : " with the environment at " + env);
    const best = {};
    if (env === "") {  // the initial states, each agent state at its best start
      for (const r of chosen) {
        const prev = best[r[0]];
        if (!prev || (r[3] && (!prev.won || (r[4] ?? 1e9) < (prev.rank ?? 1e9)))) best[r[0]] = {won: r[3], rank: r[4]};
      }
      byId("position-count").textContent = "";
    } else {  // every reachable state of the agent's turn with this environment and task state
      const e = positions.environment.indexOf(env), t = positions.task.indexOf(task);
      let n = 0, k = 0;
      for (const [a, pe, pt, rank] of positions.rows) {
        if (pe !== e || pt !== t) continue;
        n++; k += rank >= 0;
        best[positions.agent[a]] = {won: rank >= 0, rank: rank >= 0 ? rank : null};
      }
      byId("position-count").textContent = fmt(k) + " of " + fmt(n) + " reachable agent positions win with the " +
        "environment at " + env + " and the task at " + task + (positions.total > positions.rows.length ?
        " (the first " + fmt(positions.rows.length) + " of " + fmt(positions.total) + " states of the agent's turn)" : "");
    }
    drawHeat(best, env);
    const body = byId("region-table").tBodies[0];
    body.replaceChildren();
    for (const r of chosen.slice(0, 2000)) {
      const tr = html("tr");
      tr.appendChild(html("td", {}, r[0]));
      tr.appendChild(html("td", {}, r[1]));
      tr.appendChild(html("td", {}, r[2]));
      tr.appendChild(html("td", {"class": r[3] ? "won" : "lost"}, r[3] ? (r[5] ? "won (dead end)" : "won") : "lost"));
      tr.appendChild(html("td", {"class": "num"}, r[4] === null ? "-" : String(r[4])));
      body.appendChild(tr);
    }
  }
  taskSelect.addEventListener("change", drawRegions);
  envSelect.addEventListener("change", drawRegions);

  // ---- plays -----------------------------------------------------------------------------------
  const playSelect = byId("play-select");
  data.plays.forEach((p, i) => playSelect.appendChild(html("option", {value: i},
    startName(p.from) + (p.winning ? " (won)" : " (lost)"))));
  let step = 0;

  function currentPlay() { return data.plays[+playSelect.value]; }

  function showStep() {
    const entry = currentPlay();
    const list = byId("steps");
    const items = list.children;
    for (let i = 0; i < items.length; i++) items[i].classList.toggle("current", i === step);
    if (items[step]) {  // scroll the list, not the page
      const item = items[step];
      if (item.offsetTop < list.scrollTop || item.offsetTop + item.offsetHeight > list.scrollTop + list.clientHeight) {
        list.scrollTop = item.offsetTop - list.clientHeight / 2;
      }
    }
    const total = entry ? entry.play.steps.length : 0;
    byId("step-count").textContent = total ? "move " + step + " of " + total : "";
    byId("prev").disabled = step <= 0;
    byId("next").disabled = step >= total;
    const state = !entry ? null : step === 0 ? entry.play.start : entry.play.steps[step - 1].state;
    drawState(state);
  }

  function drawPlay() {
    const entry = currentPlay();
    const list = byId("steps");
    list.replaceChildren();
    step = 0;
    if (!entry) return;
    const p = entry.play;
    const first = html("li", {}, "start " + label(p.start));
    if (p.start_blocked.length) first.appendChild(html("span", {"class": "blocked"}, "  blocked: " + p.start_blocked.join(" ")));
    list.appendChild(first);
    p.steps.forEach((s, i) => {
      const who = s.player === 1 ? "agent" : "environment";
      const li = html("li");
      li.appendChild(html("span", {"class": s.player === 1 ? "agent" : "env"}, who + " " + s.action));
      li.appendChild(document.createTextNode(" → " + label(s.state) + "  task: " + s.state.task));
      const next = p.steps[i + 1];
      if (next && next.blocked.length) li.appendChild(html("span", {"class": "blocked"}, "  blocked: " + next.blocked.join(" ")));
      if (p.cycle_start !== null && i + 1 === p.cycle_start) li.appendChild(html("span", {"class": "note"}, "  (the cycle starts here)"));
      list.appendChild(li);
    });
    const cycle = "From here the play repeats the cycle from move " + p.cycle_start + " forever.";
    const ends = {task: "The task is done.", "dead-end": "The environment is stuck: a dead end, which the agent wins (task.dead_ends).",
                  cycle: cycle, "spoiled-cycle": cycle, "spoiled-violation": "The agent enters an unsafe state.",
                  "spoiled-agent-stuck": "The agent is stuck: it loses.",
                  "spoiled-environment-stuck": "The environment is stuck, a dead end the agent loses here (task.dead_ends)."};
    byId("play-end").textContent = (entry.winning ? "" : "Lost: the environment's spoiling play against the agent's best try. ") +
      ends[p.end] + (p.cause ? " Why: " + p.cause + "." : "");
    showStep();
  }

  function move(delta) {
    const entry = currentPlay();
    const total = entry ? entry.play.steps.length : 0;
    step = Math.max(0, Math.min(total, step + delta));
    showStep();
  }
  byId("prev").addEventListener("click", () => move(-1));
  byId("next").addEventListener("click", () => move(1));
  playSelect.addEventListener("change", drawPlay);
  document.addEventListener("keydown", (event) => {
    const tag = (event.target && event.target.tagName) || "";
    if (tag === "INPUT" || tag === "SELECT" || tag === "TEXTAREA") return;
    if (event.key === "ArrowRight" || event.key === "n") { move(1); event.preventDefault(); }
    if (event.key === "ArrowLeft" || event.key === "p") { move(-1); event.preventDefault(); }
  });

  // ---- strategy --------------------------------------------------------------------------------
  const filter = byId("strategy-filter");
  function drawStrategy() {
    const words = filter.value.trim().toLowerCase().split(/\s+/).filter(Boolean);
    const body = byId("strategy-table").tBodies[0];
    body.replaceChildren();
    let shown = 0;
    for (const r of data.strategy.rows) {
      const text = r.join(" ").toLowerCase();
      if (!words.every((w) => text.includes(w))) continue;
      if (++shown > 1000) continue;
      const tr = html("tr");
      r.forEach((v, i) => tr.appendChild(html("td", i === 5 ? {"class": "num"} : {}, v === null ? "-" : String(v))));
      body.appendChild(tr);
    }
    byId("strategy-count").textContent = fmt(shown) + " matching of " + fmt(data.strategy.rows.length) + " rows" +
      (data.strategy.total > data.strategy.rows.length ? " (the first " + fmt(data.strategy.rows.length) + " of " +
       fmt(data.strategy.total) + " winning agent states)" : "") + (shown > 1000 ? "; the first 1,000 shown" : "");
  }
  filter.addEventListener("input", drawStrategy);

  // ---- learning --------------------------------------------------------------------------------
  function median(values) {
    const v = [...values].sort((x, y) => x - y);
    return v.length % 2 ? v[(v.length - 1) / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
  }

  function drawLearning() {
    const learning = data.learning;
    if (!learning) return;
    byId("learning").hidden = false;
    const chart = byId("wins-svg");
    const width = 560, height = 280, pad = 44;
    chart.setAttribute("viewBox", "0 0 " + width + " " + height);
    chart.setAttribute("width", width);
    const colours = {learning: "var(--agent)", "no-learning": "var(--env)", "full-knowledge": "var(--won)"};
    const games = Math.max(1, learning.games);
    const top = Math.max(1, ...learning.runs.flatMap((run) => Object.values(run.agents).map((a) => a.wins)));
    const x = (g) => pad + (width - 2 * pad) * g / games;
    const y = (w) => height - pad - (height - 2 * pad) * w / top;
    chart.appendChild(el("line", {x1: pad, y1: height - pad, x2: width - pad, y2: height - pad, stroke: "#000"}));
    chart.appendChild(el("line", {x1: pad, y1: pad, x2: pad, y2: height - pad, stroke: "#000"}));
    chart.appendChild(el("text", {x: width / 2, y: height - 10, "text-anchor": "middle", "font-size": 12}, "games"));
    chart.appendChild(el("text", {x: 8, y: pad - 12, "font-size": 12}, "wins"));
    chart.appendChild(el("text", {x: width - pad, y: height - pad + 14, "text-anchor": "end", "font-size": 11}, fmt(games)));
    chart.appendChild(el("text", {x: pad - 4, y: pad + 4, "text-anchor": "end", "font-size": 11}, fmt(top)));
    const names = Object.keys(learning.runs[0].agents);
    for (const run of learning.runs) {
      for (const name of names) {
        const points = [[x(0), y(0)]].concat(run.agents[name].cumulative_wins.map((w, i) => [x(i + 1), y(w)]));
        chart.appendChild(el("polyline", {points: points.map((p) => p.join(",")).join(" "), fill: "none",
          stroke: colours[name] || "#000", "stroke-width": 2, "stroke-opacity": learning.runs.length > 1 ? 0.6 : 1,
          "class": "curve", "data-agent": name, "data-seed": run.seed}));
      }
    }
    const legend = byId("wins-legend");
    for (const name of names) {
      const wins = learning.runs.map((run) => run.agents[name].wins);
      const ids = learning.runs.map((run) => run.agents[name].identified_at_turn).filter((t) => t !== null);
      const li = html("li");
      li.appendChild(html("span", {"class": "swatch", style: "background:" + (colours[name] || "#000")}));
      const spread = wins.length > 1 ? " (seeds " + learning.runs.map((r) => r.seed).join(", ") + ": " +
        fmt(Math.min(...wins)) + " to " + fmt(Math.max(...wins)) + ")" : "";
      li.appendChild(document.createTextNode(name + ": " + (wins.length > 1 ? "median " : "") + fmt(median(wins)) +
        " wins of " + fmt(games) + spread + (ids.length ? ", identified at turn " + fmt(median(ids)) +
        (wins.length > 1 ? " (median)" : "") : "")));
      legend.appendChild(li);
    }
    const run = learning.runs[0];
    byId("factors-caption").textContent = "The adversary's moves the learner switched on (seed " + run.seed +
      "), in the order it saw them";
    const body = byId("factors-table").tBodies[0];
    for (const f of run.factors) {
      const tr = html("tr");
      tr.appendChild(html("td", {"class": "num"}, fmt(f.turn)));
      tr.appendChild(html("td", {}, f.learned.state + " · " + f.learned.action));
      tr.appendChild(html("td", {}, f.also.map((p) => p.state + " · " + p.action).join(", ") || "-"));
      body.appendChild(tr);
    }
  }

  drawRegions();
  drawPlay();
  drawStrategy();
  drawLearning();
})();

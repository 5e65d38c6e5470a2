// The workbench page: it asks the server (api.py, the library through its
// Python bindings) for every figure and draws it. No physics here: only
// layout, unit labels and chart data alignment (uPlot.join).
"use strict";

const state = {
  name: "", document: null, mode: null, last: null, seq: 0,
  catalogue: null, fields: {}, compareB: null,
};
const $ = (id) => document.getElementById(id);
const haveCharts = typeof window.uPlot === "function";
const GROUPS = [
  ["Vehicle (Table 1)", ["mass", "cd", "area", "f", "radius", "delta"]],
  ["Transmission", ["final_drive", "ratios", "eta_t"]],
  ["Motor", ["motor_rated", "motor_peak", "motor_base", "motor_max"]],
  ["Engine", ["engine_power", "engine_inertia"]],
  ["Torque coupler (T3 = S1·T1 + S2·T2)", ["coupler_s1", "coupler_s2"]],
  ["Battery", ["battery_series"]],
  ["Targets", ["target_top_speed", "target_grade", "target_grade_speed", "target_accel"]],
];
const MODE_IDLE = { electric: ["Engine"], engine: ["Motor", "Battery"], hybrid: [] };  // the coupler joins both paths
const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"];

// ---------------------------------------------------------------- server
async function post(path, body) {
  const r = await fetch(path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  let data;
  try { data = await r.json(); } catch (e) { data = { error: "the server answered " + r.status + " without JSON" }; }
  return { status: r.status, data };
}

// ---------------------------------------------------------------- format
function fmt(x, digits = 2) {
  if (x === null || x === undefined) return "–";
  if (typeof x !== "number") return String(x);
  return Number.isInteger(x) ? String(x) : x.toFixed(digits);
}
function el(tag, attrs = {}, ...kids) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v; else if (k === "text") e.textContent = v; else e.setAttribute(k, v);
  }
  for (const k of kids) e.append(k);
  return e;
}
function row(table, cells, cls) {
  const tr = el("tr", cls ? { class: cls } : {});
  for (const c of cells) tr.append(c instanceof Node ? c : el("td", { text: c }));
  table.append(tr);
  return tr;
}
function num(x, digits, id) {  // a number cell carrying its full value for tests and copy-paste
  const td = el("td", { text: fmt(x, digits), title: x === null ? "" : String(x) });
  if (x !== null && x !== undefined) td.dataset.value = String(x);
  if (id) td.id = id;
  return td;
}

// ---------------------------------------------------------------- charts
const charts = {};
window.__charts = charts;  // for the browser test (tests/browser) and the console
function chart(id, title, xLabel, yLabel, data, series, opts = {}) {
  const box = $(id);
  if (!haveCharts) {
    box.innerHTML = "";
    box.append(el("div", { class: "nochart", text: title + ": the chart library (uPlot) is missing; run `npm ci` in bindings/python/powertrain/web or start the server with --node-modules DIR." }));
    return;
  }
  const width = Math.max(300, box.clientWidth - 6);
  const key = JSON.stringify([title, xLabel, yLabel, series.map((s) => s.label), opts.scatter || []]);
  if (charts[id] && charts[id].key === key) { charts[id].plot.setData(data); return; }
  if (charts[id]) charts[id].plot.destroy();
  box.innerHTML = "";
  const ser = [{ label: xLabel, value: (u, v) => v == null ? "–" : v.toFixed(1) }];
  series.forEach((s, i) => {
    const c = s.color || COLORS[i % COLORS.length];
    const scatter = (opts.scatter || []).includes(i);
    ser.push({
      label: s.label, stroke: c, width: s.width || 1.5, dash: s.dash, spanGaps: true,
      value: (u, v) => v == null ? "–" : v.toPrecision(4),
      ...(scatter ? { paths: () => null, points: { show: true, size: (opts.sizes || [])[i] || 3, stroke: c, fill: c } } : { points: { show: false } }),
    });
  });
  const plot = new uPlot({
    title, width, height: opts.height || 230, series: ser,
    scales: { x: { time: false } },
    axes: [{ label: xLabel }, { label: yLabel, size: 60 }],
    cursor: { drag: { x: true, y: false } },
    legend: { live: true },
  }, data, box);
  charts[id] = { key, plot };
}
function resizeCharts() {
  for (const [id, c] of Object.entries(charts)) {
    const w = $(id).clientWidth - 6;
    if (w > 0 && Math.abs(w - c.plot.width) > 1) c.plot.setSize({ width: Math.max(300, w), height: c.plot.height });
  }
}
// per-gear curves on one speed axis: [[x...], [y gear1 ...], ...] with nulls where a gear has no point
function joined(list) { return joinTables(list.map((c) => [c.x, c.y])); }
function joinTables(tables) { return haveCharts && tables.length ? uPlot.join(tables) : [[]]; }

// ---------------------------------------------------------------- inputs
function buildInputs(fields) {
  const form = $("inputs");
  const have = new Set(fields.map((f) => f.id));
  const known = new Set(Array.from(form.querySelectorAll(".field")).map((d) => d.dataset.field));
  const same = have.size === known.size && [...have].every((x) => known.has(x));
  if (!same) {
    form.innerHTML = "";
    for (const [legend, ids] of GROUPS) {
      const fs = el("fieldset", { "data-group": legend }, el("legend", { text: legend }));
      for (const id of ids) {
        const f = fields.find((x) => x.id === id);
        if (!f) continue;
        const inputId = "in-" + id;
        const input = el("input", { id: inputId, name: id, type: "text", inputmode: "decimal", spellcheck: "false", "aria-describedby": "range-" + id });
        // Enter or leaving the field sends the value, once
        const send = () => { if (input.value !== input.dataset.sent) { input.dataset.sent = input.value; edit(id, input.value); } };
        input.addEventListener("change", send);
        input.addEventListener("keydown", (e) => { if (e.key === "Enter") { e.preventDefault(); send(); } });
        const div = el("div", { class: "field", "data-field": id },
          el("label", { for: inputId }, f.label + " ", el("span", { class: "sym", text: f.symbol })),
          input, el("span", { class: "unit", text: f.unit }),
          el("span", { class: "range", id: "range-" + id, text: "valid: " + f.range.replace(/`/g, "") }));
        fs.append(div);
      }
      if (fs.querySelector(".field")) form.append(fs);
    }
  }
  for (const f of fields) {
    state.fields[f.id] = f;
    const input = $("in-" + f.id);
    input.value = input.dataset.sent = Array.isArray(f.value) ? f.value.join(", ") : String(f.value);
  }
  showModeGroups();
}
// the components that do not drive in the mode stay editable (a coupled motor's maximum
// speed still bounds the engine mode's top speed), marked as such
function showModeGroups() {
  const idle = MODE_IDLE[state.mode] || [];
  for (const fs of $("inputs").querySelectorAll("fieldset")) {
    fs.classList.toggle("idle", idle.includes(fs.dataset.group));
    fs.querySelector("legend").dataset.note = idle.includes(fs.dataset.group) ? " — does not drive in this mode" : "";
  }
}
function markInvalid(pointer, message) {
  for (const d of document.querySelectorAll(".field.invalid")) { d.classList.remove("invalid"); d.querySelector(".msg")?.remove(); }
  if (!pointer) return null;
  // the field whose pointer the message's pointer starts with (/gearbox/ratios/1 -> ratios)
  let best = null;
  for (const f of Object.values(state.fields)) {
    if ((pointer === f.pointer || pointer.startsWith(f.pointer + "/")) && (!best || f.pointer.length > best.pointer.length)) best = f;
  }
  if (!best) return null;
  const d = document.querySelector(`.field[data-field="${best.id}"]`);
  d.classList.add("invalid");
  d.append(el("span", { class: "msg", role: "alert", text: message }));
  return best.id;
}

// ---------------------------------------------------------------- analyse
async function analyse(editOf) {
  const seq = ++state.seq;
  const t0 = performance.now();
  const body = { document: state.document, mode: state.mode, ignore_adhesion: $("ignore-adhesion").checked };
  if (editOf) body.edit = editOf;
  const { status, data } = await post("/api/analyse", body);
  if (seq !== state.seq) return;  // a newer edit is on its way
  const t1 = performance.now();
  const err = $("error");
  if (status !== 200) {
    if (data.document) state.document = data.document;
    err.hidden = false;
    err.textContent = (data.status ? data.status + ": " : "") + data.error + "\n(the figures below are those of the last valid input)";
    markInvalid(data.pointer, data.error);
    document.body.dataset.state = "invalid";
    document.body.dataset.seq = String(seq);
    return;
  }
  err.hidden = true;
  markInvalid(null);
  state.document = data.document;
  state.mode = data.mode;
  state.last = data;
  renderModes(data.info.modes);
  buildInputs(data.fields);
  const w = $("warnings");
  w.hidden = !data.warnings.length;
  w.textContent = data.warnings.length ? "Warnings (valid but unlikely):\n" + data.warnings.join("\n") : "";
  renderResults(data);
  renderCharts(data);
  renderMatching(data.report);
  const t2 = performance.now(), ms = t2 - t0;
  window.__lastUpdate = { server_ms: data.server_ms, request_ms: t1 - t0, draw_ms: t2 - t1, total_ms: ms };
  $("timing").textContent = `server ${data.server_ms.toFixed(1)} ms · edit to redraw ${ms.toFixed(0)} ms`;
  document.body.dataset.state = "ready";
  document.body.dataset.seq = String(seq);
}
function edit(id, value) { analyse({ field: id, value }); }

function renderModes(modes) {
  for (const r of document.querySelectorAll("input[name=mode]")) {
    r.disabled = !modes.includes(r.value);
    r.closest("label").classList.toggle("unavailable", r.disabled);
    r.checked = r.value === state.mode;
  }
}

const LIMITS = { power: "power (force balance)", motor_speed: "motor maximum speed", engine_speed: "engine maximum speed", adhesion: "adhesion", none: "nothing (any grade)" };
function renderResults(data) {
  const m = data.report.modes.find((x) => x.mode === data.mode);
  const t = $("results");
  t.innerHTML = "";
  row(t, [el("th", { text: data.mode + " mode" }), el("th", { text: "value" }),
    el("th", { text: "bounded by / at" + (data.ignore_adhesion ? " (adhesion ignored: idealised)" : "") })]);
  row(t, ["Top speed (km/h)", num(m.top_speed_kmh, 2, "r-top-speed"), `${LIMITS[m.top_speed_limit] || m.top_speed_limit}, gear ${m.top_speed_gear}`]);
  row(t, ["Maximum grade (%)", num(m.max_grade_pct, 2, "r-max-grade"), `${LIMITS[m.max_grade_limit] || m.max_grade_limit}, at ${fmt(m.max_grade_speed_kmh, 1)} km/h, gear ${m.max_grade_gear}`]);
  if (m.grade_speed_kmh !== undefined) row(t, [`Grade at ${fmt(m.grade_speed_kmh, 0)} km/h (%)`, num(m.grade_at_speed_pct, 2), `${LIMITS[m.grade_at_speed_limit] || m.grade_at_speed_limit}, gear ${m.grade_at_speed_gear}`]);
  row(t, ["0–100 km/h (s)", num(m.accel_0_100_s, 2, "r-accel"), m.accel_0_100_s === null ? (m.accel_error || "out of reach") : `${fmt(m.accel_0_100_distance_m, 0)} m`]);
  row(t, ["Shift speeds (km/h)", el("td", { text: m.accel_shift_speeds_kmh.map((v) => fmt(v, 1)).join(", ") || "–" }), "upshifts at full load"]);
  row(t, ["Gear speed limits (km/h)", el("td", { text: m.gear_speed_limit_kmh.map((v) => fmt(v, 1)).join(", ") }), "engine/motor maximum speed per gear"]);
  const all = $("modes-table");
  all.innerHTML = "";
  row(all, ["mode", "top speed km/h", "max grade %", "0–100 km/h s"].map((h) => el("th", { text: h })));
  for (const x of data.report.modes) row(all, [x.mode, num(x.top_speed_kmh, 2), num(x.max_grade_pct, 2), num(x.accel_0_100_s, 2)], x.mode === data.mode ? "current" : "");
}

function gearSeries(list, fmtLabel) { return list.map((c) => ({ label: fmtLabel(c[0]), x: c[1], y: c[2] })); }
function renderCharts(data) {
  const c = data.curves;
  const g = (n) => "gear " + n;
  const gears = gearSeries(c.tractive_force, g);
  const force = gears.concat(gearSeries(c.road_load, () => "road load (level)"), gearSeries(c.adhesion, () => "adhesion limit"));
  const fs = force.map((s, i) => i < gears.length ? { label: s.label }
    : i === gears.length ? { label: s.label, dash: [6, 4], color: "#000" } : { label: s.label, dash: [2, 3], color: "#8c564b" });
  chart("c-force", "Full-load tractive force, road load, adhesion limit", "speed km/h", "force N", joined(force), fs);
  const dyn = gearSeries(c.dynamic_factor, g);
  chart("c-dyn", "Dynamic factor D = (F_t − F_w)/G", "speed km/h", "D", joined(dyn), dyn);
  const acc = gearSeries(c.acceleration, g);
  const bound = data.ignore_adhesion ? "adhesion ignored" : "within adhesion";
  chart("c-acc", `Acceleration (level road, ${bound})`, "speed km/h", "m/s²", joined(acc), acc);
  const gr = gearSeries(c.grade_angle, g);
  chart("c-grade", `Gradeability (${bound})`, "speed km/h", "grade %", joined(gr), gr);
  const env = data.envelopes.map((e) => ({ label: e.label, x: e.rpm, y: e.torque_nm }));
  chart("c-env", "Full-load torque envelope", "speed rpm", "torque N·m", joined(env), env);
}

function renderMatching(report) {
  const t = $("matching");
  t.innerHTML = "";
  const m = report.matching;
  if (!m) { row(t, ["no matching: the file's targets lack top speed, grade, grade speed or 0–100 km/h time (or a planetary)"]); }
  else {
    const RPM = 60 / (2 * Math.PI);
    row(t, [el("th", { text: "matched: " + m.source }), el("th", { text: "need" }), el("th", { text: "have" }), el("th", { text: "" })]);
    row(t, ["P1 (top speed) kW", num(m.p1_w / 1e3, 1, "m-p1"), num(m.rated_power_w / 1e3, 1), "rated ≥ P1"]);
    row(t, ["P2 (grade) kW", num(m.p2_w / 1e3, 1, "m-p2"), num(m.peak_power_w / 1e3, 1), "peak ≥ max(P1, P2, P3)"]);
    row(t, ["P3 (acceleration) kW", num(m.p3_w / 1e3, 1, "m-p3"), num(m.peak_power_w / 1e3, 1), ""]);
    row(t, ["maximum speed rpm", num(m.max_speed_need_rad_s * RPM, 0), num(m.max_speed_rad_s * RPM, 0), `base ${fmt(m.base_speed_rad_s * RPM, 0)} rpm`]);
    row(t, ["torque N·m", num(m.max_torque_need_nm, 1), num(m.max_torque_nm, 1), `rated ${fmt(m.rated_torque_nm, 1)} N·m`]);
    row(t, ["i1 bounds", el("td", { text: `${fmt(m.i1_min, 3)} … ${fmt(m.i1_max, 3)}` }), num(m.i1, 3), "grade … adhesion"]);
    row(t, ["i2 bounds", el("td", { text: `${fmt(m.i2_min, 3)} … ${fmt(m.i2_max, 3)}` }), num(m.i2, 3), "resistance … speed"]);
    row(t, ["n_emax / n_e", el("td", { text: "" }), num(m.speed_ratio, 3), "bounds i2/i1 and i1/i2"]);
  }
  const c = $("checks");
  c.innerHTML = "";
  if (!report.checks) { row(c, ["no targets in this file"]); return; }
  row(c, ["", "condition", "value", "", "bound", "margin"].map((h) => el("th", { text: h })));
  for (const k of report.checks) {
    const ok = el("td", { class: k.ok ? "ok" : "fail", text: k.ok ? "pass" : "FAIL" });
    row(c, [ok, k.condition, num(k.value, 3), k.relation, num(k.bound, 3), `${fmt(k.margin, 3)} ${k.unit} (${fmt(k.margin_pct, 1)} %)`]);
  }
  c.dataset.failures = String(report.failures);
}

// ---------------------------------------------------------------- open / save
function setDocument(name, doc) {
  state.name = name; state.document = doc;
  $("docname").textContent = name;
  for (const id of Object.keys(charts)) { charts[id].plot.destroy(); delete charts[id]; }
  $("inputs").innerHTML = "";
  state.fields = {};
  return analyse();
}
function readFile(input, then) {
  const f = input.files[0];
  if (!f) return;
  const r = new FileReader();
  r.onload = () => {
    let doc;
    try { doc = JSON.parse(r.result); } catch (e) { showError(`${f.name}: not JSON: ${e.message}`); return; }
    if (typeof doc !== "object" || doc === null || Array.isArray(doc)) { showError(`${f.name}: expected a JSON object (a powertrain document)`); return; }
    then(f.name.replace(/\.json$/, ""), doc);
  };
  r.readAsText(f);
  input.value = "";
}
function showError(text) { const e = $("error"); e.hidden = false; e.textContent = text; }
function save() {
  const text = JSON.stringify(state.document, null, 2) + "\n";
  const a = el("a", { href: URL.createObjectURL(new Blob([text], { type: "application/json" })), download: (state.name || "vehicle") + ".json" });
  document.body.append(a); a.click(); a.remove();
}

// ---------------------------------------------------------------- tabs
function showTab(name) {
  for (const b of document.querySelectorAll("[role=tab]")) b.setAttribute("aria-selected", String(b.dataset.tab === name));
  for (const s of document.querySelectorAll(".tab")) s.hidden = s.id !== name;
  resizeCharts();  // drawn while hidden or at another width
  if (name === "compare") compare();
}

function seriesOf(x, y, label, extra = {}) { return { x, y, label, ...extra }; }
let cycleSeq = 0, dpSeq = 0;  // only the answer to the latest run is drawn
async function runCycle() {
  const st = $("cycle-status");
  st.className = "status"; st.textContent = "running…";
  const body = { document: state.document, cycle: $("cycle-name").value, method: $("cycle-method").value };
  const seq = ++cycleSeq;
  const { status, data } = await post("/api/cycle", body);
  if (seq !== cycleSeq) return;
  if (status !== 200) { st.className = "status bad"; st.textContent = (data.status ? data.status + ": " : "") + data.error; return; }
  st.textContent = `${data.method}: ${data.compute_ms.toFixed(0)} ms`;
  const s = data.series, sum = data.summary;
  const t = $("cycle-summary");
  t.innerHTML = "";
  const fuel = sum.fuel_g !== undefined ? sum.fuel_g : sum.fuel_kg * 1e3;
  row(t, ["fuel g", num(fuel, 1, "cy-fuel"), "distance km", num(sum.distance_m / 1e3, 2), "final SOC", num(sum.soc_final !== undefined ? sum.soc_final : sum.final_soc, 4)]);
  if (data.method === "backward") row(t, ["L/100 km", num(sum.fuel_l_per_100km, 2), "SOC-corrected fuel g", num(sum.fuel_corrected_g, 1), "missed steps", num(sum.misses.count, 0)]);
  else row(t, ["speed error rms km/h", num(sum.speed_rms_error_kmh, 3), "max km/h", num(sum.speed_max_error_kmh, 2), "tank empty", String(sum.fuel_tank_empty)]);
  const sp = [seriesOf(s.time_s, s.speed_kmh, data.method === "forward" ? "achieved" : "cycle")];
  if (s.target_kmh) sp.push(seriesOf(s.time_s, s.target_kmh, "cycle (target)", { dash: [4, 3] }));
  chart("c-speed", "Speed", "time s", "km/h", [s.time_s, ...sp.map((x) => x.y)], sp);
  chart("c-soc", "State of charge", "time s", "SOC", [s.time_s, s.soc], [{ label: "SOC" }]);
  chart("c-fuel", "Fuel used", "time s", "g", [s.time_s, s.fuel_g], [{ label: "fuel" }]);
  chart("c-mode", "Operating mode: " + data.mode_names.map((n, i) => `${i} ${n}`).join(", "), "time s", "mode", [s.time_s, s.mode], [{ label: "mode" }], { height: 200 });
  if (data.engine_map) {
    const e = data.engine_map, p = data.engine_points;
    const bands = e.efficiency_bands;
    const shade = (i) => `hsl(205, 60%, ${88 - 50 * i / Math.max(1, bands.length - 1)}%)`;  // light: low efficiency
    const list = bands.map((b, i) => seriesOf(b.rpm, b.torque_nm, b.label, { color: shade(i) }))
      .concat([seriesOf(e.full_load.rpm, e.full_load.torque_nm, "full load", { color: "#000" }),
        seriesOf(e.optimal.rpm, e.optimal.torque_nm, "best efficiency", { dash: [5, 4], color: "#d62728" }),
        seriesOf(p.rpm, p.torque_nm, "operating points", { color: "#ff7f0e" })]);
    const tables = list.map((x, i) => (i < bands.length || i === list.length - 1) ? sortPairs(x.x, x.y) : [x.x, x.y]);
    const scatter = bands.map((_, i) => i).concat([list.length - 1]);
    chart("c-map", "Engine operating points on its efficiency map", "engine speed rpm", "torque N·m", joinTables(tables), list, { scatter, height: 340, sizes: bands.map(() => 6) });
  } else { $("c-map").innerHTML = ""; $("c-map").append(el("div", { class: "nochart", text: "no engine in this powertrain" })); }
}
// the operating points as one table for uPlot.join, sorted by speed; a table holds one value per x,
// so points at an equal speed are moved apart by a relative 1e-9 (far below a pixel)
function sortPairs(x, y) {
  const idx = x.map((_, i) => i).sort((a, b) => x[a] - x[b]);
  const xs = [], ys = [];
  let last = -Infinity;
  for (const i of idx) { let v = x[i]; if (v <= last) v = last + 1e-9 * Math.max(1, Math.abs(last)); xs.push(v); ys.push(y[i]); last = v; }
  return [xs, ys];
}

async function runDP() {
  const st = $("dp-status");
  st.className = "status"; st.textContent = "solving…";
  const seq = ++dpSeq;
  const { status, data } = await post("/api/dp", { document: state.document, cycle: $("dp-cycle").value });
  if (seq !== dpSeq) return;
  const t = $("dp-summary");
  t.innerHTML = "";
  if (status !== 200) { st.className = "status bad"; st.textContent = (data.status ? data.status + ": " : "") + data.error; return; }
  st.textContent = `solved in ${(data.dp.solve_time_s * 1e3).toFixed(0)} ms (request ${data.compute_ms.toFixed(0)} ms)`;
  row(t, ["", "fuel g", "SOC-corrected fuel g", "initial SOC", "final SOC"].map((h) => el("th", { text: h })));
  row(t, ["rule-based (backward)", num(data.rules.fuel_g, 1), num(data.rules.fuel_corrected_g, 1), num(data.rules.soc_initial, 4, "dp-soc0"), num(data.rules.soc_final, 4)]);
  row(t, ["DP (optimal)", num(data.dp.fuel_g, 1, "dp-fuel"), num(data.dp.fuel_corrected_g, 1), num(data.rules.soc_initial, 4), num(data.dp.soc_final, 4)]);
  const pct = 100 * data.saved_g / data.rules.fuel_corrected_g;
  row(t, ["saved by DP (SOC-corrected)", el("td", { text: "" }), num(data.saved_g, 1, "dp-saved"), el("td", { text: `${fmt(pct, 1)} %` }), el("td", { text: "" })]);
  const a = [data.rules.time_s, data.rules.soc], b = [data.dp.time_s, data.dp.soc];
  chart("c-dpsoc", "SOC: DP against the rule-based strategy", "time s", "SOC", joinTables([a, b]), [{ label: "rule-based" }, { label: "DP" }], { height: 300 });
}

let compareSeq = 0;
async function compare() {
  const st = $("cmp-status");
  const seq = ++compareSeq;  // a later call (another B, another mode) supersedes this one
  let b = state.compareB;
  if (!b) {
    const name = $("cmp-builtin").value;
    const { data } = await post("/api/open", { name });
    b = { name, document: data.document };
    if (seq === compareSeq) state.compareB = b;
  }
  const [ra, rb] = await Promise.all([
    post("/api/analyse", { document: state.document, mode: state.mode, ignore_adhesion: $("ignore-adhesion").checked }),
    post("/api/analyse", { document: b.document, mode: state.mode, ignore_adhesion: $("ignore-adhesion").checked }),
  ]);
  if (seq !== compareSeq) return;
  if (ra.status !== 200 || rb.status !== 200) { st.className = "status bad"; st.textContent = (ra.status !== 200 ? "A: " + ra.data.error : "B: " + rb.data.error); return; }
  st.className = "status";
  const A = ra.data, B = rb.data;
  st.textContent = `A ${state.name} (${A.mode}) against B ${b.name} (${B.mode})`;
  const t = $("cmp-table");
  t.innerHTML = "";
  const ma = A.report.modes.find((x) => x.mode === A.mode), mb = B.report.modes.find((x) => x.mode === B.mode);
  row(t, ["", "A: " + state.name, "B: " + b.name].map((h) => el("th", { text: h })));
  row(t, ["mode", A.mode, B.mode]);
  row(t, ["top speed km/h", num(ma.top_speed_kmh, 2), num(mb.top_speed_kmh, 2)]);
  row(t, ["max grade %", num(ma.max_grade_pct, 2), num(mb.max_grade_pct, 2)]);
  row(t, ["0–100 km/h s", num(ma.accel_0_100_s, 2), num(mb.accel_0_100_s, 2)]);
  const fa = gearSeries(A.curves.tractive_force, (n) => "A gear " + n).concat(gearSeries(A.curves.road_load, () => "A road load"));
  const fb = gearSeries(B.curves.tractive_force, (n) => "B gear " + n).concat(gearSeries(B.curves.road_load, () => "B road load"));
  const all = fa.concat(fb);
  const style = all.map((s) => ({ label: s.label, color: s.label.startsWith("A") ? "#1f77b4" : "#d62728", dash: s.label.startsWith("B") ? [6, 3] : undefined }));
  chart("c-cmpforce", "Tractive force and road load: A solid, B dashed", "speed km/h", "force N", joined(all), style);
  const aa = gearSeries(A.curves.acceleration, (n) => "A gear " + n), ab = gearSeries(B.curves.acceleration, (n) => "B gear " + n);
  const acc = aa.concat(ab);
  chart("c-cmpacc", "Acceleration: A solid, B dashed", "speed km/h", "m/s²", joined(acc), acc.map((s) => ({ label: s.label, color: s.label.startsWith("A") ? "#1f77b4" : "#d62728", dash: s.label.startsWith("B") ? [6, 3] : undefined })));
}

// ---------------------------------------------------------------- start
async function start() {
  if (!haveCharts) {
    const b = $("banner");
    b.hidden = false;
    b.textContent = "The chart library (uPlot, from npm) is not installed: the figures are shown as tables, without charts. Run `npm ci` in bindings/python/powertrain/web, or start the server with --node-modules DIR (or PT_WEB_NODE_MODULES).";
  }
  const { data } = await post("/api/catalogue", {});
  state.catalogue = data;
  for (const sel of [$("builtin"), $("cmp-builtin")]) {
    for (const v of data.vehicles) sel.append(el("option", { value: v.name, text: v.name, title: v.summary }));
  }
  for (const sel of [$("cycle-name"), $("dp-cycle")]) {
    for (const c of data.cycles) sel.append(el("option", { value: c.name, text: c.name, title: c.summary }));
    sel.value = "WLTC_3b";
  }
  $("builtin").addEventListener("change", async (e) => {
    const { data: d } = await post("/api/open", { name: e.target.value });
    setDocument(d.name, d.document);
  });
  $("cmp-builtin").addEventListener("change", () => { state.compareB = null; compare(); });
  $("builtin").prepend(el("option", { value: "", text: "(a file)", disabled: "" }));
  $("file").addEventListener("change", (e) => readFile(e.target, (n, d) => { $("builtin").value = ""; setDocument(n, d); }));
  $("cmp-file").addEventListener("change", (e) => readFile(e.target, (n, d) => { state.compareB = { name: n, document: d }; compare(); }));
  $("save").addEventListener("click", save);
  $("cycle-run").addEventListener("click", runCycle);
  $("dp-run").addEventListener("click", runDP);
  for (const b of document.querySelectorAll("[role=tab]")) b.addEventListener("click", () => showTab(b.dataset.tab));
  for (const r of document.querySelectorAll("input[name=mode]")) r.addEventListener("change", () => { state.mode = r.value; showModeGroups(); analyse(); if (!$("compare").hidden) compare(); });
  $("ignore-adhesion").addEventListener("change", () => { analyse(); if (!$("compare").hidden) compare(); });
  window.addEventListener("resize", resizeCharts);
  const init = data.initial;
  $("builtin").value = data.vehicles.some((v) => v.name === init.name) ? init.name : "";
  if (data.vehicles.some((v) => v.name !== init.name)) $("cmp-builtin").value = data.vehicles.find((v) => v.name !== init.name).name;
  await setDocument(init.name, init.document);
}
start();

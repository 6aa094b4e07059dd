// The servosizer workbench: edit the task, see the torque-speed diagrams and the checks move.
// The page holds its own state (the task file as JSON); every edit posts the whole of it to
// /api/workbench and draws the numbers that come back (no pictures from the server).
"use strict";

const state = { task: null, defaults: null, pending: null, running: false, updates: 0, latencies: [], selectionLatencies: [] };
const NUMBER_FIELDS = /(_m_s2|_m_s3|_m_s|_deg_s2|_deg_s3|_deg_s|_s|_kg|_hz|_h)$/;
const ARRAY_FIELDS = /^(to_m|to_deg|joints_deg|tcp_m)$/;

function element(tag, attributes = {}, text = "") {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (text) node.textContent = text;
  return node;
}

function setStatus(text, kind = "") {
  const status = document.getElementById("status");
  status.textContent = text;
  status.className = kind;
}

// -- the task editor ---------------------------------------------------------------------------
function fieldInput(path, value) {
  const label = element("label");
  label.append(element("span", {}, path.split(".").slice(-1)[0]));
  const input = element("input", { "data-path": path, type: Array.isArray(value) ? "text" : "number", step: "any" });
  input.value = Array.isArray(value) ? value.join(", ") : String(value);
  input.addEventListener("change", () => onFieldChange(input));
  label.append(input);
  const error = element("div", { class: "field-error", id: `error-${path}` });
  return [label, error];
}

function renderFields() {
  const root = document.getElementById("task-fields");
  root.replaceChildren();
  state.task.task.forEach((task, i) => {
    const set = element("fieldset", { "data-task": task.name });
    set.append(element("legend", {}, `task ${task.name}${task.repeat ? " (cycle)" : ""}`));
    for (const key of ["payload_kg", "rate_hz", "required_life_h"]) {
      if (typeof task[key] === "number") set.append(...fieldInput(`task.${i}.${key}`, task[key]));
    }
    if (task.start && Array.isArray(task.start.tcp_m)) set.append(...fieldInput(`task.${i}.start.tcp_m`, task.start.tcp_m));
    task.move.forEach((move, j) => {
      set.append(element("div", { class: "move", id: `move-${i}-${j}` }, `move ${j}: ${move.name || ""} (${move.type})`));
      if (move.type === "linear") set.append(profileSelect(i, j, move));
      for (const [key, value] of Object.entries(move)) {
        if ((typeof value === "number" && NUMBER_FIELDS.test(key)) || (Array.isArray(value) && ARRAY_FIELDS.test(key))) {
          set.append(...fieldInput(`task.${i}.move.${j}.${key}`, value));
        }
      }
      set.append(element("div", { class: "field-error", id: `error-move-${i}-${j}` }));
    });
    root.append(set);
  });
  document.getElementById("task-json").value = JSON.stringify(state.task, null, 1);
}

// A linear move's profile: a trapezoid has a cruise speed, a triangle none, an S-curve a jerk limit.
function profileSelect(i, j, move) {
  const label = element("label");
  label.append(element("span", {}, "profile"));
  const select = element("select", { "data-profile": `task.${i}.move.${j}` });
  for (const kind of ["trapezoid", "triangle", "S-curve"]) select.append(element("option", { value: kind }, kind));
  select.value = move.jerk_m_s3 !== undefined ? "S-curve" : move.speed_m_s !== undefined ? "trapezoid" : "triangle";
  select.addEventListener("change", () => {
    if (select.value === "triangle") { delete move.speed_m_s; delete move.jerk_m_s3; }
    if (select.value === "trapezoid") { move.speed_m_s = move.speed_m_s || 1.0; delete move.jerk_m_s3; }
    if (select.value === "S-curve") { move.speed_m_s = move.speed_m_s || 1.0; move.jerk_m_s3 = move.jerk_m_s3 || 40.0; }
    renderFields();
    schedule();
  });
  label.append(select);
  return label;
}

function onFieldChange(input) {
  const path = input.dataset.path.split(".");
  let target = state.task;
  for (const part of path.slice(0, -1)) target = target[/^\d+$/.test(part) ? Number(part) : part];
  const key = path[path.length - 1];
  if (input.type === "text") {
    target[key] = input.value.split(",").map((v) => Number(v.trim()));
  } else {
    target[key] = input.value.trim() === "" ? NaN : Number(input.value);
  }
  document.getElementById("task-json").value = JSON.stringify(state.task, null, 1);
  schedule();
}

// -- errors next to their fields ------------------------------------------------------------------
function clearErrors() {
  for (const node of document.querySelectorAll(".field-error")) node.textContent = "";
  document.getElementById("request-error").textContent = "";
}

// The server names where bad input is ({error, location: {file, entry, field, row}}): a field of the
// task file ("task.0.move.2.acceleration_m_s2"), or a task (entry) and its move ("move.2").
function errorTarget(location) {
  const field = location.field || "";
  const direct = document.getElementById(`error-${field}`);
  if (direct) return direct;
  const i = state.task.task.findIndex((t) => t.name === location.entry);
  const move = field.match(/^move\.(\d+)/);
  if (i >= 0 && move) {
    return document.getElementById(`error-task.${i}.move.${move[1]}.to_m`) || document.getElementById(`error-move-${i}-${move[1]}`);
  }
  return null;
}

function showError(answer) {
  const message = answer.error || String(answer);
  const target = errorTarget(answer.location || {});
  if (target) target.textContent = message;
  else document.getElementById("request-error").textContent = message;
}

// -- pinned parts --------------------------------------------------------------------------------
function renderPins() {
  const root = document.getElementById("pin-fields");
  root.replaceChildren();
  for (const [axis, choice] of Object.entries(state.defaults.choices)) {
    const row = element("div", { class: "pin" });
    row.append(element("span", {}, axis));
    const selects = element("div");
    for (const [kind, names] of [["motor", choice.motors], ["transmission", choice.transmissions]]) {
      const select = element("select", { "data-axis": axis, "data-kind": kind });
      select.append(element("option", { value: "" }, `${kind}: automatic`));
      for (const name of names) select.append(element("option", { value: name }, name));
      select.addEventListener("change", schedule);
      selects.append(select);
    }
    row.append(selects);
    root.append(row);
  }
}

function pins() {
  const out = {};
  for (const select of document.querySelectorAll("#pin-fields select")) {
    if (!select.value) continue;
    out[select.dataset.axis] = out[select.dataset.axis] || {};
    out[select.dataset.axis][select.dataset.kind] = select.value;
  }
  return out;
}

function pinCurrent(summary) {
  for (const select of document.querySelectorAll("#pin-fields select")) {
    const train = summary.axes[select.dataset.axis].drivetrain;
    if (!train) continue;
    select.value = select.dataset.kind === "motor" ? train.motor.name : (train.screw || train.gearhead || { name: "" }).name;
  }
}

function options() {
  return {
    losses: document.getElementById("losses").value,
    inertia_ratio_max: Number(document.getElementById("inertia-ratio").value),
  };
}

// -- the request ----------------------------------------------------------------------------------
function schedule() {
  state.pending = { task: structuredClone(state.task), options: options(), pinned: pins() };
  if (!state.running) run();
}

// The drive trains of the last answer, pinned, under the axes the user pinned: the request that
// re-checks them on an edit. None when every axis is pinned whole already, or nothing was chosen.
function recheckPins(body) {
  if (!state.last || !state.last.summary.complete) return null;
  const pinned = {};
  let automatic = false;
  for (const [axis, record] of Object.entries(state.last.summary.axes)) {
    const user = body.pinned[axis] || {};
    if (!(user.motor && user.transmission)) automatic = true;
    const train = record.drivetrain;
    const part = train.screw || train.gearhead;
    pinned[axis] = { motor: user.motor || train.motor.name, transmission: user.transmission || (part ? part.name : null) };
  }
  return automatic ? pinned : null;
}

async function post(body, endpoint = "api/diagrams") {
  try {
    const response = await fetch(endpoint, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
    return { ok: response.ok, status: response.status, data: await response.json() };
  } catch (error) {
    setStatus(`no answer from the server: ${error}`, "error");
    return null;
  }
}

function refused(answer) {
  clearErrors();
  showError(answer.data.error ? answer.data : { error: String(answer.status) });
  setStatus("invalid input: see the message next to the field", "error");
  document.body.dataset.state = "error";
}

// An edit is answered in two steps when some axis is chosen automatically: first the current drive
// trains re-checked with the edited input (every diagram and check redrawn, exact for those parts),
// then the automatic selection, which may change them. With every axis pinned, the first step is all.
// The 3D view's frames depend on the task alone: they are asked for once the diagrams are drawn.
async function run() {
  state.running = true;
  while (state.pending) {
    const body = state.pending;
    state.pending = null;
    const started = performance.now();
    const pinned = recheckPins(body);
    let frames = null;
    if (pinned) {
      setStatus("re-checking the current drive trains…", "busy");
      const first = await post({ ...body, pinned });
      if (!first) continue;
      if (!first.ok) {
        refused(first);
        finish();
        continue;
      }
      clearErrors();
      draw(first.data);
      state.latencies.push(performance.now() - started);
      frames = drawFrames(body);
      document.body.dataset.state = "reselecting";
      setStatus("the current drive trains re-checked; re-selecting the drive trains…", "busy");
      document.body.dataset.rechecks = String(Number(document.body.dataset.rechecks || 0) + 1);
      if (state.pending) {
        await frames;
        continue; // a newer edit comes first
      }
    } else {
      setStatus("sizing…", "busy");
    }
    const answer = await post(body);
    if (!answer) continue;
    if (!answer.ok) {
      refused(answer);
    } else {
      clearErrors();
      draw(answer.data);
      const elapsed = performance.now() - started;
      (pinned ? state.selectionLatencies : state.latencies).push(elapsed);
      document.getElementById("timing").textContent = `${elapsed.toFixed(0)} ms`;
      await (frames || drawFrames(body));
      const complete = answer.data.summary.complete;
      setStatus(complete ? "every axis has a drive train" : "some axis has no passing drive train", complete ? "" : "error");
      document.body.dataset.state = "ready";
    }
    finish();
  }
  state.running = false;
}

// The 3D view's frames of the body's task, drawn when they come (after the diagrams).
async function drawFrames(body) {
  const answer = await post({ task: body.task }, "api/frames");
  if (!answer || !answer.ok) return;
  state.frames = answer.data.frames;
  drawMotion(state.frames);
}

function finish() {
  state.updates += 1;
  document.body.dataset.updates = String(state.updates);
}

// -- drawing --------------------------------------------------------------------------------------
function draw(data) {
  window.lastSummary = data.summary;
  state.last = data;
  drawSelection(data.plot.selection);
  drawPlots(data.plot);
  drawChecks(data.plot, data.summary);
  if (state.frames) setTimeout(() => { if (state.last === data) showFrame(); }, 0); // the marker on the new diagrams
}

// -- the manipulator in 3D, with a time slider that moves a marker on every diagram -----------------
function drawMotion(frames) {
  const select = document.getElementById("motion-task");
  const previous = select.value;
  select.replaceChildren(...frames.map((f, k) => element("option", { value: String(k) }, f.task)));
  if (previous && Number(previous) < frames.length) select.value = previous;
  const slider = document.getElementById("time-slider");
  const frame = frames[Number(select.value || 0)];
  slider.max = String(frame.t_s.length - 1);
  if (Number(slider.value) > frame.t_s.length - 1) slider.value = "0";
  Figures.motion("motion", frame);
  showFrame();
}

function showFrame() {
  if (!state.last || !state.frames) return;
  const k = Number(document.getElementById("motion-task").value || 0);
  const frame = state.frames[k];
  if (!frame) return;
  const n = Number(document.getElementById("time-slider").value);
  const t = frame.t_s[n];
  document.getElementById("time-label").textContent = `${frame.task}: t = ${t.toFixed(3)} s`;
  Figures.pose("motion", frame, n);
  Figures.instantGrid("torque-speed", state.last.plot, k, t);
}

// -- downloads --------------------------------------------------------------------------------------
function save(name, text, type) {
  const link = element("a", { href: URL.createObjectURL(new Blob([text], { type })), download: name });
  document.body.append(link);
  link.click();
  link.remove();
}

async function download(kind) {
  if (kind === "summary") return save("summary.json", JSON.stringify(state.last.summary, null, 2), "application/json");
  if (kind === "task") return save("task.json", JSON.stringify(state.task, null, 1), "application/json");
  if (kind === "model") return save("model.json", JSON.stringify(state.defaults.model, null, 1), "application/json");
  if (kind === "catalog") return save("catalog.json", JSON.stringify(state.defaults.catalog, null, 1), "application/json");
  const answer = await fetch(`api/${kind === "samples" ? "samples" : "report"}`, { method: "POST", headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ task: state.task, options: options(), pinned: pins() }) });
  if (!answer.ok) { showError(await answer.json()); return; }
  const blob = await answer.blob();
  const link = element("a", { href: URL.createObjectURL(blob), download: kind === "samples" ? "samples.csv" : "servosizer-report.zip" });
  document.body.append(link);
  link.click();
  link.remove();
}

// The rows are the server's (report.rows.selection_rows), as the command line and report.html print them.
function drawSelection(rows) {
  const table = element("table", { id: "selection-table" });
  const head = element("tr");
  for (const title of ["axis", "motor", "screw / gearhead", "amplifier", "resistor", "binding check", "utilisation"]) head.append(element("th", { class: "text" }, title));
  table.append(head);
  for (const r of rows) {
    const row = element("tr", { "data-axis": r.axis });
    const cells = [r.axis, r.motor || "none passes", r.transmission || "-", r.amplifier || "-", r.resistor || "-",
      r.binding_check ? `${r.binding_check} (${r.binding_task})` : "-", r.utilisation !== null && r.binding_check ? `${(100 * r.utilisation).toFixed(1)} %` : "-"];
    for (const cell of cells) row.append(element("td", { class: "text" }, cell));
    table.append(row);
  }
  document.getElementById("selection").replaceChildren(table);
}

function drawPlots(plot) {
  const root = document.getElementById("plots");
  if (!document.getElementById("torque-speed")) root.replaceChildren(element("div", { class: "plot", id: "torque-speed" }));
  Figures.torqueSpeedGrid("torque-speed", plot);
}

function drawChecks(plot, summary) {
  const table = element("table", { id: "checks-table" });
  const head = element("tr");
  head.append(element("th", { class: "text" }, "axis"));
  for (const check of plot.checks) head.append(element("th", { title: plot.titles[check] }, plot.short[check]));
  table.append(head);
  for (const axis of plot.axes) {
    const row = element("tr", { "data-axis": axis.axis });
    row.append(element("td", { class: "text" }, `${axis.axis} ${axis.motor || ""}`));
    for (const check of plot.checks) {
      const result = axis.checks ? axis.checks[check] : null;
      if (!result || result.status === "not checked") {
        row.append(element("td", { class: "unchecked", title: result ? result.detail : "", "data-check": check }, "n/c"));
        continue;
      }
      const binding = axis.binding && axis.binding.check === check;
      const cell = element("td", { class: `${result.status}${binding ? " binding" : ""}`, title: `${result.task}: ${result.detail}`, "data-check": check,
        "data-utilisation": result.utilisation === null ? "inf" : String(result.utilisation) }, result.utilisation === null ? "∞" : `${(100 * result.utilisation).toFixed(1)} %`);
      row.append(cell);
    }
    table.append(row);
  }
  document.getElementById("checks").replaceChildren(element("h3", {}, "Checks (worst task; hover for the detail)"), table);
}

// -- start ----------------------------------------------------------------------------------------
async function start() {
  const response = await fetch("api/defaults");
  state.defaults = await response.json();
  state.task = structuredClone(state.defaults.task);
  renderFields();
  renderPins();
  document.getElementById("pin-all").addEventListener("click", () => { if (state.last) { pinCurrent(state.last.summary); schedule(); } });
  document.getElementById("unpin-all").addEventListener("click", () => {
    for (const select of document.querySelectorAll("#pin-fields select")) select.value = "";
    schedule();
  });
  document.getElementById("time-slider").addEventListener("input", showFrame);
  document.getElementById("motion-task").addEventListener("change", () => drawMotion(state.frames));
  for (const button of document.querySelectorAll("[data-download]")) button.addEventListener("click", () => download(button.dataset.download));
  document.getElementById("apply-json").addEventListener("click", () => {
    try {
      state.task = JSON.parse(document.getElementById("task-json").value);
      document.getElementById("json-error").textContent = "";
      renderFields();
      schedule();
    } catch (error) {
      document.getElementById("json-error").textContent = `not JSON: ${error.message}`;
    }
  });
  document.getElementById("upload").addEventListener("change", async (event) => {
    const file = event.target.files[0];
    if (!file) return;
    const answer = await fetch("api/toml", { method: "POST", body: await file.text() });
    const data = await answer.json();
    if (!answer.ok) { document.getElementById("json-error").textContent = data.error; return; }
    state.task = data;
    renderFields();
    schedule();
  });
  for (const id of ["losses", "inertia-ratio"]) document.getElementById(id).addEventListener("change", schedule);
  schedule();
}

window.workbench = state;
start();

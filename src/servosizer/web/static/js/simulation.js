// The simulation view: the sized machine tracking its tasks under the controller and gains of the
// page's fields (POST /api/simulate, the compiled engine, as `servosizer simulate` runs it): the TCP
// tracking error with the saturation intervals, and the torque each drive applies over its
// torque-speed diagram. A gain edit simulates again (the server keeps the sizing); a task edit
// simulates once the sizing is drawn.
import { element, painted } from "./dom.js";
import { post } from "./request.js";
import { state } from "./state.js";

const CONFIG = { displaylogo: false, responsive: true };
const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"];

// The simulation's settings from its fields (numbers as the API takes them).
export function settings() {
  const number = (id) => Number(document.getElementById(id).value);
  return {
    controller: document.getElementById("sim-controller").value,
    bandwidth_hz: number("sim-bandwidth"),
    damping: number("sim-damping"),
    friction_speed_scale_rad_s: number("sim-friction"),
  };
}

export function simulationEnabled() {
  return document.getElementById("sim-enabled").checked;
}

// After a task edit, the simulation waits until the page has been idle for IDLE_MS (edits typed one
// after another size without a simulation in between); a gain edit simulates at once.
const IDLE_MS = 300;

export function simulateWhenIdle(body) {
  clearTimeout(state.simulationTimer);
  state.simulationTimer = setTimeout(() => scheduleSimulation(body), IDLE_MS);
}

export function cancelIdleSimulation() {
  clearTimeout(state.simulationTimer);
}

// A simulation of the sizing request ``body`` (the last one when omitted) with the fields' settings.
export function scheduleSimulation(body = null) {
  if (!simulationEnabled()) return;
  const base = body || state.lastBody;
  if (!base) return;
  state.simulationPending = { body: { ...base, simulation: settings() }, started: performance.now() };
  if (!state.simulating) runSimulations();
}

async function runSimulations() {
  state.simulating = true;
  while (state.simulationPending) {
    const { body, started } = state.simulationPending;
    state.simulationPending = null;
    document.body.dataset.simulation = "busy";
    document.getElementById("sim-status").textContent = "simulating…";
    const answer = await post(body, "api/simulate");
    if (!answer) continue;
    if (!answer.ok) {
      document.getElementById("sim-status").textContent = answer.data.error || String(answer.status);
      document.body.dataset.simulation = "error";
      continue;
    }
    if (state.simulationPending) continue; // a newer edit comes first
    await drawSimulation(answer.data);
    await painted();
    const elapsed = performance.now() - started; // from the edit to the figures on screen
    state.simulationLatencies.push(elapsed);
    document.getElementById("sim-status").textContent = `simulated in ${elapsed.toFixed(0)} ms (from the edit to the figures)`;
    document.body.dataset.simulation = "ready";
    document.body.dataset.simulations = String(Number(document.body.dataset.simulations || 0) + 1);
  }
  state.simulating = false;
}

// Resolves once both figures are drawn.
export function drawSimulation(data) {
  state.simulation = data;
  drawSummary(data.summary);
  return Promise.all([drawError(data.plot), drawTorques(data.plot)]);
}

// Per task: the tracking errors and each motor's saturation time (the summary's exact figures).
function drawSummary(summary) {
  const table = element("table", { id: "simulation-table" });
  const head = element("tr");
  const motors = Object.keys(summary.tasks[0].motors);
  for (const title of ["task", "peak TCP error [mm]", "RMS TCP error [mm]", "peak orientation error [mrad]", ...motors.map((m) => `${m} saturated [ms]`)]) {
    head.append(element("th", { class: title === "task" ? "text" : "" }, title));
  }
  table.append(head);
  for (const task of summary.tasks) {
    const row = element("tr", { "data-task": task.task, "data-tcp-error-peak-m": String(task.tcp_error_peak_m), "data-tcp-error-rms-m": String(task.tcp_error_rms_m) });
    row.append(element("td", { class: "text" }, task.task));
    row.append(element("td", {}, (1e3 * task.tcp_error_peak_m).toFixed(4)));
    row.append(element("td", {}, (1e3 * task.tcp_error_rms_m).toFixed(4)));
    row.append(element("td", {}, (1e3 * task.orientation_error_peak_rad).toFixed(3)));
    for (const m of motors) {
      const saturated = task.motors[m].saturation_time_s;
      row.append(element("td", { class: saturated > 0 ? "failed" : "" }, (1e3 * saturated).toFixed(1)));
    }
    table.append(row);
  }
  const controller = summary.controller;
  const title = `${controller.controller || ""}, ${controller.bandwidth_hz} Hz, damping ${controller.damping}`;
  document.getElementById("simulation-summary").replaceChildren(element("div", {}, `Simulated: ${title}`), table);
}

// The TCP tracking error against time, each task a curve; the intervals where a drive saturates shaded.
function drawError(plot) {
  const traces = plot.map((task, k) => ({ x: task.t_s, y: task.tcp_error_mm, name: task.task, mode: "lines", line: { color: COLOURS[k % COLOURS.length], width: 1.5 } }));
  const shapes = [];
  plot.forEach((task, k) => {
    for (const events of task.saturation_events_s) {
      for (const [start, end] of events) {
        shapes.push({ type: "rect", xref: "x", yref: "paper", x0: start, x1: Math.max(end, start + 1e-3), y0: 0, y1: 1,
          fillcolor: COLOURS[k % COLOURS.length], opacity: 0.12, line: { width: 0 } });
      }
    }
  });
  const layout = { height: 300, margin: { l: 70, r: 10, t: 35, b: 45 }, shapes, uirevision: "simulation-error",
    title: { text: "TCP tracking error (shaded: some drive at its torque limit)", font: { size: 12 } },
    xaxis: { title: { text: "time t [s]" }, ticklabeloverflow: "allow", range: [Math.min(...plot.map((task) => task.t_s[0])), Math.max(...plot.map((task) => task.t_s.at(-1)))] },
    yaxis: { title: { text: "TCP error [mm]" }, ticklabeloverflow: "allow", range: [0, Figures.paddedRange([0], ...plot.map((task) => task.tcp_error_mm))[1]] },
    legend: { orientation: "h", y: -0.25 } };
  return Figures.update("simulation-error", traces, layout, CONFIG);
}

// Per axis, the torque the drive applies (simulated, with time stamps as in the paper's Fig. 2) over
// the sizing's inverse-dynamics torque and the motor's peak envelope, for the task chosen in the view.
function drawTorques(plot) {
  const select = document.getElementById("sim-task");
  const previous = select.value;
  select.replaceChildren(...plot.map((task, k) => element("option", { value: String(k) }, task.task)));
  if (previous && Number(previous) < plot.length) select.value = previous;
  const k = Number(select.value || 0);
  const task = plot[k];
  const sizing = state.last ? state.last.plot : null;
  const traces = [];
  const layout = { grid: { rows: 2, columns: 3, pattern: "independent", ygap: 0.28, xgap: 0.12 }, height: 640, uirevision: "simulation-torque",
    margin: { l: 60, r: 10, t: 40, b: 50 }, legend: { orientation: "h", y: -0.12, font: { size: 10 } }, annotations: [],
    title: { text: `${task.task}: torque applied (simulated) over the sizing's torque (inverse dynamics) and the peak envelope; numbers: time from the start, s`, font: { size: 12 } } };
  task.torque_nm.forEach((torque, a) => {
    const ref = a === 0 ? "" : String(a + 1);
    const on = (trace) => ({ ...trace, xaxis: `x${ref}`, yaxis: `y${ref}`, showlegend: a === 0 && trace.showlegend !== false, legendgroup: trace.name });
    const axis = sizing && sizing.axes[a];
    if (axis && axis.envelopes) {
      traces.push(on({ x: axis.envelopes.peak.speed_rad_s, y: axis.envelopes.peak.torque_nm, name: "peak envelope", mode: "lines", line: { color: "#444", width: 1.2, dash: "dash" }, hoverinfo: "skip" }));
    }
    if (axis && axis.curves[k]) {
      traces.push(on({ x: axis.curves[k].speed_rad_s, y: axis.curves[k].torque_nm, name: "sizing (inverse dynamics)", mode: "lines", line: { color: "#aaa", width: 3 }, hoverinfo: "skip" }));
    }
    const speed = task.speed_rad_s[a];
    traces.push(on({ x: speed, y: torque, name: "applied (simulated)", mode: "lines", line: { color: COLOURS[0], width: 1.3 },
      customdata: task.t_s, hovertemplate: `M${a + 1}: t = %{customdata:.3f} s<br>ω = %{x:.1f} rad/s, M = %{y:.3f} N·m<extra></extra>` }));
    const marks = { x: [], y: [], text: [] };
    const duration = task.t_s[task.t_s.length - 1] - task.t_s[0];
    const step = [0.05, 0.1, 0.2, 0.25, 0.5, 1, 2, 5].find((s) => duration / s <= 8) || 10; // at most 8, as the grid's
    let next = task.t_s[0];
    task.t_s.forEach((t, n) => {
      if (t + 1e-9 < next) return;
      marks.x.push(speed[n]); marks.y.push(torque[n]); marks.text.push(t.toFixed(2));
      next += step;
    });
    traces.push(on({ ...marks, mode: "markers+text", textposition: "top right", name: "time marks", showlegend: false, marker: { color: COLOURS[0], size: 4 }, textfont: { size: 9, color: COLOURS[0] }, hoverinfo: "skip" }));
    const reach = Math.max(...torque.map(Math.abs), 1e-6) * 1.3;
    const speeds = [speed, ...(axis && axis.envelopes ? [axis.envelopes.peak.speed_rad_s] : []), ...(axis && axis.curves[k] ? [axis.curves[k].speed_rad_s] : [])];
    layout[`xaxis${ref}`] = { title: { text: "ω [rad/s]", font: { size: 11 } }, zeroline: true, ticklabeloverflow: "allow", range: Figures.paddedRange(...speeds) };
    layout[`yaxis${ref}`] = { title: { text: "M [N·m]", font: { size: 11 } }, zeroline: true, range: [-reach, reach], ticklabeloverflow: "allow" };
    const motor = axis ? axis.motor || "" : "";
    layout.annotations.push({ text: `<b>M${a + 1}</b>: ${motor}`, xref: `x${ref} domain`, yref: `y${ref} domain`, x: 0.5, y: 1.02, xanchor: "center", yanchor: "bottom", showarrow: false, font: { size: 12 } });
  });
  return Figures.update("simulation-torque", traces, layout, CONFIG);
}

// The view's fields: an edit simulates again (the sizing stays).
export function bindSimulationFields() {
  for (const id of ["sim-controller", "sim-bandwidth", "sim-damping", "sim-friction", "sim-enabled"]) {
    document.getElementById(id).addEventListener("change", () => scheduleSimulation());
  }
  document.getElementById("sim-task").addEventListener("change", () => { if (state.simulation) drawTorques(state.simulation.plot); });
}

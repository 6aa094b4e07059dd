// The views: the selection table (the server's rows), the torque-speed diagrams, the checks, the 3D motion.
import { element } from "./dom.js";
import { state } from "./state.js";

// -- drawing --------------------------------------------------------------------------------------
// An answer's diagrams and checks (drawDiagrams) and its selection table (drawSelection): its first
// part; then the whole answer is kept (draw). The 3D view's pose follows once the new task's frames
// come (request.drawFrames); the diagrams' marker of the slider's instant is drawn with them.
export function drawDiagrams(plot) {
  state.shownPlot = plot; // the diagrams on screen (the slider's marker is drawn on them)
  const drawn = drawPlots(plot);
  drawChecks(plot);
  return drawn; // resolved once the diagrams are drawn
}

export function draw(data) {
  window.lastSummary = data.summary;
  state.last = data;
}

// -- the manipulator in 3D, with a time slider that moves a marker on every diagram -----------------
export function drawMotion(frames) {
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

export function showFrame() {
  const instant = sliderInstant();
  if (!state.shownPlot || !instant) return;
  const { k, n, t, frame } = instant;
  document.getElementById("time-label").textContent = `${frame.task}: t = ${t.toFixed(3)} s`;
  Figures.pose("motion", frame, n);
  Figures.instantGrid("torque-speed", state.shownPlot, k, t);
}

// The 3D view's instant: the task chosen (k), the slider's frame (n) and its time (t); null before
// the frames come.
function sliderInstant() {
  if (!state.frames) return null;
  const k = Number(document.getElementById("motion-task").value || 0);
  const frame = state.frames[k];
  if (!frame) return null;
  const n = Number(document.getElementById("time-slider").value);
  return { k, n, t: frame.t_s[n], frame };
}

// The instant's marker for the diagrams of ``plot`` (null if it has no such task).
function shownInstant(plot) {
  const instant = sliderInstant();
  return instant && plot.tasks[instant.k] ? instant : null;
}

// The rows are the server's (report.rows.choice_rows: the columns of selection_rows that the choice
// decides), as the command line and report.html print them.
export function drawSelection(rows) {
  const table = element("table", { id: "selection-table" });
  const head = element("tr");
  const completing = rows.length ? Object.keys(rows[0].completion) : []; // amplifier, resistor: the server's kinds
  for (const title of ["axis", "motor", "screw / gearhead", ...completing, "binding check", "utilisation"]) head.append(element("th", { class: "text" }, title));
  table.append(head);
  for (const r of rows) {
    const row = element("tr", { "data-axis": r.axis });
    const cells = [r.axis, r.motor || "none passes", r.transmission || "-", ...completing.map((c) => r.completion[c] || "-"),
      r.binding_check ? `${r.binding_short} (${r.binding_task})` : "-", r.utilisation !== null && r.binding_check ? `${(100 * r.utilisation).toFixed(1)} %` : "-"];
    for (const cell of cells) row.append(element("td", { class: "text" }, cell));
    table.append(row);
  }
  document.getElementById("selection").replaceChildren(table);
}

export function drawPlots(plot) {
  const root = document.getElementById("plots");
  if (!document.getElementById("torque-speed")) root.replaceChildren(element("div", { class: "plot", id: "torque-speed" }));
  return Figures.torqueSpeedGrid("torque-speed", plot, shownInstant(plot));
}

export function drawChecks(plot) {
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

// The task editor: a field per number of the task file, each edit scheduling a request.
import { element } from "./dom.js";
import { schedule } from "./request.js";
import { ARRAY_FIELDS, NUMBER_FIELDS, state } from "./state.js";

// -- the task editor ---------------------------------------------------------------------------
export function fieldInput(path, value) {
  const label = element("label");
  label.append(element("span", {}, path.split(".").slice(-1)[0]));
  const input = element("input", { "data-path": path, type: Array.isArray(value) ? "text" : "number", step: "any" });
  input.value = Array.isArray(value) ? value.join(", ") : String(value);
  input.addEventListener("change", () => onFieldChange(input));
  label.append(input);
  const error = element("div", { class: "field-error", id: `error-${path}` });
  return [label, error];
}

export function renderFields() {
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
export function profileSelect(i, j, move) {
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

export function onFieldChange(input) {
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

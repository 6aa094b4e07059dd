// Bad input named next to its field: the server's {error, location} placed by location.
import { state } from "./state.js";

// -- errors next to their fields ------------------------------------------------------------------
export function clearErrors() {
  for (const node of document.querySelectorAll(".field-error")) node.textContent = "";
  document.getElementById("request-error").textContent = "";
}

// The server names where bad input is ({error, location: {file, entry, field, row}}): a field of the
// task file ("task.0.move.2.acceleration_m_s2"), or a task (entry) and its move ("move.2").
export function errorTarget(location) {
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

export function showError(answer) {
  const message = answer.error || String(answer);
  const target = errorTarget(answer.location || {});
  if (target) target.textContent = message;
  else document.getElementById("request-error").textContent = message;
}

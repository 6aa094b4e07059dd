// Parts pinned per axis, and the sizing's options.
import { element } from "./dom.js";
import { state } from "./state.js";

// -- pinned parts --------------------------------------------------------------------------------
// A choice per axis and kind; ``onChange`` runs when one changes (the request loop's schedule).
export function renderPins(onChange) {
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
      select.addEventListener("change", onChange);
      selects.append(select);
    }
    row.append(selects);
    root.append(row);
  }
}

export function pins() {
  const out = {};
  for (const select of document.querySelectorAll("#pin-fields select")) {
    if (!select.value) continue;
    out[select.dataset.axis] = out[select.dataset.axis] || {};
    out[select.dataset.axis][select.dataset.kind] = select.value;
  }
  return out;
}

// The parts of the selection's rows (the server's, as every front end has them) pinned in the fields.
export function pinCurrent(rows) {
  const byAxis = Object.fromEntries(rows.map((row) => [row.axis, row]));
  for (const select of document.querySelectorAll("#pin-fields select")) {
    const row = byAxis[select.dataset.axis];
    if (!row || !row.motor) continue;
    select.value = select.dataset.kind === "motor" ? row.motor : row.transmission_part || "";
  }
}

export function options() {
  return {
    losses: document.getElementById("losses").value,
    inertia_ratio_max: Number(document.getElementById("inertia-ratio").value),
  };
}

// Downloads: the summary, the task, the model, the catalog, the samples and the report.
import { element, save } from "./dom.js";
import { showError } from "./errors.js";
import { options, pins } from "./pins.js";
import { answered } from "./request.js";
import { state } from "./state.js";

export async function download(kind) {
  if (kind === "summary") {
    await answered(); // the summary of the table on screen, whose first part came before it
    return save("summary.json", JSON.stringify(state.last.summary, null, 2), "application/json");
  }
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

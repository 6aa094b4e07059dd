// The request loop: every edit posts the whole input; the answers are drawn as they come.
import { painted, setStatus } from "./dom.js";
import { clearErrors, showError } from "./errors.js";
import { options, pins } from "./pins.js";
import { cancelIdleSimulation, simulateWhenIdle } from "./simulation.js";
import { state } from "./state.js";
import { draw, drawDiagrams, drawMotion, drawSelection } from "./views.js";

// -- the request ----------------------------------------------------------------------------------
export function schedule() {
  cancelIdleSimulation();
  state.pending = { task: structuredClone(state.task), options: options(), pinned: pins() };
  if (!state.running) run();
}

export async function post(body, endpoint) {
  try {
    const response = await fetch(endpoint, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
    return { ok: response.ok, status: response.status, data: await response.json() };
  } catch (error) {
    setStatus(`no answer from the server: ${error}`, "error");
    return null;
  }
}

// /api/diagrams in parts (one JSON document a line, as they are computed): ``onPart`` is called with
// each as it comes; the answer is { ok, status, data } with data the parts put together (an error
// found after the first part is the answer's data, not ok).
export async function postParts(body, onPart) {
  try {
    const response = await fetch("api/diagrams", { method: "POST", headers: { "Content-Type": "application/json", Accept: "application/x-ndjson" }, body: JSON.stringify(body) });
    if (!response.ok) return { ok: false, status: response.status, data: await response.json() };
    const reader = response.body.pipeThrough(new TextDecoderStream()).getReader();
    const data = {};
    let buffer = "";
    for (;;) {
      const { value, done } = await reader.read();
      if (done) break;
      buffer += value;
      for (let end = buffer.indexOf("\n"); end >= 0; end = buffer.indexOf("\n")) {
        const part = JSON.parse(buffer.slice(0, end));
        buffer = buffer.slice(end + 1);
        if (part.error) return { ok: false, status: 422, data: part };
        Object.assign(data, part);
        onPart(part);
      }
    }
    if (!data.plot || !data.summary) throw new Error("the answer ended before its last part");
    return { ok: true, status: response.status, data: { summary: data.summary, plot: { ...data.plot, selection: data.selection } } };
  } catch (error) {
    setStatus(`no answer from the server: ${error}`, "error");
    return null;
  }
}

export function refused(answer) {
  clearErrors();
  showError(answer.data.error ? answer.data : { error: String(answer.status) });
  setStatus("invalid input: see the message next to the field", "error");
  document.body.dataset.state = "error";
}

// An edit is answered in one step: the sizing of the edited input, the automatic selection of every
// axis not pinned included, drawn as its parts come (a newer edit is asked for once it is): the
// diagrams, checks and selection table of the settled choice first (all the page shows, final),
// then the summary (for the downloads) once the server has found the runner-ups and the candidates
// tried. An edit's latency is the time to the first part on screen (``state.latencies``), the
// whole answer's to the summary in (``state.answerLatencies``). The 3D view's frames depend on the
// task alone: they are asked for once the answer is drawn and no newer edit waits.
export async function run() {
  state.running = true;
  while (state.pending) {
    const body = state.pending;
    state.pending = null;
    const started = performance.now();
    setStatus("sizing…", "busy");
    let shown = null;
    const answer = await postParts(body, (part) => {
      if (!part.plot) return; // the rest: kept below with the whole answer
      clearErrors();
      const diagrams = drawDiagrams(part.plot);
      drawSelection(part.choice);
      showComplete(part.choice.every((row) => row.motor !== null));
      shown = diagrams.then(painted).then(() => performance.now());
    });
    if (!answer) continue;
    if (!answer.ok) {
      refused(answer);
      state.lastBody = null; // nothing sized to simulate
    } else {
      draw(answer.data);
      const elapsed = (await shown) - started; // from the edit to the choice on screen
      state.latencies.push(elapsed);
      state.answerLatencies.push(performance.now() - started);
      document.getElementById("timing").textContent = `${elapsed.toFixed(0)} ms`;
      state.lastBody = answer.data.summary.complete ? body : null;
      if (!state.pending) await drawFrames(body); // a newer edit waiting is sized first; its frames follow it
      showComplete(answer.data.summary.complete);
      document.body.dataset.state = "ready";
    }
    finish();
  }
  state.running = false;
  for (const resolve of state.answerWaiters.splice(0)) resolve();
  if (state.lastBody) simulateWhenIdle(state.lastBody); // the page idle: the simulation view follows
}

// Resolves once every edit asked for is answered whole (at once if none is pending): what the summary's
// download waits for, the table on screen coming before the summary it belongs to.
export function answered() {
  return state.running ? new Promise((resolve) => state.answerWaiters.push(resolve)) : Promise.resolve();
}

function showComplete(complete) {
  setStatus(complete ? "every axis has a drive train" : "some axis has no passing drive train", complete ? "" : "error");
}

// The 3D view's frames of the body's task, drawn when they come (after the diagrams).
export async function drawFrames(body) {
  const answer = await post({ task: body.task }, "api/frames");
  if (!answer || !answer.ok) return;
  state.frames = answer.data.frames;
  drawMotion(state.frames);
}

export function finish() {
  state.updates += 1;
  document.body.dataset.updates = String(state.updates);
}

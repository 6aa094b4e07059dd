// The request loop: every edit posts the whole input; the answers are drawn as they come.
import { painted, setStatus } from "./dom.js";
import { clearErrors, showError } from "./errors.js";
import { options, pins } from "./pins.js";
import { cancelIdleSimulation, simulateWhenIdle } from "./simulation.js";
import { state } from "./state.js";
import { draw, drawDiagrams, drawMotion } from "./views.js";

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
// diagrams and checks of the settled selection first, drawn while the server looks for the
// runner-ups, then the selection table. The 3D view's frames depend on the task alone: they are
// asked for once the answer is drawn and no newer edit waits.
export async function run() {
  state.running = true;
  while (state.pending) {
    const body = state.pending;
    state.pending = null;
    const started = performance.now();
    setStatus("sizing…", "busy");
    let diagrams = null;
    const answer = await postParts(body, (part) => {
      if (part.plot) diagrams = drawDiagrams(part.plot);
    });
    if (!answer) continue;
    if (!answer.ok) {
      refused(answer);
      state.lastBody = null; // nothing sized to simulate
    } else {
      clearErrors();
      draw(answer.data);
      await diagrams;
      await painted();
      const elapsed = performance.now() - started; // from the edit to the answer on screen
      state.latencies.push(elapsed);
      document.getElementById("timing").textContent = `${elapsed.toFixed(0)} ms`;
      state.lastBody = answer.data.summary.complete ? body : null;
      if (!state.pending) await drawFrames(body); // a newer edit waiting is sized first; its frames follow it
      const complete = answer.data.summary.complete;
      setStatus(complete ? "every axis has a drive train" : "some axis has no passing drive train", complete ? "" : "error");
      document.body.dataset.state = "ready";
    }
    finish();
  }
  state.running = false;
  if (state.lastBody) simulateWhenIdle(state.lastBody); // the page idle: the simulation view follows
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

// The request loop: every edit posts the whole input; the answers are drawn as they come.
import { painted, setStatus } from "./dom.js";
import { clearErrors, showError } from "./errors.js";
import { options, pins } from "./pins.js";
import { cancelIdleSimulation, simulateWhenIdle } from "./simulation.js";
import { state } from "./state.js";
import { draw, drawMotion } from "./views.js";

// -- the request ----------------------------------------------------------------------------------
export function schedule() {
  cancelIdleSimulation();
  state.pending = { task: structuredClone(state.task), options: options(), pinned: pins() };
  if (!state.running) run();
}

export async function post(body, endpoint = "api/diagrams") {
  try {
    const response = await fetch(endpoint, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
    return { ok: response.ok, status: response.status, data: await response.json() };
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
// axis not pinned included, drawn when it comes (a newer edit is asked for once it is). The 3D view's
// frames depend on the task alone: they are asked for once the answer is drawn and no newer edit waits.
export async function run() {
  state.running = true;
  while (state.pending) {
    const body = state.pending;
    state.pending = null;
    const started = performance.now();
    setStatus("sizing…", "busy");
    const answer = await post(body);
    if (!answer) continue;
    if (!answer.ok) {
      refused(answer);
      state.lastBody = null; // nothing sized to simulate
    } else {
      clearErrors();
      await draw(answer.data);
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

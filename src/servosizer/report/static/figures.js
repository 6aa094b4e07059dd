// The interactive figures of servosizer, drawn with Plotly from the numbers of report/plot_data.py:
// the workbench's page and the static report use the same functions.
"use strict";

const Figures = (() => {
  const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"];
  const BODY_COLOURS = { column: "#333", "column lever": "#333", "column pivots": "#333", carrier: "#8c564b", outrigger: "#1f77b4",
    "outrigger to P": "#1f77b4", cylinder1: "#ff7f0e", cylinder2: "#ff7f0e", cylinder3: "#ff7f0e", rod1: "#d62728", rod2: "#d62728",
    rod3: "#d62728", wrist: "#9467bd", tool: "#2ca02c" };
  const CONFIG = { displaylogo: false, responsive: true, toImageButtonOptions: { format: "png", scale: 2 } };

  function moveName(task, n) {
    return task.moves[Math.min(task.move_index[n], task.moves.length - 1)];
  }

  // Per sample of a task, what a curve's hover shows beside ω and M: the time, the move, the joints;
  // made once per task and shared by the six axes' curves.
  const HOVER = new WeakMap();
  function hoverData(task) {
    if (!HOVER.has(task)) HOVER.set(task, task.t_s.map((t, n) => [t, moveName(task, n), ...task.q[n]]));
    return HOVER.get(task);
  }

  // The most time stamps along one operating curve (every 0.05, 0.1, 0.2, 0.25, 0.5, 1, 2 or 5 s).
  const STAMPS = 8;

  // One axis's torque-speed traces on the subplot with axes x<ref>, y<ref>: the chosen motor's
  // envelopes, each task's operating curve with time stamps as in the paper's Fig. 2 and its moves'
  // starts marked (the marks of every task in one trace: a trace fewer per task to draw); the legend
  // entries only where ``legend``. Returns the traces and the torque reach.
  function axisTraces(axis, tasks, ref, legend) {
    const traces = [];
    let reach = 0;
    const on = (trace) => ({ ...trace, xaxis: `x${ref}`, yaxis: `y${ref}`, showlegend: legend && trace.showlegend !== false, legendgroup: trace.name });
    if (axis.envelopes) {
      const suffix = axis.envelopes.from_ratings ? " (from ratings)" : "";
      traces.push(on({ x: axis.envelopes.continuous.speed_rad_s, y: axis.envelopes.continuous.torque_nm, name: `S1${suffix}`, mode: "lines", line: { color: "#444", width: 1.5 }, hoverinfo: "skip" }));
      traces.push(on({ x: axis.envelopes.peak.speed_rad_s, y: axis.envelopes.peak.torque_nm, name: `peak${suffix}`, mode: "lines", line: { color: "#444", width: 1.5, dash: "dash" }, hoverinfo: "skip" }));
      for (const value of axis.envelopes.continuous.torque_nm) reach = Math.max(reach, Math.abs(value));
    }
    // the moves' starts (diamonds) and the time stamps along the curves (dots with the time)
    const marks = { x: [], y: [], text: [], hover: [], symbol: [], size: [], colour: [] };
    const mark = (curve, task, n, colour, text, hover, symbol, size) => {
      marks.x.push(curve.speed_rad_s[n]); marks.y.push(curve.torque_nm[n]); marks.text.push(text);
      marks.hover.push(`${curve.task}: ${hover}`); marks.symbol.push(symbol); marks.size.push(size); marks.colour.push(colour);
    };
    axis.curves.forEach((curve, k) => {
      const colour = COLOURS[k % COLOURS.length];
      const task = tasks[k];
      for (const value of curve.torque_nm) reach = Math.max(reach, Math.abs(value));
      traces.push(on({
        x: curve.speed_rad_s, y: curve.torque_nm, name: curve.task, mode: "lines", line: { color: colour, width: 2 },
        customdata: hoverData(task),
        hovertemplate: `${axis.axis}: t = %{customdata[0]:.3f} s, %{customdata[1]}<br>ω = %{x:.1f} rad/s, M = %{y:.3f} N·m<br>` +
          "s = %{customdata[2]:.4f}, %{customdata[3]:.4f}, %{customdata[4]:.4f} m<br>θ4..6 = %{customdata[5]:.3f}, %{customdata[6]:.3f}, %{customdata[7]:.3f} rad<extra>" + curve.task + "</extra>",
      }));
      task.move_index.forEach((move, n) => {
        if (n === 0 || move !== task.move_index[n - 1]) mark(curve, task, n, colour, "", `${moveName(task, n)} starts`, "diamond-open", 9);
      });
      const duration = task.t_s[task.t_s.length - 1] - task.t_s[0];
      const step = [0.05, 0.1, 0.2, 0.25, 0.5, 1, 2, 5].find((s) => duration / s <= STAMPS) || 10;
      let next = 0;
      task.t_s.forEach((t, n) => {
        if (t + 1e-9 < next) return;
        mark(curve, task, n, colour, t.toFixed(2), `t = ${t.toFixed(3)} s`, "circle", 5);
        next += step;
      });
    });
    traces.push(on({ x: marks.x, y: marks.y, text: marks.text, hovertext: marks.hover, mode: "markers+text", textposition: "top right",
      showlegend: false, name: `${axis.axis} marks`, marker: { color: marks.colour, size: marks.size, symbol: marks.symbol }, textfont: { size: 9, color: marks.colour },
      hovertemplate: "%{hovertext}<extra></extra>" }));
    return { traces, reach };
  }

  // An axis range holding ``values`` (arrays of numbers, nulls skipped) with 5 % of the axis's length
  // clear at each end, as Plotly's autorange pads lines: explicit, so that an update of the data
  // alone (update()) shows the range a full redraw would.
  function paddedRange(...values) {
    let low = Infinity;
    let high = -Infinity;
    for (const array of values) for (const value of array) if (value !== null) { low = Math.min(low, value); high = Math.max(high, value); }
    if (!(high > low)) return low === Infinity ? [-1, 1] : [low - 1, high + 1];
    const pad = (0.05 / 0.9) * (high - low);
    return [low - pad, high + pad];
  }

  // Plotly.animate's options for an update in place: at once, without a redraw.
  const ANIMATE = { transition: { duration: 0 }, frame: { duration: 0, redraw: false }, mode: "immediate" };

  // What a drawing is made of but its numbers: the traces without their data arrays, the layout
  // without its axes' ranges and shapes (update() compares it with the one drawn last).
  const DATA = new Set(["x", "y", "customdata", "text", "hovertext"]);
  function outline(traces, layout) {
    const bare = (key, value) => {
      if (DATA.has(key) && Array.isArray(value)) return undefined;
      if ((key === "color" || key === "size" || key === "symbol") && Array.isArray(value)) return undefined;
      return value;
    };
    const frame = {};
    for (const [key, value] of Object.entries(layout)) {
      if (key === "shapes") continue;
      frame[key] = /^[xy]axis/.test(key) && value.range ? { ...value, range: undefined } : value;
    }
    return JSON.stringify([traces, frame], bare);
  }

  // Draw ``traces`` and ``layout`` into the element ``id``: where only the numbers differ from what it
  // shows (the data, the axes' ranges, the shapes), the traces are updated in place by Plotly.animate
  // without a redraw of the rest (about half the time of the six subplots' full redraw); otherwise
  // Plotly.react. Returns a promise resolved once drawn.
  function update(id, traces, layout, config) {
    return queued(id, () => drawn(id, traces, layout, config));
  }

  // One drawing of a figure at a time, in the order asked: a Plotly.animate whose figure is drawn
  // again before it ends never settles its promise (seen in chromium), so each drawing of the
  // figure waits for the one before.
  function queued(id, draw) {
    const div = document.getElementById(id);
    if (!div) return draw();
    const next = (div.drawing || Promise.resolve()).then(draw, draw);
    div.drawing = next.catch(() => undefined);
    return next;
  }

  function drawn(id, traces, layout, config) {
    const div = document.getElementById(id);
    const shape = outline(traces, layout);
    const afresh = () => Plotly.react(id, traces, layout, config).then((figure) => {
      figure.dataset.outline = shape;
      figure.dataset.drawn = "afresh";
      return figure;
    });
    if (div && div.data && div.dataset.outline === shape) {
      const frame = { data: traces, traces: traces.map((_, i) => i) };
      const ranges = changedRanges(div.layout, layout);
      if (ranges) frame.layout = ranges; // the axes redrawn only if their ranges change (7 ms of 60)
      div.dataset.drawn = "in place";
      const shapes = layout.shapes || [];
      const reshaped = shapes.length || (div.layout.shapes || []).length; // shapes are not animated: relaid out
      return Plotly.animate(div, frame, ANIMATE)
        .then(() => (reshaped ? Plotly.relayout(div, { shapes }) : div))
        .catch(afresh); // an update that fails: drawn afresh
    }
    return afresh();
  }

  // The axes' ranges of ``layout`` that differ from those of ``shown`` (null: none differ).
  function changedRanges(shown, layout) {
    const ranges = {};
    for (const [key, value] of Object.entries(layout)) {
      if (!/^[xy]axis/.test(key) || !value.range) continue;
      const now = shown[key] && shown[key].range;
      if (!now || now[0] !== value.range[0] || now[1] !== value.range[1]) ranges[key] = { range: value.range };
    }
    return Object.keys(ranges).length ? ranges : null;
  }

  const SPEED_AXIS = { title: { text: "motor speed ω [rad/s]" }, zeroline: true, ticklabeloverflow: "allow" };
  const TORQUE_AXIS = { title: { text: "motor torque M [N·m]" }, zeroline: true, ticklabeloverflow: "allow" };

  // One axis's torque-speed diagram (the report's); the 3D view's instant is a circle drawn as a
  // layout shape by instant() (a shape moves without redrawing the traces).
  function torqueSpeed(div, axis, tasks) {
    const { traces, reach } = axisTraces(axis, tasks, "", true);
    const layout = {
      title: { text: `${axis.axis}: ${axis.motor || "no passing drive train"} (numbers: time from the start, s; zoom out for the peak envelope)`, font: { size: 12 } },
      margin: { l: 55, r: 10, t: 35, b: 45 },
      xaxis: SPEED_AXIS,
      yaxis: { ...TORQUE_AXIS, range: [-1.3 * reach, 1.3 * reach] },
      legend: { orientation: "h", y: -0.25, font: { size: 10 } },
      uirevision: axis.axis,
    };
    return Plotly.react(div, traces, layout, CONFIG);
  }

  // Every axis's torque-speed diagram as the subplots of one figure (the workbench's: one figure
  // draws in about two thirds of the time of six), two rows of three, one legend; with ``instant``
  // ({k, t}), the marker of task k's time t on every subplot (the figure's last six traces, empty
  // without: updated with the others, no relayout of the figure after them).
  function torqueSpeedGrid(div, plot, instant = null) {
    const traces = [];
    const layout = { grid: { rows: 2, columns: 3, pattern: "independent", ygap: 0.28, xgap: 0.12 }, height: 820,
      margin: { l: 60, r: 10, t: 64, b: 50 }, legend: { orientation: "h", y: -0.1, font: { size: 10 } }, uirevision: "torque-speed",
      annotations: [] };
    plot.axes.forEach((axis, i) => {
      const ref = i === 0 ? "" : String(i + 1);
      const part = axisTraces(axis, plot.tasks, ref, i === 0);
      traces.push(...part.traces);
      const speeds = [...axis.curves.map((c) => c.speed_rad_s), ...(axis.envelopes ? [axis.envelopes.continuous.speed_rad_s, axis.envelopes.peak.speed_rad_s] : [])];
      layout[`xaxis${ref}`] = { ...SPEED_AXIS, title: { text: "ω [rad/s]", font: { size: 11 } }, range: paddedRange(...speeds) };
      layout[`yaxis${ref}`] = { ...TORQUE_AXIS, title: { text: "M [N·m]", font: { size: 11 } }, range: [-1.3 * part.reach, 1.3 * part.reach] };
      layout.annotations.push({ text: `<b>${axis.axis}</b>: ${axis.motor || "no passing drive train"}`, xref: `x${ref} domain`, yref: `y${ref} domain`,
        x: 0.5, y: 1.02, xanchor: "center", yanchor: "bottom", showarrow: false, font: { size: 12 } });
    });
    traces.push(...instantTraces(plot, instant));
    layout.title = { text: "torque-speed diagrams (numbers: time from the start, s; zoom out for the peak envelope)", font: { size: 12 } };
    return update(div, traces, layout, CONFIG);
  }

  // Move the instant's marker of a torque-speed diagram to task k's sample nearest to time t.
  function instant(div, axis, tasks, k, t) {
    return Plotly.relayout(div, { shapes: [marker(axis, tasks, k, t, "")] });
  }

  // The instant's markers on every subplot of torqueSpeedGrid: its last six traces, updated alone.
  function instantGrid(div, plot, k, t) {
    return queued(div, () => {
      const figure = document.getElementById(div);
      if (!figure || !figure.data) return Promise.resolve(figure); // not drawn (its drawing failed)
      const markers = instantTraces(plot, { k, t });
      const first = figure.data.length - markers.length;
      return Plotly.animate(figure, { data: markers, traces: markers.map((_, i) => first + i) }, ANIMATE);
    });
  }

  // Task k's time t marked on every subplot of torqueSpeedGrid (``instant``: {k, t}, or null: no marker),
  // one trace per subplot.
  function instantTraces(plot, instant) {
    return plot.axes.map((axis, i) => {
      const ref = i === 0 ? "" : String(i + 1);
      const [x, y] = instant ? nearest(axis, plot.tasks, instant.k, instant.t) : [[], []];
      return { x, y, xaxis: `x${ref}`, yaxis: `y${ref}`, mode: "markers", name: `${axis.axis} instant`, showlegend: false, hoverinfo: "skip",
        marker: { symbol: "circle-open", size: 14, color: "#000", line: { width: 2, color: "#000" } } };
    });
  }

  // The operating point of task k on ``axis`` at its sample nearest to time t, as [[ω], [M]].
  function nearest(axis, tasks, k, t) {
    const times = tasks[k].t_s;
    let best = 0;
    times.forEach((value, m) => { if (Math.abs(value - t) < Math.abs(times[best] - t)) best = m; });
    return [[axis.curves[k].speed_rad_s[best]], [axis.curves[k].torque_nm[best]]];
  }

  function marker(axis, tasks, k, t, ref) {
    const [[x], [y]] = nearest(axis, tasks, k, t);
    return { type: "circle", xref: `x${ref}`, yref: `y${ref}`, xsizemode: "pixel", ysizemode: "pixel",
      xanchor: x, yanchor: y, x0: -7, x1: 7, y0: -7, y1: 7, line: { color: "#000", width: 2 } };
  }

  // The manipulator at frame 0 of one task (every body from the compiled body poses) and the TCP path.
  function motion(div, frame) {
    const traces = Object.entries(frame.bodies).map(([name, points]) => ({
      type: "scatter3d", mode: "lines", name, line: { color: BODY_COLOURS[name] || "#000", width: name.startsWith("cylinder") ? 9 : 5 },
      x: points[0].map((p) => p[0]), y: points[0].map((p) => p[1]), z: points[0].map((p) => p[2]), hoverinfo: "name",
    }));
    const path = frame.bodies.tool.map((points) => points[0]);
    traces.push({ type: "scatter3d", mode: "lines", name: "TCP path", line: { color: "#2ca02c", dash: "dash", width: 2 },
      x: path.map((p) => p[0]), y: path.map((p) => p[1]), z: path.map((p) => p[2]), hoverinfo: "skip" });
    const layout = { margin: { l: 0, r: 0, t: 10, b: 0 }, uirevision: "motion", showlegend: false,
      scene: { aspectmode: "data", xaxis: { title: { text: "x [m]" } }, yaxis: { title: { text: "y [m]" } }, zaxis: { title: { text: "z [m]" } } } };
    return Plotly.react(div, traces, layout, CONFIG);
  }

  // The bodies of motion() at frame n.
  function pose(div, frame, n) {
    const bodies = Object.values(frame.bodies);
    Plotly.restyle(div, {
      x: bodies.map((points) => points[n].map((p) => p[0])),
      y: bodies.map((points) => points[n].map((p) => p[1])),
      z: bodies.map((points) => points[n].map((p) => p[2])),
    }, bodies.map((_, i) => i));
  }

  // Torque (with S1 and peak at the speed) and speed of every motor against time over task k.
  function history(div, plot, k) {
    const task = plot.tasks[k];
    const traces = [];
    const layout = { grid: { rows: 6, columns: 2, pattern: "independent" }, height: 1100, showlegend: false, margin: { l: 70, r: 20, t: 30, b: 40 },
      title: { text: `${task.task}: motor torques and speeds against time (grey: S1 and peak at the speed, maximum speed)`, font: { size: 12 } } };
    plot.axes.forEach((axis, a) => {
      const curve = axis.curves[k];
      const torqueAxis = 2 * a + 1;
      const speedAxis = 2 * a + 2;
      const ref = (n) => (n === 1 ? "" : String(n));
      traces.push({ x: task.t_s, y: curve.torque_nm, xaxis: `x${ref(torqueAxis)}`, yaxis: `y${ref(torqueAxis)}`, mode: "lines", line: { color: "#1f77b4", width: 1.3 }, name: `M${a + 1}` });
      if (curve.s1_at_speed_nm) {
        for (const sign of [1, -1]) {
          traces.push({ x: task.t_s, y: curve.s1_at_speed_nm.map((v) => sign * v), xaxis: `x${ref(torqueAxis)}`, yaxis: `y${ref(torqueAxis)}`, mode: "lines", line: { color: "#777", width: 0.8 }, hoverinfo: "skip" });
          traces.push({ x: task.t_s, y: curve.peak_at_speed_nm.map((v) => sign * v), xaxis: `x${ref(torqueAxis)}`, yaxis: `y${ref(torqueAxis)}`, mode: "lines", line: { color: "#777", width: 0.8, dash: "dash" }, hoverinfo: "skip" });
          traces.push({ x: [task.t_s[0], task.t_s[task.t_s.length - 1]], y: [sign * axis.max_speed_rad_s, sign * axis.max_speed_rad_s], xaxis: `x${ref(speedAxis)}`, yaxis: `y${ref(speedAxis)}`, mode: "lines", line: { color: "#777", width: 0.8, dash: "dash" }, hoverinfo: "skip" });
        }
      }
      traces.push({ x: task.t_s, y: curve.speed_rad_s, xaxis: `x${ref(speedAxis)}`, yaxis: `y${ref(speedAxis)}`, mode: "lines", line: { color: "#2ca02c", width: 1.3 }, name: `ω${a + 1}` });
      const limit = curve.s1_at_speed_nm ? Math.max(...curve.s1_at_speed_nm) : 0;
      const reach = Math.max(...curve.torque_nm.map(Math.abs), limit, 1e-6) * 1.15;
      const fast = Math.max(...curve.speed_rad_s.map(Math.abs), axis.max_speed_rad_s || 0, 1e-6) * 1.1;
      layout[`yaxis${ref(torqueAxis)}`] = { title: { text: `M${a + 1} [N·m]`, font: { size: 10 } }, range: [-reach, reach] };
      layout[`yaxis${ref(speedAxis)}`] = { title: { text: `ω${a + 1} [rad/s]`, font: { size: 10 } }, range: [-fast, fast] };
      if (a === 5) {
        layout[`xaxis${ref(torqueAxis)}`] = { title: { text: "t [s]" } };
        layout[`xaxis${ref(speedAxis)}`] = { title: { text: "t [s]" } };
      }
    });
    return Plotly.react(div, traces, layout, CONFIG);
  }

  // Per axis and check, the chosen drive train's worst utilisation (%), a heat map; not checked: grey.
  function utilisation(div, plot) {
    const rows = plot.axes.map((axis) => plot.checks.map((check) => {
      const result = axis.checks ? axis.checks[check] : null;
      return result && result.status !== "not checked" ? (result.utilisation === null ? 150 : 100 * result.utilisation) : null;
    }));
    const labels = rows.map((row) => row.map((v) => (v === null ? "n/c" : `${v.toFixed(0)} %`)));
    const names = plot.axes.map((axis) => `${axis.axis} ${axis.motor || "(none)"}`);
    const traces = [
      { type: "heatmap", z: rows.map((row) => row.map((v) => (v === null ? 0 : 1))), x: plot.checks.map((c) => plot.short[c]), y: names,
        colorscale: [[0, "#dddddd"], [1, "#dddddd"]], showscale: false, hoverinfo: "skip" },
      { type: "heatmap", z: rows, x: plot.checks.map((c) => plot.short[c]), y: names, zmin: 0, zmax: 150, text: labels, texttemplate: "%{text}",
        colorscale: "RdYlGn", reversescale: true, colorbar: { title: { text: "utilisation [%]" } }, hoverongaps: false,
        hovertemplate: "%{y}, %{x}: %{text}<extra></extra>" },
    ];
    const layout = { margin: { l: 130, r: 20, t: 10, b: 90 }, yaxis: { autorange: "reversed" }, xaxis: { tickangle: -30 } };
    return Plotly.react(div, traces, layout, CONFIG);
  }

  return { torqueSpeed, torqueSpeedGrid, instant, instantGrid, motion, pose, history, utilisation, update, paddedRange, COLOURS };
})();

// Job page plots with uPlot: curves of a series block against its abscissa (restoring curves
// against offset), time series and spectra on log-log axes. Everything comes from the result
// metadata in #result-config and the API (/series/{block}, /timeseries, /spectra), so new analyses
// need no new code here.
//
// Time series (block "time") are fetched for the window shown, initially the whole record and again
// after each zoom: as the min/max envelope in about one bin per pixel (mode=envelope), drawn as a
// band between each channel's minimum and maximum, or as the raw samples (mode=stride) once the
// window holds fewer than RAW_PER_PIXEL samples per pixel. Either way every peak is drawn exactly.
"use strict";
(function () {
  const configEl = document.getElementById("result-config");
  if (!configEl || typeof uPlot === "undefined") return;
  const config = JSON.parse(configEl.textContent);
  // The same colours as app/plots.py.
  const PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
    "#17becf", "#7f7f7f", "#bcbd22"];
  const QUANTITY = { "N": "force", "N m": "moment", "m": "length", "deg": "angle", "-": "ratio",
    "s": "time", "m/s": "velocity", "rad": "angle" };
  const RAW_PER_PIXEL = 2; // raw samples below this many samples per pixel, else the envelope
  const BAND_ALPHA = "40"; // fill opacity of an envelope band (hex byte after the colour)

  // Show forces and moments in kN or MN, as the server-side plots do.
  function displayScale(unit, maxAbs) {
    if ((unit === "N" || unit === "N m") && Number.isFinite(maxAbs)) {
      if (maxAbs >= 1e6) return [1e-6, "M" + unit];
      if (maxAbs >= 1e3) return [1e-3, "k" + unit];
    }
    return [1, unit];
  }

  // Tick labels that fit: 1e10 rather than 10,000,000,000; 0.0001 as 1e-4.
  function tick(v) {
    if (v === null || v === undefined) return "";
    const a = Math.abs(v);
    if (a !== 0 && (a >= 1e5 || a < 1e-3)) return v.toExponential(a >= 1e5 && Number.isInteger(Math.log10(a)) ? 0 : 1).replace("e+", "e");
    return String(+v.toPrecision(6));
  }
  const ticks = (u, splits) => splits.map(tick);

  function checkedChannels(form) {
    return Array.from(form.querySelectorAll('input[name="channel"]:checked')).map((i) => i.value);
  }

  function chartHeight() { return window.innerWidth < 640 ? 280 : 380; }

  async function fetchJSON(url) {
    const r = await fetch(url, { headers: { Accept: "application/json" } });
    const body = await r.json().catch(() => ({}));
    if (!r.ok) throw new Error(body.detail || ("HTTP " + r.status));
    return body;
  }

  // view: {mode: "envelope" | "stride", points} for time series; null reads every sample.
  function dataUrl(spec, channels, seed, win, view) {
    const q = new URLSearchParams({ channels: channels.join(","), format: "json", seed: String(seed) });
    if (view) {
      q.set("mode", view.mode);
      q.set("points", String(view.points));
    }
    if (win && win.start !== null) q.set("start", String(win.start));
    if (win && win.end !== null) q.set("end", String(win.end));
    if (spec.kind === "spectra") {
      q.set("block", spec.block);
      return config.api + "/spectra?" + q;
    }
    if (spec.kind === "timeseries") return config.api + "/timeseries?" + q;
    return config.api + "/series/" + encodeURIComponent(spec.block) + "?" + q;
  }

  // A channel keeps its colour when others are switched on or off: the defaults take the first
  // colours, the other channels of the block the next ones (app/plots.py does the same).
  function colourIndex(spec, name) {
    const order = spec.default_channels.concat(
      spec.channels.map((c) => c.name).filter((n) => !spec.default_channels.includes(n)));
    return Math.max(0, order.indexOf(name));
  }

  // uPlot options and data from one API answer: one y scale (and axis) per unit. An envelope
  // answer (mode "envelope": per-bin min and max) gives two series per channel, the maximum and
  // the minimum, with a band filled between them, at the middle of each bin.
  function build(spec, body, width, onSelect) {
    const log = spec.kind === "spectra";
    const banded = body.mode === "envelope";
    const units = [];
    const peak = {};
    for (const ch of body.channels) {
      const u = ch.unit || "-";
      if (!units.includes(u)) units.push(u);
      for (const arr of banded ? [ch.min, ch.max] : [ch.values]) {
        for (const v of arr) if (v !== null) peak[u] = Math.max(peak[u] || 0, Math.abs(v));
      }
    }
    const shown = {};
    for (const u of units) shown[u] = log ? [1, u] : displayScale(u, peak[u]);
    const axisLabel = body.axis.name + " [" + (body.axis.unit || "-") + "]";
    const first = body.axis.values;
    const mid = banded ? first.map((a, k) => (a + body.axis.last[k]) / 2) : first;
    // A logarithmic abscissa has no place for 0 (the 0 Hz bin of a Welch spectrum): uPlot would
    // take log10(0) = -Infinity as the scale's minimum and draw no curve at all. Those samples
    // are left out, as app/plots.py leaves them out of the images.
    const keep = log ? mid.map((v, k) => (v !== null && v > 0 ? k : -1)).filter((k) => k >= 0) : null;
    const pick = (values) => (keep ? keep.map((k) => values[k]) : values);
    const x = pick(mid);
    const data = [x];
    const series = [{ label: axisLabel }];
    const bands = [];
    const scaled = (values, f) =>
      pick(values).map((v) => (v === null || (log && v <= 0) ? null : v * f));
    body.channels.forEach((ch) => {
      const i = colourIndex(spec, ch.name);
      const u = ch.unit || "-";
      const [f, unitShown] = shown[u];
      const colour = PALETTE[i % PALETTE.length];
      const common = {
        scale: u,
        stroke: colour,
        dash: i >= PALETTE.length ? [6, 4] : undefined, // colours repeat dashed
        spanGaps: false,
      };
      if (banded) {
        data.push(scaled(ch.max, f), scaled(ch.min, f));
        series.push(
          { ...common, label: ch.name + " max [" + unitShown + "]", width: 1, points: { show: false } },
          { ...common, label: ch.name + " min [" + unitShown + "]", width: 1, points: { show: false } });
        bands.push({ series: [series.length - 2, series.length - 1], fill: colour + BAND_ALPHA });
      } else {
        data.push(scaled(ch.values, f));
        series.push({
          ...common,
          label: ch.name + " [" + unitShown + "]",
          width: 1.6,
          points: { show: x.length <= 60 },
        });
      }
    });
    const scales = { x: { time: false } };
    if (log) scales.x.distr = 3;
    const axes = [{ label: axisLabel, stroke: "#1b1f24", grid: { stroke: "#e3e7ec" }, values: ticks }];
    units.forEach((u, k) => {
      scales[u] = log ? { distr: 3 } : { auto: true };
      axes.push({
        scale: u,
        side: k % 2 === 0 ? 3 : 1,
        label: (log ? "spectral density" : QUANTITY[u] || "value") + " [" + shown[u][1] + "]",
        stroke: "#1b1f24",
        grid: { show: k === 0, stroke: "#e3e7ec" },
        values: ticks,
        size: window.innerWidth < 640 ? 56 : 70,
      });
    });
    const opts = {
      width: width,
      height: chartHeight(),
      scales: scales,
      series: series,
      bands: bands,
      axes: axes,
      legend: { live: true },
      cursor: { drag: { x: true, y: false, setScale: !onSelect } },
      hooks: onSelect ? { setSelect: [(u) => onSelect(u)] } : {},
    };
    const factors = Object.fromEntries(units.map((u) => [u, shown[u][0]]));
    return [opts, data, factors];
  }

  function plural(n, word) { return n + " " + word + (n === 1 ? "" : "s"); }

  function setUp(figure, spec) {
    const form = figure.querySelector(".plot-controls");
    const chart = figure.querySelector(".chart");
    const status = figure.querySelector(".plot-status");
    const timeseries = spec.kind === "timeseries";
    let plot = null;
    let full = null; // [first, last] abscissa of the whole record (time series)
    let win = { start: null, end: null };
    let latest = 0; // the draw whose answer is shown: an older answer arriving late is dropped

    function seed() {
      const s = form.querySelector('select[name="seed"]');
      return s ? Number(s.value) : 0;
    }

    // About one envelope bin per pixel of the plotting area (the chart less its y axes).
    function pixels() {
      const inner = plot ? plot.bbox.width / (window.devicePixelRatio || 1) : (chart.clientWidth || 600) - 140;
      return Math.max(50, Math.min(4000, Math.round(inner)));
    }

    // Samples in the window, from the record's length and span (the time block is uniform).
    function windowSamples() {
      const n = spec.n_samples || 0;
      if (!full || full[1] <= full[0]) return win.start === null && win.end === null ? n : Infinity;
      const a = Math.max(full[0], win.start === null ? full[0] : win.start);
      const b = Math.min(full[1], win.end === null ? full[1] : win.end);
      return Math.max(0, Math.ceil((n - 1) * Math.max(0, b - a) / (full[1] - full[0])) + 1);
    }

    function view() {
      if (!timeseries) return null;
      const px = pixels();
      if (windowSamples() < RAW_PER_PIXEL * px) return { mode: "stride", points: RAW_PER_PIXEL * px };
      return { mode: "envelope", points: px };
    }

    function onSelect(u) {
      if (u.select.width < 5) return;
      const a = u.posToVal(u.select.left, "x");
      const b = u.posToVal(u.select.left + u.select.width, "x");
      u.setSelect({ left: 0, width: 0, top: 0, height: 0 }, false);
      win = { start: Math.min(a, b), end: Math.max(a, b) };
      syncInputs();
      draw();
    }

    function syncInputs() {
      const s = form.querySelector('input[name="start"]');
      const e = form.querySelector('input[name="end"]');
      if (s) s.value = win.start === null ? "" : String(+win.start.toPrecision(6));
      if (e) e.value = win.end === null ? "" : String(+win.end.toPrecision(6));
    }

    function describe(body, channels) {
      const n = body.axis.values.length;
      const of = " of " + plural(channels.length, "channel");
      const hint = timeseries ? ". Drag across the plot to zoom in."
        : spec.kind !== "spectra" ? ". Drag to zoom, double-click to zoom out." : "";
      if (body.mode === "envelope") {
        return "Minimum and maximum" + of + " in " + plural(n, "bin") + " of " + body.bin_samples +
          " samples (every peak shown)" + hint;
      }
      return plural(n, "sample") + of + (timeseries ? ", every sample in the window" : "") + hint;
    }

    async function draw() {
      const channels = checkedChannels(form);
      if (!channels.length) {
        status.textContent = "Choose at least one channel to draw.";
        return;
      }
      const ticket = ++latest;
      status.textContent = "Loading…";
      try {
        let v = view();
        let body = await fetchJSON(dataUrl(spec, channels, seed(), win, v));
        // The window was shorter than the record's span suggested: draw its samples instead.
        if (body.mode === "envelope" && body.bin_samples < RAW_PER_PIXEL) {
          v = { mode: "stride", points: RAW_PER_PIXEL * pixels() };
          body = await fetchJSON(dataUrl(spec, channels, seed(), win, v));
        }
        if (ticket !== latest) return;
        const xs = body.axis.values;
        if (timeseries && win.start === null && win.end === null && xs.length) {
          full = [xs[0], (body.axis.last || xs)[xs.length - 1]];
        }
        const [opts, data, factors] = build(spec, body, chart.clientWidth || 600, timeseries ? onSelect : null);
        if (plot) plot.destroy();
        chart.textContent = "";
        plot = new uPlot(opts, data, chart);
        chart.uplot = plot; // for scripts and tests that inspect the plot
        chart.factors = factors; // display factor per unit (N shown in kN: 1e-3)
        chart.dataset.mode = body.mode === "envelope" ? "envelope" : "samples";
        chart.dataset.rendered = String(xs.length);
        status.textContent = describe(body, channels);
      } catch (err) {
        if (ticket === latest) status.textContent = "The plot could not be loaded: " + err.message;
      }
    }

    form.addEventListener("change", (e) => { if (e.target.name !== "start" && e.target.name !== "end") draw(); });
    form.addEventListener("click", (e) => {
      const action = e.target.dataset && e.target.dataset.action;
      if (action === "window") {
        const s = form.querySelector('input[name="start"]').value;
        const t = form.querySelector('input[name="end"]').value;
        win = { start: s === "" ? null : Number(s), end: t === "" ? null : Number(t) };
        draw();
      } else if (action === "reset") {
        win = { start: null, end: null };
        syncInputs();
        draw();
      }
    });
    new ResizeObserver(() => {
      if (plot && chart.clientWidth && Math.abs(plot.width - chart.clientWidth) > 4) {
        plot.setSize({ width: chart.clientWidth, height: chartHeight() });
      }
    }).observe(chart);
    draw();
  }

  for (const figure of document.querySelectorAll("figure.plot")) {
    const spec = config.plots.find((p) => p.name === figure.dataset.plot);
    if (spec && spec.kind !== "plan") setUp(figure, spec);
  }
})();

'use strict';
// gnc-console browser front-end: renders the /api/events SSE stream (a snapshot, then incremental updates) and
// posts operator commands to /api/command. Vanilla ES2020 + Chart.js 3 (global `Chart`); no build step.
(() => {
  const MAX_POINTS = 5000;            // chart points kept per series (oldest dropped)
  const VIEW_S = 90 * 60;             // default x window: the last 90 min of sim time
  const TOKEN_KEY = 'gnc-console-token';
  const C = {                          // chart colours (alarm colours match console.css)
    text: '#9fb3c8', grid: 'rgba(125,139,155,0.14)', rate: '#4fc3f7', avg: '#c792ea', dwell: '#56d4bc',
    crit: '#ff5b52', warn: '#f0a500', now: '#e6edf3', band: 'rgba(120,135,155,0.24)', predBand: 'rgba(120,135,155,0.11)',
  };

  window.gncConsole = { lastMessageWallMs: 0, messages: 0 };

  // ---------- small helpers ----------
  const $ = (id) => document.getElementById(id);
  const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
  const fmt = (v, d = 1) => (isNum(v) ? v.toFixed(d) : '—');
  const pad = (n) => String(n).padStart(2, '0');
  const hms = (t) => {                 // sim seconds -> h:mm:ss
    if (!isNum(t)) return '—';
    const s = Math.floor(Math.abs(t));
    return (t < 0 ? '-' : '') + Math.floor(s / 3600) + ':' + pad(Math.floor(s / 60) % 60) + ':' + pad(s % 60);
  };
  const mss = (t) => {                 // durations -> m:ss (minutes may exceed 60: maneuvers are quoted in minutes)
    if (!isNum(t)) return '—';
    const s = Math.round(Math.abs(t));
    return (t < 0 ? '-' : '') + Math.floor(s / 60) + ':' + pad(s % 60);
  };
  const hmm = (t) => {                 // axis ticks -> h:mm
    const m = Math.round(Math.abs(t) / 60);
    return (t < 0 ? '-' : '') + Math.floor(m / 60) + ':' + pad(m % 60);
  };
  const shortService = (s) => String(s || '').replace(/^gnc-/, '').split('-').pop();

  // Builds an element; text children are appended as text nodes (server strings never become markup).
  function el(tag, attrs = {}, ...kids) {
    const n = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) if (v != null && v !== false) n.setAttribute(k, v === true ? '' : v);
    n.append(...kids.flat().filter((k) => k != null).map((k) => (k instanceof Node ? k : String(k))));
    return n;
  }
  const badge = (text, cls) => el('span', { class: 'badge ' + cls }, text);
  const setText = (id, text, cls) => {
    const n = $(id);
    if (n.textContent !== text) n.textContent = text;
    if (cls !== undefined && n.className !== cls) n.className = cls;
  };

  // ---------- operator token (from #token=..., kept per tab, hidden from the URL) ----------
  function readToken() {
    const m = /(?:^#|&)token=([^&]*)/.exec(location.hash);
    if (m) {
      sessionStorage.setItem(TOKEN_KEY, decodeURIComponent(m[1]));
      history.replaceState(null, '', location.pathname + location.search);
    }
    return sessionStorage.getItem(TOKEN_KEY) || '';
  }
  const token = readToken();
  $('banner-token').hidden = !!token;

  // ---------- charts ----------
  // Eclipse bands behind the data, threshold lines and the "now" cursor on top. State lives on chart.$overlay
  // (not in options) so Chart.js does not proxy or deep-resolve thousands of band entries on every update.
  const overlayPlugin = {
    id: 'gncOverlay',
    beforeDraw(chart) {
      const o = chart.$overlay, a = chart.chartArea, x = chart.scales.x;
      if (!o || !a) return;
      const ctx = chart.ctx;
      ctx.save();
      ctx.beginPath(); ctx.rect(a.left, a.top, a.width, a.height); ctx.clip();
      const fill = (list, colour) => {
        ctx.fillStyle = colour;
        for (const [t0, t1] of list) {
          const x0 = x.getPixelForValue(t0), x1 = x.getPixelForValue(t1);
          if (x1 >= a.left && x0 <= a.right) ctx.fillRect(x0, a.top, Math.max(1, x1 - x0), a.height);
        }
      };
      fill(o.bands, C.band);
      fill(o.predBands, C.predBand);
      ctx.restore();
    },
    afterDatasetsDraw(chart) {
      const o = chart.$overlay, a = chart.chartArea, ctx = chart.ctx;
      if (!o || !a) return;
      ctx.save();
      ctx.font = '10px "DejaVu Sans Mono", monospace';
      ctx.lineWidth = 1;
      for (const h of o.hlines) {
        if (!isNum(h.y)) continue;
        const py = chart.scales.y.getPixelForValue(h.y);
        if (py < a.top || py > a.bottom) continue;
        ctx.strokeStyle = ctx.fillStyle = h.colour;
        ctx.setLineDash([6, 4]);
        ctx.beginPath(); ctx.moveTo(a.left, py); ctx.lineTo(a.right, py); ctx.stroke();
        ctx.textAlign = 'left';
        ctx.fillText(h.label, a.left + 4, py - 3);
      }
      if (isNum(o.now)) {
        const px = chart.scales.x.getPixelForValue(o.now);
        if (px >= a.left && px <= a.right) {
          ctx.setLineDash([]);
          ctx.strokeStyle = ctx.fillStyle = C.now;
          ctx.beginPath(); ctx.moveTo(px, a.top); ctx.lineTo(px, a.bottom); ctx.stroke();
          ctx.textAlign = 'right';
          ctx.fillText('now', px - 3, a.top + 10);
        }
      }
      ctx.restore();
    },
  };

  const line = (label, colour, extra = {}) =>
    ({ label, data: [], borderColor: colour, backgroundColor: colour, borderWidth: 1.6, pointRadius: 0, ...extra });
  const predicted = (label, colour, order) => line(label, colour, { borderDash: [5, 4], borderWidth: 1.3, order });

  function makeChart(canvas, datasets, yTitle) {
    const chart = new Chart(canvas, {
      type: 'line',
      data: { datasets },
      plugins: [overlayPlugin],
      options: {
        animation: false, parsing: false, normalized: true, spanGaps: false,
        responsive: true, maintainAspectRatio: false,
        interaction: { mode: 'nearest', axis: 'x', intersect: false },
        elements: { point: { radius: 0, hitRadius: 4 }, line: { tension: 0 } },
        scales: {
          x: {
            type: 'linear',
            ticks: { color: C.text, maxRotation: 0, callback: (v) => hmm(v), font: { size: 10 } },
            grid: { color: C.grid },
            afterBuildTicks: (scale) => {          // ticks on whole multiples of the chosen step (h:mm labels)
              const step = scale.chart.$overlay && scale.chart.$overlay.step;
              if (!step) return;
              const ticks = [];
              for (let v = Math.ceil(scale.min / step) * step; v <= scale.max; v += step) ticks.push({ value: v });
              scale.ticks = ticks;
            },
          },
          y: {
            beginAtZero: true,
            title: { display: true, text: yTitle, color: C.text, font: { size: 10 } },
            ticks: { color: C.text, font: { size: 10 } },
            grid: { color: C.grid },
            afterFit: (s) => { s.width = 58; },   // same y-axis width on both charts keeps their x axes aligned
          },
        },
        plugins: {
          legend: { align: 'end', labels: { color: C.text, boxWidth: 16, boxHeight: 2, font: { size: 10 },
            sort: (a, b) => a.datasetIndex - b.datasetIndex } },   // legend in dataset order, not draw order
          tooltip: {
            callbacks: {
              title: (items) => (items.length ? `t = ${items[0].parsed.x.toFixed(1)} s (${hms(items[0].parsed.x)})` : ''),
              label: (i) => `${i.dataset.label}: ${fmt(i.parsed.y, 2)}`,
            },
          },
        },
      },
    });
    chart.$overlay = { bands: [], predBands: [], hlines: [], now: null };
    return chart;
  }

  const rateChart = makeChart($('chart-rate'), [
    // `order`: the window average is drawn over the sun rate (they coincide in a steady hold), plans underneath
    line('sun rate', C.rate, { order: 1 }),
    line('20-min window avg', C.avg, { borderWidth: 2, order: 0 }),
    predicted('plan: sun rate', 'rgba(79,195,247,0.5)', 2),
    predicted('plan: forward 20-min avg', 'rgba(199,146,234,0.55)', 2),
  ], 'sun rate (°/min)');
  const dwellChart = makeChart($('chart-dwell'), [line('max cone dwell', C.dwell, { borderWidth: 2 })], 'cone dwell (min)');
  const [rateData, avgData] = rateChart.data.datasets.map((d) => d.data);
  const dwellData = dwellChart.data.datasets[0].data;

  // Eclipse bands [t0, t1] built incrementally from sampled sunlit flags; edges at the midpoint between samples.
  const newBands = () => ({ list: [], open: false, prevT: null });
  function addBandSample(b, t, dark) {
    const mid = b.prevT == null ? t : (b.prevT + t) / 2;
    if (dark) {
      if (b.open) b.list[b.list.length - 1][1] = t;
      else { b.list.push([mid, t]); b.open = true; }
    } else if (b.open) {
      b.list[b.list.length - 1][1] = mid;
      b.open = false;
    }
    b.prevT = t;
  }
  const isDark = (flag) => flag === 0 || flag === false;

  let bands = newBands();
  let plan = null;                     // the latest `predicted` object (null = none)

  function clearSeries() {
    for (const d of [rateData, avgData, dwellData]) d.length = 0;
    bands = newBands();
  }

  function appendSeries(rows) {
    for (const r of rows) {
      const t = r[0];
      rateData.push({ x: t, y: r[1] });
      avgData.push({ x: t, y: r[2] });
      dwellData.push({ x: t, y: r[3] });
      addBandSample(bands, t, isDark(r[4]));
    }
    const excess = rateData.length - MAX_POINTS;
    if (excess > 0) {
      for (const d of [rateData, avgData, dwellData]) d.splice(0, excess);
      const first = rateData[0].x;
      while (bands.list.length && bands.list[0][1] < first) bands.list.shift();
    }
  }

  function setPredicted(p) {
    plan = p && Array.isArray(p.points) ? p : null;
    const pts = plan ? plan.points.slice(-MAX_POINTS) : [];
    const [, , predRate, predAvg] = rateChart.data.datasets;
    predRate.data = pts.map((q) => ({ x: q[0], y: q[1] }));
    predAvg.data = pts.map((q) => ({ x: q[0], y: q[2] }));
    const pb = newBands();
    for (const q of pts) addBandSample(pb, q[0], isDark(q[3]));
    rateChart.$overlay.predBands = dwellChart.$overlay.predBands = pb.list;
  }

  // Picks a tick step (whole minutes) giving at most ~10 labels over the visible span.
  const STEPS = [60, 120, 300, 600, 900, 1200, 1800, 3600, 7200, 10800, 21600, 43200, 86400];
  function refreshCharts(S) {
    const now = S.sim ? S.sim.t_s : null;
    const ssv = S.ssv || {};
    const first = rateData.length ? rateData[0].x : now;
    const planEnd = plan && plan.points.length ? plan.points[plan.points.length - 1][0] : null;
    const whole = $('whole-run').checked;
    let min = whole ? first : Math.max(first ?? 0, (now ?? 0) - VIEW_S);
    let max = now ?? min;
    if (isNum(planEnd) && planEnd > max) max = whole ? planEnd : Math.min(planEnd, max + VIEW_S);
    if (whole && plan && plan.points.length) min = Math.min(min, plan.points[0][0]);
    if (!isNum(min) || !isNum(max)) { min = 0; max = 60; }
    if (max - min < 60) max = min + 60;
    const step = STEPS.find((s) => (max - min) / s <= 10) || STEPS[STEPS.length - 1];

    const thr = ssv.rate_threshold_deg_per_min ?? 1.67;
    const lim = ssv.dwell_limit_min ?? 20;
    for (const ch of [rateChart, dwellChart]) {
      Object.assign(ch.options.scales.x, { min, max });
      ch.$overlay.step = step;
      ch.$overlay.bands = bands.list;
      ch.$overlay.now = now;
    }
    rateChart.options.scales.y.suggestedMax = thr * 1.8;
    rateChart.$overlay.hlines = [{ y: thr, colour: C.crit, label: `SSV rate threshold ${fmt(thr, 2)} °/min` }];
    dwellChart.options.scales.y.suggestedMax = lim * 1.15;
    dwellChart.$overlay.hlines = [
      { y: lim, colour: C.crit, label: `dwell limit ${fmt(lim, 0)} min` },
      { y: 0.75 * lim, colour: C.warn, label: `75 % (${fmt(0.75 * lim, 0)} min)` },
    ];
    rateChart.update('none');
    dwellChart.update('none');
    $('charts-ready').dataset.points = String(rateData.length);
  }

  // ---------- rendering ----------
  function renderHeader(S) {
    const sim = S.sim || {};
    const t = sim.t_s;
    const st = $('sim-time');
    st.dataset.tS = String(t ?? '');
    setText('sim-time', `t = ${fmt(t, 1)} s (${hms(t)})`);
    st.title = `tick ${sim.tick ?? '—'}`;
    let mode = sim.mode || '—';
    if (sim.mode === 'lockstep') mode = isNum(sim.ticks_per_s) ? `lockstep, ${Math.round(sim.ticks_per_s)} ticks/s` : 'lockstep';
    else if (sim.mode === 'paced') mode = `paced ×${sim.time_scale ?? '—'}`;
    setText('sim-mode', mode);
    setText('sim-beta', `β ${fmt(sim.beta_deg, 1)}°  ${fmt(sim.orbit_angle_from_noon_deg, 0)}° from noon`);
    if (sim.sunlit == null) setText('sim-sun', '—', 'badge lost');
    else setText('sim-sun', sim.sunlit ? 'SUNLIT' : 'ECLIPSE', 'badge ' + (sim.sunlit ? 'sun' : 'eclipse'));
    let next = sim.has_eclipse === false ? 'no eclipse this orbit' : '';
    if (sim.has_eclipse && isNum(t)) {
      if (sim.sunlit && sim.eclipse_entry_t_s > t) next = `eclipse in ${mss(sim.eclipse_entry_t_s - t)}`;
      else if (!sim.sunlit && sim.eclipse_exit_t_s > t) next = `sunrise in ${mss(sim.eclipse_exit_t_s - t)}`;
    }
    setText('sim-eclipse', next);

    const open = (S.alarms || []).filter((a) => a.state !== 'ACKNOWLEDGED');
    const sum = $('alarm-summary');
    sum.replaceChildren(...['CRITICAL', 'WARNING'].map((sev) => {
      const n = open.filter((a) => a.severity === sev).length;
      return n ? badge(`${n} ${sev}`, (sev === 'CRITICAL' ? 'crit' : 'warn') + ' fill') : null;
    }).filter(Boolean));
    const c = S.console;
    const bc = $('banner-console');
    bc.hidden = !c || c.commanding !== false;
    if (!bc.hidden) bc.textContent = `view only: ${c.why_not || 'commanding disabled on the server'}`;
  }

  const chips = new Map();
  function renderServices(list) {
    const strip = $('services');
    const seen = new Set();
    for (const s of list || []) {
      let chip = chips.get(s.service);
      if (!chip) {
        chip = el('div', { class: 'chip' }, el('span', { class: 'name' }, s.service), el('span', { class: 'st' }),
          el('span', { class: 'age muted' }), el('span', { class: 'err' }));
        chips.set(s.service, chip);
        strip.append(chip);
      }
      seen.add(s.service);
      const lost = s.alive === false;
      const level = lost ? 'lost' : s.state === 'RUNNING' ? 'ok' : s.state === 'DEGRADED' ? 'warn' : 'info';
      chip.className = 'chip ' + level;
      chip.dataset.state = lost ? 'LOST' : s.state;
      const [, st, age, err] = chip.children;
      st.textContent = lost ? 'LOST' : s.state;
      age.textContent = isNum(s.age_s) ? `${s.age_s.toFixed(1)}s` : '';
      const bad = [s.errors ? `${s.errors} err` : '', s.samples_refused ? `${s.samples_refused} refused` : ''];
      err.textContent = bad.filter(Boolean).join(' ');
      chip.title = `${s.service} (pid ${s.pid ?? '—'}): ${lost ? 'LOST, no liveliness; last state ' : ''}${s.state}\n` +
        `${s.detail || ''}\nerrors ${s.errors ?? 0}, samples refused ${s.samples_refused ?? 0}, ` +
        `last health sample ${fmt(s.age_s, 1)} s ago`;
    }
    for (const [name, chip] of chips) if (!seen.has(name)) { chip.remove(); chips.delete(name); }
  }

  const PHASE_LEVEL = { PLANNED: 'info', EXECUTING: 'info', COMPLETED: 'ok', ABORTED: 'warn', FAILED: 'crit' };
  function renderManeuver(m, att) {
    $('maneuver-none').hidden = !!m;
    $('maneuver-body').classList.toggle('muted', !m);
    m = m || {};
    setText('maneuver-id', m.id || 'none');
    setText('maneuver-algorithm-v', m.algorithm || '—');
    setText('maneuver-path', m.from || m.to ? `${m.from || '?'} → ${m.to || '?'}` : '—');
    setText('maneuver-phase', m.phase || '—', 'phase ' + (PHASE_LEVEL[m.phase] || ''));
    const pct = isNum(m.percent) ? Math.max(0, Math.min(100, m.percent)) : 0;
    const pe = $('maneuver-percent');
    pe.dataset.percent = String(isNum(m.percent) ? m.percent : 0);
    setText('maneuver-percent', isNum(m.percent) ? `${m.percent.toFixed(1)} %` : '—');
    const bar = $('maneuver-bar');
    bar.style.width = pct + '%';
    bar.className = m.phase === 'EXECUTING' ? '' : PHASE_LEVEL[m.phase] === 'info' ? 'lost' : PHASE_LEVEL[m.phase] || '';
    setText('maneuver-times', m.phase ? `${mss(m.elapsed_s)} / ${mss(m.remaining_s)}  (${mss(m.duration_s)})` : '—');
    $('maneuver-times').title = isNum(m.start_t_s) ? `start t = ${m.start_t_s.toFixed(1)} s (${hms(m.start_t_s)})` : '';
    const over = isNum(m.propellant_used_kg) && isNum(m.propellant_predicted_kg) &&
      m.propellant_used_kg > 1.1 * m.propellant_predicted_kg;
    setText('maneuver-prop', m.phase ? `${fmt(m.propellant_used_kg, 2)} / ${fmt(m.propellant_predicted_kg, 2)} kg` : '—',
      'num' + (over ? ' warn' : ''));
    const ssvPredicted = m.predicted_rate_ssv || m.predicted_dwell_ssv;
    const flags = ssvPredicted ? ` [predicted SSV: ${[m.predicted_rate_ssv && 'rate', m.predicted_dwell_ssv && 'dwell']
      .filter(Boolean).join(', ')}]` : '';
    setText('maneuver-screening', m.screening ? m.screening + flags : '—', ssvPredicted ? 'warn' : '');

    att = att || {};
    const y = att.ypr_deg || [], r = att.ref_ypr_deg || [];
    ['y', 'p', 'r'].forEach((k, i) => { setText('att-' + k, fmt(y[i], 2)); setText('ref-' + k, fmt(r[i], 2)); });
    setText('att-err', isNum(att.error_deg) ? `${att.error_deg.toFixed(2)}°` : '—');
    setText('att-mode', att.mode ? `${att.mode}${att.command_id ? ' · ' + att.command_id : ''}` : 'attitude',
      att.mode === 'SAFE_HOLD' ? 'crit' : '');
    setText('att-prop', isNum(att.propellant_kg) ? `${att.propellant_kg.toFixed(2)} kg total` : '—');
  }

  // Current SSV values as big numbers, coloured by the alarm rule (docs/design.md §6.1): CRITICAL = a sunlit
  // window average below the threshold (or dwell at the limit), WARNING = the +10-min projection below the
  // threshold (or dwell at 75 % of the limit).
  function renderSsv(ssv) {
    const s = ssv || {};
    const thr = s.rate_threshold_deg_per_min ?? 1.67, lim = s.dwell_limit_min ?? 20;
    const avg = s.window_defined ? s.window_avg_deg_per_min : null;
    const proj = s.projection_defined ? s.projected_avg_deg_per_min : null;
    const rateLevel = s.rate_ssv || (isNum(avg) && avg < thr) ? 'crit' : isNum(proj) && proj < thr ? 'warn' : 'ok';
    const dwellLevel = s.dwell_ssv || s.max_cone_dwell_min >= lim ? 'crit' : s.max_cone_dwell_min >= 0.75 * lim ? 'warn' : 'ok';
    const box = (id, text, level) => {
      setText(id, text);
      const b = $(id).parentElement;
      const cls = b.className.replace(/ (ok|warn|crit)$/, '') + (ssv && level ? ' ' + level : '');
      if (b.className !== cls) b.className = cls;
    };
    box('v-rate', fmt(s.sun_rate_deg_per_min, 2), s.sunlit === false ? 'ok' : rateLevel);
    box('v-avg', fmt(avg, 2), isNum(avg) ? rateLevel : '');     // no complete window yet: no colour
    box('v-proj', fmt(proj, 2), isNum(proj) ? rateLevel : '');
    const minAvg = isNum(s.min_window_avg_deg_per_min) && s.min_window_avg_deg_per_min >= 0 ? s.min_window_avg_deg_per_min : null;
    box('v-minavg', fmt(minAvg, 2), minAvg === null ? '' : minAvg < thr ? 'crit' : 'ok');  // no complete window yet: no colour
    box('v-dwell', fmt(s.max_cone_dwell_min, 1), dwellLevel);
    const p = plan || {};
    box('v-pred', plan ? `${fmt(p.min_avg_deg_per_min, 2)} °/min / ${fmt(p.max_dwell_min, 1)} min` : '—',
      !plan ? '' : p.min_avg_deg_per_min < thr || p.max_dwell_min >= lim ? 'warn' : 'ok');
    $('v-pred').title = plan ? `plan ${p.plan_id}` : '';
    const f = [];
    if (ssv) f.push(s.rate_ssv ? 'RATE SSV' : 'rate ok', s.dwell_ssv ? 'DWELL SSV' : 'dwell ok',
      `window ${fmt(s.window_min, 0)} min`, `sample t = ${fmt(s.t_s, 1)} s`);
    setText('ssv-flags', f.join(' · '), 'muted' + (s.rate_ssv || s.dwell_ssv ? ' crit' : ''));
  }

  // Keyed table update: rows stay the same elements and only changed cells are replaced, so a button the
  // operator (or a test) is about to click is not swapped out under the mouse by a value update.
  function patchRow(tr, n) {
    for (const a of [...tr.attributes]) if (!n.hasAttribute(a.name)) tr.removeAttribute(a.name);
    for (const a of [...n.attributes]) if (tr.getAttribute(a.name) !== a.value) tr.setAttribute(a.name, a.value);
    [...n.cells].forEach((c, i) => {
      const o = tr.cells[i];
      if (!o) return tr.append(c);
      if (o.querySelector('details[open]')) c.querySelector('details')?.setAttribute('open', '');
      if (o.outerHTML !== c.outerHTML) o.replaceWith(c);
    });
  }

  function syncTable(tbody, items, keyOf, render, emptyText, cols) {
    const old = new Map();
    for (const r of [...tbody.rows]) if (r.dataset.key) old.set(r.dataset.key, r); else r.remove();
    let cursor = tbody.firstElementChild;
    for (const item of items) {
      const key = keyOf(item), sig = JSON.stringify(item);
      let tr = old.get(key);
      old.delete(key);
      if (!tr || tr.$sig !== sig) {
        const n = render(item);
        n.dataset.key = key;
        if (tr) patchRow(tr, n); else tr = n;
        tr.$sig = sig;
      }
      if (tr === cursor) cursor = cursor.nextElementSibling;
      else tbody.insertBefore(tr, cursor);
    }
    for (const r of old.values()) r.remove();
    if (!items.length) tbody.append(el('tr', { class: 'empty' }, el('td', { colspan: cols }, emptyText)));
  }

  const simTd = (t) => el('td', { title: isNum(t) ? `t = ${t.toFixed(1)} s` : null }, isNum(t) ? hms(t) : '—');
  const needsAck = (a) => a.state !== 'ACKNOWLEDGED' && a.acknowledged_t_s == null;

  function alarmRow(a) {
    const sev = a.severity === 'CRITICAL' ? 'crit' : 'warn';
    const open = needsAck(a);
    const dwell = a.kind === 'DWELL';
    const stateCls = a.state === 'RAISED' ? sev : a.state === 'CLEARED' ? 'info' : 'lost';
    return el('tr', {
      class: `sev-${a.severity} state-${a.state}${open ? ' active' : ''}`, 'data-alarm-id': a.alarm_id,
      'data-severity': a.severity, 'data-state': a.state, 'data-predicted': String(!!a.predicted),
    },
    el('td', {}, badge(a.severity, sev + (open ? ' fill' : ''))),
    el('td', {}, badge(a.state, stateCls)),
    el('td', {}, a.kind),
    el('td', { class: a.predicted ? 'info' : '' }, a.predicted ? 'PREDICTED' : 'actual'),
    el('td', {}, `${fmt(a.value, dwell ? 1 : 2)} / ${fmt(a.threshold, dwell ? 1 : 2)} ${dwell ? 'min' : '°/min'}`),
    simTd(a.raised_t_s), simTd(a.cleared_t_s), simTd(a.acknowledged_t_s),
    el('td', {}, a.clear_reason && a.clear_reason !== 'NONE' ? a.clear_reason : '—'),
    el('td', {}, a.maneuver_id || '—'),
    el('td', { class: 'msg' }, a.message || ''),
    el('td', {}, open ? el('button', { type: 'button', class: 'ack-button', 'data-alarm-id': a.alarm_id }, 'Acknowledge') : null));
  }

  const ACK_LEVEL = {
    RECEIVED: 'lost', ACCEPTED: 'info', PLANNING: 'info', PLAN_READY: 'info', EXECUTING: 'info',
    COMPLETED: 'ok', ABORTED: 'warn', REJECTED: 'crit', FAILED: 'crit',
  };
  function commandRow(c) {
    const acks = c.acks || [];
    const seq = acks.map((a) => `${a.state}(${shortService(a.service)}${a.reason && ACK_LEVEL[a.state] === 'crit' ? ': ' + a.reason : ''})`);
    const details = el('details', { class: 'ack-seq' }, el('summary', {}, seq.join(' → ') || 'no acknowledgement yet'),
      el('table', {}, acks.map((a) => el('tr', {}, el('td', {}, isNum(a.t_s) ? `t=${a.t_s.toFixed(1)}` : '—'),
        el('td', {}, a.service), el('td', { class: ACK_LEVEL[a.state] || '' }, a.state), el('td', {}, a.reason || '')))));
    return el('tr', { 'data-command-id': c.command_id, 'data-state': c.state || '' },
      el('td', {}, c.command_id), el('td', {}, c.kind), el('td', {}, c.sender || '—'),
      el('td', {}, (c.sent_wall || '—').replace('T', ' ')), simTd(c.sent_t_s),
      el('td', { class: 'msg' }, c.summary || ''),
      el('td', {}, c.state ? badge(c.state, ACK_LEVEL[c.state] || 'lost') : '—'),
      el('td', { class: 'seq' }, details));
  }

  function render(S) {
    renderHeader(S);
    renderServices(S.services);
    renderManeuver(S.maneuver, S.attitude);
    renderSsv(S.ssv);
    refreshCharts(S);
    const alarms = [...(S.alarms || [])].reverse();      // newest first
    syncTable($('alarms').tBodies[0], alarms, (a) => a.alarm_id, alarmRow, 'no alarms', 12);
    const open = alarms.filter(needsAck).length;
    setText('alarm-count', alarms.length ? `${alarms.length} listed, ${open} to acknowledge` : '');
    $('ack-all').hidden = open === 0;   // nothing to acknowledge: no button
    syncTable($('commands').tBodies[0], [...(S.commands || [])].reverse(), (c) => c.command_id, commandRow,
      'no commands', 8);
  }

  // ---------- live stream ----------
  let lastSim = null;                  // the latest message, to redraw on "whole run" toggles
  function onMessage(ev, snapshot) {
    let S;
    try { S = JSON.parse(ev.data); } catch (err) { console.warn('gnc-console: bad event data', err); return; }
    window.gncConsole.lastMessageWallMs = Date.now();
    window.gncConsole.messages += 1;
    setConnection('live');
    if (snapshot || S.series_reset) clearSeries();
    if (Array.isArray(S.series)) appendSeries(S.series);
    if (snapshot || 'predicted' in S) setPredicted(S.predicted ?? null);
    lastSim = S;
    render(S);
  }

  function setConnection(state) {
    setText('connection', state, 'badge ' + (state === 'live' ? 'ok' : state === 'reconnecting' ? 'warn' : 'lost'));
  }

  function connect() {
    const es = new EventSource('/api/events');
    es.onopen = () => setConnection('live');
    es.onerror = () => {
      // EventSource retries by itself unless the server answered with an error status (CLOSED): retry then too.
      setConnection('reconnecting');
      if (es.readyState === EventSource.CLOSED) setTimeout(connect, 2000);
    };
    es.addEventListener('snapshot', (e) => onMessage(e, true));
    es.addEventListener('update', (e) => onMessage(e, false));
  }

  // A stream that is open but silent is worth saying (the server sends ~4 updates/s).
  setInterval(() => {
    const age = (Date.now() - window.gncConsole.lastMessageWallMs) / 1000;
    setText('stale', window.gncConsole.messages && age > 3 ? `no data for ${Math.floor(age)} s` : '');
  }, 1000);

  $('whole-run').addEventListener('change', () => { if (lastSim) refreshCharts(lastSim); });

  // ---------- commands ----------
  async function sendCommand(body) {
    const st = $('command-status');
    const stamp = new Date().toISOString().slice(11, 19) + 'Z';
    st.className = 'status pending';
    st.textContent = `[${stamp}] sending ${body.kind}…`;
    const headers = { 'Content-Type': 'application/json' };
    if (token) headers.Authorization = 'Bearer ' + token;
    let res, reply = {};
    try {
      res = await fetch('/api/command', { method: 'POST', headers, body: JSON.stringify(body), cache: 'no-store' });
      const text = await res.text();
      try { reply = JSON.parse(text); } catch { reply = { error: text.trim() }; }
    } catch (err) {
      st.className = 'status refused';
      st.textContent = `[${stamp}] ${body.kind}: no reply from the console server (${err.message})`;
      return;
    }
    const ok = res.status >= 200 && res.status < 300;
    st.className = 'status ' + (ok ? 'ok' : 'refused');
    st.textContent = ok
      ? `[${stamp}] ${res.status} ${body.kind} accepted: command ${reply.command_id ?? '?'}`
      : `[${stamp}] ${res.status} ${body.kind} refused: ${reply.error || res.statusText || 'no reason given'}`;
  }

  const onSubmit = (id, build) => $(id).addEventListener('submit', (e) => { e.preventDefault(); sendCommand(build()); });
  onSubmit('hold-form', () => {
    const att = $('hold-attitude').value.trim();
    return att ? { kind: 'hold', attitude: att } : { kind: 'hold' };   // no attitude = hold the current one
  });
  onSubmit('abort-form', () => ({ kind: 'abort' }));
  onSubmit('maneuver-form', () => {
    let start = $('maneuver-start').value.trim() || 'now';
    if (/^[0-9.]+$/.test(start)) start = 't=' + start;                 // a bare number means a sim time
    const body = { kind: 'maneuver', to: $('maneuver-to').value.trim(), algorithm: $('maneuver-algorithm').value,
      start, accept_ssv: $('maneuver-accept-ssv').checked };
    const dur = $('maneuver-duration').value.trim();
    if (dur !== '') body.duration_min = Number(dur);                   // empty: let the server decide / refuse
    return body;
  });
  $('alarms').addEventListener('click', (e) => {                       // one delegated handler: rows are rebuilt
    const b = e.target.closest('button.ack-button');
    if (b) sendCommand({ kind: 'ack_alarm', alarm_id: b.dataset.alarmId });
  });
  $('ack-all').addEventListener('click', () => sendCommand({ kind: 'ack_alarm', all: true }));

  connect();
})();

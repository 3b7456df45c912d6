// One renderer per task type. Each draws the task into `root` and calls done(payload) when the
// participant continues. `draft` restores an arrangement after a reload; save(draft) keeps it.
"use strict";

function el(tag, attrs, ...children) {
  const n = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") n.className = v;
    else if (k === "text") n.textContent = v;  // never innerHTML: texts are escaped by design
    else n.setAttribute(k, v);
  }
  for (const c of children) if (c) n.appendChild(c);
  return n;
}

// Letters that name items without revealing what they are.
function itemName(prefix, i) { return `${prefix} ${String.fromCharCode(65 + i)}`; }

function continueButton(lang, hint) {
  const hintEl = el("p", { class: "hint", id: "continue-hint", text: hint });
  const button = el("button", { class: "primary", id: "continue", disabled: "", "aria-describedby": "continue-hint", text: t(lang, "continue") });
  return { button, hintEl, set(enabled) { button.disabled = !enabled; hintEl.hidden = enabled; } };
}

// Chapter 10: pairs from a pool into columns, at most k per column (ties).
function renderColumnRanking(root, task, ctx) {
  const lang = ctx.lang, k = task.max_per_column, n = task.items.length;
  const closeup = el("figure", { class: "closeup", "aria-live": "polite" },
    el("figcaption", { text: t(lang, "closeup") }), el("div", { class: "closeup-images" }));
  const pool = { el: el("section", { class: "pool", "aria-label": t(lang, "pool") }, el("h3", { text: t(lang, "pool") }), el("div", { class: "drop" })), capacity: n, name: t(lang, "pool") };
  const columns = [];
  const grid = el("div", { class: "columns" });
  for (let i = 0; i < n; i++) {
    const name = `${t(lang, "column")} ${i + 1}`;
    const label = i === 0 ? `${i + 1} (${t(lang, "least")})` : i === n - 1 ? `${i + 1} (${t(lang, "most")})` : `${i + 1}`;
    const c = { el: el("section", { class: "column", "aria-label": `${name}, max ${k}`, "data-index": String(i) }, el("h4", { text: label }), el("div", { class: "drop" })), capacity: k, name };
    columns.push(c); grid.appendChild(c.el);
  }
  const cont = continueButton(lang, t(lang, "needspool"));
  const board = new Board([pool, ...columns], { onChange: changed, announce: ctx.announce, fullMessage: t(lang, "full") });
  board.selectedMessage = t(lang, "selected");
  const byId = new Map();
  task.items.forEach((item, i) => {
    const img = el("img", { src: item.files.pair, alt: "", draggable: "false" });
    const node = el("div", { class: "pair", "data-id": item.id, "aria-label": itemName(t(lang, "pair"), i) }, img, el("span", { class: "tag", text: String.fromCharCode(65 + i) }));
    const show = () => showCloseup(closeup, item);
    node.addEventListener("pointerenter", show);
    node.addEventListener("focus", show);
    node.addEventListener("pointerdown", show);
    byId.set(item.id, node);
    pool.el.querySelector(".drop").appendChild(node);
    board.attach(node);
  });
  if (ctx.draft && ctx.draft.columns) {  // resume the arrangement
    ctx.draft.columns.forEach((ids, i) => ids.forEach((id) => { if (byId.has(id) && columns[i]) columns[i].el.querySelector(".drop").appendChild(byId.get(id)); }));
  }
  function ranking() { return columns.map((c) => board.items(c).map((n) => n.dataset.id)).filter((g) => g.length); }
  function changed() {
    ctx.save({ columns: columns.map((c) => board.items(c).map((n) => n.dataset.id)) });
    cont.set(board.items(pool).length === 0);
  }
  cont.button.addEventListener("click", () => ctx.done({ ranking: ranking() }));
  root.append(el("p", { class: "prompt", text: task.prompt }),
    el("div", { class: "column-task" }, el("div", { class: "board" }, pool.el, grid), closeup),
    cont.hintEl, cont.button);
  cont.set(board.items(pool).length === 0);
}

// The close-up shows original and transformed at native resolution: one image pixel per device
// pixel, so nothing is resampled.
function showCloseup(figure, item) {
  const box = figure.querySelector(".closeup-images");
  box.replaceChildren();
  for (const role of ["original", "distorted"]) {
    if (!item.files[role]) continue;
    const img = el("img", { src: item.files[role], alt: role, class: "native" });
    img.addEventListener("load", () => {
      const dpr = window.devicePixelRatio || 1;
      img.style.width = img.naturalWidth / dpr + "px";
      img.style.height = img.naturalHeight / dpr + "px";
    });
    box.appendChild(img);
  }
}

function mediaFor(item) {
  if (item.kind !== "video") return el("img", { src: item.files.image || item.files.poster || item.files.pair, alt: "", draggable: "false" });
  const v = el("video", { muted: "", loop: "", playsinline: "", preload: "auto", poster: item.files.poster || "" });
  v.muted = true;
  if (item.files.webm) v.appendChild(el("source", { src: item.files.webm, type: "video/webm" }));
  if (item.files.mp4) v.appendChild(el("source", { src: item.files.mp4, type: 'video/mp4; codecs="avc1.42E01E"' }));
  return v;
}

// Waits until every video can play through; rejects on an error or after a long time.
function loadVideos(videos, onProgress) {
  let ready = 0;
  return Promise.all(videos.map((v) => new Promise((resolve, reject) => {
    const ok = () => { cleanup(); onProgress(++ready); resolve(); };
    const fail = () => { cleanup(); reject(new Error("video")); };
    const timer = setTimeout(fail, 60000);
    const sources = [...v.querySelectorAll("source")];
    const last = sources[sources.length - 1];
    function cleanup() { clearTimeout(timer); v.removeEventListener("canplaythrough", ok); v.removeEventListener("error", fail); if (last) last.removeEventListener("error", fail); }
    if (v.readyState >= 4) return ok();
    v.addEventListener("canplaythrough", ok);
    v.addEventListener("error", fail);
    if (last) last.addEventListener("error", fail);  // every source failed
    v.load();
  })));
}

// Plays the videos together and keeps them within half a frame of the first one.
function playInSync(videos, fps) {
  for (const v of videos) { v.currentTime = 0; v.play().catch(() => {}); }
  const tolerance = 0.5 / (fps || 25);
  const timer = setInterval(() => {
    if (!videos.length || !document.body.contains(videos[0])) return clearInterval(timer);
    const lead = videos[0].currentTime;
    for (const v of videos) {
      if (v.paused) v.play().catch(() => {});
      if (v !== videos[0] && Math.abs(v.currentTime - lead) > tolerance) v.currentTime = lead;
    }
  }, 500);
}

// Chapter 11: two rows of six slots; the bottom row, left to right, is the ranking.
async function renderRowRanking(root, task, ctx) {
  const lang = ctx.lang, n = task.items.length;
  const rows = { top: [], bottom: [] };
  const rowEls = {};
  for (const row of ["top", "bottom"]) {
    rowEls[row] = el("div", { class: `row row-${row}`, "aria-label": t(lang, row) });
    for (let i = 0; i < n; i++) {
      const name = `${t(lang, row)}, ${t(lang, "slot")} ${i + 1}`;
      const c = { el: el("div", { class: "slot", "aria-label": name, "data-row": row, "data-index": String(i) }, el("div", { class: "drop" })), capacity: 1, name };
      rows[row].push(c); rowEls[row].appendChild(c.el);
    }
  }
  const cont = continueButton(lang, t(lang, "needsrow"));
  const board = new Board([...rows.top, ...rows.bottom], { onChange: changed, announce: ctx.announce, fullMessage: t(lang, "full") });
  board.selectedMessage = t(lang, "selected");
  const byId = new Map(), videos = [];
  task.items.forEach((item, i) => {
    const media = mediaFor(item);
    if (media.tagName === "VIDEO") videos.push(media);
    const node = el("div", { class: "stimulus", "data-id": item.id, "aria-label": itemName(t(lang, "stimulus"), i) }, media, el("span", { class: "tag", text: String.fromCharCode(65 + i) }));
    byId.set(item.id, node);
    rows.top[i].el.querySelector(".drop").appendChild(node);
    board.attach(node);
  });
  if (ctx.draft && ctx.draft.slots) {
    for (const [row, ids] of Object.entries(ctx.draft.slots)) ids.forEach((id, i) => { if (id && byId.has(id) && rows[row] && rows[row][i]) rows[row][i].el.querySelector(".drop").appendChild(byId.get(id)); });
  }
  const bottomIds = () => rows.bottom.map((c) => { const it = board.items(c)[0]; return it ? it.dataset.id : null; });
  function changed() {
    const slots = {};
    for (const row of ["top", "bottom"]) slots[row] = rows[row].map((c) => { const it = board.items(c)[0]; return it ? it.dataset.id : null; });
    ctx.save({ slots });
    cont.set(bottomIds().every((id) => id));
    for (const v of videos) if (v.paused) v.play().catch(() => {});  // moving a video pauses it
  }
  cont.button.addEventListener("click", () => ctx.done({ ranking: bottomIds().map((id) => [id]) }));
  const stage = el("div", { class: "rows" }, rowEls.top, rowEls.bottom);
  root.append(el("p", { class: "prompt criterion", text: task.prompt }), stage, cont.hintEl, cont.button);
  cont.set(bottomIds().every((id) => id));
  if (videos.length) {
    const status = el("div", { class: "loading", role: "status", text: `${t(lang, "loading")} (0/${videos.length})` });
    stage.classList.add("is-loading");
    root.insertBefore(status, stage);
    cont.button.disabled = true;
    try {
      await loadVideos(videos, (k) => { status.textContent = `${t(lang, "loading")} (${k}/${videos.length})`; });
      status.remove();
      stage.classList.remove("is-loading");
      ctx.started();  // the task's time starts when it can be seen
      playInSync(videos, task.items[0].fps);
      cont.set(bottomIds().every((id) => id));
    } catch (_) {
      status.className = "error";
      status.textContent = t(lang, "loadfail");
      const retry = el("button", { text: t(lang, "retry") });
      retry.addEventListener("click", () => location.reload());
      status.appendChild(retry);
    }
  }
}

function renderCriteriaForm(root, task, ctx) {
  const lang = ctx.lang;
  const form = el("form", { class: "criteria" });
  task.items.forEach((item, i) => {
    const fs = el("fieldset", { "data-id": item.id }, el("legend", { text: itemName(t(lang, "pair"), i) }),
      el("img", { src: item.files.pair, alt: "", class: "criteria-pair" }));
    for (const c of task.criteria) {
      const id = `c-${i}-${c}`;
      fs.appendChild(el("label", { for: id }, el("input", { type: "checkbox", id, name: c }), document.createTextNode(" " + t(lang, c))));
    }
    const tid = `c-${i}-text`;
    fs.appendChild(el("label", { for: tid, text: t(lang, "other") }));
    fs.appendChild(el("input", { type: "text", id: tid, name: "text", maxlength: "2000" }));
    form.appendChild(fs);
  });
  const button = el("button", { class: "primary", id: "continue", type: "submit", text: t(lang, "continue") });
  form.appendChild(button);
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const criteria = {};
    for (const fs of form.querySelectorAll("fieldset")) {
      const entry = {};
      for (const c of task.criteria) entry[c] = fs.querySelector(`input[name="${c}"]`).checked;
      entry.text = fs.querySelector('input[name="text"]').value;
      criteria[fs.dataset.id] = entry;
    }
    ctx.done({ criteria });
  });
  root.append(el("p", { class: "prompt", text: task.prompt || t(lang, "criteria_hint") }), form);
}

function renderQuestionnaire(root, task, ctx) {
  const lang = ctx.lang;
  const form = el("form", { class: "questionnaire" });
  task.questions.forEach((q, i) => {
    const fs = el("fieldset", { "data-id": q.id }, el("legend", { text: q.label }));
    if (q.kind === "choice") {
      q.options.forEach((o, j) => {
        const id = `q-${i}-${j}`;
        fs.appendChild(el("label", { for: id }, el("input", { type: "radio", id, name: q.id, value: o, ...(q.required ? { required: "" } : {}) }), document.createTextNode(" " + o)));
      });
    } else {
      fs.appendChild(el("textarea", { name: q.id, rows: "3", maxlength: "4000", "aria-label": q.label, ...(q.required ? { required: "" } : {}) }));
    }
    form.appendChild(fs);
  });
  form.appendChild(el("button", { class: "primary", id: "continue", type: "submit", text: t(lang, "submit") }));
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const answers = {};
    for (const q of task.questions) {
      const field = q.kind === "choice" ? form.querySelector(`input[name="${q.id}"]:checked`) : form.querySelector(`textarea[name="${q.id}"]`);
      if (field && field.value) answers[q.id] = field.value;
    }
    ctx.done({ answers });
  });
  root.append(el("p", { class: "prompt", text: task.prompt }), form);
}

const RENDERERS = { column_ranking: renderColumnRanking, row_ranking: renderRowRanking, criteria_form: renderCriteriaForm, questionnaire: renderQuestionnaire };

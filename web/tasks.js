// One renderer per task type (the table TASK_KINDS at the end). Each draws the task into `root` from files already in memory
// (ctx.urls: stimulus URL → object URL, see preload.js) and calls ctx.done(payload) when the
// participant continues. ctx.draft restores an arrangement after a reload; ctx.save(draft)
// keeps it. Judged media carry the class "judged" and are drawn at the study's display scale.
"use strict";

// The Continue button and its hint, in a bar that stays at the bottom of the window.
function actionsBar(lang, hint) {
  const hintEl = el("p", { class: "hint", id: "continue-hint", text: hint });
  const button = el("button", { type: "button", class: "primary", id: "continue", disabled: "", "aria-describedby": "continue-hint", text: t(lang, "continue") });
  const bar = el("div", { class: "actions" }, hintEl, button);
  return { bar, button, hintEl, set(enabled) { button.disabled = !enabled; hintEl.hidden = enabled; } };
}

// The two ends of a ranking axis, in the study's words: one line with both ends above a
// horizontal axis; for a vertical axis, the first end above it and the last below it.
function endLabel(which, text, number, arrow) {
  return el("span", { class: `end end-${which}` }, ...(which === "first" ? [el("b", { text: number }), ` ${arrow} ${text}`] : [`${text} ${arrow} `, el("b", { text: number })]));
}
function axisEnds(task, n) {
  const ends = task.ends || { first: "", last: "" };
  return el("div", { class: "axis" }, endLabel("first", ends.first, "1", "←"), el("span", { class: "axis-line", "aria-hidden": "true" }), endLabel("last", ends.last, String(n), "→"));
}
function verticalEnds(task, n) {
  const ends = task.ends || { first: "", last: "" };
  return [el("div", { class: "axis vertical" }, endLabel("first", ends.first, "1", "·")), el("div", { class: "axis vertical" }, endLabel("last", ends.last, String(n), "·"))];
}

function practiceNote(task, lang) { return task.practice ? el("p", { class: "practice", text: t(lang, "practice") }) : null; }

function examplesBlock(task, ctx, open) {
  if (!task.examples || !task.examples.length) return null;
  const figs = task.examples.map((ex) => {
    const img = el("img", { src: ctx.urls.get(ex.image) || ex.image, alt: ex.caption, class: "native judged" });
    if (ex.width && ex.height) display.size(img, ex.width, ex.height);
    else img.addEventListener("load", () => display.size(img, img.naturalWidth, img.naturalHeight));
    return el("figure", { class: "example" }, img, el("figcaption", { text: ex.caption }));
  });
  const d = el("details", { class: "examples" }, el("summary", { text: t(ctx.lang, "examples") }), el("div", { class: "example-list" }, ...figs));
  if (open) d.open = true;
  return d;
}

// A notice above the task when the window forces a fallback layout, with full screen offered.
function layoutNotice(ctx) {
  const text = el("span");
  const box = el("div", { class: "notice", role: "status", hidden: "" }, text, display.fullscreenButton(ctx.lang, ctx.log));
  return { box, show(message) { text.textContent = message + " "; box.hidden = !message; } };
}

async function decoded(img) { try { await img.decode(); } catch (_) { /* shown as is */ } }

function mediaFor(item, ctx) {
  if (item.kind !== "video") {
    const img = el("img", { src: ctx.urls.get(item.files.image) || "", alt: "", draggable: "false", class: "judged" });
    return img;
  }
  const v = el("video", { muted: "", loop: "", playsinline: "", preload: "auto", disablepictureinpicture: "", class: "judged" });
  v.muted = true;
  v.src = ctx.urls.get(item.files[videoRole(item)]) || "";  // the file preload.js fetched
  return v;
}

// Resolves once every video can play (its bytes are already in memory: no time limit needed).
function videosReady(videos) {
  return Promise.all(videos.map((v) => new Promise((resolve, reject) => {
    if (v.readyState >= 3) return resolve();
    v.addEventListener("canplay", () => resolve(), { once: true });
    v.addEventListener("error", () => reject(new Error("video")), { once: true });
    v.load();
  })));
}

// Chapter 11: two rows of as many slots as items; the bottom row, left to right, is the ranking.
async function renderRowRanking(root, task, ctx) {
  const lang = ctx.lang, n = task.items.length;
  const rows = { top: [], bottom: [] }, rowEls = {};
  for (const row of ["top", "bottom"]) {
    rowEls[row] = el("div", { class: `row row-${row}`, role: "group", "aria-label": t(lang, row) });
    for (let i = 0; i < n; i++) {
      const name = row === "bottom" ? `${t(lang, "bottom")}, ${t(lang, "position")} ${i + 1} ${t(lang, "of")} ${n}` : `${t(lang, "top")}, ${t(lang, "slot")} ${i + 1}`;
      const slot = el("div", { class: "slot", "data-row": row, "data-index": String(i) }, el("div", { class: "drop" }));
      if (row === "bottom") slot.prepend(el("span", { class: "slot-number", "aria-hidden": "true", text: String(i + 1) }));
      const c = { el: slot, capacity: 1, name, id: `${row}:${i + 1}` };
      rows[row].push(c); rowEls[row].appendChild(slot);
    }
  }
  const step = (c, key) => {
    const row = rows.top.includes(c) ? "top" : "bottom", i = rows[row].indexOf(c);
    if (key === "ArrowLeft") return rows[row][i - 1] || null;
    if (key === "ArrowRight") return rows[row][i + 1] || null;
    if (key === "ArrowUp") return row === "bottom" ? rows.top[i] : null;
    if (key === "ArrowDown") return row === "top" ? rows.bottom[i] : null;
    return null;
  };
  const cont = actionsBar(lang, t(lang, "needsrow"));
  const board = new Board([...rows.top, ...rows.bottom], { onChange: changed, announce: ctx.announce, fullMessage: t(lang, "full"), placeLabel: t(lang, "place_here"), step, log: ctx.log });
  board.selectedMessage = t(lang, "selected");
  const byId = new Map(), videos = [], media = [];
  task.items.forEach((item, i) => {
    const m = mediaFor(item, ctx);
    media.push({ m, item });
    if (m.tagName === "VIDEO") videos.push(m);
    const node = el("div", { class: "stimulus", "data-id": item.id, "aria-label": itemName(t(lang, "stimulus"), i) }, m, el("span", { class: "tag", "aria-hidden": "true", text: letter(i) }));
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
  }
  const notice = layoutNotice(ctx);
  const stage = el("div", { class: "scroller rows" }, el("div", { class: "rows-inner" }, el("p", { class: "row-caption", text: t(lang, "top") }), rowEls.top, el("p", { class: "row-caption", text: t(lang, "bottom") }), axisEnds(task, n), rowEls.bottom));
  root.append(...[el("p", { class: "prompt criterion", text: task.prompt }), practiceNote(task, lang), examplesBlock(task, ctx), notice.box, stage, cont.bar].filter(Boolean));
  root.classList.add("preparing");  // hidden until every stimulus can be shown
  cont.set(false);

  // Intrinsic sizes first (the bytes are in memory), then the layout, then the clock.
  try {
    await Promise.all([videosReady(videos), ...media.filter(({ m }) => m.tagName === "IMG").map(({ m }) => decoded(m))]);
  } catch (_) {
    return ctx.loadFailed();
  }
  let w = 0, h = 0;
  for (const { m, item } of media) {
    const mw = m.videoWidth || m.naturalWidth || item.width, mh = m.videoHeight || m.naturalHeight || item.height;
    display.size(m, mw, mh);
    w = Math.max(w, display.css(mw, mh)[0]); h = Math.max(h, display.css(mw, mh)[1]);
  }
  stage.style.setProperty("--item-w", `${w}px`);
  stage.style.setProperty("--item-h", `${h}px`);
  stage.style.setProperty("--n", String(n));
  const layout = () => {
    const need = n * (w + 14) + (n - 1) * 8, avail = display.available();
    const tooSmall = w + 14 > avail || display.viewportProblem(lang);
    ctx.layout = tooSmall ? "too_small" : need <= avail ? "rows" : "scroll";
    stage.classList.toggle("is-scrolling", ctx.layout === "scroll");
    stage.hidden = !!tooSmall;
    notice.show(tooSmall ? (display.viewportProblem(lang) || t(lang, "too_small", { need: Math.ceil(w + 14), have: Math.floor(avail) })) : ctx.layout === "scroll" ? t(lang, "narrow") : "");
    root.dataset.layout = ctx.layout;
  };
  layout();
  root.classList.remove("preparing");
  ctx.onResize(layout);
  ctx.started();  // the task's time starts when it can be seen
  if (videos.length) {
    ctx.clock = new SyncedLoops(videos, task.items[0].fps);
    ctx.clock.start();
  }
  changed();
  cont.button.addEventListener("click", () => ctx.done({ ranking: bottomIds().map((id) => [id]) }));
}

// Chapter 10: pairs from a pool into columns, at most k per column (ties). The thumbnails are
// handles; what is judged is the close-up of original and transformed at the display scale.
async function renderColumnRanking(root, task, ctx) {
  const lang = ctx.lang, k = task.max_per_column, n = task.items.length;
  const closeup = el("figure", { class: "closeup", hidden: "", "aria-live": "polite" },
    el("figcaption", { text: t(lang, "closeup") }), el("div", { class: "closeup-images" }));
  const pool = { el: el("section", { class: "pool", role: "group", "aria-label": t(lang, "pool") }, el("h3", { text: t(lang, "pool") }), el("div", { class: "drop" })), capacity: n, name: t(lang, "pool"), id: "pool" };
  const columns = [];
  const grid = el("div", { class: "columns", role: "group", "aria-label": `${(task.ends || {}).first || ""} → ${(task.ends || {}).last || ""}` });
  for (let i = 0; i < n; i++) {
    const name = `${t(lang, "column")} ${i + 1} ${t(lang, "of")} ${n}`;
    const c = { el: el("section", { class: "column", "data-index": String(i) }, el("h4", { text: String(i + 1) }), el("div", { class: "drop" })), capacity: k, name, id: `column:${i + 1}` };
    columns.push(c); grid.appendChild(c.el);
  }
  let vertical = false;
  // Arrow keys walk along the axis (skipping full columns); towards the pool leaves the axis.
  const step = (c, key) => {
    const back = vertical ? "ArrowUp" : "ArrowLeft", fwd = vertical ? "ArrowDown" : "ArrowRight";
    const toPool = vertical ? "ArrowLeft" : "ArrowUp", fromPool = vertical ? "ArrowRight" : "ArrowDown";
    const i = columns.indexOf(c);
    if (c === pool) return key === fromPool || key === fwd ? columns.find((x) => board.items(x).length < x.capacity) || null : null;
    if (key === toPool) return pool;
    const dir = key === fwd ? 1 : key === back ? -1 : 0;
    if (!dir) return null;
    for (let j = i + dir; j >= 0 && j < n; j += dir) if (board.items(columns[j]).length < k) return columns[j];
    return null;
  };
  const cont = actionsBar(lang, t(lang, "needspool"));
  const board = new Board([pool, ...columns], { onChange: changed, announce: ctx.announce, fullMessage: t(lang, "full"), placeLabel: t(lang, "place_here"), step, log: ctx.log });
  board.selectedMessage = t(lang, "selected");
  const byId = new Map(), thumbs = [];
  let shown = null;
  task.items.forEach((item, i) => {
    const img = el("img", { src: ctx.urls.get(item.files.pair) || "", alt: "", draggable: "false", class: "thumb" });
    thumbs.push(img);
    const node = el("div", { class: "pair", "data-id": item.id, "aria-label": itemName(t(lang, "pair"), i) }, img, el("span", { class: "tag", "aria-hidden": "true", text: letter(i) }));
    const show = () => { shown = node; showCloseup(closeup, item, node, ctx); };
    const hide = () => { if (shown === node && !(board.drag && board.drag.moving)) { shown = null; closeup.hidden = true; } };
    node.addEventListener("pointerenter", show);
    node.addEventListener("pointerdown", show);
    node.addEventListener("focus", show);
    node.addEventListener("pointerleave", (e) => { if (e.pointerType === "mouse") hide(); });
    node.addEventListener("blur", hide);
    byId.set(item.id, node);
    pool.el.querySelector(".drop").appendChild(node);
    board.attach(node);
  });
  // While dragging, the close-up follows the finger (or the mouse).
  document.addEventListener("pointermove", () => { if (board.drag && board.drag.moving && shown) placeCloseup(closeup, board.drag.ghost); }, { passive: true });
  if (ctx.draft && ctx.draft.columns) {  // resume the arrangement
    ctx.draft.columns.forEach((ids, i) => ids.forEach((id) => { if (byId.has(id) && columns[i]) columns[i].el.querySelector(".drop").appendChild(byId.get(id)); }));
  }
  function ranking() { return columns.map((c) => board.items(c).map((x) => x.dataset.id)).filter((g) => g.length); }
  function changed() {
    ctx.save({ columns: columns.map((c) => board.items(c).map((x) => x.dataset.id)) });
    cont.set(board.items(pool).length === 0);
  }
  cont.button.addEventListener("click", () => ctx.done({ ranking: ranking() }));
  const notice = layoutNotice(ctx);
  const axisSlot = el("div", { class: "axis-slot" }), axisEnd = el("div", { class: "axis-slot" });
  const boardEl = el("div", { class: "column-board" }, pool.el, axisSlot, grid, axisEnd);
  root.append(...[el("p", { class: "prompt", text: task.prompt }), practiceNote(task, lang), notice.box, boardEl, closeup, cont.bar].filter(Boolean));
  await Promise.all(thumbs.map(decoded));
  const layout = () => {
    const avail = display.available();
    vertical = avail / n < 84;
    boardEl.classList.toggle("vertical", vertical);
    if (vertical) { const [a, b] = verticalEnds(task, n); axisSlot.replaceChildren(a); axisEnd.replaceChildren(b); }
    else { axisSlot.replaceChildren(axisEnds(task, n)); axisEnd.replaceChildren(); }
    ctx.layout = vertical ? "vertical" : "columns";
    const problem = display.viewportProblem(lang);
    notice.show(problem || "");
    boardEl.hidden = !!problem;
    root.dataset.layout = problem ? "too_small" : ctx.layout;
  };
  layout();
  ctx.onResize(layout);
  ctx.started();
  changed();
}

// The close-up shows original and transformed at the display scale (one image pixel per device
// pixel at scale 1), beside the item, never over it where there is room.
function showCloseup(figure, item, anchor, ctx) {
  const box = figure.querySelector(".closeup-images");
  box.replaceChildren();
  for (const role of ["original", "distorted"]) {
    if (!item.files[role]) continue;
    const img = el("img", { src: ctx.urls.get(item.files[role]) || "", alt: t(ctx.lang, role), class: "native judged" });
    const fit = () => { display.size(img, img.naturalWidth, img.naturalHeight); const k = display.drawnScale(img); if (k !== null) ctx.scales.push(k); };
    if (img.complete && img.naturalWidth) fit(); else img.addEventListener("load", () => { fit(); placeCloseup(figure, anchor); });
    box.appendChild(img);
  }
  figure.hidden = false;
  placeCloseup(figure, anchor);
  ctx.log("closeup", anchor);
}

function placeCloseup(figure, anchor) {
  if (!anchor || figure.hidden) return;
  const a = anchor.getBoundingClientRect(), f = figure.getBoundingClientRect();
  const top = (document.querySelector(".bar") || { offsetHeight: 0 }).offsetHeight;
  const room = { above: a.top - top - 8, below: window.innerHeight - a.bottom - 8 };
  let y = room.above >= f.height ? a.top - 8 - f.height : room.below >= f.height ? a.bottom + 8 : room.above > room.below ? top + 4 : window.innerHeight - f.height - 4;
  let x = Math.min(Math.max(4, a.left + a.width / 2 - f.width / 2), window.innerWidth - f.width - 4);
  figure.style.transform = `translate(${Math.max(0, x)}px, ${Math.max(top, y)}px)`;
}

function renderCriteriaForm(root, task, ctx) {
  const lang = ctx.lang;
  const form = el("form", { class: "criteria" });
  task.items.forEach((item, i) => {
    const fs = el("fieldset", { "data-id": item.id }, el("legend", { text: itemName(t(lang, "pair"), i) }),
      el("img", { src: ctx.urls.get(item.files.pair) || "", alt: "", class: "criteria-pair" }));
    const group = el("div", { class: "checks", role: "group", "aria-label": t(lang, "criterion_group") });
    for (const c of task.criteria) {
      const id = `c-${i}-${c}`;
      group.appendChild(el("label", { for: id }, el("input", { type: "checkbox", id, name: c }), " " + t(lang, c)));
    }
    fs.appendChild(group);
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
  ctx.started();
}

function renderQuestionnaire(root, task, ctx) {
  const form = el("form", { class: "questionnaire" });
  task.questions.forEach((q, i) => {
    const legendId = `q-${i}-legend`;
    const fs = el("fieldset", { "data-id": q.id }, el("legend", { id: legendId, text: q.label }));
    if (q.kind === "choice") {
      q.options.forEach((o, j) => {
        const id = `q-${i}-${j}`, value = typeof o === "string" ? o : o.value, label = typeof o === "string" ? o : o.label;
        fs.appendChild(el("label", { for: id }, el("input", { type: "radio", id, name: q.id, value, ...(q.required ? { required: "" } : {}) }), " " + label));
      });
    } else {
      fs.appendChild(el("textarea", { name: q.id, rows: "3", maxlength: "4000", "aria-labelledby": legendId, ...(q.required ? { required: "" } : {}) }));
    }
    form.appendChild(fs);
  });
  form.appendChild(el("button", { class: "primary", id: "continue", type: "submit", text: t(ctx.lang, "submit") }));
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
  ctx.started();
}

// The table of task kinds the page can show: type → renderer. A kind of its own file (web/kinds/)
// adds itself here when index.html loads it, after this file.
const TASK_KINDS = { column_ranking: renderColumnRanking, row_ranking: renderRowRanking, criteria_form: renderCriteriaForm, questionnaire: renderQuestionnaire };

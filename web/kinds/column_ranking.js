// column_ranking (chapter 10), shown by the page. Registered in TASK_KINDS (tasks.js) by loading this file.
"use strict";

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

TASK_KINDS.column_ranking = renderColumnRanking;

// Moving items between containers with a mouse, a touch screen or a pen (pointer events), and
// with a keyboard or taps (select an item, then the place to put it). Containers hold at most
// `capacity` items; a full container of capacity 1 swaps its item with the one dropped.
"use strict";

class Board {
  // containers: [{el, capacity, name}], el.querySelector(".drop") receives the items.
  constructor(containers, { onChange, announce, fullMessage }) {
    this.containers = containers;
    this.onChange = onChange || (() => {});
    this.announce = announce || (() => {});
    this.fullMessage = fullMessage || "full";
    this.selected = null;
    this.drag = null;
    for (const c of containers) {
      c.el.dataset.container = "1";
      c.el.setAttribute("tabindex", "0");
      c.el.setAttribute("role", "button");
      c.el.addEventListener("click", (e) => {
        if (e.target.closest(".item") && e.target.closest(".item") !== c.el) return;
        if (this.selected) this.place(this.selected, c);
      });
      c.el.addEventListener("keydown", (e) => {
        if ((e.key === "Enter" || e.key === " ") && e.target === c.el) {
          e.preventDefault();
          if (this.selected) this.place(this.selected, c);
        }
      });
    }
  }

  containerOf(item) { return this.containers.find((c) => c.el.contains(item)); }
  items(c) { return [...c.el.querySelector(".drop").children].filter((n) => n.classList.contains("item")); }

  // Makes an item movable; it must already sit in one of the containers.
  attach(item) {
    item.classList.add("item");
    item.setAttribute("tabindex", "0");
    item.setAttribute("role", "button");
    item.setAttribute("aria-pressed", "false");
    item.addEventListener("pointerdown", (e) => this.pointerDown(e, item));
    item.addEventListener("click", (e) => {
      e.stopPropagation();
      if (this.suppressClick) { this.suppressClick = false; return; }
      this.tap(item);
    });
    item.addEventListener("keydown", (e) => {
      if (e.key === "Enter" || e.key === " ") { e.preventDefault(); e.stopPropagation(); this.tap(item); }
      if (e.key === "Escape") this.select(null);
    });
  }

  tap(item) {
    if (this.selected === item) return this.select(null);
    if (this.selected && this.containerOf(item) !== this.containerOf(this.selected)) {
      return this.place(this.selected, this.containerOf(item));
    }
    this.select(item);
  }

  select(item) {
    if (this.selected) { this.selected.classList.remove("selected"); this.selected.setAttribute("aria-pressed", "false"); }
    this.selected = item;
    for (const c of this.containers) c.el.classList.toggle("target", !!item);
    if (item) {
      item.classList.add("selected");
      item.setAttribute("aria-pressed", "true");
      this.announce(item.getAttribute("aria-label") + " " + (this.selectedMessage || "selected"));
    }
  }

  // Puts `item` into container `c`; returns false if it does not fit.
  place(item, c) {
    const from = this.containerOf(item);
    if (!c || c === from) { this.select(null); return false; }
    const inside = this.items(c);
    if (inside.length >= c.capacity) {
      if (c.capacity === 1 && from) {
        from.el.querySelector(".drop").appendChild(inside[0]);  // swap
      } else {
        this.announce(this.fullMessage);
        c.el.classList.add("refused");
        setTimeout(() => c.el.classList.remove("refused"), 400);
        this.select(null);
        return false;
      }
    }
    c.el.querySelector(".drop").appendChild(item);
    this.select(null);
    this.announce(item.getAttribute("aria-label") + " → " + c.name);
    item.focus({ preventScroll: true });
    this.onChange();
    return true;
  }

  pointerDown(e, item) {
    if (e.button !== 0 || !e.isPrimary) return;
    this.drag = { item, id: e.pointerId, x: e.clientX, y: e.clientY, moving: false, ghost: null };
    const move = (ev) => this.pointerMove(ev);
    const up = (ev) => {
      item.removeEventListener("pointermove", move);
      item.removeEventListener("pointerup", up);
      item.removeEventListener("pointercancel", up);
      this.pointerUp(ev, ev.type === "pointercancel");
    };
    item.addEventListener("pointermove", move);
    item.addEventListener("pointerup", up);
    item.addEventListener("pointercancel", up);
    try { item.setPointerCapture(e.pointerId); } catch (_) { /* synthetic events */ }
  }

  pointerMove(e) {
    const d = this.drag;
    if (!d || e.pointerId !== d.id) return;
    if (!d.moving && Math.hypot(e.clientX - d.x, e.clientY - d.y) < 6) return;
    if (!d.moving) {
      d.moving = true;
      const r = d.item.getBoundingClientRect();
      d.dx = d.x - r.left; d.dy = d.y - r.top;
      d.ghost = d.item.cloneNode(true);
      d.ghost.classList.add("ghost");
      d.ghost.removeAttribute("id");
      for (const v of d.ghost.querySelectorAll("video")) v.remove();
      d.ghost.style.width = r.width + "px";
      d.ghost.style.height = r.height + "px";
      document.body.appendChild(d.ghost);
      d.item.classList.add("dragging");
    }
    d.ghost.style.transform = `translate(${e.clientX - d.dx}px, ${e.clientY - d.dy}px)`;
    const over = this.containerAt(e.clientX, e.clientY);
    for (const c of this.containers) c.el.classList.toggle("over", c === over);
    e.preventDefault();
  }

  containerAt(x, y) {
    const el = document.elementFromPoint(x, y);
    const box = el && el.closest("[data-container]");
    return this.containers.find((c) => c.el === box) || null;
  }

  pointerUp(e, cancelled) {
    const d = this.drag;
    this.drag = null;
    if (!d || !d.moving) return;  // a tap: the click handler selects
    d.ghost.remove();
    d.item.classList.remove("dragging");
    for (const c of this.containers) c.el.classList.remove("over");
    this.suppressClick = true;
    setTimeout(() => { this.suppressClick = false; }, 0);
    if (!cancelled) this.place(d.item, this.containerAt(e.clientX, e.clientY));
  }
}

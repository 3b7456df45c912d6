// questionnaire: choice and text questions. Registered in TASK_KINDS (tasks.js) by loading
// this file.
"use strict";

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

TASK_KINDS.questionnaire = renderQuestionnaire;

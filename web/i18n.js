// Interface strings (the study's own texts come from study.json through the API).
"use strict";
const UI = {
  en: {
    agree: "I agree, start", start: "Start", continue: "Continue", submit: "Submit",
    task: "Task", of: "of", pool: "Pairs to rank", column: "Column",
    least: "least", most: "most", slot: "Slot", top: "Top row", bottom: "Bottom row",
    pair: "Pair", stimulus: "Stimulus", closeup: "Close-up: original (left), transformed (right)",
    full: "This column is full.", placed: "placed in", selected: "selected: now choose where to place it",
    loading: "Loading the videos", loadfail: "A video could not be loaded. Check your connection, then retry.",
    retry: "Retry", saving: "Saving your answers…", saved: "All answers saved",
    pending: "answers waiting to be saved", offline: "Connection lost: your answers are kept and will be sent again.",
    code: "Your completion code:", redirecting: "Returning to the recruitment site…",
    needsrow: "Place all six items in the bottom row to continue.",
    needspool: "Place every pair in a column to continue.",
    criteria_hint: "Which criteria did you use for each pair?",
    other: "Other criteria (free text)", required: "Please answer this question.",
    contrast: "contrast", sharpness: "sharpness", scale: "scale",
    error: "Something went wrong:",
  },
  fr: {
    agree: "J'accepte, commencer", start: "Commencer", continue: "Continuer", submit: "Envoyer",
    task: "Tâche", of: "sur", pool: "Paires à classer", column: "Colonne",
    least: "le moins", most: "le plus", slot: "Case", top: "Rangée du haut", bottom: "Rangée du bas",
    pair: "Paire", stimulus: "Stimulus", closeup: "Gros plan : original (gauche), transformé (droite)",
    full: "Cette colonne est pleine.", placed: "placé dans", selected: "sélectionné : choisissez où le placer",
    loading: "Chargement des vidéos", loadfail: "Une vidéo n'a pas pu être chargée. Vérifiez votre connexion puis réessayez.",
    retry: "Réessayer", saving: "Enregistrement de vos réponses…", saved: "Toutes les réponses sont enregistrées",
    pending: "réponses en attente d'enregistrement", offline: "Connexion perdue : vos réponses sont conservées et seront renvoyées.",
    code: "Votre code de fin :", redirecting: "Retour au site de recrutement…",
    needsrow: "Placez les six éléments dans la rangée du bas pour continuer.",
    needspool: "Placez chaque paire dans une colonne pour continuer.",
    criteria_hint: "Quels critères avez-vous utilisés pour chaque paire ?",
    other: "Autres critères (texte libre)", required: "Merci de répondre à cette question.",
    contrast: "contraste", sharpness: "netteté", scale: "échelle",
    error: "Une erreur s'est produite :",
  },
};
function t(lang, key) { return (UI[lang] && UI[lang][key]) || UI.en[key] || key; }

#!/usr/bin/env bash
# Builds a small synthetic study for the server tests: make_test_study.sh DIR columns|rows
#   columns: the chapter-10 study (two sets of ten texture pairs, criteria form, questionnaire)
#   rows:    the chapter-11 study (six stills, six looping videos in H.264 MP4 and VP9 WebM,
#            one still example for the flatness task)
#   choices: the same stimuli in two-alternative forced choices (forced_choice): every pair of
#            three videos, and two explicit pairs of stills
# Images and videos come from ffmpeg's lavfi test sources; the manifest lists their SHA-256.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/../../support/lavfi_pair_sets.sh"
dir=$1 kind=$2
mkdir -p "$dir"
cd "$dir"
items=()

texts='"texts": {
    "title": {"en": "Texture study", "fr": "Étude de textures"},
    "consent": {"en": "This is a test study. Your answers are anonymous.", "fr": "Ceci est une étude de test. Vos réponses sont anonymes."},
    "instructions": {"en": "Rank the items as asked. Each ranking shows its two ends: position 1 (left) and the last position (right) are labelled. Drag an item, or tap it and then tap where it goes, or use the keyboard: Tab to an item, Enter or Space picks it up, the arrow keys move it, Enter puts it down.", "fr": "Classez les éléments comme demandé. Chaque classement affiche ses deux extrémités : la position 1 (à gauche) et la dernière (à droite) sont indiquées. Faites glisser un élément, ou touchez-le puis touchez sa place, ou utilisez le clavier : Tab jusqu'\''à un élément, Entrée ou Espace le prend, les flèches le déplacent, Entrée le pose."},
    "thanks": {"en": "Thank you for taking part in this survey!", "fr": "Merci d'\''avoir participé à cette étude !"},
    "contact": {"en": "Questions: write to test@example.org.", "fr": "Questions : écrivez à test@example.org."},
    "data_notice": {"en": "We store your rankings, answers and timings, without your name.", "fr": "Nous conservons vos classements, réponses et temps, sans votre nom."}
  }'
questionnaire='{"id": "questionnaire", "type": "questionnaire",
     "prompt": {"en": "Questionnaire", "fr": "Questionnaire"},
     "questions": [
       {"id": "confidence", "kind": "choice", "required": true, "label": {"en": "How confident are you in your rankings?", "fr": "Quelle confiance avez-vous dans vos classements ?"}, "options": [{"value": "low", "label": {"en": "low", "fr": "faible"}}, {"value": "medium", "label": {"en": "medium", "fr": "moyenne"}}, {"value": "high", "label": {"en": "high", "fr": "élevée"}}]},
       {"id": "comments", "kind": "text", "label": {"en": "Were the instructions clear?", "fr": "Les instructions étaient-elles claires ?"}}]}'

if [[ $kind == columns ]]; then
  pair_set S1 48x32 0 "Texture "
  pair_set S2 48x32 10 "Texture "
  ends='"ends": {"first": {"en": "least distorted", "fr": "la moins déformée"}, "last": {"en": "most distorted", "fr": "la plus déformée"}}'
  prompt='"prompt": {"en": "Order the pairs from the least distorted (left) to the most distorted (right). Up to three pairs may share a column.", "fr": "Classez les paires de la moins déformée (à gauche) à la plus déformée (à droite). Jusqu'\''à trois paires peuvent partager une colonne."}'
  cprompt='"prompt": {"en": "Which criteria did you use for each pair?", "fr": "Quels critères avez-vous utilisés pour chaque paire ?"}'
  cat > study.json <<JSON
{
  "format": "percept-study/1",
  "id": "fractalization-test",
  "languages": ["en", "fr"],
  $texts,
  "tasks": [
    {"id": "S1", "type": "column_ranking", "criterion": "distortion", "max_per_column": 3, $prompt, $ends, "items": [$ids_S1]},
    {"id": "S2", "type": "column_ranking", "criterion": "distortion", "max_per_column": 3, $prompt, $ends, "items": [$ids_S2]},
    {"id": "criteria-S1", "type": "criteria_form", "criteria_for": "S1", "criteria": ["contrast", "sharpness", "scale"], $cprompt},
    {"id": "criteria-S2", "type": "criteria_form", "criteria_for": "S2", "criteria": ["contrast", "sharpness", "scale"], $cprompt},
    $questionnaire
  ],
  "conditions": [
    {"id": "S1-S2", "tasks": ["S1", "S2", "criteria-S2", "questionnaire"]},
    {"id": "S2-S1", "tasks": ["S2", "S1", "criteria-S1", "questionnaire"]}
  ],
  "completion": {"code": "C0DE-10"}
}
JSON
else
  # Folder names that are no word of the API (the blinding test looks for every path part).
  mkdir -p img clips
  methods=(shower_door texture_mapping dynamic_2d advection solid_texture npr_gabor)
  ff -f lavfi -i "testsrc=size=64x48:rate=1" -frames:v 6 -start_number 0 "img/s_%d.png"
  ff -f lavfi -i "testsrc2=size=64x48" -frames:v 1 "img/fig.png"
  items+=("{\"id\": \"example-flat\", \"label\": \"example-flat\", \"group\": \"figure\", \"kind\": \"still\", \"files\": {\"image\": {\"path\": \"img/fig.png\", \"sha256\": \"$(sha img/fig.png)\"}}}")
  still_ids=() video_ids=()
  for i in $(seq 0 5); do
    m=${methods[$i]}
    still_ids+=("\"still-$m\"")
    items+=("{\"id\": \"still-$m\", \"label\": \"$m\", \"group\": \"$m\", \"kind\": \"still\", \"files\": {\"image\": {\"path\": \"img/s_$i.png\", \"sha256\": \"$(sha img/s_$i.png)\"}}}")
    src="testsrc2=size=64x48:rate=25,hue=h=$((i * 60)),trim=duration=1"
    ff -f lavfi -i "$src" -c:v libx264 -preset ultrafast -pix_fmt yuv420p -movflags +faststart "clips/v_$i.mp4"
    ff -f lavfi -i "$src" -c:v libvpx-vp9 -deadline realtime -cpu-used 8 -b:v 100k "clips/v_$i.webm"
    ff -f lavfi -i "$src" -frames:v 1 "clips/v_$i.png"
    video_ids+=("\"video-$m\"")
    items+=("{\"id\": \"video-$m\", \"label\": \"$m\", \"group\": \"$m\", \"kind\": \"video\", \"attributes\": {\"fps\": 25}, \"files\": {\"mp4\": {\"path\": \"clips/v_$i.mp4\", \"sha256\": \"$(sha clips/v_$i.mp4)\"}, \"webm\": {\"path\": \"clips/v_$i.webm\", \"sha256\": \"$(sha clips/v_$i.webm)\"}, \"poster\": {\"path\": \"clips/v_$i.png\", \"sha256\": \"$(sha clips/v_$i.png)\"}}}")
  done
  stills=$(IFS=,; echo "${still_ids[*]}") videos=$(IFS=,; echo "${video_ids[*]}")
  if [[ $kind == choices ]]; then
    cat > study.json <<JSON
{
  "format": "percept-study/1",
  "id": "choices-test",
  "languages": ["en", "fr"],
  $texts,
  "tasks": [
    {"id": "coherence-pairs", "type": "forced_choice", "criterion": "coherent_motion",
     "items": ["video-shower_door", "video-advection", "video-npr_gabor"],
     "prompt": {"en": "In which animation does the pattern move more coherently with the object?", "fr": "Dans quelle animation le motif suit-il le mieux le mouvement de l'objet ?"}},
    {"id": "flatness-pairs", "type": "forced_choice", "criterion": "flatness",
     "pairs": [["still-shower_door", "still-texture_mapping"], ["still-dynamic_2d", "still-solid_texture"]],
     "prompt": {"en": "Which image looks flatter?", "fr": "Quelle image semble la plus plate ?"}},
    $questionnaire
  ],
  "conditions": [{"id": "cond-2afc", "tasks": ["coherence-pairs", "flatness-pairs", "questionnaire"]}],
  "display": {"scale": 1},
  "completion": {"code": "C0DE-2AFC", "redirect": ""}
}
JSON
  else
  cat > study.json <<JSON
{
  "format": "percept-study/1",
  "id": "regions-test",
  "languages": ["en", "fr"],
  $texts,
  "tasks": [
    {"id": "flatness", "type": "row_ranking", "criterion": "flatness", "items": [$stills],
     "prompt": {"en": "Rank the images according to how flat they appear.", "fr": "Classez les images selon leur aspect plat."},
     "ends": {"first": {"en": "least flat", "fr": "la moins plate"}, "last": {"en": "most flat", "fr": "la plus plate"}},
     "examples": [{"item": "example-flat", "caption": {"en": "looks flat: the pattern lies on the screen", "fr": "semble plat : le motif est posé sur l'écran"}}]},
    {"id": "coherence", "type": "row_ranking", "criterion": "coherent_motion", "items": [$videos],
     "prompt": {"en": "Rank the animations according to how coherently the pattern moves with the object.", "fr": "Classez les animations selon la cohérence du mouvement du motif avec l'objet."},
     "ends": {"first": {"en": "least coherent motion", "fr": "mouvement le moins cohérent"}, "last": {"en": "most coherent motion", "fr": "mouvement le plus cohérent"}}},
    {"id": "pleasantness", "type": "row_ranking", "criterion": "pleasantness", "items": [$videos],
     "prompt": {"en": "Rank the animations according to how pleasant you find them in the context of cartoon animation.", "fr": "Classez les animations selon l'agrément que vous leur trouvez dans le contexte du dessin animé."},
     "ends": {"first": {"en": "least pleasant", "fr": "la moins agréable"}, "last": {"en": "most pleasant", "fr": "la plus agréable"}}},
    $questionnaire
  ],
  "conditions": [{"id": "part2", "tasks": ["flatness", "coherence", "pleasantness", "questionnaire"]}],
  "display": {"scale": 1},
  "completion": {"code": "C0DE-11", "redirect": ""}
}
JSON
  fi
fi
{
  echo '{"format": "percept-manifest/1", "study_id": "test", "config_hash": "test", "items": ['
  (IFS=,; echo "${items[*]}")
  echo ']}'
} > manifest.json

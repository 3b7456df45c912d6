#!/usr/bin/env bash
# Builds a small synthetic study for the server tests: make_test_study.sh DIR columns|rows
#   columns: the chapter-10 study (two sets of ten texture pairs, criteria form, questionnaire)
#   rows:    the chapter-11 study (six stills, six looping videos in H.264 MP4 and VP9 WebM)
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
    "instructions": {"en": "Rank the items as asked.", "fr": "Classez les éléments comme demandé."},
    "thanks": {"en": "Thank you for taking part in this survey!", "fr": "Merci d'\''avoir participé à cette étude !"}
  }'
questionnaire='{"id": "questionnaire", "type": "questionnaire",
     "prompt": {"en": "Questionnaire", "fr": "Questionnaire"},
     "questions": [
       {"id": "confidence", "kind": "choice", "required": true, "label": {"en": "How confident are you in your rankings?", "fr": "Quelle confiance avez-vous dans vos classements ?"}, "options": ["low", "medium", "high"]},
       {"id": "comments", "kind": "text", "label": {"en": "Were the instructions clear?", "fr": "Les instructions étaient-elles claires ?"}}]}'

if [[ $kind == columns ]]; then
  pair_set S1 48x32 0 "Texture "
  pair_set S2 48x32 10 "Texture "
  prompt='"prompt": {"en": "Order the pairs from the least distorted (left) to the most distorted (right). Up to three pairs may share a column.", "fr": "Classez les paires de la moins déformée (à gauche) à la plus déformée (à droite). Jusqu'\''à trois paires peuvent partager une colonne."}'
  cprompt='"prompt": {"en": "Which criteria did you use for each pair?", "fr": "Quels critères avez-vous utilisés pour chaque paire ?"}'
  cat > study.json <<JSON
{
  "format": "percept-study/1",
  "id": "fractalization-test",
  "languages": ["en", "fr"],
  $texts,
  "tasks": [
    {"id": "S1", "type": "column_ranking", "criterion": "distortion", "max_per_column": 3, $prompt, "items": [$ids_S1]},
    {"id": "S2", "type": "column_ranking", "criterion": "distortion", "max_per_column": 3, $prompt, "items": [$ids_S2]},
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
  mkdir -p still video
  methods=(shower_door texture_mapping dynamic_2d advection solid_texture npr_gabor)
  ff -f lavfi -i "testsrc=size=64x48:rate=1" -frames:v 6 -start_number 0 "still/s_%d.png"
  still_ids=() video_ids=()
  for i in $(seq 0 5); do
    m=${methods[$i]}
    still_ids+=("\"still-$m\"")
    items+=("{\"id\": \"still-$m\", \"label\": \"$m\", \"group\": \"$m\", \"kind\": \"still\", \"files\": {\"image\": {\"path\": \"still/s_$i.png\", \"sha256\": \"$(sha still/s_$i.png)\"}}}")
    src="testsrc2=size=64x48:rate=25,hue=h=$((i * 60)),trim=duration=1"
    ff -f lavfi -i "$src" -c:v libx264 -preset ultrafast -pix_fmt yuv420p -movflags +faststart "video/v_$i.mp4"
    ff -f lavfi -i "$src" -c:v libvpx-vp9 -deadline realtime -cpu-used 8 -b:v 100k "video/v_$i.webm"
    ff -f lavfi -i "$src" -frames:v 1 "video/v_$i.png"
    video_ids+=("\"video-$m\"")
    items+=("{\"id\": \"video-$m\", \"label\": \"$m\", \"group\": \"$m\", \"kind\": \"video\", \"attributes\": {\"fps\": 25}, \"files\": {\"mp4\": {\"path\": \"video/v_$i.mp4\", \"sha256\": \"$(sha video/v_$i.mp4)\"}, \"webm\": {\"path\": \"video/v_$i.webm\", \"sha256\": \"$(sha video/v_$i.webm)\"}, \"poster\": {\"path\": \"video/v_$i.png\", \"sha256\": \"$(sha video/v_$i.png)\"}}}")
  done
  stills=$(IFS=,; echo "${still_ids[*]}") videos=$(IFS=,; echo "${video_ids[*]}")
  cat > study.json <<JSON
{
  "format": "percept-study/1",
  "id": "regions-test",
  "languages": ["en", "fr"],
  $texts,
  "tasks": [
    {"id": "flatness", "type": "row_ranking", "criterion": "flatness", "items": [$stills],
     "prompt": {"en": "Rank the images according to how flat they appear.", "fr": "Classez les images selon leur aspect plat."}},
    {"id": "coherence", "type": "row_ranking", "criterion": "coherent_motion", "items": [$videos],
     "prompt": {"en": "Rank the animations according to how coherently the pattern moves with the object.", "fr": "Classez les animations selon la cohérence du mouvement du motif avec l'objet."}},
    {"id": "pleasantness", "type": "row_ranking", "criterion": "pleasantness", "items": [$videos],
     "prompt": {"en": "Rank the animations according to how pleasant you find them in the context of cartoon animation.", "fr": "Classez les animations selon l'agrément que vous leur trouvez dans le contexte du dessin animé."}},
    $questionnaire
  ],
  "conditions": [{"id": "part2", "tasks": ["flatness", "coherence", "pleasantness", "questionnaire"]}],
  "completion": {"code": "C0DE-11", "redirect": ""}
}
JSON
fi
{
  echo '{"format": "percept-manifest/1", "study_id": "test", "config_hash": "test", "items": ['
  (IFS=,; echo "${items[*]}")
  echo ']}'
} > manifest.json

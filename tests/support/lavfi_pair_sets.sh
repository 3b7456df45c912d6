# Sourced by the synthetic-study builders (tests/unit/server/make_test_study.sh,
# tests/simulation/make_simulated_study.sh): chapter-10 texture pairs from ffmpeg's lavfi
# test sources, each listed in the manifest with its SHA-256.
ff() { ffmpeg -nostdin -loglevel error -y "$@"; }
sha() { sha256sum "$1" | cut -d' ' -f1; }

# pair_set SET SIZE START LABEL: ten testsrc frames from START seconds (originals), their
# negatives (distorted) and both side by side, in folder SET. Appends the ten pair items to the
# caller's `items` array and sets ids_SET to their quoted ids, comma-separated; item i is
# labelled LABEL followed by i.
pair_set() {
  local set=$1 size=$2 start=$3 label=$4 i id ids=()
  mkdir -p "$set"
  ff -f lavfi -i "testsrc=size=$size:rate=1:decimals=0,trim=start=$start" -frames:v 10 -start_number 0 "$set/orig_%d.png"
  ff -start_number 0 -i "$set/orig_%d.png" -vf negate -start_number 0 "$set/dist_%d.png"
  ff -start_number 0 -i "$set/orig_%d.png" -start_number 0 -i "$set/dist_%d.png" -filter_complex hstack -start_number 0 "$set/pair_%d.png"
  for i in $(seq 0 9); do
    id="$set-t$i"; ids+=("\"$id\"")
    items+=("{\"id\": \"$id\", \"label\": \"$label$i\", \"group\": \"class$i\", \"kind\": \"pair\", \"attributes\": {\"set\": \"$set\"}, \"files\": {\"original\": {\"path\": \"$set/orig_$i.png\", \"sha256\": \"$(sha "$set/orig_$i.png")\"}, \"distorted\": {\"path\": \"$set/dist_$i.png\", \"sha256\": \"$(sha "$set/dist_$i.png")\"}, \"pair\": {\"path\": \"$set/pair_$i.png\", \"sha256\": \"$(sha "$set/pair_$i.png")\"}}}")
  done
  declare -g "ids_$set=$(IFS=,; echo "${ids[*]}")"
}

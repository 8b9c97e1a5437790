#!/usr/bin/env bash
# replay and flight_report on damaged recordings (issue 6 item 3): a recording cut short, with a
# flipped bit (in a chunk, in the footer, in the magic), empty, not MCAP at all, or sound MCAP
# holding a message that is not CDR, gives a non-zero exit (not a signal, not a hang) and a
# message naming the file; the undamaged recording replays and reports with exit 0.
#   damaged_recording_test.sh   (FLIGHT_BUILD_DIR: the build, MAKE_RECORDING: the generator)
set -euo pipefail
build="${FLIGHT_BUILD_DIR:?}"
replay="$build/services/recorder/replay"
report="$build/services/recorder/flight_report"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

run_replay() { timeout 60 "$replay" --dds inproc --subscribers 0 --as-fast-as-possible --no-progress "$1"; }
run_report() { timeout 60 "$report" "$1" --out "$work/report" --no-figures; }

"$MAKE_RECORDING" "$work/sound.mcap"
"$MAKE_RECORDING" "$work/bad_payload.mcap" --bad-payload
run_replay "$work/sound.mcap" > "$work/out.txt" 2>&1 || fail "replay refused the sound recording: $(cat "$work/out.txt")"
run_report "$work/sound.mcap" > "$work/out.txt" 2>&1 || fail "flight_report refused the sound recording: $(cat "$work/out.txt")"

size=$(stat -c %s "$work/sound.mcap")
flip() {  # in out byte-offset: copies in to out with bit 4 of one byte flipped
  cp "$1" "$2"
  local byte
  byte=$(od -An -tu1 -j "$3" -N1 "$1" | tr -d ' ')
  printf "$(printf '\\%03o' $((byte ^ 16)))" | dd of="$2" bs=1 seek="$3" conv=notrunc status=none
}
head -c $((size / 2)) "$work/sound.mcap" > "$work/cut_half.mcap"
head -c $((size - 1)) "$work/sound.mcap" > "$work/cut_last_byte.mcap"
flip "$work/sound.mcap" "$work/flip_chunk.mcap" $((size / 3))
flip "$work/sound.mcap" "$work/flip_footer.mcap" $((size - 20))
flip "$work/sound.mcap" "$work/flip_magic.mcap" 1
: > "$work/empty.mcap"
echo '{"not": "a recording"}' > "$work/json.mcap"
cmp -s "$work/sound.mcap" "$work/flip_chunk.mcap" && fail "the flip did not change the file"

for damaged in cut_half cut_last_byte flip_chunk flip_footer flip_magic empty json bad_payload; do
  file="$work/$damaged.mcap"
  for tool in replay report; do
    set +e
    "run_$tool" "$file" > "$work/out.txt" 2> "$work/err.txt"
    status=$?
    set -e
    ((status != 0)) || fail "$tool accepted $damaged"
    ((status < 124)) || fail "$tool on $damaged: exit $status (a hang or a signal, not an error)"
    grep -qF "$file" "$work/err.txt" || fail "$tool on $damaged: the message does not name the file: $(cat "$work/err.txt")"
    echo "$tool $damaged: exit $status: $(head -c 200 "$work/err.txt")"
  done
done

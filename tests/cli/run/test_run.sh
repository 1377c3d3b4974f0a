#!/usr/bin/env bash
# CLI test of `hic-sim run`: the exit codes of docs/reliability.md (0, 1, 2, 3, 4, 130, 143), the
# trace as FILE or FILE.incomplete, output paths that are not regular files, the run size
# limits, stale temporary files; and traces read back by `diff` from pipes, FIFOs and stdin.
# Usage: test_run.sh HIC_SIM SOURCE_DIR
source "$(dirname "$0")/../cli_test_lib.sh" run "$1" "${2:-}"
cd "$WORK"
fig5=$SRC/scenarios/fig5_resistive_position.json

# scenario OUT PYTHON: fig5 changed by a Python statement on `s` (the parsed JSON).
scenario() {
  "$PY" -c "import json,sys; s=json.load(open(sys.argv[1])); $2; json.dump(s, open(sys.argv[3], 'w'))" \
    "$fig5" "" "$1" 2>&1 || fail "cannot write scenario $1"
}
# no_temporaries PATH: no PATH.tmp.* is left.
no_temporaries() {
  local left
  left=$(ls -d "$1".tmp.* 2>/dev/null)
  [ -z "$left" ] || fail "temporary file(s) left: $left"
}
# file_id PATH: type and inode, to check a node was written, not replaced.
file_id() { stat -c '%F %i' "$1"; }
# wait_for_handler PID: until the process catches SIGINT (SigCgt bit 2), i.e. main installed
# its handler; the signal sent before that would kill it by default.
wait_for_handler() {
  local i mask
  for i in $(seq 1 400); do
    mask=$(awk '/^SigCgt:/ {print $2}' "/proc/$1/status" 2>/dev/null)
    [ -n "$mask" ] && (((0x$mask & 2) != 0)) && return 0
    sleep 0.025
  done
  fail "process $1 never installed a SIGINT handler"
}

# --- 0: a completed run; the trace under its name, nothing else ------------------------------
expect_exit 0 "$fig5" -o ok.csv
[ -f ok.csv ] || fail "ok.csv not written"
[ -e ok.csv.incomplete ] && fail "a completed run left ok.csv.incomplete"
no_temporaries ok.csv
"$HIC_SIM" diff ok.csv ok.csv >/dev/null || fail "diff of a trace with itself"

# --- 1: a run that fails keeps its rows as FILE.incomplete only ------------------------------
scenario timeout.json 's["stages"][0]["timeout"] = 0.5; s["stages"][0]["transitions"] = [{"when": "F1 > 1000", "to": "end"}]'
expect_exit 1 timeout.json -o fail.csv
expect_in err "hic-sim: run failed: "
[ -e fail.csv ] && fail "a failed run left fail.csv"
[ -s fail.csv.incomplete ] || fail "a failed run left no fail.csv.incomplete"
no_temporaries fail.csv
"$HIC_SIM" diff fail.csv.incomplete fail.csv.incomplete >/dev/null ||
  fail "fail.csv.incomplete is not a readable trace"
# A later successful run leaves the earlier .incomplete alone and writes the file.
cp fail.csv.incomplete before.incomplete
expect_exit 0 "$fig5" -o fail.csv
[ -f fail.csv ] || fail "fail.csv not written by the second run"

# --- 4: the end time while a guard waits: the trace complete under its name, distinct ------
scenario waiting.json 's["duration"] = 0.3; s["stages"][0].pop("timeout", None); s["stages"][0]["transitions"] = [{"when": "F1 > 1000", "to": "end"}]'
expect_exit 4 waiting.json -o waiting.csv --json
expect_in err "end time reached while a guard waits"
[ -f waiting.csv ] || fail "a run that reached its end time while waiting left no waiting.csv"
[ -e waiting.csv.incomplete ] && fail "a run that reached its end time was kept as .incomplete"
"$PY" -c "import json,sys; r=json.load(open(sys.argv[1])); o=r['outcome']; sys.exit(0 if (o['status'], o['complete'], r['ok'], r['trace']['complete']) == ('guard never fired', True, False, True) else 1)" out ||
  fail "--json does not say: guard never fired, complete, not ok"

# --- 2: bad input or usage; nothing written --------------------------------------------------
expect_exit 2 does-not-exist.json -o none.csv
expect_exit 2 "$fig5" --every 0 -o none.csv
[ -e none.csv ] || [ -e none.csv.incomplete ] && fail "a bad-input run wrote a trace"
no_temporaries none.csv
# The scenario is never overwritten: directly, through a symlink or a hard link.
cp "$fig5" mine.json
ln -s mine.json mine-link.csv
ln mine.json mine-hard.csv
before=$(md5sum <mine.json)
for out in mine.json mine-link.csv mine-hard.csv "$WORK/mine.json"; do
  expect_exit 2 mine.json -o "$out"
  expect_in err "would overwrite the input file"
done
[ "$(md5sum <mine.json)" = "$before" ] || fail "the scenario file was changed"
[ -L mine-link.csv ] || fail "the symlink to the scenario was replaced"
no_temporaries mine.json

# Size limits (docs/reliability.md, "Run size limits"): 1e9 s at 1 kHz is refused at once, and
# --every cannot help (the samples themselves are too many).
scenario huge.json 's["duration"] = 1e9'
expect_exit 2 huge.json -o huge.csv
expect_in err "huge.json: /duration: a run of 1e+09 s at 1000 Hz is 1e+12 controller samples"
expect_in err "--allow-long"
grep -qF -- "--every" err && fail "--every suggested where it cannot help: $(cat err)"
[ -e huge.csv ] || [ -e huge.csv.incomplete ] && fail "a refused run wrote a trace"
no_temporaries huge.csv
# 9e4 s: 9e7 samples are allowed, but the trace would pass the byte limit; --every is named.
scenario long.json 's["duration"] = 9e4'
expect_exit 2 long.json -o long.csv
expect_in err "GB of trace"
expect_in err "write fewer rows with --every "

# --- 130 / 143: SIGINT or SIGTERM stops at the next sample, the trace is kept ---------------
set -m  # background jobs get their own process group and SIGINT not ignored
for sig in INT TERM; do
  want=$([ $sig = INT ] && echo 130 || echo 143)
  rm -f sig.csv*
  "$HIC_SIM" run long.json --every 1000 -o sig.csv >sig.out 2>sig.err &
  pid=$!
  wait_for_handler $pid
  for i in $(seq 1 400); do [ -e "sig.csv.tmp.$pid" ] && break; sleep 0.025; done
  sleep 0.2
  kill -$sig $pid
  wait $pid
  got=$?
  [ "$got" -eq "$want" ] || fail "SIG$sig: exit $got, expected $want; $(cat sig.err)"
  expect_in sig.err "hic-sim: interrupted (signal"
  expect_in sig.err "sig.csv.incomplete"
  [ -e sig.csv ] && fail "SIG$sig left sig.csv"
  [ -s sig.csv.incomplete ] || fail "SIG$sig left no sig.csv.incomplete"
  no_temporaries sig.csv
  "$HIC_SIM" diff sig.csv.incomplete sig.csv.incomplete >/dev/null ||
    fail "SIG$sig: sig.csv.incomplete is not a readable trace"
done
# --allow-long runs what the limits refuse (stopped here by SIGTERM once it is running).
"$HIC_SIM" run huge.json --allow-long --no-trace >/dev/null 2>sig.err &
pid=$!
wait_for_handler $pid
sleep 0.5
kill -TERM $pid
wait $pid
got=$?
[ "$got" -eq 143 ] || fail "--allow-long: exit $got, expected 143 (started, then SIGTERM); $(cat sig.err)"
# A second SIGINT kills at once: a run blocked opening a FIFO nobody reads never reaches a
# sample, so the first one only asks; the second one ends it.
mkfifo blocked.fifo
"$HIC_SIM" run "$fig5" -o blocked.fifo >/dev/null 2>&1 &
pid=$!
wait_for_handler $pid
sleep 0.3
kill -INT $pid
sleep 0.3
kill -0 $pid 2>/dev/null || fail "the first SIGINT killed a run that had not reached a sample"
kill -INT $pid
wait $pid
got=$?
[ "$got" -eq 130 ] || fail "second SIGINT: exit $got, expected 130"
[ -p blocked.fifo ] || fail "the FIFO was replaced"
set +m

# --- 3: the machine refuses; the rows written so far kept as .incomplete ---------------------
expect_exit 3 "$fig5" -o no-such-dir/x.csv
expect_in err "hic-sim: I/O error: cannot create trace 'no-such-dir/x.csv.tmp."
expect_in err "No such file or directory"
if [ "$(id -u)" -ne 0 ]; then
  mkdir ro && chmod 555 ro
  expect_exit 3 "$fig5" -o ro/x.csv
  expect_in err "Permission denied"
fi
expect_exit 3 "$fig5" -o "$WORK"
expect_in err "Is a directory"
# A file-size limit (ulimit -f, in KiB): SIGXFSZ is ignored, the write fails with EFBIG.
size_kib=$(($(stat -c %s ok.csv) / 1024))
[ "$size_kib" -gt 64 ] || fail "ok.csv is too small for the ulimit test ($size_kib KiB)"
(ulimit -f 32 && exec "$HIC_SIM" run "$fig5" -o big.csv) >out 2>err
got=$?
[ "$got" -eq 3 ] || fail "under ulimit -f 32: exit $got, expected 3; $(cat err)"
expect_in err "File too large"
expect_in err "the rows written so far are in 'big.csv.incomplete'"
[ -e big.csv ] && fail "under ulimit -f: big.csv written"
[ -e big.csv.incomplete ] || fail "under ulimit -f: no big.csv.incomplete"
no_temporaries big.csv

# --- Output that is not a regular file: written through, never replaced ----------------------
id_null=$(file_id /dev/null)
expect_exit 0 "$fig5" -o /dev/null
[ "$(file_id /dev/null)" = "$id_null" ] || fail "/dev/null was replaced: $(file_id /dev/null)"
if [ -c /dev/full ]; then
  id_full=$(file_id /dev/full)
  expect_exit 3 "$fig5" -o /dev/full
  expect_in err "No space left on device"
  [ "$(file_id /dev/full)" = "$id_full" ] || fail "/dev/full was replaced: $(file_id /dev/full)"
  [ -e /dev/full.incomplete ] && fail "/dev/full.incomplete created"
fi
mkfifo out.fifo
cat out.fifo >from-fifo.csv &
reader=$!
expect_exit 0 "$fig5" -o out.fifo
wait $reader
[ -p out.fifo ] || fail "the FIFO was replaced by a $(stat -c %F out.fifo)"
cmp -s from-fifo.csv ok.csv || fail "the trace read from the FIFO differs from ok.csv"
# Symlinks are followed: the target is written, the link stays; also a link to a new file.
echo old >target.csv
ln -s target.csv link.csv
expect_exit 0 "$fig5" -o link.csv
[ -L link.csv ] || fail "link.csv was replaced"
cmp -s target.csv ok.csv || fail "the symlink's target was not written"
ln -s new-target.csv dangling.csv
expect_exit 0 "$fig5" -o dangling.csv
[ -L dangling.csv ] && [ -f new-target.csv ] || fail "a link to a new file: target not created"
# A failed run through a symlink: the .incomplete is next to the target.
mkdir sub && ln -s sub/real.csv via.csv
expect_exit 1 timeout.json -o via.csv
[ -s sub/real.csv.incomplete ] || fail "no sub/real.csv.incomplete: $(ls sub)"
[ -L via.csv ] || fail "via.csv was replaced"

# --- Stale temporary files: removed only when their process is gone -------------------------
true &
dead=$!
wait $dead
echo partial >"stale.csv.tmp.$dead"
echo partial >"stale.csv.tmp.$$"  # this shell: alive
expect_exit 0 "$fig5" -o stale.csv
[ -e "stale.csv.tmp.$dead" ] && fail "the temporary file of dead process $dead was kept"
expect_in err "removed '"
[ -e "stale.csv.tmp.$$" ] || fail "the temporary file of live process $$ was removed"
rm -f "stale.csv.tmp.$$"

# --- Traces read from pipes, FIFOs and standard input (diff; plot uses the same reader) -------
"$HIC_SIM" diff <(cat ok.csv) ok.csv >out 2>err || fail "diff <(cat ok.csv): $(cat err)"
"$HIC_SIM" diff - ok.csv <ok.csv >out 2>err || fail "diff - ok.csv: $(cat err)"
mkfifo in.fifo
cat ok.csv >in.fifo &
"$HIC_SIM" diff ok.csv in.fifo >out 2>err || fail "diff from a FIFO: $(cat err)"
wait
: | "$HIC_SIM" diff - ok.csv >out 2>err
got=$?
[ "$got" -eq 2 ] || fail "diff of an empty pipe: exit $got, expected 2"
expect_in err "empty file"
# A trace truncated and rewritten while it is read: an exit code, never a signal (SIGBUS).
cp ok.csv moving.csv
for i in $(seq 1 40); do : >moving.csv; cat ok.csv >moving.csv; done &
writer=$!
for i in $(seq 1 40); do
  "$HIC_SIM" diff ok.csv moving.csv >/dev/null 2>err
  got=$?
  [ "$got" -le 3 ] || fail "diff of a file being rewritten: exit $got; $(cat err)"
done
wait $writer

# --- Every --help ends with the exit code table ----------------------------------------------
for sub in run diff validate check-duality analyze plot; do
  "$HIC_SIM" $sub --help >out 2>&1 || fail "$sub --help exited $?"
  expect_in out "Exit codes (all subcommands): 0 ok, 1 check failed"
  expect_in out "docs/reliability.md"
done

finish

#!/usr/bin/env bash
# A disk that fills up mid-run, a read-only output folder and an output path that cannot be a
# folder: a clear error naming the file, a run that stops cleanly (no crash), and everything saved
# before the fault still readable and resumable. The full disk is a real tmpfs of 300 KiB
# (mounting needs root or CAP_SYS_ADMIN; without it only the last check runs and the test is
# reported skipped).
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work"
demo="$root/pipelines/demo.yaml"
fail() { echo "FAIL: $*"; exit 1; }
expect_rc() {  # expect_rc <wanted> <log> <command...>: runs it, its stderr into <log>
  local wanted="$1" log="$2" rc=0
  shift 2
  "$@" > /dev/null 2> "$log" || rc=$?
  [ "$rc" = "$wanted" ] || { cat "$log"; fail "'$*' exited $rc, expected $wanted"; }
}
says() { grep -qF -- "$2" "$1" || { cat "$1"; fail "the error does not say '$2'"; }; }

# An output path under a regular file can never be a folder: refused before anything runs.
touch "$work/a_file"
expect_rc 2 "$work/not_a_folder.log" "$pnlidar" run "$demo" --frames 5 -q -o "$work/a_file/run"
says "$work/not_a_folder.log" "$work/a_file/run: cannot create the output folder"

disk="$work/disk"
mkdir -p "$disk"
if ! mount -t tmpfs -o size=300k pnlidar-test "$disk" 2> "$work/mount.log"; then
  echo "SKIP: cannot mount a small tmpfs here ($(cat "$work/mount.log")); the full-disk checks need root"
  exit 77
fi
trap 'umount "$disk" 2>/dev/null || true' EXIT

# 1. The demo (online learning) fills the disk with its samples: the learner's write fails, the
# run stops with that error first, naming the file and the reason, and exits 1 without a crash.
out="$disk/run"
expect_rc 1 "$work/full.log" "$pnlidar" run "$demo" --frames 300 -q -o "$out"
says "$work/full.log" "stage 'learner' (learning.batch)"
says "$work/full.log" "$out/samples/learner.libsvm"
says "$work/full.log" "No space left on device"
# What was saved whole before the fault reads back: every JSON file, the model included.
for f in "$out"/models/classify/latest.json "$out"/samples/learner.libsvm.json "$out"/samples/learner_rounds.json; do
  /usr/bin/python3 -c "import json, sys; json.load(open(sys.argv[1]))" "$f" || fail "$f does not read back"
done

# 2. With room again the run resumes and completes.
mount -o remount,size=64m "$disk"
expect_rc 0 "$work/resume.log" "$pnlidar" run "$demo" --frames 300 -q -o "$out" --resume
/usr/bin/python3 - "$out" <<'PY' || fail "the resumed run's outputs are incomplete"
import json, sys
out = sys.argv[1]
run = json.load(open(f"{out}/run.json"))
assert run["outcome"] == "completed", run["outcome"]
rounds = json.load(open(f"{out}/metrics.json"))["learner"]
assert rounds, "no learner metrics"
PY

# 3. A read-only output folder is found before the run starts (exit 2: nothing ran).
mount -o remount,ro "$disk"
expect_rc 2 "$work/read_only.log" "$pnlidar" run "$demo" --frames 5 -q -o "$out" --resume
says "$work/read_only.log" "$out: cannot write into the output folder: Read-only file system"
mount -o remount,rw "$disk"

# 4. Writers of other formats on a full disk: an error naming the file, never an abort.
rm -rf "${disk:?}"/* && mount -o remount,size=300k "$disk"
expect_rc 1 "$work/pcd.log" "$pnlidar" simulate tiny -q -o "$disk/pcd"
says "$work/pcd.log" "$disk/pcd/"
says "$work/pcd.log" "No space left on device"
rm -rf "${disk:?}"/*
expect_rc 1 "$work/bag.log" "$pnlidar" simulate tiny -q -o "$disk/scans.bag"
says "$work/bag.log" "$disk/scans.bag"
echo "disk faults: all refused cleanly"

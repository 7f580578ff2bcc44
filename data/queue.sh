# Sourced by the run scripts under data/: one resumable simulation run in a
# shared queue. Start a script once per free core: a run being made by
# another copy is skipped (a lock file beside it), a complete run is skipped,
# and an interrupted one resumes from its last checkpoint.
#
#   queue_run WORKDIR NAME SIMULATE_ARGS...   (without --out and --resume)
#
# QUEUE_SKIP: names (one a line) whose results are committed already
# (data/committed_runs.py): skipped unless their file is here, so that a
# queue restarted on a machine that lost its work folder makes only what is
# missing. QUEUE_REDO=1 makes them again.

queue_py=/usr/bin/python3

# 0 when the run file exists and its run finished.
queue_complete() {
  [ -e "$1" ] && "$queue_py" -c 'import h5py, sys; sys.exit(0 if int(h5py.File(sys.argv[1], "r").attrs.get("complete", 0)) == 1 else 1)' "$1" 2>/dev/null
}

queue_run() {
  local work=$1 name=$2; shift 2
  local out="$work/$name.h5"
  if queue_complete "$out"; then echo "$name: complete"; return 0; fi
  if [ ! -e "$out" ] && [ "${QUEUE_REDO:-0}" != 1 ] && grep -qxF -- "$name" <<<"${QUEUE_SKIP:-}"; then
    echo "$name: committed"; return 0
  fi
  # A fill that cannot reach its target Phi is an outcome, not a failure to
  # retry: its message is kept in NAME.failed.
  if [ -e "$work/$name.failed" ]; then echo "$name: no bed ($(cat "$work/$name.failed"))"; return 0; fi
  local lock
  exec {lock}>"$work/$name.lock"
  if ! flock -n "$lock"; then echo "$name: being run by another copy"; exec {lock}>&-; return 0; fi
  local args=("$@" --out "$out")
  [ -e "$out" ] && args+=(--resume)
  echo "$name: start $(date -u +%FT%TZ)"
  local t0=$SECONDS
  echo "== $(date -u +%FT%TZ) ${args[*]}" >> "$work/$name.log"
  "$exe" simulate "${args[@]}" >> "$work/$name.log" 2>&1
  local rc=$?
  if [ $rc -ne 0 ] && tail -n 1 "$work/$name.log" | grep -q "not reached within"; then
    tail -n 1 "$work/$name.log" | sed 's/^drumseg simulate: error: //' > "$work/$name.failed"
  fi
  exec {lock}>&-
  echo "$name: exit $rc after $((SECONDS - t0)) s wall $(date -u +%FT%TZ)"
}

# queue_jobs WORKDIR FILTER: the jobs of `drumseg sweep --emit-jobs` on
# standard input, one queue_run each (those whose name matches FILTER). Each
# emitted command is `EXE simulate ARGS... --out PATH`, with --resume when
# its file existed: queue_run takes ARGS and adds --out and --resume itself.
queue_jobs() {
  local work=$1 filter=$2 job out name w
  local -a words args
  while IFS= read -r job; do
    eval "words=($job)"
    out=${words[-1]}
    name=$(basename "$out" .h5)
    [[ "$name" =~ $filter ]] || continue
    args=()
    for w in "${words[@]:2:${#words[@]}-4}"; do [ "$w" != --resume ] && args+=("$w"); done
    queue_run "$work" "$name" "${args[@]}"
  done
}

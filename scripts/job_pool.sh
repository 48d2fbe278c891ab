# Sourced by sanitize.sh and fuzz.sh: runs independent jobs (test binaries, fuzz targets)
# at most N at a time. Each job is single-threaded for most of its run, so on a 2-core
# machine running them one after the other leaves a core idle.
#
#   pool_start N               at most N jobs at once (call once)
#   pool_add NAME LOG CMD...   runs CMD (a command or a shell function) with its stdout and
#                              stderr in LOG; waits first while N jobs are running
#   pool_wait                  waits for every job; prints one line per job, in the order
#                              they were added, with the LOG of each failed one; returns
#                              non-zero if any failed
# Job names must be unique; each job's exit status is kept in a file, so no status is lost
# to bash's job table however the jobs end.

pool_start() {
  pool_max=$1
  pool_names=()
  pool_logs=()
  pool_dir=$(mktemp -d)
}

pool_add() {
  local name=$1 log=$2
  shift 2
  while [ "$(jobs -rp | wc -l)" -ge "$pool_max" ]; do wait -n 2> /dev/null || true; done
  pool_names+=("$name")
  pool_logs+=("$log")
  (
    start=$SECONDS
    status=0
    "$@" > "$log" 2>&1 || status=$?
    echo "$status $((SECONDS - start))" > "$pool_dir/$name.status"
  ) &
}

pool_wait() {
  wait
  local failed=0 i name status seconds
  for i in "${!pool_names[@]}"; do
    name=${pool_names[$i]}
    if [ -f "$pool_dir/$name.status" ]; then
      read -r status seconds < "$pool_dir/$name.status"
    else
      status="lost" seconds="?"
    fi
    if [ "$status" = 0 ]; then
      echo "-- $name: ok (${seconds} s)"
    else
      echo "-- $name: FAILED (exit $status, ${seconds} s); its output:"
      tail -n 200 "${pool_logs[$i]}"
      failed=1
    fi
  done
  rm -rf "$pool_dir"
  return "$failed"
}

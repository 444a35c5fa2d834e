# Sourced by the bench scripts: the median of numbers, and whole-process timing.
# (bash; `runs` is the number of runs, set by the script that sources this.)

median() {  # numbers on stdin, one per line
  sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

seconds_of() {  # command...: the wall-clock seconds it takes (its output and status ignored)
  local start end
  start=$(date +%s.%N)
  "$@" >/dev/null 2>&1 || true
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

time_runs() {  # command...: the median over `runs` runs
  for _ in $(seq "$runs"); do
    seconds_of "$@"
  done | median
}

#!/usr/bin/env bash
# fuzz/run_fuzz.sh passes only when the fuzzer exits 0 AND completed its runs: stand-in fuzzers
# that complete, that report a leak after completing (exit 1), that crash, and that exit 0 early.
set -euo pipefail
run_fuzz="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir "$work/seeds"
fake() {  # fake NAME EXIT_CODE PRINT_DONE
  printf '#!/usr/bin/env bash\n%s\nexit %s\n' \
    "$([ "$3" = yes ] && echo 'echo "Done 300 runs in 1 second(s)"' || echo 'echo "INFO: started"')" \
    "$2" >"$work/$1"
  chmod +x "$work/$1"
}
fake complete 0 yes
fake leak_after_done 1 yes
fake crash 77 no
fake early_exit 0 no
expect() {  # expect NAME PASS|FAIL
  rc=0
  bash "$run_fuzz" "$work/$1" "$work/seeds" 300 >/dev/null 2>&1 || rc=$?
  if { [ "$2" = PASS ] && [ "$rc" -ne 0 ]; } || { [ "$2" = FAIL ] && [ "$rc" -eq 0 ]; }; then
    echo "$1: exit $rc, expected $2"
    exit 1
  fi
}
expect complete PASS
expect leak_after_done FAIL
expect crash FAIL
expect early_exit FAIL
echo "fuzz pass rule: ok"

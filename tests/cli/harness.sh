# Shared by the CLI test scripts (sourced): a scratch directory removed on exit, pass/fail counts, and
#   expect NAME CODE COMMAND...   run COMMAND (stdout, stderr in $tmp/out, $tmp/err), check its exit code
#   contains NAME FILE TEXT       FILE contains TEXT
# A script ends with `finish`: prints the counts, fails if any check failed.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 passes=0
ok() { passes=$((passes + 1)); }
bad() { echo "FAIL $1"; fails=$((fails + 1)); }
expect() {
  local name=$1 want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
  if [ "$got" -eq "$want" ]; then ok; else bad "$name: exit $got, expected $want"; cat "$tmp/out" "$tmp/err"; fi
}
contains() { if grep -qF -- "$3" "$2"; then ok; else bad "$1: '$3' not in $2"; cat "$2"; fi; }
finish() {
  echo "$passes passed, $fails failed"
  [ "$fails" -eq 0 ]
}

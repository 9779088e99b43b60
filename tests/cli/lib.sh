# Helpers of the command-line test scripts (sourced): a failure message and
# an exit-code check that also catches a hang.
fail() { echo "FAIL: $*"; exit 1; }
expect_rc() {  # expect_rc CODE LOG command...: runs command (at most 120 s), output to LOG
  local code=$1 log=$2; shift 2
  timeout 120 "$@" > "$log" 2>&1
  local rc=$?
  [ $rc -eq "$code" ] || fail "'$*' exited $rc, expected $code: $(tail -c 800 "$log")"
}

# Sourced by the e2e case scripts (run_case.sh, run_two_player.sh), after they set `name`.
# fail MESSAGE: the case's failure line, exit 1.
# stage LABEL LOG command...: runs the command with its output in LOG; on failure prints the
# command and the log's last 40 lines, then fails the case with LABEL.
fail() { echo "E2E FAIL [$name] $*"; exit 1; }
stage() {
  local label=$1 log=$2
  shift 2
  if ! "$@" > "$log" 2>&1; then
    echo "--- $label failed: $*"
    tail -n 40 "$log"
    fail "$label"
  fi
}

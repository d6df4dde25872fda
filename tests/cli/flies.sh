# Sourced by the CLI tests: `flies COMMAND...` runs an afsmc command that flies runs and publishes
# them, and succeeds when it did — exit 0 (every run passed its acceptance) or 4 (a run finished
# and failed it: the short runs of these tests do, and their verdict is not what they test).
flies() {
  local s=0
  "$@" || s=$?
  [ "$s" -eq 0 ] || [ "$s" -eq 4 ]
}

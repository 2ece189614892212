#!/bin/sh
# rostest FILE..., one after the other, and when one fails the test
# programs' own output: rostest keeps it in $ROS_HOME/log, out of the CI
# log, so a failure (or a hang's stacks, printed by HangWatch) would
# otherwise not show which test it was.
status=0
for test in "$@"; do
  marker=$(mktemp)
  rostest "$test"
  rc=$?
  if [ "$rc" -ne 0 ]; then
    status=$rc
    find "$ROS_HOME/log" -newer "$marker" -name '*-stdout.log' | while read -r f; do
      echo "---- the end of $f"
      tail -n 300 "$f"
    done
  fi
  rm -f "$marker"
done
exit "$status"

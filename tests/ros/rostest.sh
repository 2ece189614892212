#!/bin/sh
# rostest FILE, and when it fails the test programs' own output: rostest
# keeps it in $ROS_HOME/log, out of the CI log, so a failure (or a hang's
# stacks, printed by HangWatch) would otherwise not show which test it was.
marker=$(mktemp)
rostest "$@"
rc=$?
if [ "$rc" -ne 0 ]; then
  find "$ROS_HOME/log" -newer "$marker" -name '*-stdout.log' | while read -r f; do
    echo "---- the end of $f"
    tail -n 300 "$f"
  done
fi
rm -f "$marker"
exit "$rc"

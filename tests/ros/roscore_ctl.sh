#!/usr/bin/env bash
# roscore_ctl.sh start|stop -- CTest FIXTURES_SETUP / FIXTURES_CLEANUP of the ros_master tests.
# ROS_MASTER_URI (private port), ROS_HOME and ROS_LOG_DIR come from the tests' ENVIRONMENT.
set -euo pipefail
export PATH="/usr/bin:$PATH"
port="${ROS_MASTER_URI##*:}"; port="${port%/}"
pidfile="$ROS_HOME/roscore.pid"
case "$1" in
  start)
    mkdir -p "$ROS_LOG_DIR"
    if timeout 10 rostopic list >/dev/null 2>&1; then echo "a master already answers on $ROS_MASTER_URI"; exit 1; fi
    # setsid: own process group (killed as a group); all fds redirected, else CTest waits on the pipe
    setsid roscore -p "$port" >"$ROS_LOG_DIR/roscore.out" 2>&1 </dev/null &
    echo $! >"$pidfile"
    for _ in $(seq 1 300); do
      if timeout 10 rostopic list 2>/dev/null | grep -q '^/rosout$'; then echo "roscore up on $ROS_MASTER_URI"; exit 0; fi
      kill -0 "$(cat "$pidfile")" 2>/dev/null || break
      sleep 0.1
    done
    echo "roscore failed to come up"; cat "$ROS_LOG_DIR/roscore.out"; exit 1 ;;
  stop)
    [ -f "$pidfile" ] || exit 0
    pid=$(cat "$pidfile"); rm -f "$pidfile"
    kill -TERM -- "-$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || exit 0; sleep 0.1; done
    kill -KILL -- "-$pid" 2>/dev/null || true ;;
  *) echo "usage: $0 start|stop"; exit 2 ;;
esac

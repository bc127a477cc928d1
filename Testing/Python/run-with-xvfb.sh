#!/usr/bin/env bash
# Runs a command on a private Xvfb display, numbered from 100 up (never :0)
# and reported on a pipe (-displayfd); the display is then checked with a real
# client (xdpyinfo) before the command runs, and the server restarted if it
# does not answer: on a loaded machine with several servers starting at once,
# xvfb-run -a and a bare -displayfd both gave "bad X server connection".
set -u
start_server() {
  local fifo
  fifo=$(mktemp -u)
  mkfifo "$fifo"
  # -noreset: by default the server resets when its last client leaves, and a
  # client connecting during the reset gets "bad X server connection".
  # A display number far from :0: a pvbatch without DISPLAY falls back to :0,
  # and a test running beside an Xvfb there connected to it and died with it
  # ("X connection to :0 broken").
  Xvfb ":$1" -displayfd 3 -screen 0 1024x768x24 -nolisten tcp -noreset 3>"$fifo" >/dev/null 2>&1 &
  xvfb=$!
  display=""
  read -r -t 60 display <"$fifo"
  rm -f "$fifo"
  [ -n "$display" ] || return 1
  for _ in $(seq 1 50); do
    xdpyinfo -display ":$display" >/dev/null 2>&1 && return 0
    sleep 0.2
  done
  return 1
}

for attempt in 1 2 3 4 5; do
  # Another test's server may hold the number: the next attempt tries another.
  if start_server $((100 + ($$ * 7 + attempt * 131) % 800)); then
    DISPLAY=":$display" "$@"
    status=$?
    kill "$xvfb" 2>/dev/null
    wait "$xvfb" 2>/dev/null
    exit $status
  fi
  echo "run-with-xvfb: Xvfb display '${display}' did not answer (attempt $attempt)" >&2
  kill "$xvfb" 2>/dev/null
  wait "$xvfb" 2>/dev/null
done
exit 1
